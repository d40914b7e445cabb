#include <catch2/catch.hpp>

#include "core/rng.h"
#include "warp/lattice.h"
#include "warp/lattice_warp.h"

using namespace ib;

TEST_CASE("embedding round trip in strongly deformed quads", "[warp][lattice]") {
    Lattice l;
    l.cell = 32;
    // Two quads sharing an edge, strongly non-affine.
    l.first = {{0, 0}, {40, 5}, {90, -10}, {0, 30}, {25, 70}, {100, 45}};
    l.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    l.second = l.first;
    QuadLocator loc(l, l.first);
    Rng rng(3);
    int same_quad = 0;
    for (int i = 0; i < 2000; ++i) {
        const int q = int(rng.below(2));
        const double u = rng.uniform(), v = rng.uniform();
        const Vec2 p = bilinear(l.first, l.quads[size_t(q)], u, v);
        const LatticeCoords c = loc.locate(p);
        REQUIRE(c.quad >= 0);
        CHECK(glm::distance(bilinear(l.first, l.quads[size_t(c.quad)], c.u, c.v), p) < 1e-6);
        if (c.quad == q) {  // off the shared edge, the coordinates are the ones drawn
            ++same_quad;
            CHECK(c.u == Approx(u).margin(1e-9));
            CHECK(c.v == Approx(v).margin(1e-9));
        }
    }
    CHECK(same_quad > 1990);  // only points on the shared edge may land in the other quad
    CHECK(loc.locate({-50, -50}).quad == -1);
    // Just outside: the nearest quad with extrapolated coordinates reproduces the point.
    const LatticeCoords n = loc.nearest({-2, 10});
    REQUIRE(n.quad == 0);
    CHECK(n.u < 0);
    CHECK(glm::distance(bilinear(l.first, l.quads[0], n.u, n.v), Vec2(-2, 10)) < 1e-6);
}

TEST_CASE("a lattice warp carries points with their quads", "[warp][lattice]") {
    LatticeUnit unit;
    unit.lattice.cell = 10;
    unit.lattice.first = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    unit.lattice.quads = {{0, 1, 2, 3}};
    unit.lattice.second = {{20, 0}, {30, 0}, {30, 10}, {20, 10}};  // translated by 20
    const LatticeWarp warp({unit});
    const Embedding e1 = warp.embed(KeySide::First, {{5, 5}, {2, 8}});
    CHECK(e1.unit == 0);
    CHECK(e1.first_outside == -1);
    const Embedding e2 = warp.embed(KeySide::Second, {{25, 5}});
    std::vector<Vec2> out;
    warp.at(0.5)->apply(e1, out);
    CHECK(glm::distance(out[0], Vec2(15, 5)) < 1e-9);
    warp.at(0.5)->apply(e2, out);
    CHECK(glm::distance(out[0], Vec2(15, 5)) < 1e-9);  // key-2 points warped backward meet them
    warp.at(1.0)->apply(e1, out);
    CHECK(glm::distance(out[0], Vec2(25, 5)) < 1e-9);
    // Points in no quad: the unit is still chosen by majority, the point reported.
    const Embedding e3 = warp.embed(KeySide::First, {{5, 5}, {5, 5}, {12, 5}});
    CHECK(e3.unit == 0);
    CHECK(e3.first_outside == 2);
    const Embedding none = warp.embed(KeySide::First, {{50, 50}});
    CHECK(none.unit == -1);
    warp.at(0.5)->apply(none, out);
    CHECK(out[0] == Vec2(50, 50));
}

TEST_CASE("a covering lattice holds every point", "[warp][lattice]") {
    const std::vector<Vec2> pts = {{3, 4}, {100, 40}, {-20, 75}};
    const Lattice l = covering_lattice(pts, 32, 1);
    QuadLocator loc(l, l.first);
    for (const Vec2& p : pts) {
        const LatticeCoords c = loc.locate(p);
        REQUIRE(c.quad >= 0);
        CHECK(glm::distance(bilinear(l.first, l.quads[size_t(c.quad)], c.u, c.v), p) < 1e-9);
    }
    CHECK(l.first == l.second);
}

TEST_CASE("the covering lattice's quads are counted without building it", "[warp][lattice]") {
    const std::vector<Vec2> pts = {{3, 4}, {100, 40}, {-20, 75}, {101, 41}};
    for (int margin : {0, 1, 2}) {
        INFO("margin " << margin);
        CHECK(covering_quad_count(pts, 32, margin) == covering_lattice(pts, 32, margin).quads.size());
    }
    CHECK(covering_quad_count({}, 32, 1) == 0);
    CHECK(covering_quad_count(pts, 32, 0) == 3);  // two points share a cell
}

TEST_CASE("point location does not depend on the lattice's informative cell size", "[warp][lattice]") {
    Lattice l = covering_lattice({{100, 100}, {160, 130}}, 32, 1);
    for (double cell : {32.0, 0.01, 1e9}) {
        l.cell = cell;
        const QuadLocator locate(l, l.first);
        INFO("cell " << cell);
        for (const Vec2 p : {Vec2(100, 100), Vec2(160, 130)}) {
            const LatticeCoords c = locate.locate(p);  // found, and its coordinates give p back
            REQUIRE(c.quad >= 0);
            CHECK(glm::distance(bilinear(l.first, l.quads[size_t(c.quad)], c.u, c.v), p) < 1e-9);
        }
        CHECK(locate.locate({1000, 1000}).quad < 0);
    }
    // Far-away coordinates neither overflow nor hang.
    const QuadLocator locate(l, l.first);
    CHECK(locate.locate({1e300, -1e300}).quad < 0);
    CHECK(locate.nearest({1e300, 5}).quad >= 0);
}

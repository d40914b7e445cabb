#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "warp/lattice_warp.h"
#include "warp/motion_path.h"

using namespace ib;

namespace {

// A 2 x 1 lattice of 40 px quads, moved 200 px right between the keys.
Lattice moved_strip() {
    Lattice l;
    l.cell = 40;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) l.first.emplace_back(40.0 * x, 40.0 * y);
    for (const Vec2& p : l.first) l.second.push_back(p + Vec2(200, 0));
    l.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    return l;
}

// The arc length of the path from its start to where it is at share s.
double length_to(const MotionPath& m, double s) {
    const Vec2 end = m.at(s, 0);
    double length = 0;
    Vec2 previous = m.bezier[0];
    for (int i = 1; i <= 4000; ++i) {
        const Vec2 p = m.bezier_at(i / 4000.0);
        if (glm::distance(p, end) < 0.05) return length + glm::distance(previous, end);
        length += glm::distance(previous, p);
        previous = p;
    }
    return length;
}

}  // namespace

TEST_CASE("a motion path is read at arc-length shares, with its offset", "[warp][paths]") {
    MotionPath m;
    m.bezier = {Vec2(0, 0), Vec2(0, 100), Vec2(100, 100), Vec2(300, 0)};  // fast at one end, slow at the other
    const double total = length_to(m, 1.0);
    CHECK(m.at(0, 0) == m.bezier[0]);
    CHECK(glm::distance(m.at(1, 0), m.bezier[3]) < 1e-9);
    CHECK(length_to(m, 0.5) == Approx(0.5 * total).epsilon(0.01));
    CHECK(length_to(m, 0.25) == Approx(0.25 * total).epsilon(0.01));
    // The local offset moves the share read at time t.
    m.offset = {Vec2(0, 0), Vec2(0.5, 0.2), Vec2(1, 0)};
    CHECK(m.offset_at(0.25) == Approx(0.1));
    CHECK(glm::distance(m.at(0.3, 0.5), MotionPath{m.quad, m.u, m.v, m.bezier, {}}.at(0.5, 0.5)) < 1e-9);
    CHECK(m.at(0.95, 0.5) == m.bezier[3]);  // clamped
    CHECK(check_motion_path(m, 0).find("quad") != std::string::npos);
    m.quad = 0;
    CHECK(check_motion_path(m, 1).empty());
    m.bezier[2].x = std::nan("");
    CHECK(check_motion_path(m, 1).find("finite") != std::string::npos);
}

TEST_CASE("a unit whose lattice point follows an arc moves along it", "[warp][paths]") {
    LatticeUnit unit;
    unit.lattice = moved_strip();
    MotionPath m;
    m.quad = 0;
    m.u = 0.5;
    m.v = 0.5;  // the centre of the first quad: (20, 20) on key 1, (220, 20) on key 2
    m.bezier = {Vec2(20, 20), Vec2(60, -120), Vec2(180, -120), Vec2(220, 20)};
    unit.paths.push_back(m);
    const LatticeWarp with_path({unit});
    unit.paths.clear();
    const LatticeWarp straight({unit});
    for (int k = 0; k <= 10; ++k) {
        const double t = k / 10.0;
        INFO("t " << t);
        const std::vector<Vec2> v = with_path.vertices_at(0, t);
        const Vec2 point = bilinear(v, unit.lattice.quads[0], 0.5, 0.5);
        CHECK(glm::distance(point, m.at(t, t)) < 0.5);
        // The lattice keeps its shape (it only moves) ...
        CHECK(glm::distance(v[1] - v[0], Vec2(40, 0)) < 0.5);
        CHECK(glm::distance(v[3] - v[0], Vec2(0, 40)) < 0.5);
        // ... while without the path it moves in a straight line.
        CHECK(bilinear(straight.vertices_at(0, t), unit.lattice.quads[0], 0.5, 0.5).y == Approx(20).margin(1e-6));
    }
    // Halfway, the arc is far above the chord.
    CHECK(bilinear(with_path.vertices_at(0, 0.5), unit.lattice.quads[0], 0.5, 0.5).y < -60);
    // The keys are the keys.
    CHECK(glm::distance(with_path.vertices_at(0, 0)[5], Vec2(80, 40)) < 1e-3);
    CHECK(glm::distance(with_path.vertices_at(0, 1)[5], Vec2(280, 40)) < 1e-3);
}

#include <catch2/catch.hpp>

#include "warp/arap.h"
#include "warp/lattice.h"

using namespace ib;

namespace {

// A cols x rows grid of quads of size `cell` with its top-left corner at o.
Lattice grid_lattice(int cols, int rows, double cell, Vec2 o = {0, 0}) {
    Lattice l;
    l.cell = cell;
    for (int r = 0; r <= rows; ++r)
        for (int c = 0; c <= cols; ++c) l.first.push_back(o + cell * Vec2(c, r));
    auto v = [&](int c, int r) { return r * (cols + 1) + c; };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) l.quads.push_back({v(c, r), v(c + 1, r), v(c + 1, r + 1), v(c, r + 1)});
    l.second = l.first;
    return l;
}

Vec2 rotate(Vec2 p, Vec2 c, double a) {
    const Vec2 d = p - c;
    return c + Vec2(std::cos(a) * d.x - std::sin(a) * d.y, std::sin(a) * d.x + std::cos(a) * d.y);
}

double signed_area(Vec2 a, Vec2 b, Vec2 c) { return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)); }

}  // namespace

TEST_CASE("ARAP: a rigid 90 degree rotation passes through 45 degrees keeping areas", "[warp][arap]") {
    Lattice l = grid_lattice(4, 3, 32, {100, 100});
    const Vec2 c(164, 148);
    for (Vec2& p : l.second) p = rotate(p, c, M_PI / 2) + Vec2(30, -10);
    const auto data = arap_precompute(l);
    const auto mid = arap_solve(*data, 0.5);
    for (const Quad& q : l.quads) {
        for (const std::array<int, 3> tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
            const Vec2 a0 = l.first[size_t(tri[0])], a1 = l.first[size_t(tri[1])];
            const Vec2 b0 = mid[size_t(tri[0])], b1 = mid[size_t(tri[1])];
            const double angle = std::atan2(b1.y - b0.y, b1.x - b0.x) - std::atan2(a1.y - a0.y, a1.x - a0.x);
            CHECK(std::remainder(angle - M_PI / 4, 2 * M_PI) == Approx(0).margin(1e-6));
            const double rest = signed_area(l.first[size_t(tri[0])], l.first[size_t(tri[1])], l.first[size_t(tri[2])]);
            const double now = signed_area(mid[size_t(tri[0])], mid[size_t(tri[1])], mid[size_t(tri[2])]);
            CHECK(now == Approx(rest).epsilon(0.01));
            // Linear interpolation would halve the area here.
            const Vec2 l0 = 0.5 * (l.first[size_t(tri[0])] + l.second[size_t(tri[0])]);
            const Vec2 l1 = 0.5 * (l.first[size_t(tri[1])] + l.second[size_t(tri[1])]);
            const Vec2 l2 = 0.5 * (l.first[size_t(tri[2])] + l.second[size_t(tri[2])]);
            CHECK(signed_area(l0, l1, l2) < 0.6 * rest);
        }
    }
}

TEST_CASE("ARAP: t = 0 and t = 1 give the key configurations", "[warp][arap]") {
    Lattice l = grid_lattice(5, 4, 16);
    // A non-rigid deformation: shear, stretch and a bend.
    for (Vec2& p : l.second) p = Vec2(p.x * 1.3 + 0.2 * p.y, p.y * 0.8 + 0.002 * p.x * p.x) + Vec2(5, 7);
    const auto data = arap_precompute(l);
    const auto at0 = arap_solve(*data, 0), at1 = arap_solve(*data, 1);
    for (size_t v = 0; v < l.vertex_count(); ++v) {
        CHECK(glm::distance(at0[v], l.first[v]) < 1e-6);
        CHECK(glm::distance(at1[v], l.second[v]) < 1e-6);  // t = 1 gives the second key back (measured 3e-9)
    }
}

TEST_CASE("ARAP: a pure translation moves every vertex linearly", "[warp][arap]") {
    Lattice l = grid_lattice(3, 3, 32);
    for (Vec2& p : l.second) p += Vec2(40, -25);
    const auto data = arap_precompute(l);
    for (double t : {0.25, 0.5, 0.8}) {
        const auto V = arap_solve(*data, t);
        for (size_t v = 0; v < V.size(); ++v) CHECK(glm::distance(V[v], l.first[v] + t * Vec2(40, -25)) < 1e-6);
    }
}

TEST_CASE("ARAP: angles stay consistent across the ±π seam", "[warp][arap]") {
    Lattice l = grid_lattice(6, 1, 20);
    // Rotate by 170° to 190° along the strip: no triangle may jump by 2π.
    for (size_t v = 0; v < l.second.size(); ++v) {
        const double a = (170 + 20 * l.first[v].x / 120.0) * M_PI / 180;
        l.second[v] = rotate(l.first[v], {60, 10}, a);
    }
    // Halfway, every quad has turned about 90° (85° to 95°), none by -90°,
    // which a 2π jump in one triangle's angle would give.
    const auto mid = arap_solve(*arap_precompute(l), 0.5);
    for (const Quad& q : l.quads) {
        const Vec2 a = l.first[size_t(q[1])] - l.first[size_t(q[0])];
        const Vec2 b = mid[size_t(q[1])] - mid[size_t(q[0])];
        const double turned = std::atan2(b.y, b.x) - std::atan2(a.y, a.x);
        CHECK(std::fabs(std::remainder(turned - M_PI / 2, 2 * M_PI)) < 0.2);
    }
}

TEST_CASE("ARAP: disconnected parts each keep their centroid path", "[warp][arap]") {
    Lattice a = grid_lattice(2, 2, 10), b = grid_lattice(2, 2, 10, {100, 0});
    Lattice l = a;
    const int offset = int(l.first.size());
    l.first.insert(l.first.end(), b.first.begin(), b.first.end());
    for (Quad q : b.quads) {
        for (int& k : q) k += offset;
        l.quads.push_back(q);
    }
    l.second = l.first;
    for (size_t v = size_t(offset); v < l.second.size(); ++v) l.second[v] += Vec2(0, 50);  // only b moves
    const auto V = arap_solve(*arap_precompute(l), 0.5);
    for (size_t v = 0; v < size_t(offset); ++v) CHECK(glm::distance(V[v], l.first[v]) < 1e-6);
    for (size_t v = size_t(offset); v < V.size(); ++v) CHECK(glm::distance(V[v], l.first[v] + Vec2(0, 25)) < 1e-6);
}

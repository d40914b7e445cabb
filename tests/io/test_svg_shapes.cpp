#include <catch2/catch.hpp>

#include <cmath>

#include "io/svg_shapes.h"

using namespace ib;

TEST_CASE("ellipse outlines are closed and stay within the tolerance of the curve", "[io][svg]") {
    const double rx = 50, ry = 20, tol = 0.25;
    const std::vector<Vec2> e = ellipse_outline({100, 100}, rx, ry, tol);
    REQUIRE(e.size() >= 9);
    CHECK(e.front() == e.back());
    CHECK(glm::distance(e.front(), Vec2(150, 100)) < 1e-9);  // from angle 0
    for (size_t i = 1; i < e.size(); ++i) {
        const Vec2 m = 0.5 * (e[i - 1] + e[i]) - Vec2(100, 100);  // chord midpoints lie inside, close to the curve
        const double r = std::hypot(m.x / rx, m.y / ry);
        CHECK(r <= 1 + 1e-12);
        CHECK((1 - r) * ry <= tol + 1e-9);
    }
}

TEST_CASE("rect outlines are closed, square or with rounded corners", "[io][svg]") {
    const std::vector<Vec2> square = rect_outline({10, 20, 30, 40}, 0, 0, 0.25);
    CHECK(square == std::vector<Vec2>{{10, 20}, {40, 20}, {40, 60}, {10, 60}, {10, 20}});
    const std::vector<Vec2> round = rect_outline({10, 20, 30, 40}, 5, 8, 0.25);
    CHECK(glm::distance(round.front(), Vec2(15, 20)) < 1e-9);  // from (x + rx, y)
    CHECK(glm::distance(round.front(), round.back()) < 1e-9);
    for (const Vec2& p : round) {
        CHECK(p.x >= 10 - 1e-9);
        CHECK(p.x <= 40 + 1e-9);
        CHECK(p.y >= 20 - 1e-9);
        CHECK(p.y <= 60 + 1e-9);
        CHECK(glm::distance(p, Vec2(10, 20)) > 2);  // the corner itself is cut
    }
}

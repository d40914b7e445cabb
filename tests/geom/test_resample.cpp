#include <catch2/catch.hpp>

#include "geom/resample.h"

using namespace ib;

TEST_CASE("uniform resampling spaces points evenly along the arc, ends kept", "[geom][resample]") {
    // An L of length 30: 7 points every 5 px, the corner among them.
    const std::vector<Vec2> l = {{0, 0}, {20, 0}, {20, 10}};
    const std::vector<Vec2> u = resample_uniform(l, 7);
    REQUIRE(u.size() == 7);
    CHECK(u.front() == l.front());
    CHECK(u.back() == l.back());
    CHECK(glm::distance(u[4], Vec2(20, 0)) < 1e-12);
    CHECK(glm::distance(u[5], Vec2(20, 5)) < 1e-12);
    // The same walk as the weighted resampling: equal points for equal spacing.
    std::vector<WeightedPoint> w;
    resample_weighted(l, 5.0, w);
    REQUIRE(w.size() == u.size());
    for (size_t i = 0; i < u.size(); ++i) CHECK(w[i].p == u[i]);
    // Degenerate lines: copies of their point, or nothing.
    CHECK(resample_uniform({{3, 4}, {3, 4}}, 3) == std::vector<Vec2>(3, Vec2(3, 4)));
    CHECK(resample_uniform({}, 3).empty());
}

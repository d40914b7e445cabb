#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "geom/resample.h"
#include "support.h"

using namespace ib;

TEST_CASE("arc length and cumulative length of a polyline", "[geom]") {
    const std::vector<Vec2> pts = {{0, 0}, {3, 4}, {3, 10}};
    CHECK(arc_length(pts) == Approx(11.0));
    const auto s = cumulative_length(pts);
    REQUIRE(s.size() == 3);
    CHECK(s[1] == Approx(5.0));
    CHECK(s[2] == Approx(11.0));
}

TEST_CASE("arc length is the in-order sum of its segments, to the bit, across blocks", "[geom]") {
    CHECK(arc_length(std::vector<Vec2>{}) == 0.0);
    CHECK(arc_length(std::vector<Vec2>{{3, 4}}) == 0.0);
    for (size_t n : {2, 63, 64, 65, 66, 129, 300}) {  // blocks of 64 segments
        INFO(n);
        std::vector<Vec2> pts;
        for (size_t i = 0; i < n; ++i) pts.push_back({0.37 * double(i * i % 17), 1.3 * std::sin(double(i))});
        double sequential = 0;
        for (size_t i = 1; i < n; ++i) sequential += glm::distance(pts[i - 1], pts[i]);
        CHECK(arc_length(pts) == sequential);
    }
}

TEST_CASE("weighted resampling keeps the length and the step", "[geom]") {
    const Stroke s = test::arc_stroke(0, {0, 0}, 50, 0, 2.0, 40);
    std::vector<WeightedPoint> out;
    resample_weighted(s.points, 2.5, out);
    double total = 0;
    for (const auto& w : out) total += w.weight;
    CHECK(total == Approx(arc_length(s)).epsilon(1e-12));
    REQUIRE(out.size() >= 2);
    CHECK(out.front().p == s.points.front());
    CHECK(glm::distance(out.back().p, s.points.back()) < 1e-9);
    for (size_t i = 1; i < out.size(); ++i) CHECK(glm::distance(out[i - 1].p, out[i].p) <= 2.5 + 1e-9);
}

TEST_CASE("resampling a zero-length stroke yields nothing", "[geom]") {
    std::vector<WeightedPoint> out;
    resample_weighted({{1, 1}, {1, 1}}, 2.5, out);
    CHECK(out.empty());
}

TEST_CASE("subdividing long segments keeps points and interpolates pressure", "[geom]") {
    Stroke s = test::line_stroke(0, {0, 0}, {10, 0}, 2);
    s.pressure = {0.0, 1.0};
    s.points.insert(s.points.begin() + 1, Vec2(0, 0));  // a duplicate, dropped
    s.pressure.insert(s.pressure.begin() + 1, 0.0);
    subdivide_long_segments(s, 4.0);
    REQUIRE(s.points.size() == 4);  // 0, 3.33, 6.67, 10
    CHECK(s.points.back() == Vec2(10, 0));
    CHECK(s.pressure[1] == Approx(1.0 / 3));
    for (size_t i = 1; i < s.size(); ++i) CHECK(glm::distance(s.points[i - 1], s.points[i]) <= 4.0);
    // No pressure is 1 everywhere, and stays none.
    Stroke plain = test::line_stroke(0, {0, 0}, {10, 0}, 2);
    plain.pressure.clear();
    subdivide_long_segments(plain, 4.0);
    CHECK(plain.points.size() == 4);
    CHECK(plain.pressure.empty());
    CHECK(plain.width(2) == plain.thickness);
}

TEST_CASE("bounding boxes overlap test", "[geom]") {
    const BBox a = bbox({{0, 0}, {10, 10}}), b = bbox({{10, 5}, {20, 6}}), c = bbox({{11, 0}, {12, 1}});
    CHECK(a.overlaps(b));
    CHECK_FALSE(a.overlaps(c));
    CHECK_FALSE(BBox().overlaps(a));
}

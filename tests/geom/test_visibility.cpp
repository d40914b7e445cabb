#include <catch2/catch.hpp>

#include <set>

#include "geom/resample.h"
#include "geom/visibility.h"

using namespace ib;

namespace {

Stroke line_with(const std::vector<double>& tau) {
    Stroke s;
    s.id = 3;
    for (size_t i = 0; i < tau.size(); ++i) s.points.emplace_back(10.0 * double(i), 0.0);
    s.pressure.assign(tau.size(), 1.0);
    s.visibility = tau;
    return s;
}

// The indices of `tau` visible at t.
std::vector<size_t> visible_indices(const std::vector<double>& tau, double t) {
    std::vector<size_t> v;
    for (size_t i = 0; i < tau.size(); ++i)
        if (visible_at(tau[i], t)) v.push_back(i);
    return v;
}

}  // namespace

TEST_CASE("visibility thresholds: appearing, disappearing, hidden, always", "[geom][visibility]") {
    // Appears at 0.4: absent before, present from then on.
    CHECK_FALSE(visible_at(0.4, 0.0));
    CHECK_FALSE(visible_at(0.4, 0.399));
    CHECK(visible_at(0.4, 0.4));
    CHECK(visible_at(0.4, 1.0));
    // Disappears at 0.6: present before, absent from then on.
    CHECK(visible_at(-0.6, 0.0));
    CHECK(visible_at(-0.6, 0.599));
    CHECK_FALSE(visible_at(-0.6, 0.6));
    CHECK_FALSE(visible_at(-0.6, 1.0));
    // Frite's "gone at once" (-1e-8) and its hidden points (-2); 0 is always shown.
    CHECK(visible_at(-1e-8, 0.0));
    CHECK_FALSE(visible_at(-1e-8, 0.01));
    for (double t : {0.0, 0.5, 1.0}) {
        CHECK_FALSE(visible_at(kHiddenThreshold, t));
        CHECK(visible_at(0.0, t));
    }
}

TEST_CASE("a visible run ends where the interpolated thresholds cross t", "[geom][visibility]") {
    // A stroke growing from its first point: thresholds 0, 0, 0.5, 1.
    const std::vector<double> tau = {0, 0, 0.5, 1};
    const VisibleRun at_quarter = visible_run(tau, 0.25);
    CHECK_FALSE(at_quarter.whole);
    CHECK(at_quarter.first == 0);
    CHECK(at_quarter.last == 1);
    CHECK(at_quarter.tail == Approx(0.5));  // halfway from threshold 0 to 0.5
    const std::vector<Vec2> points = {{0, 0}, {10, 0}, {20, 0}, {30, 0}};
    const std::vector<Vec2> cut = cut_to_run(points, at_quarter);
    REQUIRE(cut.size() == 3);
    CHECK(cut.back().x == Approx(15));
    // The growth is continuous: the visible length rises with t.
    double previous = 0;
    for (double t = 0; t <= 1.0; t += 0.05) {
        const double length = arc_length(cut_to_run(points, visible_run(tau, t)));
        CHECK(length >= previous - 1e-9);
        previous = length;
    }
    CHECK(previous == Approx(29));  // at t = 0.95: 0.9 of the last segment (threshold 0.5 -> 1)
    // Nothing visible, and everything.
    CHECK(visible_run({0.5, 0.7}, 0.2).none);
    CHECK(cut_to_run(points, visible_run({0.5, 0.6, 0.7, 0.8}, 0.2)).empty());
    CHECK(visible_run({0, 0, 0, 0}, 0.3).whole);
    CHECK(visible_run({}, 0.3).whole);
    // A disappearing end: it retracts.
    const std::vector<double> leaving = {0, 0, -0.5, -0.5};
    const VisibleRun at_point_seven = visible_run(leaving, 0.7);
    CHECK(at_point_seven.last == 1);
    CHECK(at_point_seven.tail == 0);  // from "always" to "gone at 0.5": no slope to follow
}

TEST_CASE("strokes split for visibility are visible in one run at every t", "[geom][visibility]") {
    // Three valleys of appearance times, a disappearing end and hidden points:
    // not one run as it is.
    const Stroke s = line_with({0.8, 0.6, 0.4, 0.2, 0.4, 0.6, 0.8, 0.6, 0.3, 0.1, 0.3, 0.5, 0.9, 0.7, 0.5, 0.2,
                                -0.4, -0.5, -0.7, -0.9, kHiddenThreshold, kHiddenThreshold, 0, 0});
    const std::vector<Stroke> pieces = split_for_visibility(s);
    REQUIRE(pieces.size() > 1);
    for (const Stroke& p : pieces) {
        CHECK(p.id == s.id);
        CHECK(p.points.size() >= 2);
        CHECK(p.visibility.size() == p.points.size());
        CHECK(p.pressure.size() == p.points.size());
    }
    for (double t = 0; t <= 1.0; t += 0.01) {
        std::set<double> shown;  // x of every visible point, over the pieces
        for (const Stroke& p : pieces) {
            const std::vector<size_t> v = visible_indices(p.visibility, t);
            if (!v.empty()) CHECK(v.back() - v.front() + 1 == v.size());  // one run
            for (size_t i : v) shown.insert(p.points[i].x);
        }
        std::set<double> expected;
        for (size_t i : visible_indices(s.visibility, t)) expected.insert(s.points[i].x);
        CHECK(shown == expected);
    }
    // A stroke without thresholds is one piece, itself.
    Stroke plain = line_with({0, 0, 0});
    CHECK(split_for_visibility(plain).size() == 1);
}

TEST_CASE("visible parts: a stroke cut in two gets a second id", "[geom][visibility]") {
    const Stroke s = line_with({0, 0, 0, -0.3, -0.3, 0, 0, 0});
    std::vector<Stroke> before = visible_strokes({s}, 0.1);
    REQUIRE(before.size() == 1);
    CHECK(before[0].points.size() == 8);
    CHECK(before[0].visibility.empty());  // shown as it is
    const std::vector<Stroke> after = visible_strokes({s}, 0.5);
    REQUIRE(after.size() == 2);
    CHECK(after[0].id == 3);
    CHECK(after[1].id == 4);
    CHECK(after[0].points.back().x < 30);
    CHECK(after[1].points.front().x > 40);
    // A point only, between hidden ones (no segment shows), is no stroke; between
    // appearing ones it is the start of their growth.
    CHECK(visible_strokes({line_with({kHiddenThreshold, 0, kHiddenThreshold})}, 0.5).empty());
    const std::vector<Stroke> growing = visible_strokes({line_with({0.9, 0, 0.9})}, 0.45);
    REQUIRE(growing.size() == 1);
    CHECK(arc_length(growing[0]) == Approx(10));  // half of each neighbouring segment
}

TEST_CASE("subdivision keeps the thresholds, interpolated within one kind", "[geom][visibility]") {
    Stroke s = line_with({0.2, 0.6, -0.5});
    s.points = {{0, 0}, {8, 0}, {16, 0}};
    subdivide_long_segments(s, 4);
    REQUIRE(s.points.size() == 5);
    REQUIRE(s.visibility.size() == 5);
    CHECK(s.visibility[1] == Approx(0.4));  // between two appearing points
    CHECK(s.visibility[3] == Approx(-0.5)); // between kinds: the nearer (the later, at u = 0.5)
    Stroke plain = line_with({0, 0, 0});
    plain.visibility.clear();
    subdivide_long_segments(plain, 4);
    CHECK(plain.visibility.empty());
}

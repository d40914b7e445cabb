#include <catch2/catch.hpp>

#include "metrics/stroke_matching.h"

using namespace ib;

namespace {

TrackedStroke stroke(KeySide side, int key_stroke, double y) {
    TrackedStroke s;
    s.side = side;
    s.key_stroke = key_stroke;
    for (int i = 0; i < 5; ++i) s.points.push_back({10.0 * i, y});
    s.length = 40;
    return s;
}

}  // namespace

TEST_CASE("strokes match only within their key stroke, nearest pairs first", "[metrics][matching]") {
    CHECK(stroke_distance(stroke(KeySide::First, 0, 0), stroke(KeySide::First, 0, 3)) == Approx(3));
    const std::vector<TrackedStroke> a = {stroke(KeySide::First, 0, 0), stroke(KeySide::First, 0, 10),
                                          stroke(KeySide::Second, 0, 0)};
    const std::vector<TrackedStroke> b = {stroke(KeySide::First, 0, 9), stroke(KeySide::First, 1, 0),
                                          stroke(KeySide::First, 0, 1)};
    // a[1] and b[0] are 1 px apart, a[0] and b[2] too: both pairs; a[2] is
    // key 2's stroke 0 and b[1] another key stroke: neither matches.
    CHECK(match_strokes(a, b) == std::vector<int>{2, 0, -1});
    CHECK(match_strokes({}, b).empty());
}

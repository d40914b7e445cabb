// Stroke matching between frames (paper Sec. 4, "Stroke matching"): only
// strokes made from the same key stroke can match; greedy pairing by the
// spatial distance of Eq. 5.
#pragma once

#include <utility>
#include <vector>

#include "geom/stroke.h"
#include "warp/warp.h"

namespace ib {

// A synthesized stroke as the metrics see it.
struct TrackedStroke {
    KeySide side = KeySide::First;  // key of the interval it comes from
    int key_stroke = 0;  // index of its key stroke; strokes of one key stroke have one point count
    std::vector<Vec2> points;
    std::vector<Vec2> flow;  // reference motion flow v(x_i) per point (empty when unknown)
    double length = 0;
};

// Eq. 5: d = (1/|S|) sum_i |x_i(a) - x_i(b)|; requires equal point counts.
double stroke_distance(const TrackedStroke& a, const TrackedStroke& b);

// Greedy matching: among all pairs (i in a, j in b) from the same key stroke,
// repeatedly takes the pair of smallest distance (ties: smallest i, then j)
// and removes both. Returns match[i] = j, or -1 when a[i] is unmatched.
std::vector<int> match_strokes(const std::vector<TrackedStroke>& a, const std::vector<TrackedStroke>& b);

}  // namespace ib

// Stroke visibility: points that appear or disappear during an interval, as
// Frite's visibility tool marks them (<strokevisibility>, docs/formats.md,
// "Stroke visibility"). Each point of a stroke carries a threshold τ,
// read against the interval's interpolation time t in [0, 1]:
//   τ = 0            always visible;
//   0 < τ ≤ 1        appears: visible once t ≥ τ;
//   −1 ≤ τ < 0       disappears: visible while t < −τ;
//   τ < −1           never visible (Frite writes −2).
// A stroke is drawn where its points are visible; where visibility cuts it,
// the cut falls between a visible and a hidden point, where the thresholds
// (linearly interpolated along the segment) cross t, so a growing stroke
// grows smoothly rather than a segment at a time.
#pragma once

#include <cstddef>
#include <vector>

#include "geom/stroke.h"

namespace ib {

// The smallest and largest thresholds a document may give (Frite's "hidden").
constexpr double kHiddenThreshold = -2.0;
constexpr double kMaxThreshold = 1.0;

bool visible_at(double tau, double t);

// True when some point of `s` is ever hidden (a threshold other than 0).
bool has_visibility(const Stroke& s);

// The part of a polyline visible at t: points first..last, extended by a
// share `head` of the segment before `first` and `tail` of the one after
// `last` (each in [0, 1)). `none`: nothing is visible.
struct VisibleRun {
    size_t first = 0, last = 0;
    double head = 0, tail = 0;
    bool none = false;
    bool whole = true;  // every point visible: the polyline as it is
};

// The run of `tau`'s points visible at t, from the first visible point to
// the last (a stroke made by split_for_visibility is visible in one run at
// every t). An empty `tau` is visible everywhere.
VisibleRun visible_run(const std::vector<double>& tau, double t);

// `values` (one per point: positions, pressures, thresholds) cut to `run`;
// the ends are interpolated.
template <class T>
std::vector<T> cut_to_run(const std::vector<T>& values, const VisibleRun& run) {
    if (run.whole) return values;
    std::vector<T> out;
    if (run.none || values.empty()) return out;
    out.reserve(run.last - run.first + 3);
    if (run.head > 0) out.push_back(values[run.first] + run.head * (values[run.first - 1] - values[run.first]));
    out.insert(out.end(), values.begin() + long(run.first), values.begin() + long(run.last) + 1);
    if (run.tail > 0) out.push_back(values[run.last] + run.tail * (values[run.last + 1] - values[run.last]));
    return out;
}

// `s` drawn along `points` (its own points, warped and cut to `run`), with
// its pressure cut alike; no thresholds (shown as it is).
Stroke shown_stroke(const Stroke& s, std::vector<Vec2> points, const VisibleRun& run);

// `s` split into pieces each visible in one run at every t (neighbouring
// pieces share their end point), none shorter than a few points (such a
// piece may show a hidden point between visible ones); a stroke without
// visibility is one piece.
std::vector<Stroke> split_for_visibility(const Stroke& s);

// What of `s` is visible at t: its visible runs as strokes (points, pressure
// and thresholds cut), without thresholds of their own (shown as they are).
// The first keeps the stroke's id; later ones take ids from `next_id` on,
// which is advanced.
std::vector<Stroke> visible_parts(const Stroke& s, double t, long long& next_id);

// Every stroke of a layer as shown at t (visible_parts, ids kept unique).
std::vector<Stroke> visible_strokes(const std::vector<Stroke>& strokes, double t);

}  // namespace ib

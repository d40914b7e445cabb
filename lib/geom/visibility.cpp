#include "geom/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ib {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// split_for_visibility's shortest piece, in points (about 12 px of a key
// stroke subdivided to 4 px); a piece that short keeps a point or two that
// could be hidden while its neighbours show (its run spans them).
constexpr size_t kMinPiecePoints = 4;

// A threshold as the time span [appear, disappear) in which its point shows.
double appear_time(double tau) { return tau > 0 ? tau : (tau >= -1 ? 0.0 : kInf); }
double disappear_time(double tau) { return tau >= 0 ? kInf : (tau >= -1 ? -tau : -kInf); }

// Where, from a visible point (τ_in) towards a hidden one (τ_out), the
// interpolated span stops holding t: the share of the segment still shown.
double crossing_share(double tau_in, double tau_out, double t) {
    double share = 1.0;
    const double a_in = appear_time(tau_in), a_out = appear_time(tau_out);
    if (a_out > t) share = std::isfinite(a_out) ? std::min(share, (t - a_in) / (a_out - a_in)) : 0.0;
    const double b_in = disappear_time(tau_in), b_out = disappear_time(tau_out);
    if (b_out <= t)
        share = std::isfinite(b_out) && std::isfinite(b_in) ? std::min(share, (b_in - t) / (b_in - b_out)) : 0.0;
    return std::clamp(share, 0.0, 1.0);
}

// Points [first, last] (all visible at t, or the span from the first visible
// to the last) with their interpolated ends.
VisibleRun run_between(const std::vector<double>& tau, size_t first, size_t last, double t) {
    VisibleRun r;
    r.whole = false;
    r.first = first;
    r.last = last;
    if (first > 0) r.head = crossing_share(tau[first], tau[first - 1], t);
    if (last + 1 < tau.size()) r.tail = crossing_share(tau[last], tau[last + 1], t);
    return r;
}

// Tracks whether a sequence stays valley-shaped (non-increasing, then
// non-decreasing) as values are appended.
class ValleyShape {
public:
    // False when `v` (after `previous`) breaks the shape.
    bool add(double previous, double v) {
        if (rising_) return !(v < previous);
        if (v > previous) rising_ = true;
        return true;
    }

private:
    bool rising_ = false;
};

Stroke piece_of(const Stroke& s, size_t first, size_t last) {
    Stroke p = s;
    p.points.assign(s.points.begin() + long(first), s.points.begin() + long(last) + 1);
    if (!s.pressure.empty()) p.pressure.assign(s.pressure.begin() + long(first), s.pressure.begin() + long(last) + 1);
    p.visibility.assign(s.visibility.begin() + long(first), s.visibility.begin() + long(last) + 1);
    return p;
}

bool never_visible(const Stroke& s) {
    return std::all_of(s.visibility.begin(), s.visibility.end(), [](double tau) { return tau < -1; });
}

}  // namespace

bool visible_at(double tau, double t) { return appear_time(tau) <= t && t < disappear_time(tau); }

bool has_visibility(const Stroke& s) {
    return std::any_of(s.visibility.begin(), s.visibility.end(), [](double tau) { return tau != 0; });
}

VisibleRun visible_run(const std::vector<double>& tau, double t) {
    size_t first = tau.size(), last = 0;
    for (size_t i = 0; i < tau.size(); ++i)
        if (visible_at(tau[i], t)) {
            first = std::min(first, i);
            last = i;
        }
    VisibleRun run;
    if (tau.empty() || (first == 0 && last + 1 == tau.size())) return run;
    if (first == tau.size()) {
        run.whole = false;
        run.none = true;
        return run;
    }
    return run_between(tau, first, last, t);
}

Stroke shown_stroke(const Stroke& s, std::vector<Vec2> points, const VisibleRun& run) {
    Stroke out;
    out.id = s.id;
    out.thickness = s.thickness;
    out.color = s.color;
    out.from = s.from;
    out.points = std::move(points);
    if (!out.points.empty()) out.pressure = cut_to_run(s.pressure, run);
    return out;
}

// Greedy: a piece grows while its appear times stay valley-shaped and its
// disappear times peak-shaped; then the visible points at any t, those with
// appear ≤ t < disappear, are the intersection of two runs: one run.
std::vector<Stroke> split_for_visibility(const Stroke& s) {
    if (!has_visibility(s) || s.visibility.size() != s.points.size()) return {s};
    std::vector<Stroke> pieces;
    size_t start = 0;
    ValleyShape appear, disappear_negated;
    for (size_t i = 1; i < s.size(); ++i) {
        const bool fits = appear.add(appear_time(s.visibility[i - 1]), appear_time(s.visibility[i])) &&
                          disappear_negated.add(-disappear_time(s.visibility[i - 1]), -disappear_time(s.visibility[i]));
        // A piece of fewer than kMinPiecePoints points is extended instead:
        // a run of a few points would be a speck, and its candidates specks.
        if (fits || i - start < kMinPiecePoints) continue;
        pieces.push_back(piece_of(s, start, i - 1));
        start = i - 1;
        appear = ValleyShape();
        disappear_negated = ValleyShape();
        appear.add(appear_time(s.visibility[i - 1]), appear_time(s.visibility[i]));
        disappear_negated.add(-disappear_time(s.visibility[i - 1]), -disappear_time(s.visibility[i]));
    }
    pieces.push_back(piece_of(s, start, s.size() - 1));
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(), never_visible), pieces.end());
    return pieces;
}

std::vector<Stroke> visible_parts(const Stroke& s, double t, long long& next_id) {
    std::vector<Stroke> parts;
    if (!has_visibility(s) || s.visibility.size() != s.points.size()) {
        parts.push_back(s);
        parts.back().visibility.clear();
        return parts;
    }
    for (size_t i = 0; i < s.size();) {
        if (!visible_at(s.visibility[i], t)) {
            ++i;
            continue;
        }
        size_t last = i;
        while (last + 1 < s.size() && visible_at(s.visibility[last + 1], t)) ++last;
        const VisibleRun run = run_between(s.visibility, i, last, t);
        Stroke p = s;
        p.points = cut_to_run(s.points, run);
        if (!s.pressure.empty()) p.pressure = cut_to_run(s.pressure, run);
        p.visibility.clear();
        if (p.points.size() >= 2 && arc_length(p) > 0) {
            if (!parts.empty()) p.id = int(next_id++ % 2147483648LL);  // ids past 2^31 - 1 wrap
            parts.push_back(std::move(p));
        }
        i = last + 1;
    }
    return parts;
}

std::vector<Stroke> visible_strokes(const std::vector<Stroke>& strokes, double t) {
    long long next_id = 0;
    for (const Stroke& s : strokes) next_id = std::max(next_id, (long long)s.id + 1);
    std::vector<Stroke> out;
    for (const Stroke& s : strokes) {
        std::vector<Stroke> parts = visible_parts(s, t, next_id);
        out.insert(out.end(), std::make_move_iterator(parts.begin()), std::make_move_iterator(parts.end()));
    }
    return out;
}

}  // namespace ib

#include "synth/candidates.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "core/rng.h"
#include "density/density_map.h"

namespace ib {

static size_t median_index(const std::vector<Vec2>& points) { return points.size() / 2; }

std::vector<Vec2> linear_perturbation(const std::vector<Vec2>& points, const double L[4]) {
    std::vector<Vec2> out(points.size());
    if (points.empty()) return out;
    const Vec2 xm = points[median_index(points)];
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec2 d = points[i] - xm;
        out[i] = Vec2((1 + L[0]) * d.x + L[1] * d.y, L[2] * d.x + (1 + L[3]) * d.y) + xm;
    }
    return out;
}

Vec2 tangent_at(const std::vector<Vec2>& points, size_t i) {
    const size_t n = points.size();
    if (n < 2) return Vec2(1, 0);
    // Widen the difference until the two points differ (duplicates).
    for (size_t k = 1; k < n; ++k) {
        const size_t a = i >= k ? i - k : 0, b = std::min(n - 1, i + k);
        const Vec2 d = points[b] - points[a];
        const double len = glm::length(d);
        if (len > 0) return d / len;
    }
    return Vec2(1, 0);
}

std::vector<Vec2> slide(const std::vector<Vec2>& points, size_t j) {
    const size_t m = median_index(points);
    const Vec2 tm = tangent_at(points, m), tj = tangent_at(points, j);
    // R_{m->j}: rotation taking t(x_m) onto t(x_j).
    const double c = glm::dot(tm, tj), s = tm.x * tj.y - tm.y * tj.x;
    const Vec2 xm = points[m], xj = points[j];
    std::vector<Vec2> out(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec2 d = points[i] - xm;
        out[i] = Vec2(c * d.x - s * d.y, s * d.x + c * d.y) + xj;
    }
    return out;
}

SegmentIndex key_ink_index(const std::vector<Stroke>& key_strokes) {
    std::vector<const std::vector<Vec2>*> lines;
    for (const Stroke& s : key_strokes) lines.push_back(&s.points);
    return SegmentIndex(lines, kInkOffsetCap, 4.0);
}

// Mean distance of a candidate's points to the key's ink; once the sum shows
// the mean must pass `limit`, it stops (the candidate is rejected anyway)
// and returns a value above it.
static double ink_offset(const std::vector<Vec2>& points, const SegmentIndex& ink, double limit) {
    const double budget = limit * double(points.size());
    double sum = 0;
    for (const Vec2& p : points) {
        // Nothing beyond what is left of the budget can keep it: search no further.
        sum += ink.distance(p, budget - sum + 1e-9);
        if (sum > budget) return sum / double(points.size());
    }
    return points.empty() ? 0.0 : sum / double(points.size());
}

std::vector<Candidate> generate_candidates(const KeyStrokeSource& key, const GridSpec& grid,
                                           const DensityParams& density, const CandidateParams& params, uint64_t seed) {
    const Stroke& key_stroke = key.stroke;
    const int key_stroke_index = key.index;
    const SegmentIndex* key_ink = key.key_ink;
    std::vector<Candidate> out;
    out.push_back({key_stroke_index, key_stroke.id, 0, key_stroke.points});
    if (key_stroke.points.size() < 2 || params.per_stroke <= 0) return out;

    // D_S of the key stroke, for the filter; only its bounding box is stamped.
    const DensityMap key_density = polyline_density(key_stroke.points, grid, density);
    const double threshold =
        params.filter_level * *std::max_element(key_density.value.begin(), key_density.value.end());

    const bool ink_filter = params.max_ink_offset < std::numeric_limits<double>::infinity();
    std::optional<SegmentIndex> own_ink;
    if (ink_filter && !key_ink) key_ink = &own_ink.emplace(key_ink_index({key_stroke}));

    Rng rng(seed);
    for (int k = 0; k < params.per_stroke; ++k) {
        // (a) linear perturbation about the median point (Eq. 1).
        const double r = params.linear_range;
        const double L[4] = {rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r)};
        std::vector<Vec2> pts = linear_perturbation(key_stroke.points, L);

        // (b) sliding to a random point within a quarter of the arc length of the median (Eq. 2).
        const std::vector<double> s = cumulative_length(pts);
        const size_t m = median_index(pts);
        const double reach = params.slide_fraction * s.back();
        std::vector<size_t> reachable;
        for (size_t j = 0; j < pts.size(); ++j)
            if (std::fabs(s[j] - s[m]) < reach) reachable.push_back(j);
        const size_t j = reachable.empty() ? m : reachable[rng.below(reachable.size())];
        if (j != m) pts = slide(pts, j);

        // (c) density filtering: enough points where D_S exceeds the level.
        size_t covered = 0;
        for (const Vec2& p : pts)
            if (key_density.at(p) > threshold) ++covered;
        if (double(covered) < params.min_coverage * double(pts.size())) continue;
        // (d) the ink filter: on the key's ink, on average.
        const double offset = ink_filter ? ink_offset(pts, *key_ink, params.max_ink_offset) : 0.0;
        if (offset > params.max_ink_offset) continue;
        out.push_back({key_stroke_index, key_stroke.id, k + 1, std::move(pts), offset});
    }
    return out;
}

}  // namespace ib

#include "geom/stroke.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/simd.h"

namespace ib {

namespace {

// |p[i + 1] - p[i]| for i < n: the square roots side by side (vectorized);
// the caller sums them in order, so the total is the same bits as one loop.
IB_SIMD_CLONES void segment_lengths(const Vec2* __restrict p, size_t n, double* __restrict out) {
    for (size_t i = 0; i < n; ++i) {
        const double dx = p[i + 1].x - p[i].x, dy = p[i + 1].y - p[i].y;
        out[i] = std::sqrt(dx * dx + dy * dy);
    }
}

}  // namespace

double arc_length(const std::vector<Vec2>& points) {
    constexpr size_t kBlock = 64;
    double lengths[kBlock];
    double len = 0;
    for (size_t i = 0; i + 1 < points.size(); i += kBlock) {
        const size_t n = std::min(kBlock, points.size() - 1 - i);
        segment_lengths(points.data() + i, n, lengths);
        for (size_t k = 0; k < n; ++k) len += lengths[k];
    }
    return len;
}

double total_length(const std::vector<Stroke>& strokes) {
    double len = 0;
    for (const Stroke& s : strokes) len += arc_length(s);
    return len;
}

double median_of(std::vector<double> v) {
    if (v.empty()) return 0;
    const size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + long(m), v.end());
    const double hi = v[m];
    if (v.size() % 2) return hi;
    return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + long(m)));
}

std::vector<double> cumulative_length(const std::vector<Vec2>& points) {
    std::vector<double> s(points.size(), 0.0);
    for (size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + glm::distance(points[i - 1], points[i]);
    return s;
}

void BBox::add(const Vec2& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

bool BBox::overlaps(const BBox& o) const {
    return !(empty() || o.empty() || hi.x < o.lo.x || o.hi.x < lo.x || hi.y < o.lo.y || o.hi.y < lo.y);
}

BBox bbox(const std::vector<Vec2>& points) {
    BBox b;
    for (const Vec2& p : points) b.add(p);
    return b;
}

void set_widths(Stroke& s, const std::vector<double>& widths) {
    s.thickness = widths.empty() ? 0.0 : *std::max_element(widths.begin(), widths.end());
    s.pressure.resize(widths.size());
    for (size_t i = 0; i < widths.size(); ++i) s.pressure[i] = s.thickness > 0 ? widths[i] / s.thickness : 1.0;
}

}  // namespace ib

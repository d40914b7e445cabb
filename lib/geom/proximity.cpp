#include "geom/proximity.h"

#include <algorithm>
#include <cmath>

namespace ib {

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + u * ab));
}

SegmentIndex::SegmentIndex(const std::vector<const std::vector<Vec2>*>& polylines, double radius)
    : radius_(radius > 0 ? radius : 1.0) {
    for (const std::vector<Vec2>* line : polylines) {
        const std::vector<Vec2>& pts = *line;
        if (pts.size() == 1) segments_.push_back({pts[0], pts[0]});
        for (size_t i = 1; i < pts.size(); ++i) segments_.push_back({pts[i - 1], pts[i]});
    }
    // A segment goes into every cell its bounding box touches; a query then
    // looks at its own cell and the eight around it.
    for (size_t s = 0; s < segments_.size(); ++s) {
        const Segment& g = segments_[s];
        const auto cell = [&](double v) { return int64_t(std::floor(std::clamp(v / radius_, -4e5, 4e5))); };
        const int64_t x0 = cell(std::min(g.a.x, g.b.x)), x1 = cell(std::max(g.a.x, g.b.x));
        const int64_t y0 = cell(std::min(g.a.y, g.b.y)), y1 = cell(std::max(g.a.y, g.b.y));
        if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4096) continue;  // absurdly long segment: not indexed
        for (int64_t x = x0; x <= x1; ++x)
            for (int64_t y = y0; y <= y1; ++y) buckets_[key(x, y)].push_back(uint32_t(s));
    }
}

bool SegmentIndex::near(const Vec2& p) const {
    const int64_t cx = int64_t(std::floor(std::clamp(p.x / radius_, -4e5, 4e5)));
    const int64_t cy = int64_t(std::floor(std::clamp(p.y / radius_, -4e5, 4e5)));
    for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy) {
            auto it = buckets_.find(key(cx + dx, cy + dy));
            if (it == buckets_.end()) continue;
            for (uint32_t s : it->second)
                if (point_segment_distance(p, segments_[s].a, segments_[s].b) <= radius_) return true;
        }
    return false;
}

}  // namespace ib

#include "geom/proximity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ib {

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + u * ab));
}

double SegmentIndex::Segment::squared_distance(const Vec2& p) const {
    const Vec2 ap = p - a;
    const double u = std::clamp(glm::dot(ap, ab) * inv_len2, 0.0, 1.0);
    const Vec2 d = ap - u * ab;
    return glm::dot(d, d);
}

SegmentIndex::SegmentIndex(const std::vector<const std::vector<Vec2>*>& polylines, double radius, double cell)
    : radius_(radius > 0 ? radius : 1.0), cell_(cell > 0 ? std::min(cell, radius_) : radius_),
      rings_(int(std::ceil(radius_ / cell_ - 1e-9))), hints_exact_(std::sqrt(radius_ * radius_) <= radius_),
      buckets_(cell_) {
    for (const std::vector<Vec2>* line : polylines) {
        const std::vector<Vec2>& pts = *line;
        auto add = [&](const Vec2& a, const Vec2& b) {
            const double len2 = glm::dot(b - a, b - a);
            // A segment too short to invert counts as its first point.
            segments_.push_back({a, b - a, len2 > 1e-200 ? 1 / len2 : 0.0});
        };
        if (pts.size() == 1) add(pts[0], pts[0]);
        for (size_t i = 1; i < pts.size(); ++i) add(pts[i - 1], pts[i]);
    }
    // A segment goes into every cell its bounding box touches; a query then
    // looks at its own cell and the rings around it out to the radius.
    // An absurdly long segment (over 4096 cells) is not indexed.
    for (size_t s = 0; s < segments_.size(); ++s) {
        const Vec2 a = segments_[s].a, b = a + segments_[s].ab;
        buckets_.insert_box(glm::min(a, b), glm::max(a, b), uint32_t(s));
    }
}

bool SegmentIndex::near(const Vec2& p, long& hint) const {
    if (hint >= 0 && hints_exact_ && segments_[size_t(hint)].squared_distance(p) <= radius_ * radius_) return true;
    const bool found = nearest(p, true, radius_, &hint) <= radius_;
    if (!found) hint = -1;
    return found;
}

double SegmentIndex::nearest(const Vec2& p, bool any, double within, long* found) const {
    const GridCell c = buckets_.cell_of(p);
    const double radius2 = within * within;
    const int rings = std::min(rings_, int(std::ceil(within / cell_ - 1e-9)));
    double best2 = std::numeric_limits<double>::infinity();  // squared distances
    long best = -1;
    // p's distance to the edge of its own bucket.
    const double fx = p.x - double(c.x) * cell_, fy = p.y - double(c.y) * cell_;
    const double margin = std::max(0.0, std::min({fx, cell_ - fx, fy, cell_ - fy}));
    for (int r = 0; r <= rings; ++r) {
        // Every point of ring r's buckets is at least (r - 1) cells and the
        // margin from p.
        const double ring = double(r - 1) * cell_ + margin;
        if (r > 0 && ring * ring >= best2) break;
        const bool searched = buckets_.for_each_in_ring(c, r, [&](const std::vector<uint32_t>& ids) {
            for (uint32_t s : ids) {
                const double d2 = segments_[s].squared_distance(p);
                if (d2 < best2) {
                    best2 = d2;
                    best = long(s);
                }
                if (any && d2 <= radius2) return false;  // found one: stop
            }
            return true;
        });
        if (!searched) break;
    }
    if (found) *found = best;
    return std::sqrt(best2);
}

}  // namespace ib

#include "geom/proximity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ib {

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
    if (!index_densely()) file_in_buckets();
}

// A segment goes into every cell its bounding box touches; a query then
// looks at its own cell and the rings around it out to the radius. An
// absurdly long segment (over BucketGrid::kMaxBoxCells cells) is not indexed.
bool SegmentIndex::cells_of(size_t s, Bucket& lo, Bucket& hi) const {
    const Vec2 a = segments_[s].a, b = a + segments_[s].ab;
    return buckets_.box_cells(glm::min(a, b), glm::max(a, b), lo, hi);
}

void SegmentIndex::file_in_buckets() {
    for (size_t s = 0; s < segments_.size(); ++s) {
        const Vec2 a = segments_[s].a, b = a + segments_[s].ab;
        buckets_.insert_box(glm::min(a, b), glm::max(a, b), uint32_t(s));
    }
}

// The cells in one array over the segments' window (counted, summed,
// filled in segment order: each cell's ids in the order the buckets would
// hold them), when that window is not many more cells than the ids filed;
// false (nothing done) otherwise.
bool SegmentIndex::index_densely() {
    Bucket lo, hi, window_lo{0, 0}, window_hi{-1, -1};
    double filed = 0;
    for (size_t s = 0; s < segments_.size(); ++s) {
        if (!cells_of(s, lo, hi)) continue;
        if (window_hi.x < window_lo.x) {
            window_lo = lo;
            window_hi = hi;
        }
        window_lo = {std::min(window_lo.x, lo.x), std::min(window_lo.y, lo.y)};
        window_hi = {std::max(window_hi.x, hi.x), std::max(window_hi.y, hi.y)};
        filed += double((hi.x - lo.x + 1) * (hi.y - lo.y + 1));
    }
    if (window_hi.x < window_lo.x) return false;  // nothing to file
    // In doubles: clamped coordinates span up to 2e15 cells a side.
    const double window = (double(window_hi.x) - double(window_lo.x) + 1) * (double(window_hi.y) - double(window_lo.y) + 1);
    if (window > 2 * filed + 1024 || filed >= double(UINT32_MAX)) return false;
    dense_ = true;
    window_ = window_lo;
    columns_ = window_hi.x - window_lo.x + 1;
    rows_ = window_hi.y - window_lo.y + 1;
    start_.assign(size_t(columns_ * rows_) + 1, 0);
    auto each_cell = [&](auto&& f) {
        for (size_t s = 0; s < segments_.size(); ++s) {
            if (!cells_of(s, lo, hi)) continue;
            for (int64_t y = lo.y; y <= hi.y; ++y)
                for (int64_t x = lo.x; x <= hi.x; ++x) f(size_t((y - window_.y) * columns_ + (x - window_.x)), s);
        }
    };
    each_cell([&](size_t k, size_t) { ++start_[k + 1]; });
    for (size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    ids_.resize(start_.back());
    std::vector<uint32_t> next(start_.begin(), start_.end() - 1);
    each_cell([&](size_t k, size_t s) { ids_[next[k]++] = uint32_t(s); });
    return true;
}

bool SegmentIndex::near(const Vec2& p, long& hint) const {
    if (hint >= 0 && hints_exact_ && segments_[size_t(hint)].squared_distance(p) <= radius_ * radius_) return true;
    const bool found = nearest(p, true, radius_, &hint) <= radius_;
    if (!found) hint = -1;
    return found;
}

double SegmentIndex::nearest(const Vec2& p, bool any, double within, long* found) const {
    const Bucket c = buckets_.bucket_of(p);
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
        const bool searched = for_each_in_ring(c, r, [&](const auto& ids) {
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

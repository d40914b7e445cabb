// "Is there ink near this point, and how far is it?": polyline segments filed
// in square cells for proximity queries up to a fixed radius (the
// key-coverage and ink-distance diagnostics, docs/metrics.md; the candidates'
// ink offset, docs/method.md). The cells are one array over the segments'
// window when that is compact (a frame's strokes), else a BucketGrid (strokes
// scattered over an absurd extent); both hold the same ids in the same order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "geom/bucket_grid.h"
#include "geom/stroke.h"

namespace ib {

class SegmentIndex {
public:
    // Indexes every segment of the polylines (a single point counts as a
    // zero-length segment) for queries up to distance `radius`, in buckets
    // of `cell` px (default: the radius; smaller buckets pay off for nearest
    // queries in dense ink).
    SegmentIndex(const std::vector<const std::vector<Vec2>*>& polylines, double radius, double cell = 0);

    // True when some indexed segment passes within `radius` of p.
    bool near(const Vec2& p) const { return nearest(p, true, radius_) <= radius_; }
    // The same answer, trying first the segment `hint` that a previous query
    // found (the points of one line are mostly near the segment their
    // neighbour was near); `hint` is then a segment within the radius, or -1.
    bool near(const Vec2& p, long& hint) const;
    // Distance from p to the nearest indexed segment, or `radius` when none
    // lies closer (so means of it are capped at the radius).
    double distance(const Vec2& p) const { return std::min(radius_, nearest(p, false, radius_)); }
    // The same, searching only out to `within` (at most the radius): `within`
    // when nothing is closer. Cheaper where a caller needs no more.
    double distance(const Vec2& p, double within) const {
        const double r = std::min(radius_, within);
        return std::min(r, nearest(p, false, r));
    }
    double radius() const { return radius_; }

private:
    struct Segment {
        Vec2 a, ab;       // start and direction (b - a)
        double inv_len2;  // 1 / |ab|², 0 for a point
        double squared_distance(const Vec2& p) const;
    };
    // The nearest segment's distance (infinity when none is within
    // `within`), searching rings of buckets around p's, nearest first; stops
    // once a ring cannot hold anything closer, or with `any` at the first
    // segment within `within`.
    // `found`, if given, is set to the segment whose distance is returned (-1: none).
    double nearest(const Vec2& p, bool any, double within, long* found = nullptr) const;
    bool cells_of(size_t s, Bucket& lo, Bucket& hi) const;
    bool index_densely();
    void file_in_buckets();
    // BucketGrid::for_each_in_ring's visit (the same cells in the same order),
    // over the dense cells when there are, with a span of ids.
    template <class F>
    bool for_each_in_ring(Bucket c, int64_t r, F&& f) const;
    double radius_, cell_;
    int rings_;
    // A hint's d² <= radius² then answers as the search would: the search's
    // segment has d² <= radius² too, and √(radius²) <= radius.
    bool hints_exact_;
    std::vector<Segment> segments_;
    BucketGrid buckets_;  // cell -> segments, unless dense_
    // Dense: cell window_ + (x, y) holds ids_[start_[k] .. start_[k + 1]),
    // k = y * columns_ + x.
    bool dense_ = false;
    Bucket window_;
    int64_t columns_ = 0, rows_ = 0;
    std::vector<uint32_t> start_, ids_;
};

template <class F>
bool SegmentIndex::for_each_in_ring(Bucket c, int64_t r, F&& f) const {
    if (!dense_) return buckets_.for_each_in_ring(c, r, [&](const std::vector<uint32_t>& ids) { return f(ids); });
    struct Span {
        const uint32_t *first, *last;
        const uint32_t* begin() const { return first; }
        const uint32_t* end() const { return last; }
    };
    return BucketGrid::for_each_ring_bucket(c, r, [&](int64_t x, int64_t y) {
        if (x < window_.x || y < window_.y || x >= window_.x + columns_ || y >= window_.y + rows_) return true;
        const size_t k = size_t((y - window_.y) * columns_ + (x - window_.x));
        return start_[k] == start_[k + 1] || f(Span{ids_.data() + start_[k], ids_.data() + start_[k + 1]});
    });
}

}  // namespace ib

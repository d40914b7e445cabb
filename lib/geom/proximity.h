// "Is there ink near this point?": a bucket grid of polyline segments for
// fixed-radius proximity queries (the key-coverage diagnostic, docs/metrics.md).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geom/stroke.h"

namespace ib {

class SegmentIndex {
public:
    // Indexes every segment of the polylines (a single point counts as a
    // zero-length segment) for queries of distance `radius`.
    SegmentIndex(const std::vector<const std::vector<Vec2>*>& polylines, double radius);

    // True when some indexed segment passes within `radius` of p.
    bool near(const Vec2& p) const;

private:
    struct Segment {
        Vec2 a, b;
    };
    int64_t key(int64_t ix, int64_t iy) const { return ix * 0x100000 + iy; }
    double radius_;
    std::vector<Segment> segments_;
    std::unordered_map<int64_t, std::vector<uint32_t>> buckets_;  // cell (size radius) -> segments
};

// Distance from p to the segment ab.
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace ib

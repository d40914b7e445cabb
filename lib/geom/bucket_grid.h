// The one spatial hash: item ids filed in buckets (square cells of a fixed size)
// that their point or bounding box touches, for queries near a point. Used by
// the segment index where its segments are scattered (geom/proximity.h; it
// keeps a compact window's buckets in one array), point location in lattices
// (warp/lattice.h) and E_m's neighbourhoods (metrics/temporal_metrics.cpp);
// nanoflann's k-d tree serves registration's nearest-point queries.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "geom/stroke.h"

namespace ib {

// A bucket (a square cell of the grid): column x, row y.
struct Bucket {
    int64_t x = 0, y = 0;
    bool operator==(const Bucket& o) const { return x == o.x && y == o.y; }
};

class BucketGrid {
public:
    // Buckets of `bucket_size` px (> 0). Coordinates are clamped to
    // ±`max_index` buckets (NaN to bucket 0), so absurd coordinates land in
    // the outermost buckets.
    explicit BucketGrid(double bucket_size, double max_index = 1e15);

    int64_t index_of(double v) const {
        const double i = std::floor(v / cell_);
        if (std::isnan(i)) return 0;
        return int64_t(std::clamp(i, -max_index_, max_index_));
    }
    Bucket bucket_of(const Vec2& p) const { return {index_of(p.x), index_of(p.y)}; }

    // Files `id` in p's bucket. Ids keep their filing order within a bucket.
    void insert(const Vec2& p, uint32_t id) { insert(bucket_of(p), id); }
    void insert(Bucket c, uint32_t id) { cells_[c].push_back(id); }
    // Files `id` in every bucket the box touches, unless that is more than
    // `max_cells` buckets (then nothing: the caller finds it otherwise).
    bool insert_box(const Vec2& lo, const Vec2& hi, uint32_t id, int64_t max_cells = kMaxBoxCells);
    static constexpr int64_t kMaxBoxCells = 4096;
    // The buckets [a, b] (corners) that insert_box would file a box in; false
    // when they are more than max_cells.
    bool box_cells(const Vec2& lo, const Vec2& hi, Bucket& a, Bucket& b, int64_t max_cells = kMaxBoxCells) const;

    // The ids filed in bucket c (null when none).
    const std::vector<uint32_t>* at(Bucket c) const {
        const auto it = cells_.find(c);
        return it == cells_.end() ? nullptr : &it->second;
    }

    // f(ids) for every non-empty bucket of the ring at Chebyshev distance r
    // around c (r = 0: c itself), rows in order, columns in order within a
    // row, until f returns false. False when f stopped it.
    template <class F>
    bool for_each_in_ring(Bucket c, int64_t r, F&& f) const {
        return for_each_ring_bucket(c, r, [&](int64_t x, int64_t y) {
            const std::vector<uint32_t>* ids = at({x, y});
            return !ids || f(*ids);
        });
    }
    // visit(x, y) for every bucket of that ring in that order, until it
    // returns false (then false): the ring walk, for other bucket stores.
    template <class F>
    static bool for_each_ring_bucket(Bucket c, int64_t r, F&& visit) {
        for (int64_t y = c.y - r; y <= c.y + r; ++y) {
            const bool edge_row = y == c.y - r || y == c.y + r;
            const int64_t step = edge_row || r == 0 ? 1 : 2 * r;
            for (int64_t x = c.x - r; x <= c.x + r; x += step)
                if (!visit(x, y)) return false;
        }
        return true;
    }
    // f(ids) for every non-empty bucket within Chebyshev distance r of c, rows
    // in order, columns in order within a row.
    template <class F>
    void for_each_within(Bucket c, int64_t r, F&& f) const {
        for (int64_t y = c.y - r; y <= c.y + r; ++y)
            for (int64_t x = c.x - r; x <= c.x + r; ++x)
                if (const std::vector<uint32_t>* ids = at({x, y})) f(*ids);
    }

private:
    // Neighbouring buckets hash to neighbouring buckets (x · 2^20 + y): a
    // query's ring of buckets stays in cache. A multiplicative mix made
    // SegmentIndex's queries 30% slower.
    struct CellHash {
        size_t operator()(const Bucket& c) const {
            return size_t(uint64_t(c.x) * 0x100000u + uint64_t(c.y));  // unique for rows within ±2^19
        }
    };
    double cell_, max_index_;
    std::unordered_map<Bucket, std::vector<uint32_t>, CellHash> cells_;
};

}  // namespace ib

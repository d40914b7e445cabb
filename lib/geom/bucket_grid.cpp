#include "geom/bucket_grid.h"

#include <algorithm>
#include <cmath>

namespace ib {

BucketGrid::BucketGrid(double bucket_size, double max_index)
    : cell_(bucket_size > 0 ? bucket_size : 1.0), max_index_(max_index) {}

bool BucketGrid::box_cells(const Vec2& lo, const Vec2& hi, Bucket& a, Bucket& b, int64_t max_cells) const {
    a = bucket_of(lo);
    b = bucket_of(hi);
    const int64_t columns = b.x - a.x + 1, rows = b.y - a.y + 1;
    return columns <= max_cells && rows <= max_cells && columns * rows <= max_cells;
}

bool BucketGrid::insert_box(const Vec2& lo, const Vec2& hi, uint32_t id, int64_t max_cells) {
    Bucket a, b;
    if (!box_cells(lo, hi, a, b, max_cells)) return false;
    for (int64_t y = a.y; y <= b.y; ++y)
        for (int64_t x = a.x; x <= b.x; ++x) insert(Bucket{x, y}, id);
    return true;
}

}  // namespace ib

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "geom/bucket_grid.h"

using namespace ib;

TEST_CASE("bucket grid cells floor coordinates, negative ones too, and clamp absurd ones", "[geom][bucket_grid]") {
    const BucketGrid grid(10, 1000);
    CHECK(grid.bucket_of({0, 9.999}) == Bucket{0, 0});
    CHECK(grid.bucket_of({-0.001, 10}) == Bucket{-1, 1});
    CHECK(grid.bucket_of({-10, -10.5}) == Bucket{-1, -2});
    CHECK(grid.index_of(1e300) == 1000);
    CHECK(grid.index_of(-std::numeric_limits<double>::infinity()) == -1000);
    CHECK(grid.index_of(std::nan("")) == 0);
}

TEST_CASE("bucket grid keeps filing order within a cell and files boxes in every touched cell", "[geom][bucket_grid]") {
    BucketGrid grid(1);
    grid.insert(Vec2(0.5, 0.5), 7);
    grid.insert(Vec2(0.2, 0.9), 3);
    REQUIRE(grid.at({0, 0}) != nullptr);
    CHECK(*grid.at({0, 0}) == std::vector<uint32_t>{7, 3});
    CHECK(grid.at({1, 0}) == nullptr);

    REQUIRE(grid.insert_box({0.5, 0.5}, {2.5, 1.5}, 9));
    for (int64_t y = 0; y <= 1; ++y)
        for (int64_t x = 0; x <= 2; ++x) {
            REQUIRE(grid.at({x, y}) != nullptr);
            CHECK(grid.at({x, y})->back() == 9u);
        }
    CHECK(grid.at({3, 1}) == nullptr);
    // A box over more than max_cells cells is refused and files nothing.
    CHECK_FALSE(grid.insert_box({10, 10}, {20, 20}, 11, 100));
    CHECK(grid.at({10, 10}) == nullptr);
    CHECK(grid.insert_box({10, 10}, {19.5, 19.5}, 11, 100));
}

TEST_CASE("bucket grid rings visit exactly the cells at that Chebyshev distance, row by row", "[geom][bucket_grid]") {
    BucketGrid grid(1);
    for (int64_t y = -4; y <= 4; ++y)
        for (int64_t x = -4; x <= 4; ++x) grid.insert(Bucket{x, y}, uint32_t((y + 4) * 9 + (x + 4)));
    const Bucket c{0, 0};
    for (int64_t r = 0; r <= 3; ++r) {
        std::vector<uint32_t> visited;
        grid.for_each_in_ring(c, r, [&](const std::vector<uint32_t>& ids) {
            visited.insert(visited.end(), ids.begin(), ids.end());
            return true;
        });
        std::vector<uint32_t> expected;  // brute force, rows then columns
        for (int64_t y = -r; y <= r; ++y)
            for (int64_t x = -r; x <= r; ++x)
                if (std::max(std::abs(x), std::abs(y)) == r) expected.push_back(uint32_t((y + 4) * 9 + (x + 4)));
        CHECK(visited == expected);
    }
    // Stopping early: the ring reports it and visits no more cells.
    int calls = 0;
    CHECK_FALSE(grid.for_each_in_ring(c, 2, [&](const std::vector<uint32_t>&) { return ++calls < 3; }));
    CHECK(calls == 3);
    // The square within r: (2r + 1)² cells, in row order.
    std::vector<uint32_t> square;
    grid.for_each_within({1, 1}, 1, [&](const std::vector<uint32_t>& ids) { square.push_back(ids.front()); });
    CHECK(square == std::vector<uint32_t>{40, 41, 42, 49, 50, 51, 58, 59, 60});
}

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/rng.h"
#include "geom/proximity.h"
#include "support.h"

using namespace ib;

namespace {

// Rough strokes over a 300 px square, plus a lone dot.
std::vector<std::vector<Vec2>> rough_lines(uint64_t seed) {
    Rng rng(seed);
    std::vector<std::vector<Vec2>> lines;
    for (int i = 0; i < 40; ++i) {
        std::vector<Vec2> line{{rng.uniform(0, 300), rng.uniform(0, 300)}};
        for (int k = 0, n = 1 + int(rng.below(12)); k < n; ++k)
            line.push_back(line.back() + Vec2(rng.uniform(-15, 15), rng.uniform(-15, 15)));
        lines.push_back(line);
    }
    lines.push_back({{150, 150}});
    return lines;
}

double brute_distance(const std::vector<std::vector<Vec2>>& lines, const Vec2& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& l : lines) {
        if (l.size() == 1) best = std::min(best, glm::length(p - l[0]));
        for (size_t i = 1; i < l.size(); ++i) best = std::min(best, test::point_segment_distance(p, l[i - 1], l[i]));
    }
    return best;
}

}  // namespace

TEST_CASE("segment index queries match a brute force, with its cells in one array or hashed", "[geom][proximity]") {
    for (const bool far_outlier : {false, true}) {  // a segment 1e9 px away makes the window too sparse for one array
        std::vector<std::vector<Vec2>> lines = rough_lines(far_outlier ? 2 : 1);
        if (far_outlier) lines.push_back({{1e9, 1e9}, {1e9 + 3, 1e9}});
        lines.push_back({{-1e7, 5}, {1e7, 5}});  // over 4096 cells: not indexed either way
        std::vector<const std::vector<Vec2>*> ptrs;
        for (const auto& l : lines) ptrs.push_back(&l);
        const std::vector<std::vector<Vec2>> indexed(lines.begin(), lines.end() - 1);
        for (const double cell : {0.0, 4.0}) {
            const SegmentIndex index(ptrs, 20.0, cell);
            Rng rng(7);
            long hint = -1;
            int near_count = 0;
            for (int q = 0; q < 3000; ++q) {
                // Points along a walk (so hints are reused) and some jumps.
                const Vec2 p = q % 50 == 0 ? Vec2(rng.uniform(-40, 340), rng.uniform(-40, 340))
                                           : Vec2(150 + 120 * std::cos(q * 0.01), 150 + 120 * std::sin(q * 0.013));
                const double d = brute_distance(indexed, p);
                CHECK(index.distance(p) == Approx(std::min(20.0, d)).margin(1e-9));
                CHECK(index.distance(p, 5.0) == Approx(std::min(5.0, d)).margin(1e-9));
                if (std::fabs(d - 20.0) < 1e-6) continue;  // on the radius: either answer
                CHECK(index.near(p) == (d <= 20.0));
                CHECK(index.near(p, hint) == (d <= 20.0));
                near_count += d <= 20.0;
            }
            CHECK(near_count > 300);
            CHECK(near_count < 2900);
        }
    }
}

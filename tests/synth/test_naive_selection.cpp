#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "synth/naive_selection.h"
#include "synth/selection_fixture.h"

using namespace ib;
using test::SelectionFixture;

TEST_CASE("the direct stamp evaluates the same Gaussians as the separable one", "[synth][naive]") {
    const DensityParams dp;
    const GridSpec grid = GridSpec::for_canvas(300, 200, dp);
    const Stroke s = test::arc_stroke(0, {150, 100}, 60, 0.2, 2.5, 40);
    DensityMap direct(grid), separable(grid);
    stamp_polyline_direct(s.points, dp, 0.5, direct);
    stamp_polyline(s.points, dp, 0.5, separable);
    double max_diff = 0, max_value = 0;
    for (size_t c = 0; c < direct.value.size(); ++c) {
        max_diff = std::max(max_diff, std::fabs(direct.value[c] - separable.value[c]));
        max_value = std::max(max_value, direct.value[c]);
    }
    REQUIRE(max_value > 0);
    CHECK(max_diff < 1e-12 * max_value);
    // Half the arc's length, as a density of length should integrate to.
    CHECK(direct.integral() == Approx(0.5 * arc_length(s.points)).epsilon(0.01));
}

TEST_CASE("the incremental selection picks what the naive reference picks", "[synth][selection]") {
    for (double t : {0.1, 0.37, 0.5, 0.9}) {
        SelectionFixture a(t), b(t);
        std::vector<char> eligible(a.cands.size(), 1);
        eligible[3] = 0;  // an excluded candidate stays excluded
        double sa[2] = {0, 0}, sb[2] = {0, 0};
        const auto fast = select_strokes({a.cands, eligible, a.targets}, a.engine, sa, nullptr, PaperRules::rule());
        const auto naive = select_strokes_naive({b.cands, eligible, b.targets}, b.dp, b.target, sb);
        CHECK(fast == naive);
        CHECK(std::find(fast.begin(), fast.end(), 3) == fast.end());
        // Both leave the same D* behind.
        DensityMap left(a.grid), attr(a.grid);
        a.engine.read(left, attr);
        double max_diff = 0;
        for (size_t c = 0; c < left.value.size(); ++c) max_diff = std::max(max_diff, std::fabs(left.value[c] - b.target.value[c]));
        CHECK(max_diff < 1e-12);
    }
}


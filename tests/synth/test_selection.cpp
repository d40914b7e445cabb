#include <catch2/catch.hpp>

#include <set>

#include "core/rng.h"

#include "synth/selection.h"
#include "synth/selection_fixture.h"

using namespace ib;
using test::SelectionFixture;


TEST_CASE("Algorithm 1 (paper rules) stops within one stroke above L*", "[synth][selection]") {
    for (double t : {0.2, 0.5, 0.8}) {
        SelectionFixture fx(t);
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        const auto picks = select_strokes({fx.cands, eligible, fx.targets}, fx.engine, sel, nullptr, PaperRules::rule());
        REQUIRE(!picks.empty());
        const double L = sel[0] + sel[1];
        INFO("t = " << t << " L = " << L << " L* = " << fx.targets.L_star());
        CHECK(L >= fx.targets.L_star());
        CHECK(L - fx.cands[size_t(picks.back())].length < fx.targets.L_star());
        // No candidate is picked twice.
        std::vector<int> sorted = picks;
        std::sort(sorted.begin(), sorted.end());
        CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    }
}

TEST_CASE("the length ratio decides the side, without dividing by zero near t = 0 and 1", "[synth][selection]") {
    for (double t : {0.0, 1e-9, 1.0 - 1e-9, 1.0}) {
        SelectionFixture fx(t);
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        const auto picks = select_strokes({fx.cands, eligible, fx.targets}, fx.engine, sel, nullptr, PaperRules::rule());
        INFO("t = " << t);
        REQUIRE(!picks.empty());
        const KeySide expected = t < 0.5 ? KeySide::First : KeySide::Second;
        // At t = 0 or 1 the other side has no share at all; just inside, the
        // ratio rule lets at most one stroke of the other side in.
        int others = 0;
        for (int p : picks) others += fx.cands[size_t(p)].side != expected;
        CHECK(others <= ((t == 0.0 || t == 1.0) ? 0 : 1));
        CHECK(std::isfinite(sel[0] + sel[1]));
    }
}

TEST_CASE("nothing is picked where no candidate covers positive density", "[synth][selection]") {
    SelectionFixture fx(0.5);
    CpuDensityEngine empty(fx.grid, fx.dp);
    std::vector<char> eligible(fx.cands.size(), 1);
    double sel[2] = {0, 0};
    CHECK(select_strokes({fx.cands, eligible, fx.targets}, empty, sel).empty());
    // Already at L*: nothing to add.
    double full[2] = {1e6, 1e6};
    CHECK(select_strokes({fx.cands, eligible, fx.targets}, fx.engine, full).empty());
}

TEST_CASE("the balanced budget never moves L away from L*", "[synth][selection]") {
    for (double t : {0.2, 0.5, 0.8}) {
        SelectionFixture fx(t);
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        const auto picks = select_strokes({fx.cands, eligible, fx.targets}, fx.engine, sel);
        REQUIRE(!picks.empty());
        const double L_star = fx.targets.L_star();
        double L = 0;
        for (int p : picks) {
            const double before = std::fabs(L - L_star);
            L += fx.cands[size_t(p)].length;
            INFO("t = " << t << " L = " << L << " L* = " << L_star);
            CHECK(std::fabs(L - L_star) < before);
        }
        CHECK(L == Approx(sel[0] + sel[1]));
    }
    // L* under half of every candidate: no pick at all (the paper's rule
    // would overshoot by a whole stroke).
    SelectionFixture fx(0.5);
    fx.targets.key_length[0] = fx.targets.key_length[1] = 15;  // L* = 15; candidates are 40 and 200 long
    std::vector<char> eligible(fx.cands.size(), 1);
    double sel[2] = {0, 0};
    CHECK(select_strokes({fx.cands, eligible, fx.targets}, fx.engine, sel).empty());
    double paper_sel[2] = {0, 0};
    SelectionFixture fp(0.5);
    fp.targets = fx.targets;
    CHECK(select_strokes({fp.cands, eligible, fp.targets}, fp.engine, paper_sel, nullptr, PaperRules::rule()).size() == 1);
}

TEST_CASE("the balanced budget takes nothing from a key whose share is zero", "[synth][selection]") {
    for (double t : {1e-9, 1.0 - 1e-9}) {
        SelectionFixture fx(t);
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        const auto picks = select_strokes({fx.cands, eligible, fx.targets}, fx.engine, sel);
        REQUIRE(!picks.empty());
        const KeySide expected = t < 0.5 ? KeySide::First : KeySide::Second;
        for (int p : picks) CHECK(fx.cands[size_t(p)].side == expected);
    }
}

TEST_CASE("the share criterion picks one candidate per key stroke and reaches sparse strokes", "[synth][selection]") {
    // Key 1: a dense bundle of 10 long strokes along y = 100 (each key stroke
    // with 3 candidates) and one short isolated stroke at y = 300. D* is key
    // 1 alone (t = 0); L* is half of key 1's length.
    DensityParams dp;
    const GridSpec grid = GridSpec::for_canvas(400, 400, dp);
    SelectionFixture fx(0.0);
    fx.cands.clear();
    CpuDensityEngine engine(grid, dp);
    for (int k = 0; k < 10; ++k)
        for (int c = 0; c < 3; ++c) fx.add(KeySide::First, {50, 95.0 + k + c}, {350, 96.0 + k + c}, k);
    fx.add(KeySide::First, {180, 300}, {220, 300}, 10);
    double key_length = 0;
    for (const FrameCandidate& c : fx.cands)
        if (c.key_stroke == 10 || (&c - fx.cands.data()) % 3 == 0) {
            engine.stamp(c.points, 1.0, 0.0);
            key_length += c.length;
        }
    fx.targets.t = 0;
    fx.targets.key_length[0] = key_length / 2;
    fx.targets.key_length[1] = 0;
    auto run = [&](const SelectionRule& rule) {
        CpuDensityEngine e = engine;
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        return select_strokes({fx.cands, eligible, fx.targets}, e, sel, nullptr, rule);
    };
    const auto share = run(SelectionRule{});
    std::set<int> strokes;
    for (int p : share) CHECK(strokes.insert(fx.cands[size_t(p)].key_stroke).second);
    CHECK(strokes.count(10) == 1);
    // The paper's C = sum D* spends L* on the long bundle first.
    int isolated = 0;
    for (int p : run(PaperRules::rule())) isolated += fx.cands[size_t(p)].key_stroke == 10;
    CHECK(isolated == 0);
}

// Algorithm 1 with the share criterion and the paper's budget, every score
// computed from D* after every pick: what the lazy arg-max must pick.
static std::vector<int> share_by_full_scan(const std::vector<FrameCandidate>& cands, std::vector<char> available,
                                           const SelectionTargets& targets, const DensityParams& dp,
                                           DensityMap target) {
    auto covered = [&](size_t i) {
        double sum = 0;
        for (const Vec2& x : cands[i].points) sum += target.at(x);
        return sum;
    };
    std::vector<double> initial(cands.size(), 0);
    for (size_t i = 0; i < cands.size(); ++i)
        if (available[i]) initial[i] = covered(i);
    std::vector<int> picks;
    double selected[2] = {0, 0};
    while (selected[0] + selected[1] < targets.L_star()) {
        const KeySide side = targets.side_to_pick(selected);
        int best = -1;
        double best_score = 0, best_c = 0;
        for (size_t i = 0; i < cands.size(); ++i) {
            if (!available[i] || cands[i].side != side || !(initial[i] > 0)) continue;
            const double c = covered(i), score = cands[i].weight * c / initial[i];
            if (best < 0 || score > best_score || (score == best_score && c > best_c)) {
                best = int(i);
                best_score = score;
                best_c = c;
            }
        }
        if (best < 0) break;
        picks.push_back(best);
        for (size_t i = 0; i < cands.size(); ++i)
            if (cands[i].side == cands[size_t(best)].side && cands[i].key_stroke == cands[size_t(best)].key_stroke)
                available[i] = 0;
        selected[int(side)] += cands[size_t(best)].length;
        stamp_polyline(cands[size_t(best)].points, dp, -1.0, target);
    }
    return picks;
}

TEST_CASE("the lazy arg-max picks what a full scan of every score picks", "[synth][selection]") {
    // Rough bundles: key strokes drawn over one another, each with several
    // candidates (siblings) a few px apart, on both sides, some not eligible.
    for (uint64_t seed = 1; seed <= 6; ++seed) {
        Rng rng(seed);
        SelectionFixture fx(0.5);
        fx.cands.clear();
        DensityMap target(fx.grid);
        for (int side = 0; side < 2; ++side)
            for (int k = 0; k < 14; ++k) {
                const Vec2 a(rng.uniform(80, 200), rng.uniform(150, 250));
                const Vec2 b = a + Vec2(rng.uniform(40, 160), rng.uniform(-30, 30));
                stamp_polyline({a, b}, fx.dp, 0.5, target);
                for (int c = 0, n = 2 + int(rng.below(5)); c < n; ++c) {
                    const Vec2 d(rng.uniform(-4, 4), rng.uniform(-4, 4));
                    fx.add(KeySide(side), a + d, b - d, k);
                    fx.cands.back().weight = rng.uniform(0.9, 1.0);
                }
            }
        std::vector<char> eligible(fx.cands.size(), 1);
        for (size_t i = 0; i < eligible.size(); ++i) eligible[i] = rng.uniform() > 0.15;
        fx.targets.t = 0.5;
        fx.targets.key_length[0] = fx.targets.key_length[1] = 900;
        CpuDensityEngine engine(fx.grid, fx.dp);
        engine.load(target, DensityMap(fx.grid));
        double selected[2] = {0, 0};
        const SelectionRule rule{CoverageCriterion::Share, LengthBudget::Paper};
        const std::vector<int> lazy = select_strokes({fx.cands, eligible, fx.targets}, engine, selected, nullptr, rule);
        const std::vector<int> full = share_by_full_scan(fx.cands, eligible, fx.targets, fx.dp, target);
        CHECK(lazy.size() > 8);
        CHECK(lazy == full);
    }
}

TEST_CASE("I[D_S] of a polyline matches its map", "[synth][selection]") {
    DensityParams dp;
    const GridSpec g = GridSpec::for_canvas(300, 300, dp);
    const Stroke s = test::arc_stroke(0, {150, 150}, 50, 0, 3, 30);
    CHECK(integrated_density(s.points, g, dp) == Approx(polyline_density(s.points, g, dp).integral()));
    // Independent of the map: I[D_S] grows with arc length alone (a
    // normalized kernel per unit length), whatever the stroke's shape.
    const Stroke line = test::line_stroke(1, {50, 100}, {250, 100}, 40);
    const Stroke half = test::line_stroke(2, {50, 100}, {150, 100}, 20);
    const double per_px_arc = integrated_density(s.points, g, dp) / arc_length(s);
    const double per_px_line = integrated_density(line.points, g, dp) / arc_length(line);
    CHECK(per_px_arc == Approx(per_px_line).epsilon(0.02));
    CHECK(integrated_density(half.points, g, dp) == Approx(0.5 * integrated_density(line.points, g, dp)).epsilon(0.02));
}

TEST_CASE("Algorithm 2: omega -> 0 is Algorithm 1, gamma = 0 admits nothing, omega = 1 stops at L*", "[synth][selection]") {
    const double t = 0.5;
    std::vector<int> exact;
    {
        SelectionFixture fx(t);
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        exact = select_strokes({fx.cands, eligible, fx.targets}, fx.engine, sel, nullptr, PaperRules::rule());
    }
    REQUIRE(!exact.empty());
    auto batched = [&](double gamma, double omega) {
        SelectionFixture fx(t);
        std::vector<char> eligible(fx.cands.size(), 1);
        double sel[2] = {0, 0};
        return select_strokes_batched({fx.cands, eligible, fx.targets}, fx.dp, BatchParams{gamma, omega}, fx.engine, sel);
    };
    // A batch of one stroke recomputes C after every pick: Algorithm 1's picks.
    CHECK(batched(1e9, 1e-9) == exact);
    // OverlapCount < γ C̄ with γ = 0 admits no stroke.
    CHECK(batched(0, 0.25).empty());
    // ω = 1: one batch may run to L*, and stops within one stroke above it.
    SelectionFixture fx(t);
    std::vector<char> eligible(fx.cands.size(), 1);
    double sel[2] = {0, 0};
    const auto wide = select_strokes_batched({fx.cands, eligible, fx.targets}, fx.dp, BatchParams{1e9, 1.0}, fx.engine, sel);
    REQUIRE(!wide.empty());
    CHECK(sel[0] + sel[1] >= fx.targets.L_star());
    CHECK(sel[0] + sel[1] - fx.cands[size_t(wide.back())].length < fx.targets.L_star());
}

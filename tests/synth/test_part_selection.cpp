#include <catch2/catch.hpp>

#include "synth/naive_selection.h"
#include "synth/part_selection.h"
#include "synth/selection_fixture.h"

using namespace ib;
using test::SelectionFixture;

TEST_CASE("a part's selection runs the implementation its parameters name", "[synth][selection]") {
    const double t = 0.4;
    SynthesisParams params;
    params.rule = PaperRules::rule();
    SelectionFixture expected(t);
    const std::vector<char> eligible(expected.cands.size(), 1);
    // Exact: Algorithm 1 under params.rule.
    {
        SelectionFixture fx(t);
        double direct[2] = {0, 0}, dispatched[2] = {0, 0};
        const auto want = select_strokes({expected.cands, eligible, expected.targets}, expected.engine, direct, nullptr,
                                         params.rule);
        const auto got = select_part(params, {fx.cands, eligible, fx.targets}, fx.engine, dispatched, nullptr);
        CHECK(got == want);
        CHECK(dispatched[0] == direct[0]);
    }
    // Batched: Algorithm 2 with params.batch.
    {
        params.selection = Selection::Batched;
        params.batch.omega = 0.5;
        SelectionFixture a(t), b(t);
        double direct[2] = {0, 0}, dispatched[2] = {0, 0};
        const auto want = select_strokes_batched({a.cands, eligible, a.targets}, a.dp, params.batch, a.engine, direct);
        const auto got = select_part(params, {b.cands, eligible, b.targets}, b.engine, dispatched, nullptr);
        CHECK(got == want);
        CHECK(dispatched[1] == direct[1]);
    }
    // Naive: D* from the rebuild, then the reference's picks.
    {
        params.selection = Selection::Naive;
        SelectionFixture a(t), b(t);
        const SelectionFixture initial(t);
        int rebuilt = 0;
        auto rebuild = [&](DensityMap& d) {
            ++rebuilt;
            d = initial.target;
        };
        double direct[2] = {0, 0}, dispatched[2] = {0, 0};
        const auto want = select_strokes_naive({a.cands, eligible, a.targets}, a.dp, a.target, direct);
        const auto got = select_part_naive({b.cands, eligible, b.targets}, params.density, b.engine, dispatched, nullptr, rebuild);
        CHECK(got == want);
        CHECK(rebuilt == int(got.size()) + 1);  // before each pick, and for the D* it leaves
    }
}

#include <catch2/catch.hpp>

#include "synth/frame_preparation.h"
#include "synth/two_part_interval.h"

using namespace ib;

namespace {

struct Prepared {
    test::TwoPartInterval in{2, 2.0};
    IntervalLayout layout{in.key(0), in.key(1), in.registration()};
    SynthesisParams params;
    GridSpec grid = GridSpec::for_canvas(200, 100, params.density);
};

}  // namespace

TEST_CASE("a prepared frame holds the candidates warped to t and faded to their key near it", "[synth][preparation]") {
    Prepared s;
    s.params.key_fade = 0.25;
    s.params.rule.budget = LengthBudget::Balanced;
    const FramePreparation preparation(s.layout, s.params, nullptr);
    PreparedFrame pf;
    InkCanvas canvas;
    preparation.prepare(0.1, pf, nullptr, canvas);
    CHECK(pf.t == 0.1);
    REQUIRE(pf.cands.size() == 8);
    CHECK(pf.parts.empty());
    // Candidate 1: key 1's left stroke shifted 1 px; unit 0 moves by (1, 0)
    // at t = 0.1, and key 1's fade there is 0.1 / 0.25 = 0.4 of the shift.
    const Vec2 key_point = s.in.strokes[0][0].points[3];
    CHECK(pf.cands[1].points[3].x == Approx(key_point.x + 1 + 0.4));
    CHECK(pf.cands[1].points[3].y == Approx(key_point.y));
    CHECK(pf.cands[1].side == KeySide::First);
    CHECK(pf.cands[1].key_stroke == 0);
    CHECK(pf.cands[1].length == Approx(60));
    // Key 2's candidates are 0.9 from their key: not faded; unit 1 moves by (0, 2).
    const Vec2 second = s.in.strokes[1][1].points[3];
    CHECK(pf.cands[7].points[3].x == Approx(second.x + 1));
    CHECK(pf.cands[7].points[3].y == Approx(second.y + 2));
    CHECK(pf.warped_keys[1][1][3].y == Approx(second.y + 2));
    CHECK(pf.warped_key_length[0][0] == Approx(60));
    CHECK(pf.key_ink.empty());  // the balanced budget measures no I*
    CHECK_FALSE(preparation.ink_budget());
}

TEST_CASE("a part's D* blends its warped keys and is the same stamped ahead or on the frame's engine",
          "[synth][preparation]") {
    Prepared s;
    s.params.rule.budget = LengthBudget::Ink;
    const FramePreparation preparation(s.layout, s.params, nullptr);
    REQUIRE(preparation.ink_budget());
    CpuDensityEngine stamper(s.grid, s.params.density), engine(s.grid, s.params.density);
    PreparedFrame ahead, here;
    InkCanvas canvas;
    preparation.prepare(0.3, ahead, &stamper, canvas);
    preparation.prepare(0.3, here, nullptr, canvas);
    REQUIRE(ahead.parts.size() == 2);
    REQUIRE(ahead.key_ink.size() == 2);
    CHECK(ahead.key_ink[0] > 0);
    for (size_t p = 0; p < 2; ++p) {
        SelectionTargets targets;
        preparation.stamp_part(p, here, engine, targets);
        DensityMap target, attribute;
        engine.read(target, attribute);
        CHECK(target.value == ahead.parts[p].target.value);
        CHECK(attribute.value == ahead.parts[p].attribute.value);
        CHECK(targets.key_length[0] == Approx(60));
        CHECK(targets.key_length[1] == Approx(60));
        CHECK(targets.L_star() == Approx(60));
        CHECK(ahead.parts[p].targets.L_star() == targets.L_star());
        // D* of one line of length 60 on either side integrates to about 60.
        CHECK(target.integral() == Approx(60).epsilon(0.02));
    }
}

TEST_CASE("candidates warped on demand are those warped up front, and the others wait", "[synth][preparation]") {
    Prepared s;
    s.params.key_fade = 0.25;
    const FramePreparation preparation(s.layout, s.params, nullptr);
    PreparedFrame all, lazy;
    InkCanvas canvas;
    preparation.prepare(0.1, all, nullptr, canvas);
    preparation.prepare(0.1, lazy, nullptr, canvas, FramePreparation::Candidates::OnDemand);
    REQUIRE(lazy.cands.size() == all.cands.size());
    for (size_t g = 0; g < all.cands.size(); ++g) {
        CHECK(all.warped[g]);
        CHECK_FALSE(lazy.warped[g]);
        CHECK(lazy.cands[g].side == all.cands[g].side);
        CHECK(lazy.cands[g].key_stroke == all.cands[g].key_stroke);
        CHECK(lazy.cands[g].weight == all.cands[g].weight);
    }
    preparation.warp_candidate(lazy, 1);
    preparation.warp_candidate(lazy, 1);  // once only: the fade is not applied twice
    CHECK(lazy.warped[1]);
    CHECK_FALSE(lazy.warped[0]);
    CHECK(lazy.cands[1].points == all.cands[1].points);
    CHECK(lazy.cands[1].length == all.cands[1].length);
}

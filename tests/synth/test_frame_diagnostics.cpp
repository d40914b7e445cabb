#include <catch2/catch.hpp>

#include "synth/frame_diagnostics.h"
#include "synth/two_part_interval.h"

using namespace ib;

namespace {

// A frame at t whose strokes are the given warped key strokes.
FrameSynthesis frame_of(const PreparedFrame& pf, const std::vector<std::pair<int, size_t>>& strokes,
                        const test::TwoPartInterval& in) {
    FrameSynthesis out;
    out.t = pf.t;
    for (auto [k, i] : strokes) {
        Stroke s = in.strokes[k][i];
        s.points = pf.warped_keys[k][i];
        out.strokes.push_back(s);
    }
    return out;
}

}  // namespace

TEST_CASE("frame diagnostics measure key coverage per part and the frame's ink against its keys'",
          "[synth][diagnostics]") {
    const test::TwoPartInterval in(1, 40.0);  // key 2 40 px below key 1
    const IntervalLayout layout(in.key(0), in.key(1), in.registration());
    SynthesisParams params;
    params.rule.budget = LengthBudget::Paper;
    const FramePreparation preparation(layout, params, nullptr);
    PreparedFrame pf;
    InkCanvas canvas;
    preparation.prepare(0.25, pf, nullptr, canvas);

    // Key 1's left stroke and key 2's right one: part 0 covered by (1 - t),
    // part 1 by t of its points.
    FrameSynthesis out = frame_of(pf, {{0, 0}, {1, 1}}, in);
    measure_coverage(layout, pf, out);
    REQUIRE(out.part_coverage.size() == 2);
    CHECK(out.part_coverage[0] == Approx(0.75));
    CHECK(out.part_coverage[1] == Approx(0.25));
    CHECK(out.key_coverage == Approx(0.5));
    CHECK(out.median_length == Approx(60));
    CHECK(out.key_median_length == Approx(60));

    // All of key 1: its ink exactly, 0 px from key ink; key 2 lies 40 px off,
    // more than the cap, so the keys are kInkDistanceCap apart.
    FrameSynthesis first = frame_of(pf, {{0, 0}, {0, 1}}, in);
    measure_ink(layout, pf, first);
    CHECK(first.ink_ratio == Approx(1.0).epsilon(0.01));
    CHECK(first.ink_distance == Approx(0.0).margin(1e-9));
    CHECK(first.looseness == Approx(0.0).margin(1e-9));

    // measure_diagnostics does what the parameters ask, no more.
    FrameSynthesis none = frame_of(pf, {}, in);
    params.diagnostics = false;
    params.ink_diagnostics = false;
    measure_diagnostics(layout, params, pf, none);
    CHECK(none.part_coverage.empty());
    params.diagnostics = true;
    measure_diagnostics(layout, params, pf, none);
    CHECK(none.key_coverage == 0.0);
    CHECK(none.ink_ratio == 1.0);  // not measured
}

#include <catch2/catch.hpp>

#include "synth/frame_assembler.h"
#include "synth/two_part_interval.h"

using namespace ib;

TEST_CASE("the frame assembler reads thickness from A*/D* and the flow from the two warps", "[synth][assembler]") {
    test::TwoPartInterval in(2, 2.0);
    in.strokes[1][1].pressure.assign(16, 0.5);
    const IntervalLayout layout(in.key(0), in.key(1), in.registration());
    const GridSpec grid = GridSpec::for_canvas(200, 100, DensityParams{});
    DensityMap target(grid), attribute(grid);
    std::fill(target.value.begin(), target.value.end(), 2.0);
    std::fill(attribute.value.begin(), attribute.value.end(), 6.0);  // thickness 3 where D* = 2
    const auto now = in.warp.at(0.5), before = in.warp.at(0.25);
    const std::vector<VisibleRun> runs[2];
    const FrameAssembler assembler(layout, *now, *before, runs);
    FrameSynthesis out;
    std::vector<Vec2> points;
    now->apply(layout.embedding_of(7), points);
    assembler.emit({&target, &attribute}, 7, points, true, out);
    REQUIRE(out.strokes.size() == 1);
    const Stroke& s = out.strokes[0];
    CHECK(s.points == points);
    CHECK(s.thickness == Approx(1.5));  // 3 × pressure 0.5: the largest width
    CHECK(s.pressure == std::vector<double>(16, 1.0));
    CHECK(s.from.key == 1);
    CHECK(s.from.key_stroke == 11);
    CHECK(s.from.candidate == 1);
    CHECK(out.refs[0] == CandidateRef{KeySide::Second, 3, 1});
    CHECK(out.kept == std::vector<char>{1});
    // Unit 1 moves by (0, 20 t): 5 px down between t = 0.25 and 0.5.
    REQUIRE(out.flow[0].size() == 16);
    for (const Vec2& v : out.flow[0]) CHECK(glm::length(v - Vec2(0, 5)) < 1e-9);
    // Where D* vanishes, the key stroke's own thickness.
    std::fill(target.value.begin(), target.value.end(), 0.0);
    assembler.emit({&target, &attribute}, 0, in.candidates[0][0].points, false, out);
    CHECK(out.strokes[1].thickness == in.strokes[0][0].thickness);
    CHECK(out.strokes[1].id == 1);
    CHECK(out.kept == std::vector<char>{1, 0});
}

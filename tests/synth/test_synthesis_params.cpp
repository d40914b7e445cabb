#include <catch2/catch.hpp>

#include <cmath>

#include "synth/frame_synthesis.h"
#include "synth/profile_timer.h"
#include "synth/synthesis_params.h"

using namespace ib;

TEST_CASE("selections parse and name themselves; only exact selection takes Algorithm 1's rules",
          "[synth][params]") {
    CHECK(parse_selection("exact") == Selection::Exact);
    CHECK(parse_selection("batched") == Selection::Batched);
    CHECK_FALSE(parse_selection("naive"));  // the benchmark's reference only
    CHECK(std::string(selection_name(Selection::Naive)) == "naive");
    CHECK(std::string(selection_name(Selection::Batched)) == "batched");
    SynthesisParams p;
    p.rule.consensus = 4;
    CHECK(resolve(p).rule.criterion == CoverageCriterion::Share);
    CHECK(resolve(p).rule.consensus == 4);
    CHECK(resolve(p).candidates.max_ink_offset == p.candidates.max_ink_offset);
    p.selection = Selection::Batched;
    CHECK(resolve(p).rule.criterion == CoverageCriterion::Paper);
    CHECK(resolve(p).rule.budget == LengthBudget::Paper);
    CHECK(std::isinf(resolve(p).candidates.max_ink_offset));
    CHECK(resolve(p).candidates.filter_level == p.candidates.filter_level);  // only the rule and the ink filter
    p.selection = Selection::Naive;
    CHECK(resolve(p).rule.criterion == CoverageCriterion::Paper);
    CHECK(resolve(p).candidates.max_ink_offset == p.candidates.max_ink_offset);
    p.selection = Selection::Exact;
    use_paper_rules(p);
    CHECK(p.rule.budget == LengthBudget::Paper);
    CHECK(p.key_fade == 0);
    CHECK(p.density.stamp_step() == 2.5);
    CHECK(std::isinf(p.candidates.max_ink_offset));
}

TEST_CASE("a phase timer charges elapsed time to the field it names, and nothing without a profile",
          "[synth][params]") {
    SynthesisProfile profile;
    PhaseTimer timer(&profile);
    volatile double sink = 0;
    for (int i = 0; i < 200000; ++i) sink = sink + std::sqrt(double(i));
    timer.charge(&SynthesisProfile::selection);
    timer.charge(&SynthesisProfile::assembly);
    CHECK(profile.selection > 0);
    CHECK(profile.assembly >= 0);
    CHECK(profile.assembly < profile.selection);
    CHECK(profile.warping == 0);
    PhaseTimer off(nullptr);
    off.charge(&SynthesisProfile::selection);  // no profile: nothing to do, no crash
}

TEST_CASE("candidate refs compare by side and index", "[synth][params]") {
    CHECK(CandidateRef{KeySide::First, 3, 1} == CandidateRef{KeySide::First, 3, 2});
    CHECK_FALSE(CandidateRef{KeySide::First, 3, 1} == CandidateRef{KeySide::Second, 3, 1});
    FrameSynthesis f;
    CHECK(f.key_coverage == 1);
    CHECK(kInkDistanceCap > kCoverageRadius);
}

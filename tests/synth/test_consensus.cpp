#include <catch2/catch.hpp>

#include "synth/consensus.h"
#include "synth/two_part_interval.h"

using namespace ib;

TEST_CASE("consensus weights rank key strokes by their distance to the other key's ink", "[synth][consensus]") {
    test::TwoPartInterval in(1, 2.0);  // key 2's strokes 2 px below key 1's
    in.strokes[1][1] = test::line_stroke(11, {120, 90}, {180, 90}, 16);  // its right stroke 38 px off
    in.candidates[1][1].points = in.strokes[1][1].points;
    const IntervalLayout layout(in.key(0), in.key(1), in.registration());
    SelectionRule rule;
    rule.criterion = CoverageCriterion::Share;
    rule.consensus = 4;
    rule.consensus_floor = 0;
    const auto w = consensus_weights(layout, rule);
    REQUIRE(w[0].size() == 2);
    REQUIRE(w[1].size() == 2);
    // 2 px apart: 1 / (1 + (2/4)²); 38 px apart: the distance capped at kInkDistanceCap.
    CHECK(w[0][0] == Approx(0.8).epsilon(1e-6));
    CHECK(w[1][0] == Approx(0.8).epsilon(1e-6));
    const double capped = 1 / (1 + (kInkDistanceCap / 4) * (kInkDistanceCap / 4));
    CHECK(w[0][1] == Approx(capped).epsilon(1e-6));
    CHECK(w[1][1] == Approx(capped).epsilon(1e-6));
    rule.consensus_floor = 0.9;
    CHECK(consensus_weights(layout, rule)[0][1] == 0.9);
    // No weights without a scale, or under the paper's criterion.
    for (const SelectionRule& off : {SelectionRule{CoverageCriterion::Share}, SelectionRule{CoverageCriterion::Paper}}) {
        SelectionRule r = off;
        if (r.criterion == CoverageCriterion::Paper) r.consensus = 4;
        const auto ones = consensus_weights(layout, r);
        CHECK(ones[0] == std::vector<double>{1, 1});
        CHECK(ones[1] == std::vector<double>{1, 1});
    }
}

#include <catch2/catch.hpp>

#include "geom/ink.h"
#include "synth/ink_budget.h"
#include "synth/two_part_interval.h"

using namespace ib;

TEST_CASE("the ink budget measures I* per part and scales a part's widths towards it", "[synth][ink]") {
    test::TwoPartInterval in(1, 2.0);
    for (Stroke& s : in.strokes[1]) s.thickness = 4;  // key 2 draws twice as wide
    const IntervalLayout layout(in.key(0), in.key(1), in.registration());
    const InkBudget budget(layout);
    InkCanvas scratch;
    std::vector<std::vector<Vec2>> warped[2];
    for (int k = 0; k < 2; ++k)
        for (const Stroke& s : in.strokes[k]) warped[k].push_back(s.points);
    const std::vector<double> at0 = budget.key_ink(0, warped, scratch), at1 = budget.key_ink(1, warped, scratch);
    const std::vector<double> half = budget.key_ink(0.5, warped, scratch);
    REQUIRE(at0.size() == 2);
    // I* interpolates the keys' ink; key 2's is about twice key 1's.
    CHECK(at1[0] / at0[0] == Approx(2.0).epsilon(0.15));
    CHECK(half[0] == Approx(0.5 * (at0[0] + at1[0])).epsilon(1e-9));

    // A part whose strokes render 5% less than I*: widths grow to meet it
    // within the 3% slack; 30% less: the factor stops at 1.1.
    auto matched = [&](double share) {
        std::vector<Stroke> strokes = {in.strokes[0][0]};
        const double ink = budget.key_ink(0, warped, scratch)[0];
        budget.match(0, ink / share, strokes, 0, scratch);
        return strokes[0].thickness / in.strokes[0][0].thickness;
    };
    const double near = matched(0.95);
    CHECK(near > 1.0);
    CHECK(near < 1.1);
    CHECK(matched(0.7) == Approx(1.1));
    CHECK(matched(1.0) == 1.0);
    // Strokes before `first` are another part's: untouched; no target: nothing.
    std::vector<Stroke> strokes = {in.strokes[0][0], in.strokes[0][1]};
    budget.match(1, 10 * at0[1], strokes, 1, scratch);
    CHECK(strokes[0].thickness == in.strokes[0][0].thickness);
    CHECK(strokes[1].thickness == Approx(1.1 * in.strokes[0][1].thickness));
    budget.match(1, 0.0, strokes, 0, scratch);
    CHECK(strokes[0].thickness == in.strokes[0][0].thickness);
}

TEST_CASE("keys whose strokes stay put have their ink measured once, to the bit", "[synth][ink]") {
    test::TwoPartInterval in(1, 2.0);
    const IdentityWarp identity;
    const test::StillUnitWarp still;
    IntervalWarp at_rest, in_unit;
    at_rest.warp = &identity;  // no unit: strokes stay put
    in_unit.warp = &still;     // a unit that happens not to move
    const IntervalLayout rest_layout(in.key(0), in.key(1), at_rest), unit_layout(in.key(0), in.key(1), in_unit);
    const InkBudget once(rest_layout), every_frame(unit_layout);
    InkCanvas scratch;
    std::vector<std::vector<Vec2>> warped[2], elsewhere[2];
    for (int k = 0; k < 2; ++k)
        for (const Stroke& s : in.strokes[k]) {
            warped[k].push_back(s.points);
            elsewhere[k].push_back(std::vector<Vec2>(s.points.size(), Vec2(500, 500)));
        }
    for (double t : {0.0, 0.3, 1.0}) {
        INFO(t);
        const std::vector<double> measured = every_frame.key_ink(t, warped, scratch);
        CHECK(once.key_ink(t, warped, scratch) == measured);
        // The points given are not read again: the ink is the keys' own.
        CHECK(once.key_ink(t, elsewhere, scratch) == measured);
        CHECK_FALSE(every_frame.key_ink(t, elsewhere, scratch) == measured);
    }
}

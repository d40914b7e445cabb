#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "geom/ink.h"
#include "synth/ink_budget.h"
#include "synth/key_embedding.h"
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

namespace {

// Unit 0 scaled about (100, 50) by scale(t): the keys' ink follows it.
class ScalingWarp final : public Warp {
public:
    explicit ScalingWarp(double (*scale)(double)) : scale_(scale) {}
    Embedding embed(KeySide side, const std::vector<Vec2>& points, int) const override {
        Embedding e = IdentityWarp().embed(side, points);
        e.unit = 0;
        return e;
    }
    std::unique_ptr<FrameWarp> at(double t) const override { return std::make_unique<Frame>(scale_(t)); }

private:
    class Frame final : public FrameWarp {
    public:
        explicit Frame(double s) : s_(s) {}
        void apply(const Embedding& e, std::vector<Vec2>& out) const override {
            out = e.coords;
            for (Vec2& p : out) p = Vec2(100, 50) + s_ * (p - Vec2(100, 50));
        }

    private:
        double s_;
    };
    double (*scale_)(double);
};

struct SampledBudgets {
    test::TwoPartInterval in{1, 2.0};
    ScalingWarp warp;
    IntervalWarp reg;
    IntervalLayout layout;
    InkBudget every_frame, sampled;  // an interval of kInkSamples frames, and one frame more
    std::vector<std::vector<Vec2>> elsewhere[2];

    explicit SampledBudgets(double (*scale)(double))
        : warp(scale), reg(registration(warp)), layout(in.key(0), in.key(1), reg),
          every_frame(layout, size_t(InkBudget::kInkSamples)), sampled(layout, size_t(InkBudget::kInkSamples) + 1) {
        for (int k = 0; k < 2; ++k)
            for (const Stroke& s : in.strokes[k]) elsewhere[k].push_back(std::vector<Vec2>(s.points.size(), Vec2(500, 500)));
    }
    static IntervalWarp registration(const Warp& w) {
        IntervalWarp r;
        r.warp = &w;
        return r;
    }
    std::array<std::vector<std::vector<Vec2>>, 2> warped_at(double t) const {
        std::array<std::vector<std::vector<Vec2>>, 2> w;
        for (int k = 0; k < 2; ++k) warp_embedded(*warp.at(t), layout.key(k).stroke_embeddings, w[size_t(k)]);
        return w;
    }
};

}  // namespace

TEST_CASE("a long interval's I* is measured at nine times and interpolated between", "[synth][ink]") {
    const SampledBudgets b([](double t) { return 1 + 2 * t; });
    InkCanvas scratch;
    for (double t : {0.0, 0.25, 0.625, 1.0}) {  // sampled times: the same to the bit
        INFO(t);
        const auto w = b.warped_at(t);
        const std::vector<double> measured = b.every_frame.key_ink(t, w.data(), scratch);
        CHECK(b.sampled.key_ink(t, w.data(), scratch) == measured);
        CHECK(b.sampled.key_ink(t, b.elsewhere, scratch) == measured);  // not rendered again
    }
    const auto w0 = b.warped_at(0), w1 = b.warped_at(1);
    CHECK(b.every_frame.key_ink(1, w1.data(), scratch)[0] > 2.5 * b.every_frame.key_ink(0, w0.data(), scratch)[0]);
    for (double t : {0.03, 0.3, 0.61, 0.97}) {  // between: within 1% of the measured ink
        INFO(t);
        const auto w = b.warped_at(t);
        const std::vector<double> measured = b.every_frame.key_ink(t, w.data(), scratch);
        const std::vector<double> interpolated = b.sampled.key_ink(t, w.data(), scratch);
        REQUIRE(measured.size() == b.layout.parts().size());
        REQUIRE(interpolated.size() == measured.size());
        for (size_t p = 0; p < measured.size(); ++p) CHECK(interpolated[p] == Approx(measured[p]).epsilon(0.01));
        CHECK(b.sampled.key_ink(t, b.elsewhere, scratch) == interpolated);
        CHECK_FALSE(b.every_frame.key_ink(t, b.elsewhere, scratch) == measured);  // short intervals: rendered
    }
}

TEST_CASE("where a key's sampled ink bends sharply, its frames are rendered", "[synth][ink]") {
    // Smallest at t = 1/2: the spans on either side of it, t in [3/8, 5/8], bend.
    const SampledBudgets b([](double t) { return 1 + 4 * std::fabs(t - 0.5); });
    InkCanvas scratch;
    for (double t : {0.4, 0.5, 0.6}) {
        INFO(t);
        const auto w = b.warped_at(t);
        CHECK(b.sampled.key_ink(t, w.data(), scratch) == b.every_frame.key_ink(t, w.data(), scratch));
        CHECK(b.sampled.key_ink(t, b.elsewhere, scratch) == b.every_frame.key_ink(t, b.elsewhere, scratch));
    }
    for (double t : {0.1, 0.3, 0.7, 0.9}) {  // straight spans: interpolated
        INFO(t);
        const auto w = b.warped_at(t);
        CHECK(b.sampled.key_ink(t, b.elsewhere, scratch) == b.sampled.key_ink(t, w.data(), scratch));
    }
}

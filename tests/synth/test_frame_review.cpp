#include <catch2/catch.hpp>

#include "synth/frame_review.h"
#include "synth/two_part_interval.h"

using namespace ib;

namespace {

struct Prepared {
    test::TwoPartInterval in;
    IntervalLayout layout;
    SynthesisParams params;
    FramePreparation preparation;
    PreparedFrame pf;

    explicit Prepared(double offset, double t)
        : in(1, offset), layout(in.key(0), in.key(1), in.registration()), preparation(layout, params, nullptr) {
        InkCanvas canvas;
        preparation.prepare(t, pf, nullptr, canvas);
    }

    // A frame whose strokes are key k's warped strokes `which`, with their refs.
    FrameSynthesis frame(int k, const std::vector<size_t>& which) const {
        FrameSynthesis out;
        out.t = pf.t;
        for (size_t i : which) {
            Stroke s = in.strokes[k][i];
            s.points = pf.warped_keys[k][i];
            out.strokes.push_back(s);
            out.refs.push_back({KeySide(k), 0, int(i)});
        }
        return out;
    }
};

}  // namespace

TEST_CASE("review: ghosting is how far the keys at t lie from each other, capped", "[synth][review]") {
    CHECK(ghosting_distance(Prepared(2, 0.25).pf, 1) == Approx(2).margin(1e-9));
    CHECK(ghosting_distance(Prepared(40, 0.25).pf, 1) == Approx(kInkDistanceCap));
    // A key that shows nothing is not judged.
    Prepared empty(2, 0.5);
    empty.pf.warped_keys[1].assign(empty.pf.warped_keys[1].size(), {});
    CHECK(ghosting_distance(empty.pf, 1) == 0);
}

TEST_CASE("review: part coverage, tangles and E_d of a frame", "[synth][review]") {
    const Prepared p(2, 0.25);
    // Key 1's left stroke alone: its part is covered (key 2 lies 2 px off), the other is not.
    const std::vector<double> cover = review_part_coverage(p.layout, p.pf, p.frame(0, {0}).strokes, 1);
    REQUIRE(cover.size() == 2);
    CHECK(cover[0] == Approx(1));
    CHECK(cover[1] == Approx(0));

    // A stroke that turns back where its key stroke runs straight is tangled.
    FrameSynthesis out = p.frame(0, {0, 1});
    CHECK(tangled_strokes(p.layout, out) == 0);
    std::vector<Vec2>& q = out.strokes[1].points;
    q[9] = q[7];
    CHECK(tangled_strokes(p.layout, out) == 1);

    // Both of key 1's strokes: the keys' length at t, so E_d is 0; one of
    // them: half of it.
    const ReviewMeter meter(p.layout, GridSpec::for_canvas(200, 100, p.params.density), 1);
    FrameSynthesis whole = p.frame(0, {0, 1}), half = p.frame(0, {0});
    meter.measure(p.pf, whole);
    meter.measure(p.pf, half);
    CHECK(whole.review.measured);
    CHECK(whole.review.density_error == Approx(0).margin(1e-9));
    CHECK(half.review.density_error == Approx(0.5));
    CHECK(half.review.coverage == Approx(0));
    CHECK(whole.review.folded_quads == 0);  // a warp without lattices folds nothing
    CHECK(whole.review.off_canvas == 0);
}

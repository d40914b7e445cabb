#include <catch2/catch.hpp>

#include "density/density_map.h"
#include "metrics/interval_metrics.h"
#include "support.h"

using namespace ib;

namespace {

// An inbetween showing key 1's stroke `s` still, against a target of `target` I[D*].
FrameSynthesis still_frame(const Stroke& s, double t, double target) {
    FrameSynthesis f;
    f.t = t;
    f.strokes = {s};
    f.refs = {CandidateRef{KeySide::First, 0, 0}};
    f.flow = {std::vector<Vec2>(s.points.size(), Vec2(0, 0))};
    f.target_integral = target;
    return f;
}

}  // namespace

TEST_CASE("an interval's metrics: still strokes neither flicker, pop nor move, and E_d follows I[D*]",
          "[metrics][interval]") {
    const DensityParams dp;
    const GridSpec grid = GridSpec::for_canvas(300, 200, dp);
    const Stroke line = test::line_stroke(0, {50, 100}, {250, 100}, 41);
    const std::vector<Stroke> first = {line}, second = {line, test::line_stroke(1, {50, 150}, {250, 150}, 41)};
    const double I = integrated_density(line.points, grid, dp);
    std::vector<FrameSynthesis> frames = {still_frame(line, 0.25, I), still_frame(line, 0.5, 2 * I),
                                          still_frame(line, 0.75, I)};
    const IntervalMetrics m = measure_interval(first, second, frames, grid, dp);
    REQUIRE(m.frames.size() == 3);
    REQUIRE(m.density_errors.size() == 3);
    CHECK(m.density_errors[0] == Approx(0).margin(1e-12));
    CHECK(m.density_errors[1] == Approx(0.5));  // half of a target twice the ink
    for (const FrameMetrics& f : m.frames) {
        CHECK(f.strokes == 1);
        CHECK(f.length == Approx(200));
        CHECK(f.E_f == 0);
        CHECK(f.E_m == Approx(0).margin(1e-12));
    }
    // The second key adds a stroke: its row counts both.
    CHECK(m.into_second_key.strokes == 2);
    // E_d's rule for an empty target: 0 with no ink, 1 with some.
    frames = {still_frame(line, 0.5, 0.0)};
    CHECK(measure_interval(first, second, frames, grid, dp).density_errors[0] == 1.0);
    frames[0].strokes.clear();
    frames[0].refs.clear();
    frames[0].flow.clear();
    CHECK(measure_interval(first, second, frames, grid, dp).density_errors[0] == 0.0);
}

#include <catch2/catch.hpp>

#include "metrics/report.h"
#include "metrics/temporal_metrics.h"

using namespace ib;

namespace {

TrackedStroke line(int key_stroke, Vec2 a, Vec2 b, int n = 11) {
    TrackedStroke s;
    s.key_stroke = key_stroke;
    for (int i = 0; i < n; ++i) s.points.push_back(a + (b - a) * (double(i) / (n - 1)));
    s.length = glm::distance(a, b);
    return s;
}

TrackedStroke moved(TrackedStroke s, Vec2 d) {
    for (Vec2& p : s.points) p += d;
    return s;
}

MetricsFrame frame(std::vector<TrackedStroke> s, bool measured = true) { return {std::move(s), measured}; }

}  // namespace

TEST_CASE("matching pairs strokes of the same key stroke by Eq. 5", "[metrics]") {
    const TrackedStroke a = line(0, {0, 0}, {100, 0}), b = moved(a, {0, 10}), c = moved(a, {0, 2});
    TrackedStroke other = moved(a, {0, 1});
    other.key_stroke = 1;  // close, but another key stroke: never matched
    CHECK(stroke_distance(a, b) == Approx(10));
    const auto m = match_strokes({a, b}, {other, b, c});
    CHECK(m[0] == 2);  // a <-> c (distance 2) before a <-> b (10)
    CHECK(m[1] == 1);  // b <-> b
    CHECK(match_strokes({other}, {a, b})[0] == -1);
}

TEST_CASE("a stroke that vanishes for 2 frames and comes back flickers, not pops", "[metrics]") {
    const TrackedStroke s = line(0, {0, 0}, {100, 0});
    const TrackedStroke anchor = line(1, {0, 50}, {100, 50});  // always there
    // Frames: s, gone, gone, s again (3 frames later, same place).
    std::vector<MetricsFrame> f = {frame({s, anchor}, false), frame({anchor}), frame({anchor}), frame({s, anchor}),
                                   frame({s, anchor}, false)};
    const auto m = temporal_metrics(f, MetricsParams{});
    REQUIRE(m.size() == 3);
    // Frame 3: s reappears -> flicker; its length over L(Ŝ_3) = 200.
    CHECK(m[2].E_f == Approx(0.5));
    CHECK(m[2].E_p == Approx(0));
    // Frame 1: s disappears, but that disappearance ends in a flicker: no popping either.
    CHECK(m[0].E_p == Approx(0));
    CHECK(m[0].E_f == 0);
    // Far away it is not a flicker but two pops.
    f[3] = frame({moved(s, {0, 40}), anchor});
    const auto far = temporal_metrics(f, MetricsParams{});
    CHECK(far[2].E_f == 0);
    CHECK(far[2].E_p == Approx(0.5));
    CHECK(far[0].E_p == Approx(1.0));  // s (100) disappears; L(Ŝ_1) = 100
}

TEST_CASE("constant-speed straight motion is the smooth end of E_s; zigzag is not", "[metrics]") {
    const TrackedStroke s = line(0, {0, 0}, {100, 0});
    std::vector<MetricsFrame> f;
    for (int k = 0; k < 5; ++k) f.push_back(frame({moved(s, {3.0 * k, 2.0 * k})}, k > 0 && k < 4));
    const auto m = temporal_metrics(f, MetricsParams{});
    for (const FrameMetrics& x : m) CHECK(x.E_s == Approx(1.0));
    // Back and forth: x(t) on the chord's far side: deviation = Δ -> E_s = 0.
    std::vector<MetricsFrame> z;
    for (int k = 0; k < 5; ++k) z.push_back(frame({moved(s, {0, k % 2 ? 4.0 : 0.0})}, k > 0 && k < 4));
    for (const FrameMetrics& x : temporal_metrics(z, MetricsParams{})) CHECK(x.E_s == Approx(0.0).margin(1e-12));
    // A still stroke counts as smooth (docs/metrics.md).
    std::vector<MetricsFrame> still(4, frame({s}));
    still.front().measured = still.back().measured = false;
    for (const FrameMetrics& x : temporal_metrics(still, MetricsParams{})) CHECK(x.E_s == Approx(1.0));
}

TEST_CASE("a stroke moving exactly with the flow has E_m = 0", "[metrics]") {
    TrackedStroke s = line(0, {0, 0}, {100, 0});
    std::vector<MetricsFrame> f;
    for (int k = 0; k < 4; ++k) {
        TrackedStroke x = moved(s, {5.0 * k, -1.0 * k});
        x.flow.assign(x.points.size(), Vec2(5, -1));
        f.push_back(frame({x}, k > 0));
    }
    for (const FrameMetrics& x : temporal_metrics(f, MetricsParams{})) CHECK(x.E_m == Approx(0).margin(1e-12));
    // Against a still reference flow the error is the speed |(5, -1)|.
    for (MetricsFrame& fr : f)
        for (TrackedStroke& x : fr.strokes) x.flow.assign(x.points.size(), Vec2(0, 0));
    for (const FrameMetrics& x : temporal_metrics(f, MetricsParams{})) CHECK(x.E_m == Approx(std::sqrt(26.0)));
}

TEST_CASE("E_m averages motion over the ℓ neighbourhood (local cancellation)", "[metrics]") {
    // Two overlapping strokes jitter in opposite directions: their average
    // motion cancels, so against a zero flow E_m is zero.
    const TrackedStroke a = line(0, {0, 0}, {100, 0});
    TrackedStroke b = line(1, {0, 1}, {100, 1});
    std::vector<MetricsFrame> f = {frame({a, b}, false), frame({moved(a, {0, 2}), moved(b, {0, -2})})};
    for (MetricsFrame& fr : f)
        for (TrackedStroke& x : fr.strokes) x.flow.assign(x.points.size(), Vec2(0, 0));
    const auto m = temporal_metrics(f, MetricsParams{});
    CHECK(m[0].E_m == Approx(0).margin(1e-12));
}

TEST_CASE("the CSV report is RFC 4180 with stable numbers", "[metrics]") {
    MetricsRow r;
    r.frame = 3;
    r.layer_name = "arm, left";
    r.E_f = 1.0 / 3;
    const std::string header =
        "frame,layer,layer_name,kind,interval,t,strokes,length,L_star,E_f,E_p,E_s,E_m,E_d,key_coverage,median_length,"
        "key_median_length,ink_ratio,ink_distance,looseness,registration_mean,registration_p95,part_coverage_min,review,"
        "review_reasons\n";
    r.has_ink = true;
    r.ink_ratio = 1.125;
    r.ink_distance = 0.75;
    r.looseness = 0.5;
    CHECK(metrics_csv({r}, false) == header + "3,0,\"arm, left\",inbetween,0,0,0,0,0,0.333333,0,0,0,0,1,0,0,1.125,0.75,0.5,,,1,0,\n");
    r.has_registration = true;  // an interval that automatic registration fitted
    r.registration_mean = 1.5;
    r.registration_p95 = 4.25;
    r.part_coverage_min = 0.5;
    CHECK(metrics_csv({r}, false) == header + "3,0,\"arm, left\",inbetween,0,0,0,0,0,0.333333,0,0,0,0,1,0,0,1.125,0.75,0.5,1.5,4.25,0.5,0,\n");
    r.review = true;  // reasons hold ';' and spaces, never a comma
    r.review_reasons = "ghosting=14 px;lattice_fold=4 quads";
    CHECK_THAT(metrics_csv({r}, false), Catch::EndsWith(",0.5,1,ghosting=14 px;lattice_fold=4 quads\n"));
    r.key = true;  // a key row leaves the coverages empty
    CHECK_THAT(metrics_csv({r}, false), Catch::EndsWith(",1.5,4.25,,0,\n"));
    CHECK_THAT(metrics_csv({r}, true), Catch::Contains(",synthesis_ms\n"));
    const Summary s = summarize({4, 1, 3, 2, 100});
    CHECK(s.mean == Approx(22));
    CHECK(s.median == 3);
    CHECK(s.p95 == 100);
}

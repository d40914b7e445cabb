#include <catch2/catch.hpp>

#include "app/output_frame_queue.h"
#include "support.h"

using namespace ib;

TEST_CASE("output frames leave the queue in order once every layer has its part", "[app][queue]") {
    Scene scene;
    scene.width = scene.height = 100;
    for (int l = 0; l < 2; ++l) {
        LayerTrack t;
        t.name = "layer" + std::to_string(l);
        t.keys = {{0, 0, "a", {test::line_stroke(0, {10, 10}, {90, 10}, 5)}, "a"},
                  {3, 1, "b", {test::line_stroke(0, {10, 20}, {90, 20}, 5)}, "b"}};
        t.intervals.resize(1);
        scene.layers.push_back(t);
    }
    scene.first_frame = 0;
    scene.last_frame = 3;
    KeyCandidates keys;
    keys.prepared = {{scene.layers[0].keys[0].strokes, scene.layers[0].keys[1].strokes},
                     {scene.layers[1].keys[0].strokes, scene.layers[1].keys[1].strokes}};
    OutputFrameQueue queue(scene, FrameSet(FrameRange{0, 3}), keys, true);
    auto part = [](double t) {
        LayerFrame lf;
        lf.state = LayerState::Inbetween;
        lf.interval = 0;
        lf.synthesis.t = t;
        lf.synthesis.strokes = {test::line_stroke(0, {0, 0}, {1, 1}, 2)};
        return lf;
    };
    REQUIRE(queue.next_ready());  // frame 0: both layers' keys
    OutputFrame f0 = queue.take_next();
    CHECK(f0.info.frame == 0);
    CHECK(f0.info.layers[1].is_key);
    CHECK_FALSE(queue.next_ready());
    queue.add(0, 2, part(2 / 3.0));  // out of order: frame 1 still waits
    queue.add(1, 1, part(1 / 3.0));
    CHECK_FALSE(queue.next_ready());
    queue.add(0, 1, part(1 / 3.0));
    queue.add(1, 2, part(2 / 3.0));
    queue.add(1, 99, part(0.5));  // outside the range: dropped
    CHECK(queue.held() == 4);
    REQUIRE(queue.next_ready());
    CHECK(queue.take_next().info.layers[0].t == Approx(1 / 3.0));
    REQUIRE(queue.next_ready());
    CHECK(queue.take_next().drawing.layers[1].name == "layer1");
    CHECK(queue.inbetween_frames() == 2);
    // With metrics, the key after an interval waits for that interval's end.
    CHECK_FALSE(queue.next_ready());
    FrameMetrics pop;
    pop.E_p = 0.25;
    queue.interval_done(0, 0, pop);
    CHECK_FALSE(queue.next_ready());
    queue.interval_done(1, 0, std::nullopt);
    REQUIRE(queue.next_ready());
    const OutputFrame last = queue.take_next();
    CHECK(last.layers[0].has_metrics);
    CHECK(last.layers[0].metrics.E_p == 0.25);
    CHECK(last.layers[0].key_median_length == Approx(80));
    CHECK(queue.complete());
    CHECK(queue.held() == 0);
}

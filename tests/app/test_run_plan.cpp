#include <catch2/catch.hpp>

#include "app/frame_range.h"
#include "app/run_plan.h"

using namespace ib;

namespace {

// A layer with keys at `frames`; interval i holds its first key when hold[i].
RunRequest request(const FrameSet& frames, bool metrics) {
    RunRequest r;
    r.frames = frames;
    r.metrics = metrics;
    return r;
}
LayerTrack track(const std::vector<long>& frames, const std::vector<bool>& hold = {}) {
    LayerTrack t;
    for (long f : frames) t.keys.push_back({f, int(t.keys.size()), "k", {}, "k"});
    t.intervals.resize(frames.size() - 1);
    for (size_t i = 0; i < hold.size(); ++i) t.intervals[i].hold = hold[i];
    return t;
}

}  // namespace

TEST_CASE("frame ranges intersect, count and overlap", "[app][range]") {
    const FrameRange r{3, 7};
    CHECK(r.count() == 5);
    CHECK(r.contains(3));
    CHECK_FALSE(r.contains(8));
    CHECK(r.overlaps(7, 20));
    CHECK_FALSE(r.overlaps(8, 20));
    CHECK(r.intersect({5, 100}).first == 5);
    CHECK(r.intersect({5, 100}).last == 7);
    CHECK(r.intersect({9, 10}).empty());
    CHECK(r.intersect({9, 10}).count() == 0);
    CHECK(FrameRange{LONG_MIN, LONG_MAX}.count() > 1e18);
}

TEST_CASE("a run plans the intervals its range needs and their keys", "[app][plan]") {
    Scene scene;
    scene.layers = {track({0, 10, 20}), track({5, 15}, {true})};
    scene.first_frame = 0;
    scene.last_frame = 20;
    // Frames 12-14: layer 0's second interval, layer 1's held interval (no keys needed).
    RunPlan plan = plan_run(scene, request(FrameSet(FrameRange{12, 14}), false));
    REQUIRE(plan.intervals.size() == 2);
    CHECK(plan.intervals[0].layer == 1);  // earliest first: layer 1's starts at frame 5
    CHECK(plan.intervals[1].layer == 0);
    CHECK(plan.intervals[1].index == 1);
    REQUIRE(plan.keys.size() == 2);
    CHECK(plan.keys[0].index == 1);
    CHECK(plan.keys[1].index == 2);
    // Key frame 10 alone: layer 1's held interval, and layer 0's first only
    // when metrics measure the pop into key 10.
    plan = plan_run(scene, request(FrameSet(FrameRange{10, 10}), false));
    REQUIRE(plan.intervals.size() == 1);
    CHECK(plan.intervals[0].layer == 1);
    CHECK(plan.keys.empty());
    plan = plan_run(scene, request(FrameSet(FrameRange{10, 10}), true));
    REQUIRE(plan.intervals.size() == 2);
    CHECK(plan.intervals[0].layer == 0);  // it starts at frame 0, layer 1's at 5
    CHECK(plan.intervals[0].index == 0);
    CHECK(plan.keys.size() == 2);
    // A stepped list that lands on key frames only needs no interval.
    CHECK(plan_run(scene, request(*parse_frame_list("0-20x10"), false)).intervals.size() == 1);  // layer 1's hold at 10
    CHECK(plan_run(scene, request(*parse_frame_list("11-19x4,20"), false)).intervals.size() == 2);
    // Adjacent keys have no inbetween to make.
    scene.layers = {track({0, 1})};
    CHECK(plan_run(scene, request(FrameSet(FrameRange{0, 1}), false)).intervals.empty());
}

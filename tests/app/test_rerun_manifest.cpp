#include <catch2/catch.hpp>

#include "app/farm.h"
#include "app/rerun_manifest.h"
#include "support.h"

using namespace ib;

namespace {

// One layer, keys every 4 frames, each a line at height 10 k.
Scene line_scene(size_t keys) {
    Scene s;
    s.width = s.height = 200;
    LayerTrack t;
    for (size_t k = 0; k < keys; ++k)
        t.keys.push_back({long(4 * k), int(k), "k", {test::line_stroke(0, {10, 10.0 * double(k)}, {90, 10.0 * double(k)}, 5)}, "k"});
    t.intervals.resize(keys - 1);
    s.layers.push_back(t);
    s.first_frame = 0;
    s.last_frame = long(4 * (keys - 1));
    return s;
}

}  // namespace

TEST_CASE("a key's edit changes the fingerprints of the two jobs beside it", "[app][rerun]") {
    Scene scene = line_scene(5);
    const std::vector<FarmJob> jobs = farm_jobs(scene);
    REQUIRE(jobs.size() == 4);
    const RerunManifest before = scene_manifest(scene, jobs, "v1");
    scene.layers[0].keys[2].strokes[0].points[1].x += 1;  // key 2 at frame 8: jobs 1 (5-8) and 2 (9-12)
    const RerunManifest after = scene_manifest(scene, jobs, "v1");
    CHECK(after.options == before.options);
    CHECK(after.jobs[0].inputs == before.jobs[0].inputs);
    CHECK(after.jobs[1].inputs != before.jobs[1].inputs);
    CHECK(after.jobs[2].inputs != before.jobs[2].inputs);
    CHECK(after.jobs[3].inputs == before.jobs[3].inputs);
    const FrameSet changed = changed_frames(after, before, [](long) { return true; });
    REQUIRE(changed.spans().size() == 2);
    CHECK(changed.spans()[0] == FrameSpan{5, 8, 1});
    CHECK(changed.spans()[1] == FrameSpan{9, 12, 1});
    // Another version or seed: every job.
    CHECK(scene_manifest(scene, jobs, "v2").options != after.options);
    scene.seed = 9;
    CHECK(changed_frames(scene_manifest(scene, jobs, "v1"), after, [](long) { return true; }).count() == 17);  // frames 0-16
}

TEST_CASE("a manifest reads back what it wrote, and a missing frame file or manifest remakes a job", "[app][rerun]") {
    const Scene scene = line_scene(3);
    const RerunManifest m = scene_manifest(scene, farm_jobs(scene), "v1");
    const std::optional<RerunManifest> back = parse_manifest(manifest_json(m));
    REQUIRE(back);
    CHECK(back->options == m.options);
    REQUIRE(back->jobs.size() == 2);
    CHECK(back->jobs[1].inputs == m.jobs[1].inputs);
    CHECK(changed_frames(m, back, [](long) { return true; }).empty());
    CHECK(changed_frames(m, back, [](long f) { return f != 6; }).spans().front() == FrameSpan{5, 8, 1});
    CHECK(changed_frames(m, std::nullopt, [](long) { return true; }).count() == 9);
    for (const char* bad : {"", "{", "[]", R"({"format": "inbetween-manifest", "version": 2})",
                            R"({"format": "inbetween-manifest", "version": 1, "options": 3, "jobs": []})"}) {
        INFO(bad);
        CHECK_FALSE(parse_manifest(bad));
    }
}

#include <catch2/catch.hpp>

#include "app/farm.h"
#include "app/scene.h"
#include "app/sequence.h"

using namespace ib;

namespace {
LayerTrack track_with_keys(const std::vector<long>& frames) {
    LayerTrack t;
    for (long f : frames) t.keys.push_back({f, int(t.keys.size()), "k", {}, "k"});
    t.intervals.resize(frames.size() - 1);
    return t;
}
}  // namespace

TEST_CASE("farm jobs: one per key interval, covering the scene's frames once", "[app][farm]") {
    Scene scene;
    scene.layers.push_back(track_with_keys({0, 10, 25}));
    scene.first_frame = 0;
    scene.last_frame = 25;
    const std::vector<FarmJob> jobs = farm_jobs(scene);
    REQUIRE(jobs.size() == 2);
    CHECK(jobs[0].first_frame == 0);
    CHECK(jobs[0].last_frame == 10);  // a job ends at its second key: the pop into it is measured there
    CHECK(jobs[1].first_frame == 11);
    CHECK(jobs[1].last_frame == 25);
    CHECK(farm_plan_text(jobs) == "0\t0-10\n1\t11-25\n");
}

TEST_CASE("farm jobs: layers with other keys split at every key frame", "[app][farm]") {
    Scene scene;
    scene.layers.push_back(track_with_keys({0, 10, 20}));
    scene.layers.push_back(track_with_keys({4, 10, 16}));
    scene.first_frame = 0;
    scene.last_frame = 22;  // a scene range past the last key
    const std::vector<FarmJob> jobs = farm_jobs(scene);
    REQUIRE(jobs.size() == 5);  // ends at 4, 10, 16, 20 and the scene's last frame
    long next = 0;
    for (const FarmJob& j : jobs) {
        CHECK(j.first_frame == next);
        CHECK(j.last_frame >= j.first_frame);
        next = j.last_frame + 1;
    }
    CHECK(next == 23);
    CHECK(jobs[0].last_frame == 4);
    CHECK(jobs[2].last_frame == 16);
    CHECK(jobs[3].last_frame == 20);
}

TEST_CASE("farm jobs: a scene with a single key frame in range is one job", "[app][farm]") {
    Scene scene;
    scene.layers.push_back(track_with_keys({0, 10}));
    scene.first_frame = 0;
    scene.last_frame = 10;
    CHECK(farm_jobs(scene).size() == 1);
}

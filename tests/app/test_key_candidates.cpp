#include <catch2/catch.hpp>

#include <limits>

#include "app/key_candidates.h"
#include "support.h"

using namespace ib;

TEST_CASE("key candidates are made for the planned keys only, the same for any thread count", "[app][candidates]") {
    Scene scene;
    scene.width = scene.height = 200;
    LayerTrack t;
    for (int k = 0; k < 3; ++k)
        t.keys.push_back({long(10 * k), k, "key",
                          {test::line_stroke(1, {20, 50.0 + k}, {180, 60}, 30), test::line_stroke(2, {5, 5}, {5, 5}, 3),
                           test::arc_stroke(3, {100, 120}, 40, 0, 2, 30)},
                          "key"});
    t.intervals.resize(2);
    scene.layers = {t};
    SynthesisParams params;
    params.candidates.max_ink_offset = std::numeric_limits<double>::infinity();  // the paper's spread candidates
    const std::vector<RunJob> keys = {{0, 1}, {0, 2}};
    const KeyCandidates one = make_key_candidates(scene, keys, params, 1);
    const KeyCandidates two = make_key_candidates(scene, keys, params, 2);
    CHECK(one.prepared[0][0].empty());  // not planned
    REQUIRE(one.prepared[0][1].size() == 2);  // the zero-length stroke dropped
    CHECK(one.prepared[0][1][1].id == 3);
    CHECK(one.key_stroke_count == 4);
    CHECK(one.candidate_count == one.candidates[0][1].size() + one.candidates[0][2].size());
    CHECK(one.candidate_count > 4);
    for (size_t k : {size_t(1), size_t(2)}) {
        REQUIRE(one.candidates[0][k].size() == two.candidates[0][k].size());
        for (size_t c = 0; c < one.candidates[0][k].size(); ++c)
            CHECK(one.candidates[0][k][c].points == two.candidates[0][k][c].points);
    }
    // prepare_key_strokes subdivides long segments to max_segment.
    const std::vector<Stroke> fine = prepare_key_strokes({test::line_stroke(0, {0, 0}, {100, 0}, 2)}, 4.0);
    REQUIRE(fine.size() == 1);
    CHECK(fine[0].points.size() >= 26);
    for (size_t i = 1; i < fine[0].points.size(); ++i)
        CHECK(glm::distance(fine[0].points[i], fine[0].points[i - 1]) <= 4.0 + 1e-9);
}

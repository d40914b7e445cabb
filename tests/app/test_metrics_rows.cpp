#include <catch2/catch.hpp>

#include "app/metrics_rows.h"
#include "app/sequence.h"
#include "support.h"

using namespace ib;

TEST_CASE("a run's metrics rows: one per inbetween and layer, and one per key after an interval", "[app][metrics]") {
    SceneSpec spec;
    Warnings w;
    for (int k = 0; k < 2; ++k) {
        const std::string p = test::source_path("samples/01_style/key" + std::to_string(k + 1) + ".json");
        spec.key_paths.push_back(p);
        spec.keys.push_back(read_drawing_file(p, w));
    }
    spec.key_frames = evenly_spaced_frames(2, 4);
    const Scene scene = assemble_scene(spec, w);
    RunRequest o;
    o.metrics = true;
    const SequenceResult r = run_sequence(scene, o);
    const std::vector<MetricsRow> rows = metrics_rows(r);
    REQUIRE(rows.size() == 5);  // 4 inbetweens, then key 2's pop
    for (size_t i = 0; i < 4; ++i) {
        CHECK(rows[i].frame == long(i + 1));
        CHECK_FALSE(rows[i].key);
        CHECK(rows[i].t > 0);
        CHECK(rows[i].t < 1);
        CHECK(rows[i].strokes == r.frames[i + 1].drawing.layers[0].strokes.size());
        CHECK(rows[i].E_d < 0.05);
        CHECK(rows[i].has_ink);
        CHECK(rows[i].part_coverage_min == rows[i].key_coverage);  // one part
    }
    CHECK(rows[4].key);
    CHECK(rows[4].frame == 5);
    // The same rows frame by frame, as a streaming sink appends them.
    std::vector<MetricsRow> streamed;
    for (const OutputFrame& f : r.frames) append_metrics_rows(f, streamed);
    REQUIRE(streamed.size() == rows.size());
    for (size_t i = 0; i < rows.size(); ++i) CHECK(streamed[i].E_f == rows[i].E_f);
}

TEST_CASE("a metrics row's part coverage is its least covered part's", "[app][metrics]") {
    OutputFrame f;
    f.drawing.layers.resize(2);
    f.layers.resize(2);
    for (LayerFrame& lf : f.layers) {
        lf.state = LayerState::Inbetween;
        lf.has_metrics = true;
    }
    f.layers[0].synthesis.key_coverage = 0.85;
    f.layers[0].synthesis.part_coverage = {0.9, 0.25, 0.95};  // a group that lost its strokes
    f.layers[1].synthesis.key_coverage = 0.75;                // a layer measured without parts
    std::vector<MetricsRow> rows;
    append_metrics_rows(f, rows);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].key_coverage == 0.85);
    CHECK(rows[0].part_coverage_min == 0.25);
    CHECK(rows[1].part_coverage_min == 0.75);
}

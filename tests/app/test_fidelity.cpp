// Fidelity on whole scenes (docs/method.md, "Selection rule"): every part of
// the keys is drawn, stroke lengths follow the keys', E_d holds, and frames
// meet their keys. On the samples, and on the Frite documents in
// ../shared/data/frite (skipped when absent).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "app/frite_scene.h"
#include "app/scene_file.h"
#include "app/sequence.h"
#include "geom/proximity.h"
#include "geom/resample.h"
#include "io/frite_reader.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {

// The paper reports E_d < 0.0464 on its sequences; frames of a few strokes
// per part cannot always come that close with whole strokes (docs/method.md
// lists the frames over 0.05).
constexpr double kMaxDensityError = 0.1;

const char* const kSamples[] = {"01_style", "02_style_change", "03_thickness", "04_moving",
                                "05_multi_layer", "06_table2", "07_table2_large"};

SequenceResult run(const Scene& scene) {
    Warnings w;
    RunRequest o;
    o.threads = 2;
    o.metrics = true;
    return run_sequence(scene, o);
}

// The checks every inbetween of a run must pass. Exemptions, measured and
// explained in docs/method.md: `median_exempt` for a style change (the
// mixture's median is not the interpolated medians) and for munchzoom;
// `coverage_exempt` for munchzoom, a clean line drawing whose keys differ in
// detail (no frame can hold both keys' lines within 8 px), whose small
// late frames also miss E_d.
void check_inbetweens(const SequenceResult& r, const std::string& name, bool median_exempt, bool coverage_exempt) {
    for (const OutputFrame& f : r.frames)
        for (size_t l = 0; l < f.layers.size(); ++l) {
            const LayerFrame& lf = f.layers[l];
            if (lf.state != LayerState::Inbetween) continue;
            const FrameSynthesis& s = lf.synthesis;
            INFO(name << " frame " << f.info.frame << " layer " << l << " t " << s.t << " L* " << s.L_star);
            // Frames whose L* is below the shortest candidate cannot be met
            // by whole strokes (listed in docs/method.md).
            if (s.L_star < s.min_candidate_length) continue;
            if (coverage_exempt) continue;
            CHECK(s.key_coverage >= 0.9);
            CHECK(lf.E_d < kMaxDensityError);
            if (!median_exempt && s.strokes.size() >= 20)
                CHECK(std::fabs(s.median_length / s.key_median_length - 1) <= 0.25);
        }
}

// Share of the points of `key` (resampled every 2 px) within `radius` of `frame`.
double ink_near(const std::vector<Stroke>& key, const std::vector<Stroke>& frame, double radius) {
    std::vector<const std::vector<Vec2>*> lines;
    for (const Stroke& s : frame) lines.push_back(&s.points);
    const SegmentIndex index(lines, radius);
    size_t near = 0, total = 0;
    for (const Stroke& s : key) {
        std::vector<WeightedPoint> pts;
        resample_weighted(s.points, 2.0, pts);
        for (const WeightedPoint& p : pts) {
            ++total;
            near += index.near(p.p);
        }
    }
    return total ? double(near) / double(total) : 1.0;
}

}  // namespace

TEST_CASE("every sample keeps its parts, its stroke lengths and its density", "[app][fidelity][samples]") {
    for (const char* name : kSamples) {
        Warnings w;
        const Scene scene = load_scene_file(test::source_path(std::string("samples/") + name + "/scene.json"), w);
        check_inbetweens(run(scene), name, std::string(name) == "02_style_change", false);
    }
}

TEST_CASE("frames next to a key hold that key's ink", "[app][fidelity][samples]") {
    for (const char* name : kSamples) {
        Warnings w;
        Scene scene = load_scene_file(test::source_path(std::string("samples/") + name + "/scene.json"), w);
        respace_keys(scene, 46);
        const SequenceResult r = run(scene);
        for (const OutputFrame& f : r.frames)
            for (size_t l = 0; l < f.layers.size(); ++l) {
                if (f.layers[l].state != LayerState::Key) continue;
                // The inbetween after this key, and the one before it.
                const size_t i = size_t(&f - r.frames.data());
                for (size_t j : {i + 1, i - 1}) {
                    if (j >= r.frames.size() || r.frames[j].layers[l].state != LayerState::Inbetween) continue;
                    INFO(name << " key frame " << f.info.frame << " layer " << l << " next to frame "
                              << r.frames[j].info.frame);
                    CHECK(ink_near(f.drawing.layers[l].strokes, r.frames[j].drawing.layers[l].strokes, 5.0) >= 0.95);
                }
            }
        // The paper's rules hold less of the key there.
        if (std::string(name) == "06_table2") {
            Scene paper = scene;
            paper.params.rule = PaperRules::rule();
            paper.params.key_fade = PaperRules::key_fade;
            const SequenceResult p = run(paper);
            const auto& key = r.frames[0].drawing.layers[0].strokes;
            CHECK(ink_near(key, p.frames[1].drawing.layers[0].strokes, 5.0) <
                  ink_near(key, r.frames[1].drawing.layers[0].strokes, 5.0));
        }
    }
}

TEST_CASE("the pop into each key is in the report and small", "[app][fidelity][samples]") {
    Warnings w;
    const Scene scene = load_scene_file(test::source_path("samples/06_table2/scene.json"), w);
    const SequenceResult r = run(scene);
    const LayerFrame& key = r.frames.back().layers[0];
    REQUIRE(key.state == LayerState::Key);
    REQUIRE(key.has_metrics);
    CHECK(key.metrics.E_p < 0.2);
    Scene paper = scene;
    paper.params.rule = PaperRules::rule();
    paper.params.key_fade = PaperRules::key_fade;
    paper.params.candidates.max_ink_offset = PaperRules::max_ink_offset;
    CHECK(run(paper).frames.back().layers[0].metrics.E_p > 0.5);
}

TEST_CASE("every Frite document keeps its groups, stroke lengths and density", "[app][fidelity][frite]") {
    const auto docs = test::frite_documents();
    if (docs.empty()) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    for (const std::string& path : docs) {
        Warnings w;
        const Scene scene = scene_from_frite(read_frite(path, w), path);
        const std::string name = fs::path(path).parent_path().filename().string();
        // munchzoom is a clean line drawing whose keys differ in detail: no
        // frame can hold both keys' lines within 8 px; the flour sack's
        // impact mixes long strokes of key 9 with short ones of key 15, so
        // its median is not the interpolated medians (docs/method.md).
        const SequenceResult r = run(scene);
        check_inbetweens(r, name, name == "munchzoom" || name == "floursack", name == "munchzoom");
        if (name != "richards-williams-front-walk" && name != "floursack") continue;
        for (const OutputFrame& f : r.frames)
            for (const LayerFrame& lf : f.layers) {
                if (lf.state != LayerState::Inbetween) continue;
                INFO(name << " frame " << f.info.frame);
                for (double c : lf.synthesis.part_coverage) CHECK(c >= 0.8);
            }
    }
}

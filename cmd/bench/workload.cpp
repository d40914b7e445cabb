#include "workload.h"

#include <algorithm>

#include "core/error.h"
#include "core/rng.h"
#include "app/sequence.h"
#include "app/scene_file.h"
#include "synth/candidates.h"

namespace bench {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? 0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void make_candidates(Workload& w) {
    for (int k = 0; k < 2; ++k) {
        w.candidates[k].clear();
        for (size_t i = 0; i < w.strokes[k].size(); ++i) {
            const ib::Stroke& s = w.strokes[k][i];
            auto c = ib::generate_candidates({s, int(i)}, w.grid, w.scene.params.density, w.scene.params.candidates,
                                             ib::hash_key({w.scene.seed, 0x63616e64u, 0, uint64_t(k), uint64_t(s.id)}));
            w.candidates[k].insert(w.candidates[k].end(), c.begin(), c.end());
        }
    }
}

Workload load(const std::string& name, const std::string& scene_path, int per_stroke) {
    ib::Warnings warnings;
    ib::Scene scene = ib::load_scene_file(scene_path, warnings);
    if (per_stroke >= 0) scene.params.candidates.per_stroke = per_stroke;
    return from_scene(name, std::move(scene));
}

Workload from_scene(const std::string& name, ib::Scene scene) {
    Workload w;
    w.name = name;
    w.scene = std::move(scene);
    // The paper's Table 2 workloads are its candidate counts (1,048 and 4,330
    // on its two scenes): the ink filter, which keeps about one candidate per
    // key stroke, is off here (docs/performance.md).
    w.scene.params.candidates.max_ink_offset = ib::PaperRules::max_ink_offset;
    const ib::LayerTrack& t = w.scene.layers.at(0);
    for (int k = 0; k < 2; ++k) w.strokes[k] = ib::prepare_key_strokes(t.keys[size_t(k)].strokes, w.scene.max_segment);
    w.grid = ib::density_grid(w.scene);
    const long f0 = t.keys[0].frame, f1 = t.keys[1].frame;
    for (long f = f0 + 1; f < f1; ++f) w.times.push_back(t.intervals[0].spacing(double(f - f0) / double(f1 - f0)));
    w.identity = std::make_unique<ib::IdentityWarp>();
    return w;
}

std::vector<ib::FrameSynthesis> synthesize(const Workload& w, ib::Selection selection, ib::SynthesisProfile* profile,
                                           const SynthesisRun& run) {
    const ib::LayerTrack& t = w.scene.layers.at(0);
    const ib::IntervalSpec& spec = t.intervals[0];
    ib::IntervalWarp reg = ib::interval_warp(spec, *w.identity);
    reg.allow_outside = true;
    ib::SynthesisParams params = w.scene.params;
    params.selection = selection;
    if (run.paper || selection == ib::Selection::Naive) {
        // Candidates are made before (make_candidates): the paper's filter
        // level set here changes none of them.
        ib::use_paper_rules(params);
    }
    const ib::IntervalInput interval{{0, "key1", &w.strokes[0], &w.candidates[0]},
                                     {1, "key2", &w.strokes[1], &w.candidates[1]}, reg, w.grid};
    std::vector<double> times(w.times.begin(), w.times.begin() + std::min(run.max_frames, w.times.size()));
    return ib::synthesize_interval(interval, times, ib::resolve(params), 7, {run.engine, run.threads, profile});
}

const std::vector<Row>& stage_rows() {
    static const std::vector<Row> rows = {
        {"S_k(t): warping & resampling", &ib::SynthesisProfile::warping},
        {"I*: the keys' rendered ink at t", &ib::SynthesisProfile::key_ink},
        {"D*(t): target density interpolation", &ib::SynthesisProfile::target_density},
        {"D(S): stroke (covered) densities", &ib::SynthesisProfile::stroke_densities},
        {"S^: stroke selection", &ib::SynthesisProfile::selection},
        {"D*: density map update", &ib::SynthesisProfile::density_update},
        {"ink budget", &ib::SynthesisProfile::ink_budget},
        {"output strokes, flow, histories", &ib::SynthesisProfile::assembly},
        {"key coverage diagnostics", &ib::SynthesisProfile::diagnostics},
        {"review signals", &ib::SynthesisProfile::review},
        {"other", &ib::SynthesisProfile::other},
    };
    return rows;
}

}  // namespace bench

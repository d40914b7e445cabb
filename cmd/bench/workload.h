// The benchmark's workloads: a scene's first interval with its key strokes
// and candidates, synthesized on the identity warp (the paper's Table 2
// measures synthesis, not registration), and the stage rows it reports.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "app/scene.h"
#include "synth/interval.h"
#include "warp/warp.h"

namespace bench {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v);
double seconds_since(Clock::time_point t0);

struct Workload {
    std::string name;
    ib::Scene scene;
    std::vector<ib::Stroke> strokes[2];
    std::vector<ib::Candidate> candidates[2];
    std::vector<double> times;
    std::unique_ptr<ib::IdentityWarp> identity;
    ib::GridSpec grid;
};

// The candidates of both keys, as a run makes them.
void make_candidates(Workload& w);
// The first interval of a scene file; per_stroke >= 0 overrides N.
Workload load(const std::string& name, const std::string& scene_path, int per_stroke);
// The same from a scene already built (its key strokes prepared here).
Workload from_scene(const std::string& name, ib::Scene scene);

// `paper`: the paper's selection rule, fixed candidates and stamp step (what
// the naive reference implements), else the scene's (the defaults).
// How much of a workload synthesize() runs, and how.
struct SynthesisRun {
    size_t max_frames = SIZE_MAX;
    ib::DensityEngine* engine = nullptr;  // null: the CPU engine
    bool paper = false;                   // the paper's rules (use_paper_rules)
    int threads = 1;
};
std::vector<ib::FrameSynthesis> synthesize(const Workload& w, ib::Selection selection, ib::SynthesisProfile* profile,
                                           const SynthesisRun& run = {});

// One row of the per-frame breakdown: a stage of SynthesisProfile.
struct Row {
    const char* label;
    double ib::SynthesisProfile::*field;
};
const std::vector<Row>& stage_rows();

}  // namespace bench

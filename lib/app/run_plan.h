// Which jobs a run needs (docs/farm.md): the (layer, key) jobs that make
// candidates and the (layer, interval) jobs that synthesize, for the frames
// in the run's request only.
#pragma once

#include <vector>

#include "app/frame_range.h"
#include "app/run_request.h"
#include "app/scene.h"

namespace ib {

struct RunJob {
    size_t layer = 0, index = 0;  // index of a key or of an interval in the layer
};

struct RunPlan {
    std::vector<RunJob> keys;       // in layer, then key order
    std::vector<RunJob> intervals;  // earliest first (frames complete, and leave memory, in order)
};

// Whether the interval between key frames f0 and f1 is needed for `frames`:
// one of its inbetweens is in the set, or (with metrics) its second key,
// whose row measures the pop into it.
bool interval_needed(const FrameSet& frames, long f0, long f1, bool metrics);

// The (layer, interval) jobs a request needs, earliest first: those
// interval_needed says of the request's frames within the scene's. The one
// rule for a run, its registration and a farm job (whose request is its
// interval's frames).
std::vector<RunJob> needed_intervals(const Scene& scene, const RunRequest& request);

// The needed intervals, and their keys unless an interval holds its first
// key (Frite's end marker).
RunPlan plan_run(const Scene& scene, const RunRequest& request);

}  // namespace ib

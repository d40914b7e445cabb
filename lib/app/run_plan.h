// Which jobs a run needs (docs/farm.md): the (layer, key) jobs that make
// candidates and the (layer, interval) jobs that synthesize, for the frames
// in the run's range only.
#pragma once

#include <vector>

#include "app/frame_range.h"
#include "app/scene.h"

namespace ib {

struct RunJob {
    size_t layer = 0, index = 0;  // index of a key or of an interval in the layer
};

struct RunPlan {
    std::vector<RunJob> keys;       // in layer, then key order
    std::vector<RunJob> intervals;  // earliest first (frames complete, and leave memory, in order)
};

// An interval is needed when one of its inbetweens is in `range`, or (with
// metrics) its second key, whose row measures the pop into it; its keys are
// needed unless it holds its first key (Frite's end marker).
RunPlan plan_run(const Scene& scene, const FrameRange& range, bool metrics);

}  // namespace ib

// Synthesis of all inbetween frames of one layer between two keys, stage by
// stage (docs/architecture.md, "A frame, top to bottom"):
//   1-2 once per interval: keys embedded in the warp, parts (interval_layout)
//   3-4 per frame, history-free: candidates warped to t, I*, D* and A*
//       (frame_preparation, ink_budget; Sec. 3.2)
//   5   the temporal strategy's kept and held-back strokes (strategy; Sec. 3.4)
//   6   Algorithm 1 or 2 on each part (part_selection; Sec. 3.3)
//   7   output strokes and their widths (frame_assembler, ink_budget)
//   8   the strategy's histories (strategy)
//   9   diagnostics for the metrics report (frame_diagnostics)
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "density/density_engine.h"
#include "density/grid.h"
#include "synth/frame_synthesis.h"
#include "synth/interval_layout.h"
#include "synth/profile_timer.h"
#include "synth/synthesis_params.h"
#include "warp/stroke_binding.h"

namespace ib {

// One layer's interval: its two keys, their registration, and the grid of
// the density maps.
struct IntervalInput {
    KeyLayerInput first, second;
    IntervalWarp registration;
    GridSpec grid;
};

// How the frames are computed, not what they are: the frames are the same
// for any engine of equal precision, thread count and profile.
struct SynthesisResources {
    // Null: the interval's own CPU engine. Otherwise the caller's (GL).
    DensityEngine* engine = nullptr;
    // With threads > 1 (the CPU engine, no profile), each frame's
    // history-free work (stages 3, 4) is prepared on a second thread while
    // the frame before it is synthesized, and stage 9 measured there.
    int threads = 1;
    SynthesisProfile* profile = nullptr;  // where time goes (the benchmark)
};

// Called with each frame as it is finished: its index in `times`, its synthesis.
using FrameConsumer = std::function<void(size_t, FrameSynthesis&&)>;

// Synthesizes the frames at interpolation times `times` (each in (0, 1)), in
// order, one at a time, so a caller need not hold the interval's frames;
// `seed` keys every random decision of this interval and layer. Each part
// (the key strokes that follow one warp unit: a Frite group, a lattice of a
// multi-lattice file) is synthesized on its own, with its own D*, L* and
// L*_{1/2}, as the paper's layers are (Sec. 5, Fig. 13); the frame is their union.
void synthesize_interval(const IntervalInput& interval, const std::vector<double>& times, const SynthesisParams& params,
                         uint64_t seed, const FrameConsumer& consume, const SynthesisResources& resources = {});

// All frames, in order.
std::vector<FrameSynthesis> synthesize_interval(const IntervalInput& interval, const std::vector<double>& times,
                                                const SynthesisParams& params, uint64_t seed,
                                                const SynthesisResources& resources = {});

}  // namespace ib

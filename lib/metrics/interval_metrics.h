// The metrics of one interval (docs/metrics.md): E_f, E_p, E_s, E_m (Sec.
// 4.1-4.2) over its frames with its keys at both ends, and E_d (Sec. 4.3) of
// each inbetween. One measurement for the run's report and for `evaluate`'s
// baselines.
#pragma once

#include <vector>

#include "density/grid.h"
#include "geom/stroke.h"
#include "metrics/temporal_metrics.h"
#include "synth/frame_synthesis.h"

namespace ib {

// The metrics view of strokes: prepared key strokes of one side, or a synthesized frame's.
std::vector<TrackedStroke> tracked_key_strokes(const std::vector<Stroke>& prepared, KeySide side);
std::vector<TrackedStroke> tracked_strokes(const FrameSynthesis& frame);

struct IntervalMetrics {
    std::vector<FrameMetrics> frames;  // E_f, E_p, E_s, E_m per inbetween
    std::vector<double> density_errors;  // E_d per inbetween (density_error)
    FrameMetrics into_second_key;      // the pop from the last inbetween into the second key
};

// The metrics of an interval's inbetweens `frames` (in order, each with its
// strokes, candidates, flow and I[D*]); its keys take part as the first and
// last frames, so strokes appearing or vanishing next to a key count. ℓ of
// Eq. 10 is the lattice cell of `density`.
IntervalMetrics measure_interval(const std::vector<Stroke>& first_key, const std::vector<Stroke>& second_key,
                                 const std::vector<FrameSynthesis>& frames, const GridSpec& grid,
                                 const DensityParams& density);

}  // namespace ib

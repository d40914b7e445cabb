// Temporal incoherence and motion metrics (paper Sec. 4.1-4.2, Eq. 6-11),
// with the normalization choices of docs/metrics.md.
#pragma once

#include <vector>

#include "metrics/stroke_matching.h"

namespace ib {

// One frame of an interval as the metrics see it; the interval's keys are
// frames too (their strokes are the key strokes), so that strokes appearing
// or disappearing next to a key count.
struct MetricsFrame {
    std::vector<TrackedStroke> strokes;
    bool measured = false;  // true for inbetweens: a row of metrics is computed
};

struct FrameMetrics {
    double E_f = 0;  // flickering (Eq. 6)
    double E_p = 0;  // popping (Eq. 7)
    double E_s = 0;  // smoothness of stroke motion (Eq. 8-9), in [0, 1]
    double E_m = 0;  // motion incoherence (Eq. 10-11), px per frame
    size_t strokes = 0;
    double length = 0;  // L(Ŝ_t)
};

struct MetricsParams {
    double neighbourhood = 32;      // ℓ: radius of N_ℓ in Eq. 10, px
    double flicker_distance = 0.2;  // d < L(Ŝ_t) / 5 for a flicker
};

// Metrics of every measured frame, in order (one entry per measured frame).
std::vector<FrameMetrics> temporal_metrics(const std::vector<MetricsFrame>& frames, const MetricsParams& params);

}  // namespace ib

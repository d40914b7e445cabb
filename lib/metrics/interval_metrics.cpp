#include "metrics/interval_metrics.h"

#include "metrics/density_error.h"

namespace ib {

std::vector<TrackedStroke> tracked_key_strokes(const std::vector<Stroke>& prepared, KeySide side) {
    std::vector<TrackedStroke> out;
    for (size_t i = 0; i < prepared.size(); ++i)
        out.push_back({side, int(i), prepared[i].points, {}, arc_length(prepared[i])});
    return out;
}

std::vector<TrackedStroke> tracked_strokes(const FrameSynthesis& f) {
    std::vector<TrackedStroke> out;
    for (size_t i = 0; i < f.strokes.size(); ++i)
        out.push_back({f.refs[i].side, f.refs[i].key_stroke, f.strokes[i].points, f.flow[i], arc_length(f.strokes[i])});
    return out;
}

IntervalMetrics measure_interval(const std::vector<Stroke>& first_key, const std::vector<Stroke>& second_key,
                                 const std::vector<FrameSynthesis>& frames, const GridSpec& grid,
                                 const DensityParams& density) {
    std::vector<MetricsFrame> seq;
    seq.push_back({tracked_key_strokes(first_key, KeySide::First), false});
    for (const FrameSynthesis& f : frames) seq.push_back({tracked_strokes(f), true});
    seq.push_back({tracked_key_strokes(second_key, KeySide::Second), true});
    MetricsParams mp;
    mp.neighbourhood = density.lattice_cell;
    IntervalMetrics out;
    out.frames = temporal_metrics(seq, mp);
    out.into_second_key = out.frames.back();
    out.frames.pop_back();
    for (const FrameSynthesis& f : frames)
        out.density_errors.push_back(density_error(f.target_integral, f.strokes, grid, density));
    return out;
}

}  // namespace ib

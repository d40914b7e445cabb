#include "metrics/interval_metrics.h"

#include "geom/visibility.h"
#include "metrics/density_error.h"

namespace ib {

// A key as its frame shows it: each stroke's part visible at t = 0 of the
// key's own interval (stroke visibility; a hidden stroke is not there).
std::vector<TrackedStroke> tracked_key_strokes(const std::vector<Stroke>& prepared, KeySide side) {
    std::vector<TrackedStroke> out;
    for (size_t i = 0; i < prepared.size(); ++i) {
        if (prepared[i].visibility.empty()) {
            out.push_back({side, int(i), prepared[i].points, {}, arc_length(prepared[i])});
            continue;
        }
        std::vector<Vec2> shown = cut_to_run(prepared[i].points, visible_run(prepared[i].visibility, 0.0));
        if (shown.size() < 2) continue;
        const double length = arc_length(shown);
        out.push_back({side, int(i), std::move(shown), {}, length});
    }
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

#include "app/run_plan.h"

#include <algorithm>

namespace ib {

bool interval_needed(const FrameSet& frames, long f0, long f1, bool metrics) {
    return (f1 - f0 > 1 && frames.overlaps(f0 + 1, f1 - 1)) || (metrics && frames.contains(f1));
}

RunPlan plan_run(const Scene& scene, const FrameSet& frames, bool metrics) {
    RunPlan plan;
    for (size_t l = 0; l < scene.layers.size(); ++l) {
        const LayerTrack& track = scene.layers[l];
        std::vector<bool> key_needed(track.keys.size(), false);
        for (size_t i = 0; i < track.intervals.size(); ++i) {
            const long f0 = track.keys[i].frame, f1 = track.keys[i + 1].frame;
            if (!interval_needed(frames, f0, f1, metrics)) continue;
            plan.intervals.push_back({l, i});
            if (!track.intervals[i].hold) key_needed[i] = key_needed[i + 1] = true;
        }
        for (size_t k = 0; k < track.keys.size(); ++k)
            if (key_needed[k]) plan.keys.push_back({l, k});
    }
    std::stable_sort(plan.intervals.begin(), plan.intervals.end(), [&](const RunJob& a, const RunJob& b) {
        return scene.layers[a.layer].keys[a.index].frame < scene.layers[b.layer].keys[b.index].frame;
    });
    return plan;
}

}  // namespace ib

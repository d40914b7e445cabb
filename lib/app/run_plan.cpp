#include "app/run_plan.h"

#include <algorithm>

namespace ib {

bool interval_needed(const FrameSet& frames, long f0, long f1, bool metrics) {
    return (f1 - f0 > 1 && frames.overlaps(f0 + 1, f1 - 1)) || (metrics && frames.contains(f1));
}

std::vector<RunJob> needed_intervals(const Scene& scene, const RunRequest& request) {
    const FrameSet frames = frames_to_make(scene, request);
    std::vector<RunJob> needed;
    for (size_t l = 0; l < scene.layers.size(); ++l) {
        const LayerTrack& track = scene.layers[l];
        for (size_t i = 0; i < track.intervals.size(); ++i)
            if (interval_needed(frames, track.keys[i].frame, track.keys[i + 1].frame, request.metrics))
                needed.push_back({l, i});
    }
    std::stable_sort(needed.begin(), needed.end(), [&](const RunJob& a, const RunJob& b) {
        return scene.layers[a.layer].keys[a.index].frame < scene.layers[b.layer].keys[b.index].frame;
    });
    return needed;
}

RunPlan plan_run(const Scene& scene, const RunRequest& request) {
    RunPlan plan;
    plan.intervals = needed_intervals(scene, request);
    std::vector<std::vector<bool>> key_needed(scene.layers.size());
    for (size_t l = 0; l < scene.layers.size(); ++l) key_needed[l].assign(scene.layers[l].keys.size(), false);
    for (const RunJob& job : plan.intervals)
        if (!scene.layers[job.layer].intervals[job.index].hold)
            key_needed[job.layer][job.index] = key_needed[job.layer][job.index + 1] = true;
    for (size_t l = 0; l < scene.layers.size(); ++l)
        for (size_t k = 0; k < key_needed[l].size(); ++k)
            if (key_needed[l][k]) plan.keys.push_back({l, k});
    return plan;
}

}  // namespace ib

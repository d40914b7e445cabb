#include "app/farm.h"

#include <algorithm>

#include "app/scene.h"

namespace ib {

std::vector<FarmJob> farm_jobs(const Scene& scene) {
    // Key frames strictly inside the scene's range end one job each.
    std::vector<long> ends;
    for (const LayerTrack& track : scene.layers)
        for (const LayerKey& key : track.keys)
            if (key.frame > scene.first_frame && key.frame < scene.last_frame) ends.push_back(key.frame);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    ends.push_back(scene.last_frame);
    std::vector<FarmJob> jobs;
    long first = scene.first_frame;
    for (long end : ends) {
        jobs.push_back({jobs.size(), first, end});
        first = end + 1;
    }
    return jobs;
}

std::string farm_plan_text(const std::vector<FarmJob>& jobs) {
    std::string text;
    for (const FarmJob& j : jobs)
        text += std::to_string(j.index) + "\t" + std::to_string(j.first_frame) + "-" + std::to_string(j.last_frame) + "\n";
    return text;
}

}  // namespace ib

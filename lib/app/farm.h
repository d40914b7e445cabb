// Farm runs (docs/farm.md): a scene split into independent jobs, one per key
// interval, that a job array (Slurm, GNU parallel, a studio farm) runs as
// separate processes writing into one output folder. A job's files are the
// same bytes as the same files of a run over the whole scene, because every
// interval is synthesized from its own seed (app/sequence).
#pragma once

#include <string>
#include <vector>

namespace ib {

struct Scene;

// The frames of one job: key interval `index` of the scene, frames
// (key_index, key_index+1]; the first job also holds the frames from the
// scene's first, the last those up to its last. Key frames are those of any
// layer, so in a scene whose layers have different keys a job may cover part
// of a layer's interval (which is then synthesized by each job that needs it).
struct FarmJob {
    size_t index = 0;
    long first_frame = 0, last_frame = 0;
};

std::vector<FarmJob> farm_jobs(const Scene& scene);

// One line per job: "INDEX<TAB>FIRST-LAST", the second field as --frames takes it.
std::string farm_plan_text(const std::vector<FarmJob>& jobs);

}  // namespace ib

// --changed-only (docs/cli.md, "Reruns"): a manifest in the output folder
// records a content hash of each farm job's inputs (its keys, intervals,
// lattices and timing) and of the run's options; a rerun makes again only
// the jobs whose hash changed, or whose frame files are gone, and leaves
// every other frame file untouched.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/farm.h"
#include "app/frame_range.h"
#include "app/scene.h"

namespace ib {

struct ManifestJob {
    long first_frame = 0, last_frame = 0;
    std::string inputs;  // hash of what its frames are made from, hex
};

struct RerunManifest {
    std::string options;  // hash of what every frame depends on, hex
    std::vector<ManifestJob> jobs;
};

// The manifest of `scene` as it is now; `version` names the program (a new
// one may make other frames).
RerunManifest scene_manifest(const Scene& scene, const std::vector<FarmJob>& jobs, const std::string& version);

// Where a scene's manifest lives: DIR/.NAME.manifest.json.
std::string manifest_path(const OutputOptions& output);

std::string manifest_json(const RerunManifest& manifest);
// Nullopt for a file that is not a manifest this version reads (the run
// then makes every frame).
std::optional<RerunManifest> parse_manifest(const std::string& text);

// The frames to make again: those of each job of `now` that `before` does
// not hold with the same hash (all of them when the options differ), or
// one of whose frame files `exists` does not find.
FrameSet changed_frames(const RerunManifest& now, const std::optional<RerunManifest>& before,
                        const std::function<bool(long frame)>& frame_files_exist);

}  // namespace ib

// Writes a Scene as files: a scene.json in the layered form, one drawing per
// layer key and one lattice file per registered interval (docs/formats.md).
// Running the written scene gives the same frames as the scene itself.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/scene.h"

namespace ib {

// Every row of the parameter table (app/parameter_table) as the scene file
// writes them, section by section, on one line.
std::string settings_json(const SceneSettings& settings);
// A registered interval's lattice file (`iv.lattice` must be set).
std::string interval_lattice_json(const IntervalSpec& iv);
// Key `key` of `track` as a one-layer drawing file on the scene's canvas.
std::string key_drawing_json(const Scene& scene, const LayerTrack& track, size_t key);

// (path, content) pairs under `folder`, scene.json first.
std::vector<std::pair<std::string, std::string>> scene_files(const Scene& scene, const std::string& folder);

}  // namespace ib

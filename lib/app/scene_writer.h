// Writes a Scene as files: a scene.json in the layered form, one drawing per
// layer key and one lattice file per registered interval (docs/formats.md).
// Running the written scene gives the same frames as the scene itself.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/scene.h"

namespace ib {

// (path, content) pairs under `folder`, scene.json first.
std::vector<std::pair<std::string, std::string>> scene_files(const Scene& scene, const std::string& folder);

}  // namespace ib

// A Frite document as a Scene: each Frite layer is a track; each keyframe
// a key; the post groups of a key with lattices are the lattice units of its
// interval (REF_POS at this key, TARGET_POS on the next), each with its own
// spacing; a group's corresponding pre group on the next key (corresp) names
// the key-2 strokes it carries, other key-2 strokes go to the unit whose
// target lattice holds them. A layer's last keyframe, when empty, is Frite's
// end marker: the key before it is held (warped, not synthesized) up to it.
#pragma once

#include "app/scene.h"
#include "io/frite_reader.h"

namespace ib {

Scene scene_from_frite(const FriteDocument& doc, const std::string& path);

// True when the file is a Frite document (.xml with a Frite root).
bool is_frite_file(const std::string& path);

}  // namespace ib

// A key drawing's outline: its canvas and its layers' names, without their
// strokes. A farm job reads the keys it draws in full and the scene's other
// keys as outlines, which is all the scene's layer tracks need of them
// (docs/farm.md). A JSON drawing's outline is skimmed with simdjson's
// On-Demand parser, which passes over the strokes without building them.
#pragma once

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "geom/stroke.h"

namespace ib {

// The drawing's canvas and layers (names as read_drawing_file gives them),
// every layer without strokes. A file that is not JSON (.svg, .scap), or
// whose outline does not skim cleanly (malformed, a canvas out of range), is
// read in full instead, so its errors are read_drawing_file's.
Drawing read_drawing_outline(const std::string& path, Warnings& warnings);

// The outline of an inbetween-drawing's JSON text, or nullopt where it does
// not skim cleanly. Where parse_drawing_json reads the text, this reads the
// same canvas and layer names.
std::optional<Drawing> json_drawing_outline(const std::string& text);

}  // namespace ib

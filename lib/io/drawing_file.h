// Key drawings as files: the format chosen by extension (docs/formats.md):
// .json (inbetween-drawing), .svg, .scap.
#pragma once

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "geom/stroke.h"

namespace ib {

enum class DrawingFormat { Json, Svg, Scap };

// The format a file name's extension (any case) names; nullopt for others.
std::optional<DrawingFormat> drawing_format_for(const std::string& path);

// Reads a drawing in the format its extension names; with another
// extension, SVG when the text starts with '<', else JSON.
Drawing read_drawing_file(const std::string& path, Warnings& warnings);

// The drawing as the text of a file in `format` (an SVG as a frame, at frame 0).
std::string drawing_file_text(const Drawing& d, DrawingFormat format);

}  // namespace ib

// The JSON key-drawing format "inbetween-drawing" (docs/formats.md,
// docs/schemas/drawing.schema.json). Synthesized frames are written in the
// same format, so a frame read back gives the same drawing.
#pragma once

#include <string>

#include "geom/stroke.h"
#include "io/frame_info.h"

namespace ib {

// Reads a drawing from JSON text; `filename` is used in error locations.
Drawing parse_drawing_json(const std::string& text, const std::string& filename);


std::string drawing_to_json(const Drawing& d, const FrameInfo* info = nullptr);

// `s` as a JSON string literal (quotes, backslashes and control characters escaped).
std::string json_quoted(const std::string& s);

// True when a parsed JSON text declares the given "format" value.
bool json_declares_format(const std::string& text, const std::string& format);

}  // namespace ib

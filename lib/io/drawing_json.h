// The JSON key-drawing format "inbetween-drawing" (docs/formats.md,
// docs/schemas/drawing.schema.json). Synthesized frames are written in the
// same format, so a frame read back gives the same drawing.
#pragma once

#include <string>

#include "geom/stroke.h"

namespace ib {

// Reads a drawing from JSON text; `filename` is used in error locations.
Drawing parse_drawing_json(const std::string& text, const std::string& filename);
Drawing read_drawing_json(const std::string& path);

// Optional frame metadata written beside the drawing: the frame number and,
// per layer, its interpolation time and whether it shows a key.
struct LayerFrameInfo {
    double t = 0;        // interpolation time within the layer's interval
    bool is_key = false; // the layer shows one of its keys, verbatim
};
struct FrameInfo {
    int frame = 0;
    std::vector<LayerFrameInfo> layers;  // one per drawing layer (missing: t = 0, not a key)
    LayerFrameInfo layer(size_t i) const { return i < layers.size() ? layers[i] : LayerFrameInfo{}; }
};

std::string write_drawing_json(const Drawing& d, const FrameInfo* info = nullptr);

// `s` as a JSON string literal (quotes, backslashes and control characters escaped).
std::string json_quoted(const std::string& s);

// True when a parsed JSON text declares the given "format" value.
bool json_declares_format(const std::string& text, const std::string& format);

}  // namespace ib

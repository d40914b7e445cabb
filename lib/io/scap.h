// The `.scap` rough-sketch format of StrokeAggregator and StrokeStrip
// (docs/formats.md, ".scap sketches"): `#width height`, an optional
// `@thickness`, then one `{ ... }` block per stroke holding `#stroke_id
// cluster_id`, an optional `@thickness` and `x y pressure` lines.
#pragma once

#include <string>

#include "core/diagnostics.h"
#include "geom/stroke.h"

namespace ib {

// One layer named after the file's stem. A pressure of 0 on every point of a
// file means "not recorded" (the published sketches) and reads as 1; lines
// starting with `#` outside a block after the header are comments.
Drawing parse_drawing_scap(const std::string& text, const std::string& filename, Warnings& warnings);

// Every layer's strokes in order (the format has no layers or colours: the
// cluster id written is the layer index); widths as thickness x pressure.
std::string drawing_to_scap(const Drawing& d);

}  // namespace ib

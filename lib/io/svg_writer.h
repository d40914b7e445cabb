// One SVG per frame: a <g> per layer, a <path> per stroke with its width and
// provenance as data- attributes (docs/formats.md, "Frame SVG").
#pragma once

#include <string>

#include "geom/stroke.h"
#include "io/frame_info.h"

namespace ib {

std::string drawing_to_svg(const Drawing& d, const FrameInfo& info);

}  // namespace ib

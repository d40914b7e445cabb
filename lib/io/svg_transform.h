// SVG transform lists (SVG 1.1 section 7.6) as 2x3 affine maps.
#pragma once

#include <string_view>

#include "core/parsed.h"
#include "geom/affine.h"

namespace ib {

// Parses a transform list into the product of its transforms.
Parsed<Affine> parse_svg_transform(std::string_view s);

}  // namespace ib

// SVG transform lists (SVG 1.1 section 7.6) as 2x3 affine maps.
#pragma once

#include <optional>
#include <string_view>

#include "geom/affine.h"

namespace ib {

// Parses a transform list; nullopt (with the byte offset) when malformed.
std::optional<Affine> parse_svg_transform(std::string_view s, size_t* error_offset = nullptr);

}  // namespace ib

// Colour values as written in our JSON ("#rrggbb[aa]") and in SVG paint, read and written.
#pragma once

#include <string>
#include <string_view>

#include "core/parsed.h"
#include "geom/stroke.h"

namespace ib {

// "#rgb", "#rrggbb", "#rrggbbaa", "rgb(r, g, b)" (integers or percentages)
// and the basic SVG colour keywords; an error (offset 0, the forms it takes)
// when not a colour.
Parsed<Color> parse_color(std::string_view s);

// "#rrggbb" for opaque colours, "#rrggbbaa" otherwise (as our JSON and SVG write them).
std::string format_color(const Color& c);

}  // namespace ib

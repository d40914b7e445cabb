// Colour values as written in our JSON ("#rrggbb[aa]") and in SVG paint, read and written.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "geom/stroke.h"

namespace ib {

// "#rgb", "#rrggbb", "#rrggbbaa", "rgb(r, g, b)" (integers or percentages)
// and the basic SVG colour keywords. nullopt when not a colour.
std::optional<Color> parse_color(std::string_view s);

// "#rrggbb" for opaque colours, "#rrggbbaa" otherwise (as our JSON and SVG write them).
std::string format_color(const Color& c);

}  // namespace ib

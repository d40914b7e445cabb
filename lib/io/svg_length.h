// SVG lengths: a number with an optional CSS unit or a percentage (SVG 2,
// 8.4 "Units"; CSS Values 3), resolved to px; and number lists (viewBox,
// points).
#pragma once

#include <string_view>
#include <vector>

#include "core/parsed.h"

namespace ib {

// What relative units refer to where a length is read.
struct LengthContext {
    double percent_of = 0;       // 100%, px (0: percentages are not lengths here)
    double font_size = 16;       // em; ex and ch are half of it, as resvg resolves them without fonts
    double root_font_size = 16;  // rem: the root element's font size
};

// px; an error when `text` is not a length (an unknown unit, trailing
// text, a non-finite number). Absolute units are at 96 px per inch.
Parsed<double> parse_svg_length(std::string_view text, const LengthContext& context);

// Finite numbers separated by white space and/or commas, each with an
// optional sign; on an error, the numbers before it.
Parsed<std::vector<double>> parse_number_list(std::string_view text);

}  // namespace ib

// SVG path data (SVG 1.1 section 8.3), in two layers like svgtypes: a
// tokenizer state machine that reads commands as written, and a normalizer
// that yields absolute MoveTo/LineTo/CubicTo/Close only (H/V become lines,
// S/Q/T become cubics, arcs become cubic pieces).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/parsed.h"
#include "geom/stroke.h"

namespace ib {

struct PathCommand {
    enum Kind { MoveTo, LineTo, CubicTo, Close } kind;
    Vec2 c1{0, 0}, c2{0, 0}, p{0, 0};  // control points for CubicTo; p = end point
};

// Parses and normalizes path data. On malformed data, the error and the
// commands parsed before it (SVG's error rule: render up to the error).
Parsed<std::vector<PathCommand>> parse_svg_path(std::string_view data);

// Flattens normalized commands into polylines, one per subpath, with cubics
// subdivided until their control polygon is within `tolerance` px of the chord.
std::vector<std::vector<Vec2>> flatten_path(const std::vector<PathCommand>& commands, double tolerance);

}  // namespace ib

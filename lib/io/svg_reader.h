// SVG key drawings: shape elements become strokes (each subpath one stroke),
// top-level <g> become layers, transforms are applied to the points and
// stroke-width becomes thickness (docs/formats.md, "SVG key drawings").
#pragma once

#include <string>

#include "core/diagnostics.h"
#include "geom/stroke.h"

namespace ib {

struct SvgReadOptions {
    double flatten_tolerance = 0.1;  // px, for curves
};

Drawing parse_drawing_svg(const std::string& text, const std::string& filename, const SvgReadOptions& options,
                          Warnings& warnings);

// The review's reasons a written frame carries on its root <svg>
// (data-review-reasons, docs/formats.md), as written; "" when it has none or
// the text is not XML.
std::string svg_review_reasons(const std::string& text);

}  // namespace ib

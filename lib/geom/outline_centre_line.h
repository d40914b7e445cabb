// A filled brush-stroke outline — the closed polygon around a stroke that
// Blender's Grease Pencil SVG export and Krita write (fill set, stroke none)
// — as the stroke's centre line with a width at each point
// (docs/formats.md, "Filled outlines").
#pragma once

#include <string>
#include <vector>

#include "geom/stroke.h"

namespace ib {

// Outlines up to this size (bounding-box diagonal, px) may be as wide as
// long: dots. Larger ones must be longer than twice their width.
constexpr double kMaxDotSize = 16;

struct CentreLine {
    std::vector<Vec2> points;
    std::vector<double> widths;  // px, one per point
};

// The outline is split at its two caps — the two places where it turns
// back on itself, about half a turn within a few stroke widths — into two
// sides; points at equal shares of each side's length are paired, the
// centre line runs through the pairs' midpoints and the width is their
// distance; the caps' tips are trimmed. Fails (false, with `why`) for an
// outline with no two caps or one wider than half its length (beyond
// kMaxDotSize): a filled region, not a stroke.
bool outline_centre_line(const std::vector<Vec2>& outline, CentreLine& out, std::string& why);

// Even-odd point-in-polygon test (the polygon is taken as closed).
bool polygon_contains(const std::vector<Vec2>& polygon, Vec2 p);

}  // namespace ib

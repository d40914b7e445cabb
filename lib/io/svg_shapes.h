// The outlines of SVG's basic shapes (SVG 2, chapter 10) as closed polylines,
// flattened within a tolerance.
#pragma once

#include <vector>

#include "geom/stroke.h"

namespace ib {

// An ellipse from angle 0, closed (last point = first), with enough
// segments that the chords stay within `tolerance` px (8 to 4096).
std::vector<Vec2> ellipse_outline(Vec2 centre, double rx, double ry, double tolerance);

// A rectangle from (x + rx, y) clockwise on screen, corners rounded by
// elliptical quarter arcs of radii rx, ry (already resolved and clamped to
// half the width and height; 0: square corners), closed.
struct Rect {
    double x = 0, y = 0, width = 0, height = 0;
};
std::vector<Vec2> rect_outline(const Rect& rect, double rx, double ry, double tolerance);

}  // namespace ib

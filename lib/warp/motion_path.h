// Motion paths (Frite's trajectories, <trajs>): a lattice point that follows
// a cubic Bézier curve through an interval, a hard constraint of the ARAP
// interpolation (warp/arap.h). docs/formats.md, "Motion paths".
#pragma once

#include <array>
#include <vector>

#include "geom/stroke.h"

namespace ib {

struct MotionPath {
    int quad = -1;         // the lattice quad (index in Lattice::quads) holding the point
    double u = 0, v = 0;   // its bilinear coordinates there (warp/lattice.h)
    std::array<Vec2, 4> bezier;  // control points; from the point on key 1 to it on key 2
    // Frite's local offset: (t, δ) knots, δ added to the unit's time where
    // the curve is read; linear between knots, 0 when empty.
    std::vector<Vec2> offset;

    Vec2 bezier_at(double b) const;  // the curve at its own parameter b in [0, 1]
    // Where the point is at unit time s: at arc-length share s + offset(t)
    // (clamped to [0, 1]) along the curve, t the interval's time.
    Vec2 at(double s, double t) const;
    double offset_at(double t) const;
};

// Why `path` cannot be used ("" when it can): finite control points within
// ±kMaxCoordinate, a quad in [0, quads), u, v in [0, 1], offset knots with
// rising t.
std::string check_motion_path(const MotionPath& path, size_t quads);

}  // namespace ib

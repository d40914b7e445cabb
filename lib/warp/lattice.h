// Lattices: sparse regular grids of quads with one vertex position per key
// of an interval (the registration of [EBB23]); points are embedded as
// (quad, bilinear coordinates) and follow the quads' corners.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "geom/bucket_grid.h"
#include "geom/stroke.h"
#include "warp/warp.h"

namespace ib {

// A quad's corners in order top-left, top-right, bottom-right, bottom-left
// (y down), as indices into the lattice's vertex arrays.
using Quad = std::array<int, 4>;

struct Lattice {
    double cell = 32.0;                 // ℓ, for documentation and defaults
    std::vector<Quad> quads;
    std::vector<Vec2> first;            // #V vertex positions at the interval's first key
    std::vector<Vec2> second;           // #V vertex positions at its second key

    size_t vertex_count() const { return first.size(); }
    const std::vector<Vec2>& config(KeySide side) const { return side == KeySide::First ? first : second; }
};

// A point's place in a lattice: bilinear coordinates (u, v) in quad `quad`:
// p = (1-u)(1-v) c0 + u(1-v) c1 + uv c2 + (1-u)v c3.
struct LatticeCoords {
    int quad = -1;
    double u = 0, v = 0;
};

// Bilinear interpolation in quad q of configuration `positions` (inline:
// every candidate point is warped by it at every frame).
inline Vec2 bilinear(const std::vector<Vec2>& P, const Quad& q, double u, double v) {
    return (1 - u) * (1 - v) * P[size_t(q[0])] + u * (1 - v) * P[size_t(q[1])] + u * v * P[size_t(q[2])] +
           (1 - u) * v * P[size_t(q[3])];
}

// Inverse bilinear map: (u, v) with bilinear(q, u, v) = p, by Newton's method
// (exact for parallelograms in one step, converges in a few for strongly
// deformed quads). Returns false if it does not converge.
bool inverse_bilinear(const std::vector<Vec2>& positions, const Quad& q, const Vec2& p, double& u, double& v);

// Point location in one configuration of a lattice, with a bucket grid over
// the quads' bounding boxes.
class QuadLocator {
public:
    QuadLocator(const Lattice& lattice, const std::vector<Vec2>& positions);

    // The quad containing p (u, v in [0, 1] up to 1e-9); quad -1 when none does.
    LatticeCoords locate(const Vec2& p) const;
    // The quad whose (u, v) is closest to [0, 1]^2, coordinates extrapolated
    // (for points just outside the lattice); quad -1 for an empty lattice.
    LatticeCoords nearest(const Vec2& p) const;
    // For a point outside the lattice: the closest point of any quad's
    // boundary (Euclidean), as coordinates in [0, 1]^2 of that quad; quad -1
    // for an empty lattice.
    LatticeCoords closest_boundary_point(const Vec2& p) const;

private:
    const Lattice& lattice_;
    const std::vector<Vec2>& positions_;
    std::vector<BBox> boxes_;
    BucketGrid buckets_;  // the quads' bounding boxes
};

// Twice the signed area of quad q in configuration P (positive: its corners
// top-left, top-right, bottom-right, bottom-left run clockwise on the page, y down).
double quad_twice_area(const std::vector<Vec2>& P, const Quad& q);
// Whether quad q is a bow-tie in P: two opposite edges cross.
bool quad_is_bowtie(const std::vector<Vec2>& P, const Quad& q);
// Whether quad q is folded in P: a bow-tie, turned over, or without area
// (at most 1e-6 cell^2): it cannot carry strokes without tangling them.
bool quad_is_folded(const std::vector<Vec2>& P, const Quad& q, double cell);
// The quads of `l` folded in its second configuration, in order.
std::vector<int> second_key_folds(const Lattice& l);

// A lattice of ℓ-sized quads over every cell touched by the points (dilated
// by `margin` cells), with identical first and second configurations.
Lattice covering_lattice(const std::vector<Vec2>& points, double cell, int margin);
// The quad count covering_lattice would give, without building it.
size_t covering_quad_count(const std::vector<Vec2>& points, double cell, int margin);

}  // namespace ib

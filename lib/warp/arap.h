// As-rigid-as-possible shape interpolation of a lattice between its two key
// configurations (Alexa, Cohen-Or, Levin 2000), split like libigl's ARAP into
// a precomputation (factor once per interval) and a solve (once per frame).
#pragma once

#include <memory>
#include <vector>

#include "warp/lattice.h"

namespace ib {

struct ArapData;  // the factored system, triangle rotations and stretches

// Splits each quad into two triangles (c0 c1 c2, c0 c2 c3), polar-decomposes
// each triangle's first -> second affine map A = R(θ) S, makes the angles θ
// consistent between neighbouring triangles (no 2π jumps), and factors the
// area-weighted least-squares system (one per coordinate, sparse Cholesky).
// Lattice points held on paths (`held`: quad and bilinear coordinates, the
// motion paths' points) are hard constraints of the solve, kept by a penalty
// a million times the system's stiffness (off their target by about 1e-6 of
// the pull on them); a connected part holding one is placed by them, not by
// its centroid.
std::shared_ptr<const ArapData> arap_precompute(const Lattice& lattice, const std::vector<LatticeCoords>& held = {});

// Vertex positions at time t: each triangle's target map is
// A(t) = R(tθ) ((1-t) I + t S); the positions minimizing
// sum_T area_T ||J_T(V) - A_T(t)||^2 are found, and each connected part of the
// lattice holding no constrained point is translated so that its vertex
// centroid moves linearly.
// t = 0 and t = 1 give back the two key configurations.
// `targets`: where each held point is at t (one per `held`, in order).
std::vector<Vec2> arap_solve(const ArapData& data, double t, const std::vector<Vec2>& targets = {});

}  // namespace ib

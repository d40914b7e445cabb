// Automatic registration of two rough key drawings: a lattice over key 1's
// strokes whose second configuration carries key 1 onto key 2, fitted from
// the strokes' point distributions alone (never stroke-to-stroke pairs, since
// rough keys differ in stroke count). Stages (docs/method.md, "Automatic
// registration"): a robust global affine alignment (ICP from several start
// rotations), then an as-rigid-as-possible fit of the lattice vertices,
// alternating closest-point correspondences in both directions with one
// sparse solve, coarse to fine and rigid to flexible; last, no quad left
// folded on key 2 (the lattice reader refuses folds).
#pragma once

#include <vector>

#include "geom/stroke.h"
#include "warp/lattice.h"

namespace ib {

struct RegistrationParams {
    double cell = 16;          // lattice cell, px (half the scene's lattice cell ℓ)
    int margin = 1;            // lattice cells around key 1's points
    double sample_step = 4;    // px between sampled stroke points
    int start_angles = 12;     // global alignment: ICP from this many start rotations
    int global_iterations = 25;
    // Non-rigid fit: ARAP weights from rigid to flexible, iterations each;
    // a level is kept only when it brings the ink closer by level_gain.
    std::vector<double> rigidity = {100, 30, 10, 3, 1, 0.3, 0.1, 0.03, 0.01};
    int iterations_per_level = 6;
    double level_gain = 0.98;
    // Closest-point pairs further than `trim` times the median distance, and
    // further than `trim_floor_cells` cells, are outliers.
    double trim = 3.0, trim_floor_cells = 1.0;
    // How much of a pair's distance along key 2's stroke is forgiven: 0
    // point-to-point, 1 point-to-line (docs/method.md, "Automatic registration").
    double point_to_line = 0.5;
    // Coarse to fine: first a lattice of this many cells per cell, over these rigidities.
    double coarse_factor = 4;
    std::vector<double> coarse_rigidity = {100, 30, 10, 3, 1};
    // Threads one fit may use (its start rotations, its nearest-point
    // queries); the fit does not depend on them.
    int threads = 1;
};

// Residuals between the warped key-1 ink and the key-2 ink, both ways
// (each point to the nearest point of the other drawing), px.
struct RegistrationFit {
    double mean = 0, p95 = 0;
    double forward = 0, backward = 0;  // means one way: key 1 -> key 2, key 2 -> key 1
};

struct Registration {
    Lattice lattice;       // first: over key 1; second: fitted onto key 2
    RegistrationFit fit;
    RegistrationFit global_fit;  // after the global alignment alone
    RegistrationFit stiff_fit;   // after the levels of rigidity >= 1 (what poor_fit judges)
    RegistrationFit identity_fit;  // of the keys as they are (no warp)
};

// Fits the registration; key drawings without points give the identity.
Registration register_keys(const std::vector<Stroke>& key1, const std::vector<Stroke>& key2,
                           const RegistrationParams& params = {});

// The quads of the lattice register_keys would fit (work and memory grow
// with them), counted before any fit.
size_t registration_quads(const std::vector<Stroke>& key1, const RegistrationParams& params = {});

// The residual of the keys as they are (Registration::identity_fit, without
// the fit).
RegistrationFit in_place_fit(const std::vector<Stroke>& key1, const std::vector<Stroke>& key2,
                             const RegistrationParams& params = {});

// A fit (Registration::stiff_fit) that leaves this much residual, in scene
// lattice cells, mean or 95th percentile, is poor: the keys probably do not
// show the same thing (a ring against a cross: 9.9 px mean, 72 px p95; the
// Frite documents' intervals: at most 5.0 px mean, 22 px p95).
constexpr double kPoorFitCells = 0.5, kPoorFitP95Cells = 1.0;
inline bool poor_fit(const RegistrationFit& fit, double lattice_cell) {
    return fit.mean > kPoorFitCells * lattice_cell || fit.p95 > kPoorFitP95Cells * lattice_cell;
}

}  // namespace ib

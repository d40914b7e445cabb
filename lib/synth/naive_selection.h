// The straightforward reference of Algorithm 1 (Selection::Naive): what a
// direct implementation computes, D* and every C(S') from scratch after
// every pick. The benchmark measures the incremental selection against it,
// and tests check that both pick alike.
#pragma once

#include <functional>
#include <vector>

#include "density/density_engine.h"
#include "density/density_map.h"
#include "synth/profile_timer.h"
#include "synth/selection.h"

namespace ib {

// A stamp evaluated one 2-D Gaussian per cell (no separable recurrence):
// scale * w * G added into `density` for every sample of the polyline
// resampled every params.stamp_step() px.
void stamp_polyline_direct(const std::vector<Vec2>& points, const DensityParams& params, double scale,
                           DensityMap& density);

// After every pick, D* is recomputed in full (by `rebuild_target`, which
// stamps the key strokes and the strokes already in Ŝ; when empty, from a
// copy of the initial D*) minus all picks so far, and every C(S') from
// scratch. The contract of select_strokes under the paper's rule and (up to
// floating-point ties) the same picks.
std::vector<int> select_strokes_naive(const SelectionProblem& problem, const DensityParams& params,
                                      DensityMap& target_density, double selected_length[2],
                                      SynthesisProfile* profile = nullptr,
                                      const std::function<void(DensityMap&)>& rebuild_target = {});

// Stage 6 by the naive reference, for a frame's part: D* read from the
// engine, then stamped from scratch after every pick with `rebuild_target`
// (the part's key strokes, less the strokes already in Ŝ).
std::vector<int> select_part_naive(const SelectionProblem& problem, const DensityParams& params, DensityEngine& engine,
                                   double selected_length[2], SynthesisProfile* profile,
                                   const std::function<void(DensityMap&)>& rebuild_target);

}  // namespace ib

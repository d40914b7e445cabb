#include "synth/naive_selection.h"

#include <algorithm>
#include <cmath>

#include "geom/resample.h"

namespace ib {

void stamp_polyline_direct(const std::vector<Vec2>& points, const DensityParams& params, double scale,
                           DensityMap& density) {
    std::vector<WeightedPoint> samples;
    resample_weighted(points, params.stamp_step(), samples);
    const GridSpec& g = density.grid;
    const double sigma = params.sigma(), r = params.support();
    for (const WeightedPoint& s : samples) {
        const int ix0 = std::max(0, int(std::ceil((s.p.x - r - g.origin.x) / g.h - 0.5)));
        const int ix1 = std::min(g.nx - 1, int(std::floor((s.p.x + r - g.origin.x) / g.h - 0.5)));
        const int iy0 = std::max(0, int(std::ceil((s.p.y - r - g.origin.y) / g.h - 0.5)));
        const int iy1 = std::min(g.ny - 1, int(std::floor((s.p.y + r - g.origin.y) / g.h - 0.5)));
        for (int iy = iy0; iy <= iy1; ++iy)
            for (int ix = ix0; ix <= ix1; ++ix) {
                const Vec2 d = g.center(ix, iy) - s.p;
                density.value[size_t(iy) * size_t(g.nx) + size_t(ix)] +=
                    scale * s.weight * std::exp(-glm::dot(d, d) / (2 * sigma * sigma)) / (2 * M_PI * sigma * sigma);
            }
    }
}

std::vector<int> select_strokes_naive(const SelectionProblem& problem, const DensityParams& params,
                                      DensityMap& target_density, double selected_length[2], SynthesisProfile* profile,
                                      const std::function<void(DensityMap&)>& rebuild_target) {
    const std::vector<FrameCandidate>& candidates = problem.candidates;
    const std::vector<char>& eligible = problem.eligible;
    const SelectionTargets& targets = problem.targets;
    PhaseTimer timer(profile);
    const DensityMap initial = target_density;
    const double L_star = targets.L_star();
    std::vector<char> available(eligible);
    std::vector<double> covered(candidates.size(), 0.0);
    std::vector<int> picks;
    while (selected_length[0] + selected_length[1] < L_star) {
        // Full recomputation of D* = D*_0 - sum of picked D_Ŝ ...
        if (rebuild_target) rebuild_target(target_density);
        else target_density = initial;
        for (int p : picks) stamp_polyline_direct(candidates[size_t(p)].points, params, -1.0, target_density);
        timer.charge(&SynthesisProfile::density_update);
        // ... and of every C(S').
        for (size_t i = 0; i < candidates.size(); ++i) {
            if (!available[i]) continue;
            double sum = 0;
            for (const Vec2& x : candidates[i].points) sum += target_density.at(x);
            covered[i] = sum;
        }
        timer.charge(&SynthesisProfile::stroke_densities);
        const KeySide side = targets.side_to_pick(selected_length);
        const int best = arg_max_coverage(candidates, available, covered, side);
        timer.charge(&SynthesisProfile::selection);
        if (best < 0 || !(covered[size_t(best)] > 0)) break;
        if (profile) ++profile->picks;
        picks.push_back(best);
        available[size_t(best)] = 0;
        selected_length[int(side)] += candidates[size_t(best)].length;
    }
    if (rebuild_target) rebuild_target(target_density);
    else target_density = initial;
    for (int p : picks) stamp_polyline_direct(candidates[size_t(p)].points, params, -1.0, target_density);
    return picks;
}

std::vector<int> select_part_naive(const SelectionProblem& problem, const DensityParams& params, DensityEngine& engine,
                                   double selected_length[2], SynthesisProfile* profile,
                                   const std::function<void(DensityMap&)>& rebuild_target) {
    DensityMap target, attribute;
    engine.read(target, attribute);
    return select_strokes_naive(problem, params, target, selected_length, profile, rebuild_target);
}

}  // namespace ib

#include "synth/selection.h"

#include "synth/profile_timer.h"

#include <limits>

namespace ib {

namespace {

// Arg-max of C over eligible, unpicked candidates of one side; -1 if none.
int arg_max_coverage(const std::vector<FrameCandidate>& candidates, const std::vector<char>& available,
                     const std::vector<double>& covered, KeySide side) {
    int best = -1;
    double best_c = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < candidates.size(); ++i) {
        if (!available[i] || candidates[i].side != side) continue;
        if (covered[i] > best_c) {
            best_c = covered[i];
            best = int(i);
        }
    }
    return best;
}

}  // namespace

std::vector<int> select_strokes(const std::vector<FrameCandidate>& candidates, const std::vector<char>& eligible,
                                const SelectionTargets& targets, const DensityParams& params,
                                DensityMap& target_density, double selected_length[2], SynthesisProfile* profile) {
    PhaseTimer timer(profile);
    const GridSpec& grid = target_density.grid;
    const size_t ncells = grid.size();
    const double L_star = targets.L_star();
    std::vector<int> picks;
    if (selected_length[0] + selected_length[1] >= L_star) return picks;

    // Cell -> candidate entries (CSR), one entry per candidate point.
    std::vector<uint32_t> start(ncells + 1, 0);
    std::vector<char> available(eligible);
    for (size_t i = 0; i < candidates.size(); ++i) {
        if (!available[i]) continue;
        for (const Vec2& p : candidates[i].points) {
            const long c = grid.cell_of(p);
            if (c >= 0) ++start[size_t(c) + 1];
        }
    }
    for (size_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
    std::vector<uint32_t> entry(start[ncells]);
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    // C(S') = sum_i D*(x'_i) (Algorithm 1 line 4), computed once here.
    std::vector<double> covered(candidates.size(), 0.0);
    const std::vector<double>& D = target_density.value;
    for (size_t i = 0; i < candidates.size(); ++i) {
        if (!available[i]) continue;
        double sum = 0;
        for (const Vec2& p : candidates[i].points) {
            const long c = grid.cell_of(p);
            if (c < 0) continue;
            entry[fill[size_t(c)]++] = uint32_t(i);
            sum += D[size_t(c)];
        }
        covered[i] = sum;
    }

    std::vector<double> delta(ncells, 0.0);
    std::vector<uint32_t> touched;
    std::vector<WeightedPoint> samples;
    timer.charge(&SynthesisProfile::stroke_densities);
    while (selected_length[0] + selected_length[1] < L_star) {
        const KeySide side = targets.side_to_pick(selected_length);
        const int best = arg_max_coverage(candidates, available, covered, side);
        timer.charge(&SynthesisProfile::selection);
        if (best < 0 || !(covered[size_t(best)] > 0)) break;  // fail-safes, Algorithm 1 lines 7, 10
        if (profile) ++profile->picks;
        const FrameCandidate& s = candidates[size_t(best)];
        picks.push_back(best);
        available[size_t(best)] = 0;
        selected_length[int(side)] += s.length;

        // D* <- D* - D_Ŝ (line 13), and C(S') -= D_Ŝ(x'_i) for the touched points.
        samples.clear();
        resample_weighted(s.points, params.resample_step, samples);
        touched.clear();
        for (const WeightedPoint& wp : samples)
            for_each_stamp_cell(grid, params, wp.p, wp.weight, [&](size_t c, double g) {
                if (delta[c] == 0) touched.push_back(uint32_t(c));
                delta[c] += g;
            });
        std::vector<double>& Dm = target_density.value;
        for (uint32_t c : touched) {
            const double d = delta[c];
            Dm[c] -= d;
            for (uint32_t k = start[c]; k < start[c + 1]; ++k) covered[entry[k]] -= d;
            delta[c] = 0;
        }
        timer.charge(&SynthesisProfile::density_update);
    }
    return picks;
}

std::vector<int> select_strokes_naive(const std::vector<FrameCandidate>& candidates, const std::vector<char>& eligible,
                                      const SelectionTargets& targets, const DensityParams& params,
                                      DensityMap& target_density, double selected_length[2], SynthesisProfile* profile,
                                      const std::function<void(DensityMap&)>& rebuild_target) {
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

double integrated_density(const std::vector<Vec2>& points, const GridSpec& grid, const DensityParams& params) {
    std::vector<WeightedPoint> samples;
    resample_weighted(points, params.resample_step, samples);
    double sum = 0;
    for (const WeightedPoint& wp : samples)
        for_each_stamp_cell(grid, params, wp.p, wp.weight, [&](size_t, double g) { sum += g; });
    return sum * grid.cell_area();
}

}  // namespace ib

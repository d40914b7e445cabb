#include "density/density_engine.h"

namespace ib {

namespace {

// Covered densities kept exact under D* updates: a cell -> candidate points
// index (CSR, one entry per point) is built once; subtracting a stroke's
// stamp from D* updates only the candidates with points in the touched cells.
class CpuCoverage final : public Coverage {
public:
    CpuCoverage(const std::vector<const std::vector<Vec2>*>& candidates, const std::vector<char>& eligible,
                const DensityParams& params, DensityMap& target)
        : params_(params), target_(target), covered_(candidates.size(), 0.0) {
        const GridSpec& grid = target.grid;
        const size_t ncells = grid.size();
        start_.assign(ncells + 1, 0);
        for (size_t i = 0; i < candidates.size(); ++i) {
            if (!eligible[i]) continue;
            for (const Vec2& p : *candidates[i]) {
                const long c = grid.cell_of(p);
                if (c >= 0) ++start_[size_t(c) + 1];
            }
        }
        for (size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
        entry_.resize(start_[ncells]);
        std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
        const std::vector<double>& D = target.value;
        for (size_t i = 0; i < candidates.size(); ++i) {
            if (!eligible[i]) continue;
            double sum = 0;
            for (const Vec2& p : *candidates[i]) {
                const long c = grid.cell_of(p);
                if (c < 0) continue;
                entry_[fill[size_t(c)]++] = uint32_t(i);
                sum += D[size_t(c)];
            }
            covered_[i] = sum;
        }
        delta_.assign(ncells, 0.0);
    }

    const std::vector<double>& covered() override { return covered_; }

    void subtract(const std::vector<Vec2>& stroke, double scale) override {
        samples_.clear();
        resample_weighted(stroke, params_.resample_step, samples_);
        touched_.clear();
        for (const WeightedPoint& wp : samples_)
            for_each_stamp_cell(target_.grid, params_, wp.p, scale * wp.weight, [&](size_t c, double g) {
                if (delta_[c] == 0) touched_.push_back(uint32_t(c));
                delta_[c] += g;
            });
        std::vector<double>& D = target_.value;
        for (uint32_t c : touched_) {
            const double d = delta_[c];
            D[c] -= d;
            for (uint32_t k = start_[c]; k < start_[c + 1]; ++k) covered_[entry_[k]] -= d;
            delta_[c] = 0;
        }
    }

private:
    const DensityParams& params_;
    DensityMap& target_;
    std::vector<double> covered_;
    std::vector<uint32_t> start_, entry_, touched_;
    std::vector<double> delta_;
    std::vector<WeightedPoint> samples_;
};

}  // namespace

CpuDensityEngine::CpuDensityEngine(const GridSpec& grid, const DensityParams& params)
    : params_(params), density_(grid), attribute_(grid) {}

void CpuDensityEngine::clear() {
    std::fill(density_.value.begin(), density_.value.end(), 0.0);
    std::fill(attribute_.value.begin(), attribute_.value.end(), 0.0);
}

void CpuDensityEngine::stamp(const std::vector<Vec2>& polyline, double scale, double attribute) {
    if (attribute != 0) stamp_polyline(polyline, params_, scale, density_, &attribute_, attribute);
    else stamp_polyline(polyline, params_, scale, density_);
}

void CpuDensityEngine::read(DensityMap& density, DensityMap& attribute) {
    density.grid = density_.grid;
    density.value = density_.value;
    attribute.grid = attribute_.grid;
    attribute.value = attribute_.value;
}

std::unique_ptr<Coverage> CpuDensityEngine::coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                                     const std::vector<char>& eligible) {
    return std::make_unique<CpuCoverage>(candidates, eligible, params_, density_);
}

}  // namespace ib

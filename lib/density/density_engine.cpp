#include "density/density_engine.h"

#include "core/error.h"
#include "core/simd.h"

#include <glm/gtc/type_ptr.hpp>

namespace ib {

namespace {

// delta += scale * the stamps of the samples, listing in `touched` each cell
// the first time a stamp reaches it (its delta still 0): the order of
// `touched` fixes the order in which covered densities change, so it is kept
// sample by sample.
IB_SIMD_CLONES void accumulate_stamps(const std::vector<WeightedPoint>& samples, const GridSpec& grid,
                                      const DensityParams& params, double scale, std::vector<double>& delta,
                                      std::vector<uint32_t>& touched) {
    double* __restrict dl = delta.data();
    for (const WeightedPoint& wp : samples)
        for_each_stamp_row(grid, params, wp.p, scale * wp.weight,
                           [&](size_t first, int n, double gy, const double* __restrict gx) {
                               double* __restrict row = dl + first;
                               for (int i = 0; i < n; ++i)
                                   if (row[i] == 0) touched.push_back(uint32_t(first + size_t(i)));
                               for (int i = 0; i < n; ++i) row[i] += gy * gx[i];
                           });
}

// GridSpec::cell_of of n points (-1 off the grid) without branches, so that
// the AVX2 clone vectorizes it; the grid has at most kMaxGridCells cells
// (the engine's constructor checks).
IB_SIMD_CLONES void point_cells(const GridSpec& grid, const Vec2* points, size_t n, int32_t* __restrict cells) {
    // Locals: the stores could otherwise alias the grid's int fields. The
    // points as x, y pairs of doubles: glm's union members do not vectorize.
    const double ox = grid.origin.x, oy = grid.origin.y, h = grid.h, nx = grid.nx, ny = grid.ny;
    const int32_t row = grid.nx;
    const double* xy = glm::value_ptr(points[0]);
    for (size_t k = 0; k < n; ++k) {
        // On [0, nx) truncation is floor, and v < nx is floor(v) < nx.
        const double vx = (xy[2 * k] - ox) / h, vy = (xy[2 * k + 1] - oy) / h;
        const bool inside = (vx >= 0) & (vy >= 0) & (vx < nx) & (vy < ny);  // & : no branches
        const int32_t c = int32_t(inside ? vy : 0.0) * row + int32_t(inside ? vx : 0.0);
        cells[k] = inside ? c : -1;
    }
}

// The cells of every eligible candidate's points, candidate i's at
// s.point_cells[s.offsets[i] .. s.offsets[i + 1]) (none when not eligible).
void list_point_cells(const std::vector<const std::vector<Vec2>*>& candidates, const std::vector<char>& eligible,
                      const GridSpec& grid, CoverageScratch& s) {
    s.offsets.assign(candidates.size() + 1, 0);
    size_t total = 0;
    for (size_t i = 0; i < candidates.size(); ++i) {
        s.offsets[i] = total;
        if (eligible[i]) total += candidates[i]->size();
    }
    s.offsets[candidates.size()] = total;
    s.point_cells.resize(total);
    for (size_t i = 0; i < candidates.size(); ++i)
        if (eligible[i] && !candidates[i]->empty())
            point_cells(grid, candidates[i]->data(), candidates[i]->size(), &s.point_cells[s.offsets[i]]);
}

// Covered densities kept exact under D* updates: a cell -> candidate points
// index (CSR, one entry per point) is built once; subtracting a stroke's
// stamp from D* updates only the candidates with points in the touched cells.
// Its buffers are the engine's, reused from frame to frame.
class CpuCoverage final : public Coverage {
public:
    CpuCoverage(const std::vector<const std::vector<Vec2>*>& candidates, const std::vector<char>& eligible,
                const DensityParams& params, DensityMap& target, CoverageScratch& scratch)
        : params_(params), target_(target), s_(scratch) {
        const GridSpec& grid = target.grid;
        const size_t ncells = grid.size();
        // Every eligible point's cell first; the index is then counted,
        // summed and filled from them.
        list_point_cells(candidates, eligible, grid, s_);
        s_.start.assign(ncells + 1, 0);
        for (int32_t c : s_.point_cells)
            if (c >= 0) ++s_.start[size_t(c) + 1];
        for (size_t c = 0; c < ncells; ++c) s_.start[c + 1] += s_.start[c];
        s_.entry.resize(s_.start[ncells]);
        s_.fill.assign(s_.start.begin(), s_.start.end() - 1);
        s_.covered.assign(candidates.size(), 0.0);
        const std::vector<double>& D = target.value;
        for (size_t i = 0; i < candidates.size(); ++i) {
            double sum = 0;
            for (size_t k = s_.offsets[i]; k < s_.offsets[i + 1]; ++k) {
                const int32_t c = s_.point_cells[k];
                if (c < 0) continue;
                s_.entry[s_.fill[size_t(c)]++] = uint32_t(i);
                sum += D[size_t(c)];
            }
            s_.covered[i] = sum;
        }
        if (s_.delta.size() != ncells) s_.delta.assign(ncells, 0.0);  // kept all zero between uses
    }

    const std::vector<double>& covered() override { return s_.covered; }

    void subtract(const std::vector<Vec2>& stroke, double scale) override {
        s_.samples.clear();
        resample_weighted(stroke, params_.stamp_step(), s_.samples);
        s_.touched.clear();
        std::vector<double>& delta = s_.delta;
        accumulate_stamps(s_.samples, target_.grid, params_, scale, delta, s_.touched);
        std::vector<double>& D = target_.value;
        std::vector<double>& covered = s_.covered;
        for (uint32_t c : s_.touched) {
            const double d = delta[c];
            D[c] -= d;
            for (uint32_t k = s_.start[c]; k < s_.start[c + 1]; ++k) covered[s_.entry[k]] -= d;
            delta[c] = 0;
        }
    }

private:
    const DensityParams& params_;
    DensityMap& target_;
    CoverageScratch& s_;
};

// Covered densities summed from D* when asked: each candidate's point cells
// are listed once; subtracting a stroke stamps D* only. Costs a candidate's
// points per refresh instead of every candidate point in the stamp's
// footprint per subtraction (which grows with the square of the strokes
// drawn over one area: docs/performance.md, "Scaling").
class CpuLazyCoverage final : public Coverage {
public:
    CpuLazyCoverage(const std::vector<const std::vector<Vec2>*>& candidates, const std::vector<char>& eligible,
                    const DensityParams& params, DensityMap& target, CoverageScratch& scratch)
        : params_(params), target_(target), s_(scratch) {
        list_point_cells(candidates, eligible, target.grid, s_);
        s_.covered.assign(candidates.size(), 0.0);  // summed when asked for (covered())
    }

    const std::vector<double>& covered() override {
        for (size_t i = 0; i < s_.covered.size(); ++i) s_.covered[i] = refresh(i);
        return s_.covered;
    }

    double refresh(size_t i) override {
        const double* D = target_.value.data();
        const int32_t* cells = s_.point_cells.data();
        double sum = 0;
        for (size_t k = s_.offsets[i]; k < s_.offsets[i + 1]; ++k)
            if (cells[k] >= 0) sum += D[cells[k]];
        return sum;
    }

    void subtract(const std::vector<Vec2>& stroke, double scale) override {
        stamp_polyline(stroke, params_, -scale, target_, {}, s_.samples);
    }

private:
    const DensityParams& params_;
    DensityMap& target_;
    CoverageScratch& s_;
};

}  // namespace

CpuDensityEngine::CpuDensityEngine(const GridSpec& grid, const DensityParams& params)
    : params_(params), density_(checked(grid)), attribute_(grid) {}

const GridSpec& CpuDensityEngine::checked(const GridSpec& grid) {
    if (double(grid.nx) * double(grid.ny) > double(kMaxGridCells))
        throw Error(ErrorKind::Limit, "a density grid of " + std::to_string(grid.nx) + "x" + std::to_string(grid.ny) +
                                          " cells is over the CPU engine's " + std::to_string(kMaxGridCells));
    return grid;
}

void CpuDensityEngine::clear() {
    std::fill(density_.value.begin(), density_.value.end(), 0.0);
    std::fill(attribute_.value.begin(), attribute_.value.end(), 0.0);
}

void CpuDensityEngine::stamp(const std::vector<Vec2>& polyline, double scale, double attribute) {
    stamp_polyline(polyline, params_, scale, density_, {attribute != 0 ? &attribute_ : nullptr, attribute},
                   scratch_.samples);
}

void CpuDensityEngine::read(DensityMap& density, DensityMap& attribute) {
    density.grid = density_.grid;
    density.value = density_.value;
    attribute.grid = attribute_.grid;
    attribute.value = attribute_.value;
}

void CpuDensityEngine::load(const DensityMap& density, const DensityMap& attribute) {
    density_.value = density.value;
    attribute_.value = attribute.value;
}

std::unique_ptr<Coverage> CpuDensityEngine::coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                                     const std::vector<char>& eligible) {
    return std::make_unique<CpuCoverage>(candidates, eligible, params_, density_, scratch_);
}

std::unique_ptr<Coverage> CpuDensityEngine::lazy_coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                                          const std::vector<char>& eligible) {
    return std::make_unique<CpuLazyCoverage>(candidates, eligible, params_, density_, scratch_);
}

}  // namespace ib

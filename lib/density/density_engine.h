// Where a frame's density work happens (paper Sec. 3.2-3.3): the target
// density D* and thickness attribute map A*, and the covered densities C(S')
// of the candidates as D* loses the strokes picked. CpuDensityEngine is the
// reference; the GL backend (lib/density/gl) computes the same quantities.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "density/density_map.h"

namespace ib {

// C(S') = sum_i D*(x'_i) for a set of candidates, kept current as strokes are
// subtracted from D*.
class Coverage {
public:
    virtual ~Coverage() = default;
    // C of every candidate (those not eligible: 0), after all subtractions so far.
    virtual const std::vector<double>& covered() = 0;
    // D* <- D* - scale D_S (scale -1 puts a stroke back).
    virtual void subtract(const std::vector<Vec2>& stroke, double scale = 1.0) = 0;
    // C of candidate i after all subtractions so far. A lazy coverage
    // (DensityEngine::lazy_coverage) computes it here from D*; others read covered().
    virtual double refresh(size_t i) { return covered()[i]; }
};

class DensityEngine {
public:
    virtual ~DensityEngine() = default;
    virtual const GridSpec& grid() const = 0;
    // D* = A* = 0.
    virtual void clear() = 0;
    // D* += scale D_S and A* += scale attribute D_S for the polyline S.
    virtual void stamp(const std::vector<Vec2>& polyline, double scale, double attribute) = 0;
    // The current D* and A*.
    virtual void read(DensityMap& density, DensityMap& attribute) = 0;
    // Covered densities of the candidates (their points) against the current
    // D*; subtracting through it changes this engine's D*. One coverage of
    // an engine at a time (they share its buffers).
    virtual std::unique_ptr<Coverage> coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                               const std::vector<char>& eligible) = 0;
    // The same for a caller that reads C one candidate at a time (refresh)
    // and seldom reads them all: subtracting then changes only D*, and C is
    // summed from D* when asked (Algorithm 1's lazy arg-max). Engines without
    // such a coverage give coverage()'s.
    virtual std::unique_ptr<Coverage> lazy_coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                                    const std::vector<char>& eligible) {
        return coverage(candidates, eligible);
    }
};

// The CPU coverage's buffers (cell -> candidate index, covered densities,
// the stamp being subtracted), kept by its engine so that a frame allocates
// nothing once the first has sized them.
struct CoverageScratch {
    std::vector<int32_t> point_cells;       // cell of each eligible candidate point (-1: off the grid)
    std::vector<size_t> offsets;            // candidate i's point cells start here
    std::vector<uint32_t> start, fill, entry, touched;
    std::vector<double> covered, delta;     // delta: all zero between subtractions
    std::vector<WeightedPoint> samples;
};

// The most cells a CPU engine's grid may have: cells are indexed by int32_t.
constexpr long kMaxGridCells = 2147483647;

class CpuDensityEngine final : public DensityEngine {
public:
    // Throws ErrorKind::Limit for a grid of more than kMaxGridCells cells.
    CpuDensityEngine(const GridSpec& grid, const DensityParams& params);
    const GridSpec& grid() const override { return density_.grid; }
    void clear() override;
    void stamp(const std::vector<Vec2>& polyline, double scale, double attribute) override;
    void read(DensityMap& density, DensityMap& attribute) override;
    // D* and A* set to maps read from another CPU engine on the same grid.
    void load(const DensityMap& density, const DensityMap& attribute);
    std::unique_ptr<Coverage> coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                       const std::vector<char>& eligible) override;
    std::unique_ptr<Coverage> lazy_coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                            const std::vector<char>& eligible) override;

private:
    static const GridSpec& checked(const GridSpec& grid);
    DensityParams params_;
    DensityMap density_, attribute_;
    CoverageScratch scratch_;
};

}  // namespace ib

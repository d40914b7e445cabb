// Density maps D and attribute maps built by additive Gaussian stamping of
// arc-length resampled strokes (paper Sec. 3.2, Fig. 4).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/simd.h"
#include "density/grid.h"
#include "geom/resample.h"

namespace ib {

// A scalar field on a GridSpec; value in stroke length per px^2, so that the
// integral I[D] of one stroke's density is its length (up to stamp truncation
// and the grid's edge).
struct DensityMap {
    GridSpec grid;
    std::vector<double> value;

    DensityMap() = default;
    explicit DensityMap(const GridSpec& g) : grid(g), value(g.size(), 0.0) {}

    // D(x): the value of the cell containing x (0 outside the grid).
    double at(const Vec2& x) const {
        const long c = grid.cell_of(x);
        return c < 0 ? 0.0 : value[size_t(c)];
    }
    // I[D] = sum of D over cells times the cell area.
    double integral() const;
};

// Calls f(first_cell, n, gy, gx) for each row of the stamp of one point p
// with weight w: cells first_cell .. first_cell + n - 1 of the row get
// g = gy * gx[i] = w * G_sigma(center - p), G_sigma the normalized 2-D
// Gaussian, for cells whose centre lies within `support` of p in x and y.
// A row is one loop, which the compiler vectorizes.
template <class F>
void for_each_stamp_row(const GridSpec& grid, const DensityParams& params, const Vec2& p, double w, F&& f);

// An attribute map stamped with a density (Sec. 3.2's thickness map A*):
// each stamp adds `value` times the density's into `map` (null: none).
struct AttributeStamp {
    DensityMap* map = nullptr;
    double value = 0;
};

// Stamps a polyline resampled every params.stamp_step() px: adds
// scale * w * G into `density` for every sample of weight w and
// scale * w * attribute.value * G into attribute.map, if any (scale -1
// subtracts a stroke; 1 - t and t blend two keys).
void stamp_polyline(const std::vector<Vec2>& points, const DensityParams& params, double scale,
                    DensityMap& density, const AttributeStamp& attribute = {});
// The same, resampling into `samples` (a caller's buffer, reused).
void stamp_polyline(const std::vector<Vec2>& points, const DensityParams& params, double scale,
                    DensityMap& density, const AttributeStamp& attribute, std::vector<WeightedPoint>& samples);

// The density D_S of one polyline alone.
DensityMap polyline_density(const std::vector<Vec2>& points, const GridSpec& grid, const DensityParams& params);

// I[D_S] of one polyline, without building its map.
double integrated_density(const std::vector<Vec2>& points, const GridSpec& grid, const DensityParams& params);

// ---------------------------------------------------------------------------

template <class F>
IB_INLINE_INTO_CLONES void for_each_stamp_row(const GridSpec& grid, const DensityParams& params, const Vec2& p, double w,
                                              F&& f) {
    const double sigma = params.sigma(), r = params.support();
    const double inv_h = 1.0 / grid.h;
    // Cells whose centres origin + (i + 1/2) h lie in [p - r, p + r] (clamped
    // as doubles first, so far-away points cannot overflow an int).
    auto index = [](double v, int hi) { return int(std::clamp(v, -1.0, double(hi))); };
    const int ix0 = std::max(0, index(std::ceil((p.x - r - grid.origin.x) * inv_h - 0.5), grid.nx));
    const int ix1 = std::min(grid.nx - 1, index(std::floor((p.x + r - grid.origin.x) * inv_h - 0.5), grid.nx));
    const int iy0 = std::max(0, index(std::ceil((p.y - r - grid.origin.y) * inv_h - 0.5), grid.ny));
    const int iy1 = std::min(grid.ny - 1, index(std::floor((p.y + r - grid.origin.y) * inv_h - 0.5), grid.ny));
    if (ix0 > ix1 || iy0 > iy1) return;
    constexpr int kStack = 64;
    double gx_stack[kStack];
    std::vector<double> gx_heap;
    const int nx = ix1 - ix0 + 1;
    double* gx = gx_stack;
    if (nx > kStack) {
        gx_heap.resize(size_t(nx));
        gx = gx_heap.data();
    }
    const double inv2s2 = 1.0 / (2.0 * sigma * sigma);
    const double norm = w / (2.0 * M_PI * sigma * sigma);
    // exp(-(d + kh)^2 / 2σ²) along a row by recurrence: each value is the
    // previous times r, and r itself is multiplied by c = exp(-h² / σ²), so a
    // stamp costs 5 exponentials instead of one per row and column.
    const double h = grid.h, c = std::exp(-h * h * 2.0 * inv2s2);
    {
        const double d = grid.origin.x + (ix0 + 0.5) * h - p.x;
        double g = std::exp(-d * d * inv2s2), r = std::exp(-(2 * d * h + h * h) * inv2s2);
        for (int i = 0; i < nx; ++i) {
            gx[i] = g;
            g *= r;
            r *= c;
        }
    }
    const double d = grid.origin.y + (iy0 + 0.5) * h - p.y;
    double gy = norm * std::exp(-d * d * inv2s2), ry = std::exp(-(2 * d * h + h * h) * inv2s2);
    for (int iy = iy0; iy <= iy1; ++iy) {
        f(size_t(iy) * size_t(grid.nx) + size_t(ix0), nx, gy, static_cast<const double*>(gx));
        gy *= ry;
        ry *= c;
    }
}

}  // namespace ib

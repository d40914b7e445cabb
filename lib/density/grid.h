// The low-resolution grid on which density and attribute maps live
// (paper Sec. 3.2). Exact definitions are in docs/method.md, "Density and attribute maps".
#pragma once

#include <cmath>

#include "geom/stroke.h"

namespace ib {

// Parameters of the density maps. Everything derives from the lattice cell
// size l (the paper's default is 32 px).
struct DensityParams {
    double lattice_cell = 32.0;   // l in px
    // Arc-length step of stamped points, px; 0: stamp_step() ties it to the
    // kernel, sigma / kSamplesPerSigma. The paper stamps every 2.5 px
    // (Sec. 3.2, PaperRules::resample_step); a sum of Gaussians spaced
    // sigma / 4 apart differs from their line integral by about e^-316, so
    // sigma / 4 draws the same map with 1/2.4 of the stamps at l = 32
    // (docs/performance.md, "Stamp spacing").
    double resample_step = 0;
    double sigma_per_cell = 0.75; // sigma = 3/4 l (Sec. 3.2)
    double cells_per_lattice_cell = 4.0;  // map pixel size h = l / 4
    double support_sigmas = 3.0;  // stamp support: |dx|, |dy| <= 3 sigma

    double sigma() const { return sigma_per_cell * lattice_cell; }
    double pixel_size() const { return lattice_cell / cells_per_lattice_cell; }  // h, a density map pixel
    double support() const { return support_sigmas * sigma(); }
    static constexpr double kSamplesPerSigma = 4;
    double stamp_step() const { return resample_step > 0 ? resample_step : sigma() / kSamplesPerSigma; }
};

// A regular grid of nx * ny square cells of size h whose cell (0, 0) starts at
// `origin`. It covers the canvas plus a margin of one stamp support on every
// side, so strokes slightly off canvas keep their density.
struct GridSpec {
    Vec2 origin{0, 0};
    double h = 8.0;
    int nx = 0, ny = 0;

    static GridSpec for_canvas(double width, double height, const DensityParams& params);

    size_t size() const { return size_t(nx) * size_t(ny); }
    // Index of the cell containing p, or -1 outside the grid.
    long cell_of(const Vec2& p) const {
        const double fx = std::floor((p.x - origin.x) / h), fy = std::floor((p.y - origin.y) / h);
        if (!(fx >= 0 && fy >= 0 && fx < nx && fy < ny)) return -1;
        return long(fy) * nx + long(fx);
    }
    Vec2 center(int ix, int iy) const { return origin + h * Vec2(ix + 0.5, iy + 0.5); }
    double cell_area() const { return h * h; }
};

}  // namespace ib

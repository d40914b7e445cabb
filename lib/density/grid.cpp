#include "density/grid.h"

#include <algorithm>
#include <cmath>

namespace ib {

GridSpec GridSpec::for_canvas(double width, double height, const DensityParams& params) {
    GridSpec g;
    g.h = params.pixel_size();
    const double margin = params.support();
    g.origin = Vec2(-margin, -margin);
    // Clamped as doubles first: a canvas of 1e10 px must not wrap an int
    // (app/limits then refuses the grid as too large).
    auto cells = [&](double extent) {
        const double n = std::ceil((extent + 2 * margin) / g.h);
        return std::isfinite(n) ? int(std::clamp(n, 1.0, 1e9)) : 1;
    };
    g.nx = cells(width);
    g.ny = cells(height);
    return g;
}

}  // namespace ib

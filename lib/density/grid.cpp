#include "density/grid.h"

namespace ib {

GridSpec GridSpec::for_canvas(double width, double height, const DensityParams& params) {
    GridSpec g;
    g.h = params.cell();
    const double margin = params.support();
    g.origin = Vec2(-margin, -margin);
    g.nx = std::max(1, int(std::ceil((width + 2 * margin) / g.h)));
    g.ny = std::max(1, int(std::ceil((height + 2 * margin) / g.h)));
    return g;
}

}  // namespace ib

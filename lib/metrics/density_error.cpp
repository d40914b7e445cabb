#include "metrics/density_error.h"

#include <cmath>

#include "synth/selection.h"

namespace ib {

double density_error(double target_integral, const std::vector<Stroke>& synthesized, const GridSpec& grid,
                     const DensityParams& params) {
    double sum = 0;
    for (const Stroke& s : synthesized) sum += integrated_density(s.points, grid, params);
    if (!(target_integral > 0)) return sum > 0 ? 1.0 : 0.0;
    return std::fabs(target_integral - sum) / target_integral;
}

}  // namespace ib

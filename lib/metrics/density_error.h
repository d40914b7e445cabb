// Total density metric E_d (paper Sec. 4.3, Eq. 12).
#pragma once

#include <vector>

#include "density/grid.h"
#include "geom/stroke.h"

namespace ib {

// E_d(t) = |I[D*] - sum_Ŝ I[D_Ŝ]| / I[D*]; 0 when I[D*] = 0 and no stroke
// was synthesized, 1 when I[D*] = 0 but some were.
double density_error(double target_integral, const std::vector<Stroke>& synthesized, const GridSpec& grid,
                     const DensityParams& params);

}  // namespace ib

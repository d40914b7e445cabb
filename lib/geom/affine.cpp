#include "geom/affine.h"

#include <cmath>

namespace ib {

double Affine::mean_scale() const { return std::sqrt(std::fabs(a * d - b * c)); }

}  // namespace ib

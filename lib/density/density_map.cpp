#include "density/density_map.h"

namespace ib {

double DensityMap::integral() const {
    double sum = 0;
    for (double v : value) sum += v;
    return sum * grid.cell_area();
}

void stamp_polyline(const std::vector<Vec2>& points, const DensityParams& params, double sign,
                    DensityMap& density, DensityMap* attribute, double attribute_value) {
    std::vector<WeightedPoint> samples;
    resample_weighted(points, params.resample_step, samples);
    double* d = density.value.data();
    if (attribute) {
        double* a = attribute->value.data();
        const double av = sign * attribute_value;
        for (const WeightedPoint& s : samples)
            for_each_stamp_cell(density.grid, params, s.p, s.weight, [&](size_t c, double g) {
                d[c] += sign * g;
                a[c] += av * g;
            });
    } else {
        for (const WeightedPoint& s : samples)
            for_each_stamp_cell(density.grid, params, s.p, sign * s.weight, [&](size_t c, double g) { d[c] += g; });
    }
}

DensityMap polyline_density(const std::vector<Vec2>& points, const GridSpec& grid, const DensityParams& params) {
    DensityMap m(grid);
    stamp_polyline(points, params, 1.0, m);
    return m;
}

}  // namespace ib

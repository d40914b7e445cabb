#include "density/density_map.h"

#include "core/simd.h"

namespace ib {

double DensityMap::integral() const {
    double sum = 0;
    for (double v : value) sum += v;
    return sum * grid.cell_area();
}

void stamp_polyline(const std::vector<Vec2>& points, const DensityParams& params, double scale,
                    DensityMap& density, const AttributeStamp& attribute) {
    std::vector<WeightedPoint> samples;
    stamp_polyline(points, params, scale, density, attribute, samples);
}

namespace {

// The stamps of a resampled polyline (stamp_polyline's inner loops).
IB_SIMD_CLONES void stamp_samples(const std::vector<WeightedPoint>& samples, const DensityParams& params, double sign,
                                  DensityMap& density, DensityMap* attribute, double attribute_value) {
    double* __restrict d = density.value.data();
    if (attribute) {
        double* __restrict a = attribute->value.data();
        const double av = sign * attribute_value;
        for (const WeightedPoint& s : samples)
            for_each_stamp_row(density.grid, params, s.p, s.weight,
                               [&](size_t first, int n, double gy, const double* __restrict gx) {
                                   double* __restrict dr = d + first;
                                   double* __restrict ar = a + first;
                                   for (int i = 0; i < n; ++i) {
                                       const double g = gy * gx[i];
                                       dr[i] += sign * g;
                                       ar[i] += av * g;
                                   }
                               });
    } else {
        for (const WeightedPoint& s : samples)
            for_each_stamp_row(density.grid, params, s.p, sign * s.weight,
                               [&](size_t first, int n, double gy, const double* __restrict gx) {
                                   double* __restrict dr = d + first;
                                   for (int i = 0; i < n; ++i) dr[i] += gy * gx[i];
                               });
    }
}

}  // namespace

void stamp_polyline(const std::vector<Vec2>& points, const DensityParams& params, double scale,
                    DensityMap& density, const AttributeStamp& attribute, std::vector<WeightedPoint>& samples) {
    samples.clear();
    resample_weighted(points, params.stamp_step(), samples);
    stamp_samples(samples, params, scale, density, attribute.map, attribute.value);
}

DensityMap polyline_density(const std::vector<Vec2>& points, const GridSpec& grid, const DensityParams& params) {
    DensityMap m(grid);
    stamp_polyline(points, params, 1.0, m);
    return m;
}

double integrated_density(const std::vector<Vec2>& points, const GridSpec& grid, const DensityParams& params) {
    std::vector<WeightedPoint> samples;
    resample_weighted(points, params.stamp_step(), samples);
    double sum = 0;
    for (const WeightedPoint& wp : samples)
        for_each_stamp_row(grid, params, wp.p, wp.weight, [&](size_t, int n, double gy, const double* gx) {
            for (int i = 0; i < n; ++i) sum += gy * gx[i];
        });
    return sum * grid.cell_area();
}

}  // namespace ib

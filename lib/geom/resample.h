// Arc-length resampling of polylines.
#pragma once

#include <vector>

#include "geom/stroke.h"

namespace ib {

// A point of a uniformly resampled polyline with its share of the arc length
// (trapezoid weights: the weights of one polyline add up to its length).
struct WeightedPoint {
    Vec2 p;
    double weight;
};

// Resamples a polyline every `step` px or less along its arc length, both end
// points included (ceil(L / step) + 1 points, uniform spacing L / n). A
// zero-length polyline yields nothing.
void resample_weighted(const std::vector<Vec2>& points, double step, std::vector<WeightedPoint>& out);

// `n` points spaced evenly along the polyline's arc length, both ends
// included (the same walk as resample_weighted); n copies of its point when
// it has no length, none when it is empty.
std::vector<Vec2> resample_uniform(const std::vector<Vec2>& points, size_t n);

// Inserts points so that no segment is longer than `max_segment` px; existing
// points are kept, consecutive duplicates dropped.
void subdivide_long_segments(Stroke& s, double max_segment);

}  // namespace ib

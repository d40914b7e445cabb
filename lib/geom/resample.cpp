#include "geom/resample.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace ib {

namespace {

// The one arc-length walk: `segments` + 1 points at arc lengths k L /
// segments (the last at L exactly) of a polyline of length L > 0, each
// handed to `emit(k, point)`.
template <class Emit>
void walk_evenly(const std::vector<Vec2>& points, double length, int segments, Emit&& emit) {
    const double spacing = length / segments;
    size_t seg = 0;        // current polyline segment [seg, seg+1]
    double seg_start = 0;  // arc length at points[seg]
    double seg_len = glm::distance(points[0], points[1]);
    for (int k = 0; k <= segments; ++k) {
        const double s = k == segments ? length : k * spacing;
        while (seg + 2 < points.size() && s > seg_start + seg_len) {
            seg_start += seg_len;
            ++seg;
            seg_len = glm::distance(points[seg], points[seg + 1]);
        }
        const double a = seg_len > 0 ? std::clamp((s - seg_start) / seg_len, 0.0, 1.0) : 0.0;
        emit(k, points[seg] + a * (points[seg + 1] - points[seg]));
    }
}

}  // namespace

void resample_weighted(const std::vector<Vec2>& points, double step, std::vector<WeightedPoint>& out) {
    const double length = arc_length(points);
    if (points.size() < 2 || !(length > 0)) return;
    // At most 1e7 samples, whatever the stroke (inputs are bounded to ±1e7 px).
    const int segments = int(std::clamp(std::ceil(length / step - 1e-9), 1.0, 1e7));
    const double spacing = length / segments;
    walk_evenly(points, length, segments, [&](int k, const Vec2& p) {
        out.push_back({p, (k == 0 || k == segments) ? 0.5 * spacing : spacing});
    });
}

std::vector<Vec2> resample_uniform(const std::vector<Vec2>& points, size_t n) {
    const double length = arc_length(points);
    if (points.size() < 2 || n < 2 || !(length > 0))
        return std::vector<Vec2>(points.empty() ? 0 : n, points.empty() ? Vec2() : points.front());
    std::vector<Vec2> out;
    out.reserve(n);
    walk_evenly(points, length, int(n - 1), [&](int, const Vec2& p) { out.push_back(p); });
    return out;
}

// A threshold for a point inserted at share u between thresholds a and b:
// interpolated between two of one kind (appearing, disappearing), else the
// nearer one's (geom/visibility.h).
static double inserted_threshold(double a, double b, double u) {
    const auto kind = [](double tau) { return tau > 0 ? 1 : (tau == 0 ? 0 : (tau >= -1 ? -1 : -2)); };
    if (kind(a) == kind(b)) return a + u * (b - a);
    return u < 0.5 ? a : b;
}

void subdivide_long_segments(Stroke& s, double max_segment) {
    const bool thresholds = s.visibility.size() == s.points.size() && !s.visibility.empty();
    // Empty pressure is 1 everywhere (Stroke::pressure), and stays empty (as
    // does one of another length than the points).
    const bool pressures = s.pressure.size() == s.points.size();
    const auto pressure = [&](size_t i) { return pressures ? s.pressure[i] : 1.0; };
    std::vector<Vec2> pts;
    std::vector<double> pres, vis;
    for (size_t i = 0; i < s.points.size(); ++i) {
        if (!pts.empty()) {
            const Vec2 a = pts.back(), b = s.points[i];
            const double d = glm::distance(a, b);
            if (d == 0) continue;
            const int n = int(std::ceil(d / max_segment - 1e-9));
            const double pa = pres.back(), pb = pressure(i);
            const double va = thresholds ? vis.back() : 0.0;
            for (int k = 1; k < n; ++k) {
                const double u = double(k) / n;
                pts.push_back(a + u * (b - a));
                pres.push_back(pa + u * (pb - pa));
                if (thresholds) vis.push_back(inserted_threshold(va, s.visibility[i], u));
            }
        }
        pts.push_back(s.points[i]);
        pres.push_back(pressure(i));
        if (thresholds) vis.push_back(s.visibility[i]);
    }
    s.points = std::move(pts);
    if (pressures) s.pressure = std::move(pres);
    else s.pressure.clear();
    if (thresholds) s.visibility = std::move(vis);
}

}  // namespace ib

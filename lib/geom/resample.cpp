#include "geom/resample.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace ib {

void resample_weighted(const std::vector<Vec2>& points, double step, std::vector<WeightedPoint>& out) {
    const double length = arc_length(points);
    if (points.size() < 2 || !(length > 0)) return;
    // At most 1e7 samples, whatever the stroke (inputs are bounded to ±1e7 px).
    const int segments = int(std::clamp(std::ceil(length / step - 1e-9), 1.0, 1e7));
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
        const Vec2 p = points[seg] + a * (points[seg + 1] - points[seg]);
        const double w = (k == 0 || k == segments) ? 0.5 * spacing : spacing;
        out.push_back({p, w});
    }
}

void subdivide_long_segments(Stroke& s, double max_segment) {
    std::vector<Vec2> pts;
    std::vector<double> pres;
    for (size_t i = 0; i < s.points.size(); ++i) {
        if (!pts.empty()) {
            const Vec2 a = pts.back(), b = s.points[i];
            const double d = glm::distance(a, b);
            if (d == 0) continue;
            const int n = int(std::ceil(d / max_segment - 1e-9));
            const double pa = pres.back(), pb = s.pressure[i];
            for (int k = 1; k < n; ++k) {
                const double u = double(k) / n;
                pts.push_back(a + u * (b - a));
                pres.push_back(pa + u * (pb - pa));
            }
        }
        pts.push_back(s.points[i]);
        pres.push_back(s.pressure[i]);
    }
    s.points = std::move(pts);
    s.pressure = std::move(pres);
}

}  // namespace ib

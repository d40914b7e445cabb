#include "io/svg_shapes.h"

#include <algorithm>
#include <cmath>

namespace ib {

// Segments for a full turn of radius r: chord sagitta r (1 - cos(π/n)) <= tolerance.
static int turn_segments(double r, double tolerance) {
    const double needed = std::ceil(M_PI / std::acos(std::max(-1.0, 1.0 - tolerance / std::max(r, 1e-9))));
    return int(std::clamp(needed, 8.0, 4096.0));
}

std::vector<Vec2> ellipse_outline(Vec2 centre, double rx, double ry, double tolerance) {
    const int n = turn_segments(std::max(rx, ry), tolerance);
    std::vector<Vec2> pts;
    pts.reserve(size_t(n) + 1);
    for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        pts.emplace_back(centre.x + rx * std::cos(a), centre.y + ry * std::sin(a));
    }
    pts.push_back(pts.front());
    return pts;
}

std::vector<Vec2> rect_outline(const Rect& rect, double rx, double ry, double tolerance) {
    const double x = rect.x, y = rect.y, w = rect.width, h = rect.height;
    if (!(rx > 0 && ry > 0))
        return {Vec2(x, y), Vec2(x + w, y), Vec2(x + w, y + h), Vec2(x, y + h), Vec2(x, y)};
    const int quarter = std::max(2, turn_segments(std::max(rx, ry), tolerance) / 4);
    // Corner centres, each with the angle its quarter arc starts at (y down).
    const Vec2 centres[4] = {{x + w - rx, y + ry}, {x + w - rx, y + h - ry}, {x + rx, y + h - ry}, {x + rx, y + ry}};
    std::vector<Vec2> pts{Vec2(x + rx, y)};
    for (int c = 0; c < 4; ++c) {
        const double a0 = -M_PI / 2 + c * M_PI / 2;
        for (int k = 0; k <= quarter; ++k) {
            const double a = a0 + (M_PI / 2) * k / quarter;
            const Vec2 p(centres[c].x + rx * std::cos(a), centres[c].y + ry * std::sin(a));
            if (p != pts.back()) pts.push_back(p);  // no repeated point where a side has zero length
        }
    }
    pts.back() = pts.front();  // the last arc ends where the outline began
    return pts;
}

}  // namespace ib

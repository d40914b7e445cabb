#include "warp/motion_path.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace ib {

namespace {

// Arc length is measured on this many chords of the curve.
constexpr int kArcSamples = 256;

}  // namespace

Vec2 MotionPath::bezier_at(double b) const {
    const double a = 1 - b;
    return a * a * a * bezier[0] + 3 * a * a * b * bezier[1] + 3 * a * b * b * bezier[2] + b * b * b * bezier[3];
}

double MotionPath::offset_at(double t) const {
    if (offset.empty()) return 0.0;
    if (t <= offset.front().x) return offset.front().y;
    for (size_t i = 1; i < offset.size(); ++i)
        if (t <= offset[i].x) {
            const double span = offset[i].x - offset[i - 1].x;
            const double w = span > 0 ? (t - offset[i - 1].x) / span : 1.0;
            return offset[i - 1].y + w * (offset[i].y - offset[i - 1].y);
        }
    return offset.back().y;
}

// The chord lengths are summed in order and the share found by a linear walk:
// the same point for the same inputs, whatever the caller.
Vec2 MotionPath::at(double s, double t) const {
    const double share = std::clamp(s + offset_at(t), 0.0, 1.0);
    std::array<double, kArcSamples + 1> length{};
    Vec2 previous = bezier[0];
    for (int i = 1; i <= kArcSamples; ++i) {
        const Vec2 p = bezier_at(double(i) / kArcSamples);
        length[size_t(i)] = length[size_t(i - 1)] + glm::distance(previous, p);
        previous = p;
    }
    const double wanted = share * length.back();
    if (!(length.back() > 0)) return bezier[0];
    for (int i = 1; i <= kArcSamples; ++i)
        if (wanted <= length[size_t(i)]) {
            const double chord = length[size_t(i)] - length[size_t(i - 1)];
            const double w = chord > 0 ? (wanted - length[size_t(i - 1)]) / chord : 0.0;
            return bezier_at((double(i - 1) + w) / kArcSamples);
        }
    return bezier[3];
}

std::string check_motion_path(const MotionPath& path, size_t quads) {
    // isfinite before any comparison: a NaN compared raises FE_INVALID (the
    // Debug build traps it).
    for (const Vec2& p : path.bezier)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate)
            return "control points must be finite, within ±1e7 px";
    if (path.quad < 0 || size_t(path.quad) >= quads) return "its quad is not in the lattice";
    if (!std::isfinite(path.u) || !std::isfinite(path.v) || path.u < 0 || path.u > 1 || path.v < 0 || path.v > 1)
        return "u and v must be in [0, 1]";
    for (size_t i = 0; i < path.offset.size(); ++i) {
        if (!std::isfinite(path.offset[i].x) || !std::isfinite(path.offset[i].y) || std::fabs(path.offset[i].y) > 1)
            return "offset knots must be finite, offsets within [-1, 1]";
        if (i > 0 && !(path.offset[i].x > path.offset[i - 1].x)) return "offset knots must have rising t";
    }
    return "";
}

}  // namespace ib

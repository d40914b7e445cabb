// What every fuzz target checks about a reader's result, beyond "no crash":
// only ib::Error may escape a reader (anything else is a finding), every
// coordinate is finite and within the readers' bound, the output is not
// out of proportion to the input, and a drawing written and read back is
// the same drawing. A failed check aborts, which libFuzzer reports.
#pragma once

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "geom/stroke.h"

namespace ib::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
    std::abort();
}

inline void require(bool ok, const std::string& what) {
    if (!ok) fail(what);
}

inline bool finite_in_range(double v) { return std::isfinite(v) && std::fabs(v) <= kMaxCoordinate * 1.0001; }

inline size_t point_count(const Drawing& d) {
    size_t n = 0;
    for (const Layer& l : d.layers)
        for (const Stroke& s : l.strokes) n += s.points.size();
    return n;
}

// Finite sizes, coordinates, thickness and pressure; at most
// `points_per_byte` points per input byte.
inline void check_drawing(const Drawing& d, size_t input_bytes, double points_per_byte) {
    require(std::isfinite(d.width) && std::isfinite(d.height), "non-finite canvas size");
    for (const Layer& l : d.layers)
        for (const Stroke& s : l.strokes) {
            require(std::isfinite(s.thickness) && s.thickness >= 0, "bad thickness");
            require(s.pressure.empty() || s.pressure.size() == s.points.size(), "pressure size");
            for (double p : s.pressure) require(std::isfinite(p), "non-finite pressure");
            require(s.visibility.empty() || s.visibility.size() == s.points.size(), "visibility size");
            for (double tau : s.visibility) require(tau >= -2 && tau <= 1, "visibility threshold out of range");
            for (const Vec2& p : s.points) require(finite_in_range(p.x) && finite_in_range(p.y), "coordinate");
        }
    require(double(point_count(d)) <= points_per_byte * double(input_bytes + 1), "points out of proportion");
}

// Shortest stroke of a drawing (infinity when it has none). Writers round
// coordinates (SVG: 3 decimals), so a stroke far below a pixel may collapse
// to zero length and legitimately not read back: round trips are compared
// only when every stroke is at least a pixel long.
inline double shortest_stroke(const Drawing& d) {
    double m = INFINITY;
    for (const Layer& l : d.layers)
        for (const Stroke& s : l.strokes) m = std::min(m, arc_length(s));
    return m;
}

// Same layers, strokes and points, coordinates within `tolerance` px.
inline void require_same_geometry(const Drawing& a, const Drawing& b, double tolerance) {
    require(a.layers.size() == b.layers.size(), "round trip: layer count");
    for (size_t l = 0; l < a.layers.size(); ++l) {
        const auto& sa = a.layers[l].strokes;
        const auto& sb = b.layers[l].strokes;
        require(sa.size() == sb.size(), "round trip: stroke count");
        for (size_t i = 0; i < sa.size(); ++i) {
            require(sa[i].points.size() == sb[i].points.size(), "round trip: point count");
            for (size_t k = 0; k < sa[i].points.size(); ++k) {
                const Vec2 d = sa[i].points[k] - sb[i].points[k];
                require(std::fabs(d.x) <= tolerance && std::fabs(d.y) <= tolerance, "round trip: point moved");
            }
            require(std::fabs(sa[i].thickness - sb[i].thickness) <= tolerance, "round trip: thickness");
        }
    }
}

}  // namespace ib::fuzz

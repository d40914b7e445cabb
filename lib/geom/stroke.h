// Strokes, layers and drawings: the data every module shares.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace ib {

using Vec2 = glm::dvec2;

struct Color {
    uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

// Where a synthesized stroke came from (written as data- attributes in SVG).
struct Provenance {
    int key = -1;         // index of the key drawing in the sequence
    int key_stroke = -1;  // id of the key stroke it perturbs
    int candidate = -1;   // index of the candidate among that key stroke's
};

// What every reader accepts (docs/formats.md): canvas coordinates within
// ±kMaxCoordinate px (beyond that they are no drawing and would overflow the
// grid arithmetic), canvas sizes and stroke widths up to kMaxCanvasSize px.
constexpr double kMaxCoordinate = 1e7;
constexpr double kMaxCanvasSize = 1e6;
constexpr double kMaxStrokeWidth = 1e6;

// A polyline with per-point pressure. The drawn width at point i is
// thickness * pressure[i] (thickness where pressure is empty).
struct Stroke {
    int id = 0;
    std::vector<Vec2> points;
    std::vector<double> pressure;  // same size as points, in [0, 1] typically; empty: 1 everywhere
    double thickness = 1.0;        // base width in px
    Color color;
    Provenance from;               // set on synthesized strokes only
    // Per point: when it is visible in the interval from this key (threshold τ,
    // geom/visibility.h). Empty: always visible.
    std::vector<double> visibility;

    size_t size() const { return points.size(); }
    double width(size_t i) const { return pressure.empty() ? thickness : thickness * pressure[i]; }
};

// Gives `s` these drawn widths, one per point: thickness their largest,
// pressure each one's share of it (1 where all are 0).
void set_widths(Stroke& s, const std::vector<double>& widths);

struct Layer {
    std::string name;
    std::vector<Stroke> strokes;
};

struct Drawing {
    double width = 0, height = 0;  // canvas size in px
    std::vector<Layer> layers;
};

// Arc length of a polyline.
double arc_length(const std::vector<Vec2>& points);
inline double arc_length(const Stroke& s) { return arc_length(s.points); }

// Total arc length L(S) of a set of strokes.
double total_length(const std::vector<Stroke>& strokes);

// Median of a list of lengths (mean of the middle two for an even count; 0 for none).
double median_of(std::vector<double> lengths);

// Cumulative arc length at each point (first is 0).
std::vector<double> cumulative_length(const std::vector<Vec2>& points);

struct BBox {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    bool empty() const { return lo.x > hi.x; }
    void add(const Vec2& p);
    bool overlaps(const BBox& o) const;
};
BBox bbox(const std::vector<Vec2>& points);

}  // namespace ib

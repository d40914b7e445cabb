#include <catch2/catch.hpp>

#include "density/density_map.h"
#include "support.h"

using namespace ib;

TEST_CASE("grid covers the canvas plus one stamp support", "[density]") {
    DensityParams p;  // l = 32: h = 8, sigma = 24, support = 72
    const GridSpec g = GridSpec::for_canvas(800, 600, p);
    CHECK(g.h == 8);
    CHECK(g.origin == Vec2(-72, -72));
    CHECK(g.nx == 118);  // (800 + 144) / 8
    CHECK(g.ny == 93);
    CHECK(g.cell_of({-72, -72}) == 0);
    CHECK(g.cell_of({-73, 0}) == -1);
    CHECK(g.cell_of({-72 + 8.5, -72}) == 1);
}

TEST_CASE("the integral of a stroke's density is its length (3-sigma truncation)", "[density]") {
    DensityParams p;
    const GridSpec g = GridSpec::for_canvas(800, 600, p);
    const Stroke s = test::line_stroke(0, {250, 300}, {550, 300}, 2);
    const DensityMap d = polyline_density(s.points, g, p);
    // A separable Gaussian cut at 3 sigma in x and y keeps erf(3/sqrt 2)^2 of its mass.
    const double kept = std::pow(std::erf(3 / std::sqrt(2.0)), 2);
    CHECK(d.integral() == Approx(300 * kept).epsilon(0.002));
}

TEST_CASE("density is symmetric and zero outside the stamp support", "[density]") {
    DensityParams p;
    const GridSpec g = GridSpec::for_canvas(800, 600, p);
    // Centred on a cell centre so that the symmetry is exact on the grid.
    const Vec2 c = g.center(50, 40);
    const DensityMap d = polyline_density({c - Vec2(40, 0), c + Vec2(40, 0)}, g, p);
    CHECK(d.at(c + Vec2(0, 16)) == Approx(d.at(c - Vec2(0, 16))));
    CHECK(d.at(c + Vec2(24, 0)) == Approx(d.at(c - Vec2(24, 0))));
    CHECK(d.at(c) > d.at(c + Vec2(0, 16)));
    CHECK(d.at(c + Vec2(0, 80)) == 0.0);   // beyond 3 sigma = 72 px
    CHECK(d.at(c + Vec2(0, 64)) > 0.0);
}

TEST_CASE("stamping with a negative sign undoes stamping", "[density]") {
    DensityParams p;
    const GridSpec g = GridSpec::for_canvas(400, 300, p);
    const Stroke s = test::arc_stroke(0, {200, 150}, 60, 0, 3, 30, 3.0);
    DensityMap d(g), a(g);
    stamp_polyline(s.points, p, 1.0, d, {&a, s.thickness});
    // The attribute map normalized by density gives back the thickness.
    const Vec2 on = s.points[10];
    CHECK(a.at(on) / d.at(on) == Approx(3.0));
    stamp_polyline(s.points, p, -1.0, d);
    double max_abs = 0;
    for (double v : d.value) max_abs = std::max(max_abs, std::fabs(v));
    CHECK(max_abs < 1e-15);
}

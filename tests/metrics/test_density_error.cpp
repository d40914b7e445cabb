#include <catch2/catch.hpp>

#include "density/density_map.h"
#include "metrics/density_error.h"
#include "support.h"

using namespace ib;

TEST_CASE("E_d (Eq. 12) compares integrated densities", "[metrics]") {
    DensityParams dp;
    const GridSpec g = GridSpec::for_canvas(400, 400, dp);
    const Stroke a = test::line_stroke(0, {100, 200}, {300, 200}, 20);
    const double I = polyline_density(a.points, g, dp).integral();
    CHECK(density_error(I, {a}, g, dp) == Approx(0).margin(1e-12));
    // The same stroke shifted (a mere offset) has the same integrated density.
    const Stroke shifted = test::line_stroke(1, {100, 230}, {300, 230}, 20);
    CHECK(density_error(I, {shifted}, g, dp) == Approx(0).margin(1e-3));
    // Twice the strokes: error 1. Half the length: error 1/2.
    CHECK(density_error(I, {a, shifted}, g, dp) == Approx(1.0).epsilon(1e-3));
    const Stroke half = test::line_stroke(2, {100, 200}, {200, 200}, 10);
    CHECK(density_error(I, {half}, g, dp) == Approx(0.5).epsilon(0.01));
    CHECK(density_error(0, {}, g, dp) == 0.0);
    CHECK(density_error(0, {a}, g, dp) == 1.0);
}

#include <catch2/catch.hpp>

#include "core/error.h"
#include "density/density_engine.h"

using namespace ib;

namespace {

// A D* with a distinct value in every cell, and candidates whose points sit
// on and just off the grid's edges, or absurdly far (no NaN: inputs are
// checked before they reach an engine, and Debug builds trap on it).
struct EdgeFixture {
    DensityParams dp;
    GridSpec grid = GridSpec::for_canvas(200, 120, dp);
    DensityMap target{grid};
    std::vector<std::vector<Vec2>> points;

    EdgeFixture() {
        for (size_t c = 0; c < target.value.size(); ++c) target.value[c] = 1.0 + 0.001 * double(c);
        const Vec2 o = grid.origin, end = o + grid.h * Vec2(grid.nx, grid.ny);
        const double tiny = 1e-9;
        points = {
            {o, o - Vec2(tiny, 0), o - Vec2(0, tiny), o + Vec2(grid.h, grid.h)},
            {end, end - Vec2(tiny, tiny), Vec2(end.x, o.y + 1), Vec2(o.x + 1, end.y)},
            {Vec2(1e300, 0), Vec2(0, -1e300), Vec2(-1e300, -1e300), Vec2(50, 60)},
            {},
            {Vec2(o.x - 0.5 * grid.h, o.y + 3), Vec2(10.25, 20.75), Vec2(199.9, 119.9)},
        };
    }
    std::vector<const std::vector<Vec2>*> sets() const {
        std::vector<const std::vector<Vec2>*> s;
        for (const auto& p : points) s.push_back(&p);
        return s;
    }
    // C = sum of D*(x) over the points, in their order (DensityMap::at).
    double expected(size_t i) const {
        double sum = 0;
        for (const Vec2& x : points[i]) sum += target.at(x);
        return sum;
    }
};

}  // namespace

TEST_CASE("covered densities sum the target density at each point's cell up to the grid's edges", "[density]") {
    EdgeFixture fx;
    CpuDensityEngine engine(fx.grid, fx.dp);
    engine.load(fx.target, DensityMap(fx.grid));
    std::vector<char> eligible(fx.points.size(), 1);
    eligible[4] = 0;
    const auto lazy = engine.lazy_coverage(fx.sets(), eligible);
    const std::vector<double> from_lazy = lazy->covered();
    const auto exact = engine.coverage(fx.sets(), eligible);
    for (size_t i = 0; i < fx.points.size(); ++i) {
        const double want = eligible[i] ? fx.expected(i) : 0.0;
        CHECK(from_lazy[i] == want);  // the same cells, summed in the same order
        CHECK(exact->covered()[i] == want);
        CHECK(lazy->refresh(i) == want);
    }
    CHECK(fx.expected(0) == fx.target.value[0] + fx.target.value[size_t(fx.grid.nx) + 1]);  // two points off the grid
}

TEST_CASE("a lazy coverage and an exact one agree after subtractions", "[density]") {
    EdgeFixture fx;
    CpuDensityEngine a(fx.grid, fx.dp), b(fx.grid, fx.dp);
    a.load(fx.target, DensityMap(fx.grid));
    b.load(fx.target, DensityMap(fx.grid));
    const std::vector<char> eligible(fx.points.size(), 1);
    const auto lazy = a.lazy_coverage(fx.sets(), eligible);
    const auto exact = b.coverage(fx.sets(), eligible);
    const std::vector<Vec2> stroke{{0, 0}, {80, 40}, {190, 110}};
    lazy->subtract(stroke);
    exact->subtract(stroke);
    lazy->subtract(stroke, 0.5);
    exact->subtract(stroke, 0.5);
    for (size_t i = 0; i < fx.points.size(); ++i) CHECK(lazy->refresh(i) == Approx(exact->covered()[i]).margin(1e-12));
    CHECK(lazy->refresh(4) < fx.expected(4));  // the stroke passes near its points
}

TEST_CASE("a CPU engine refuses a grid of more cells than it can index", "[density]") {
    GridSpec huge;
    huge.nx = huge.ny = 50000;  // 2.5e9 cells: checked before anything is allocated
    try {
        CpuDensityEngine engine(huge, DensityParams{});
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Limit);
    }
}

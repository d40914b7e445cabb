// Rendered ink and ink distances (geom/ink.h, geom/proximity.h): the ink
// diagnostics of the metrics report and the candidates' ink filter.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.h"
#include "geom/ink.h"
#include "geom/proximity.h"
#include "support.h"

using namespace ib;

TEST_CASE("rendered ink: a stroke's area, overlaps saturate, opacity composites over", "[geom][ink]") {
    const Stroke a = test::line_stroke(0, {100.3, 100.6}, {200.3, 100.6}, 26, 4.0);
    // 100 px x 4 px plus two round caps of radius 2.
    const double area = 100 * 4 + M_PI * 4;
    CHECK(rendered_ink({&a}) == Approx(area).epsilon(0.02));
    // The same stroke twice is not twice the ink (only its anti-aliased
    // edges darken, as in any renderer), a stroke elsewhere is.
    const double twice = rendered_ink({&a, &a});
    CHECK(twice > rendered_ink({&a}));
    CHECK(twice < 1.15 * rendered_ink({&a}));
    Stroke b = a;
    for (Vec2& p : b.points) p.y += 50;
    CHECK(rendered_ink({&a, &b}) == Approx(2 * rendered_ink({&a})).epsilon(1e-6));
    // Half-opaque: half the ink, and two on top of each other three quarters.
    Stroke h = a;
    h.color.a = 128;
    const double alpha = 128.0 / 255.0;
    CHECK(rendered_ink({&h}) == Approx(alpha * rendered_ink({&a})).epsilon(1e-3));
    CHECK(rendered_ink({&h, &h}) == Approx((1 - (1 - alpha) * (1 - alpha)) * rendered_ink({&a})).epsilon(0.06));
    // Pressure narrows it; a scale changes the pixels, not the answer.
    Stroke thin = a;
    thin.pressure.assign(thin.points.size(), 0.5);
    CHECK(rendered_ink({&thin}) == Approx(100 * 2 + M_PI).epsilon(0.03));
    CHECK(rendered_ink({&a}, 0.5) == Approx(rendered_ink({&a})).epsilon(0.03));
    // Far off the canvas costs only its ink.
    Stroke far = a;
    for (Vec2& p : far.points) p += Vec2(-3e6, 2e6);
    CHECK(rendered_ink({&far}) == Approx(rendered_ink({&a})).epsilon(1e-3));
}

TEST_CASE("ink canvas: each stroke's added ink, summing to the rendered ink", "[geom][ink]") {
    const Stroke a = test::line_stroke(0, {100.3, 100.6}, {200.3, 100.6}, 26, 4.0);
    Stroke b = a;
    for (Vec2& p : b.points) p.y += 2;  // half on top of a
    InkCanvas canvas;
    const double first = canvas.add(a);
    CHECK(first == Approx(rendered_ink({&a})).epsilon(1e-6));
    const double second = canvas.add(b);
    CHECK(second > 0.3 * first);  // its lower half is new ink
    CHECK(second < 0.7 * first);
    CHECK(canvas.add(a) < 0.1 * first);  // a again: only its anti-aliased edges darken
    CHECK(canvas.ink() == Approx(canvas.summed_ink()).epsilon(1e-6));
    CHECK(canvas.summed_ink() == Approx(rendered_ink({&a, &b, &a})).epsilon(1e-9));
    CHECK(InkCanvas().add(Stroke{}) == 0.0);
}

TEST_CASE("ink canvas: a reset canvas renders as a new one, at its new scale", "[geom][ink]") {
    const Stroke a = test::line_stroke(0, {100.3, 100.6}, {200.3, 140.6}, 26, 4.0);
    Stroke b = a;
    for (Vec2& p : b.points) p += Vec2(-40.0, 3.0);  // crossing tiles a left blank
    InkCanvas fresh(0.5, 0.1);
    fresh.add(b);
    const double expected = fresh.add(a);
    InkCanvas reused(1.0, 0.0);
    reused.add(a);
    reused.add(a);
    reused.reset(0.5, 0.1);
    CHECK(reused.ink() == 0.0);
    CHECK(reused.summed_ink() == 0.0);
    reused.add(b);
    CHECK(reused.add(a) == expected);  // to the bit: nothing of the first picture is left
    CHECK(reused.ink() == fresh.ink());
    CHECK(reused.summed_ink() == fresh.summed_ink());
    reused.release();  // memory given back: blank as well
    CHECK(reused.summed_ink() == 0.0);
    CHECK(reused.add(b) == InkCanvas(0.5, 0.1).add(b));
}

TEST_CASE("ink canvas: a tolerance drops points, not ink", "[geom][ink]") {
    // An arc of radius 80 px sampled every 0.5 px, with a pressure ramp.
    Stroke arc;
    arc.thickness = 3;
    for (int i = 0; i <= 400; ++i) {
        const double a = i * 0.5 / 80;
        arc.points.push_back(Vec2(200, 200) + 80.0 * Vec2(std::cos(a), std::sin(a)));
        arc.pressure.push_back(0.5 + 0.5 * i / 400.0);
    }
    const double exact = rendered_ink({&arc}, 0.5);
    InkCanvas coarse(0.5, 0.1);
    CHECK(coarse.add(arc) == Approx(exact).epsilon(0.01));
    InkCanvas none(0.5, 0.0);
    CHECK(none.add(arc) == Approx(exact).epsilon(1e-9));  // the same pixels, summed in another order
    // A zig-zag keeps its corners: its ink is that of the full polyline.
    Stroke zig = test::line_stroke(0, {0, 0}, {100, 0}, 11, 2.0);
    for (size_t i = 0; i < zig.points.size(); ++i) zig.points[i].y = i % 2 ? 10 : 0;
    InkCanvas z(1.0, 0.1);
    CHECK(z.add(zig) == Approx(rendered_ink({&zig})).epsilon(1e-9));
}

TEST_CASE("rendered ink: the scale bounds the pixels a hostile width would touch", "[geom][ink]") {
    const Stroke wide = test::line_stroke(0, {0, 0}, {1000, 0}, 11, 5000.0);
    const double scale = ink_scale_for({&wide}, 1e6);
    CHECK(scale < 0.1);
    CHECK(rendered_ink({&wide}, scale) == Approx(1000 * 5000 + M_PI * 2500 * 2500).epsilon(0.05));
    Stroke dot;  // one point: a round dot of the stroke's width
    dot.points = {{10, 10}};
    dot.thickness = 20000.0;
    CHECK(ink_scale_for({&dot}, 1e6) < 0.1);
    CHECK(rendered_ink({&dot}, ink_scale_for({&dot}, 1e6)) == Approx(M_PI * 1e8).epsilon(0.05));
    const Stroke normal = test::line_stroke(0, {0, 0}, {100, 0}, 11, 2.0);
    CHECK(ink_scale_for({&normal}, 1e6) == 1.0);
}

TEST_CASE("segment index: nearest distance matches brute force, capped at the radius", "[geom][proximity]") {
    Rng rng(5);
    std::vector<std::vector<Vec2>> lines(40);
    for (auto& l : lines) {
        Vec2 p(rng.uniform(0, 200), rng.uniform(0, 200));
        for (int i = 0; i < 6; ++i) {
            l.push_back(p);
            p += Vec2(rng.uniform(-6, 6), rng.uniform(-6, 6));
        }
    }
    std::vector<const std::vector<Vec2>*> ptrs;
    for (const auto& l : lines) ptrs.push_back(&l);
    for (const double cell : {0.0, 4.0, 2.5}) {
        const SegmentIndex index(ptrs, 16, cell);
        for (int q = 0; q < 300; ++q) {
            const Vec2 p(rng.uniform(-20, 220), rng.uniform(-20, 220));
            double best = 1e300;
            for (const auto& l : lines)
                for (size_t i = 1; i < l.size(); ++i) best = std::min(best, test::point_segment_distance(p, l[i - 1], l[i]));
            INFO("cell " << cell << " query " << p.x << ", " << p.y);
            CHECK(index.distance(p) == Approx(std::min(best, 16.0)));
            CHECK(index.near(p) == (best <= 16.0));
        }
    }
}

TEST_CASE("mean ink distance: a parallel line 2 px off is 2 px away", "[geom][ink]") {
    const Stroke a = test::line_stroke(0, {0, 0}, {100, 0}, 11);
    const Stroke b = test::line_stroke(1, {0, 2}, {100, 2}, 7);
    const SegmentIndex index({&a.points}, 32, 4);
    CHECK(mean_ink_distance({&b.points}, index) == Approx(2.0));
    CHECK(mean_ink_distance({&a.points}, index) == Approx(0.0).margin(1e-12));
    const Stroke far = test::line_stroke(2, {0, 100}, {100, 100}, 7);
    CHECK(mean_ink_distance({&far.points}, index) == Approx(32.0));  // capped
}

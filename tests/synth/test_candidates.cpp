#include <catch2/catch.hpp>

#include <algorithm>

#include "density/density_map.h"
#include "synth/candidates.h"
#include "synth/selection_rule.h"
#include "support.h"

using namespace ib;

TEST_CASE("Eq. 1: linear perturbation about the median point", "[synth][candidates]") {
    const Stroke s = test::line_stroke(0, {0, 0}, {100, 0}, 11);
    const double zero[4] = {0, 0, 0, 0};
    CHECK(linear_perturbation(s.points, zero) == s.points);
    const double stretch[4] = {0.1, 0, 0, 0};
    const auto p = linear_perturbation(s.points, stretch);
    CHECK(p[5] == s.points[5]);  // the median x_m, m = |S| / 2, stays
    CHECK(p[0].x == Approx(-5));
    CHECK(p[10].x == Approx(105));
}

TEST_CASE("Eq. 2: sliding moves the median onto x_j with aligned tangents", "[synth][candidates]") {
    const Stroke line = test::line_stroke(0, {0, 0}, {100, 0}, 11);
    const auto slid = slide(line.points, 8);
    CHECK(slid[5].x == Approx(80));
    for (const Vec2& p : slid) CHECK(p.y == Approx(0).margin(1e-12));
    // On an arc it is a rigid motion: neighbour distances are kept.
    const Stroke arc = test::arc_stroke(1, {0, 0}, 50, 0, 2, 21);
    const auto moved = slide(arc.points, 14);
    CHECK(glm::distance(moved[10], arc.points[14]) < 1e-9);
    for (size_t i = 1; i < arc.size(); ++i)
        CHECK(glm::distance(moved[i - 1], moved[i]) == Approx(glm::distance(arc.points[i - 1], arc.points[i])));
    const Vec2 t = tangent_at(moved, 10), tj = tangent_at(arc.points, 14);
    CHECK(glm::dot(t, tj) == Approx(1.0));
}

TEST_CASE("candidates: key stroke first, same point count, filtered by density", "[synth][candidates]") {
    DensityParams dp;
    const GridSpec g = GridSpec::for_canvas(400, 400, dp);
    const Stroke s = test::arc_stroke(42, {200, 200}, 80, 0, 2.5, 60);
    CandidateParams cp;
    cp.max_ink_offset = PaperRules::max_ink_offset;  // the density filter alone
    const auto c = generate_candidates({s, 3}, g, dp, cp, 1234);
    REQUIRE(c.size() >= 2);
    REQUIRE(int(c.size()) <= cp.per_stroke + 1);
    CHECK(c[0].index == 0);
    CHECK(c[0].points == s.points);
    const DensityMap key = polyline_density(s.points, g, dp);
    for (const Candidate& k : c) {
        CHECK(k.key_stroke_id == 42);
        CHECK(k.key_stroke_index == 3);
        REQUIRE(k.points.size() == s.points.size());
        size_t on = 0;
        for (const Vec2& p : k.points) on += key.at(p) > 0;
        CHECK(double(on) >= 0.95 * double(k.points.size()));
    }
    // Perturbations differ from the key stroke.
    CHECK(c[1].points != s.points);
}

TEST_CASE("candidates are deterministic in the seed", "[synth][candidates]") {
    DensityParams dp;
    const GridSpec g = GridSpec::for_canvas(400, 400, dp);
    const Stroke s = test::arc_stroke(0, {200, 200}, 80, 0, 2.5, 60);
    CandidateParams cp;
    cp.max_ink_offset = PaperRules::max_ink_offset;  // perturbations to compare (the ink filter keeps none here)
    const auto a = generate_candidates({s, 0}, g, dp, cp, 7), b = generate_candidates({s, 0}, g, dp, cp, 7);
    const auto other = generate_candidates({s, 0}, g, dp, cp, 8);
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) CHECK(a[i].points == b[i].points);
    REQUIRE(a.size() >= 2);
    REQUIRE(other.size() >= 2);
    CHECK(other[1].points != a[1].points);
    // With the ink filter too: the same candidates for the same seed.
    const auto fa = generate_candidates({s, 0}, g, dp, {}, 7), fb = generate_candidates({s, 0}, g, dp, {}, 7);
    REQUIRE(fa.size() == fb.size());
    for (size_t i = 0; i < fa.size(); ++i) CHECK(fa[i].points == fb[i].points);
}

TEST_CASE("a narrow density kernel rejects candidates that leave the stroke", "[synth][candidates]") {
    DensityParams dp;
    dp.lattice_cell = 2;  // sigma 1.5 px: support 4.5 px
    const GridSpec g = GridSpec::for_canvas(400, 400, dp);
    const Stroke s = test::arc_stroke(0, {200, 200}, 120, 0, 4, 200);  // long, curved
    CandidateParams cp;
    cp.max_ink_offset = PaperRules::max_ink_offset;  // the density filter alone
    const auto c = generate_candidates({s, 0}, g, dp, cp, 99);
    CHECK(int(c.size()) < cp.per_stroke + 1);
    CHECK(c[0].points == s.points);  // the key stroke is always kept
}

TEST_CASE("the ink filter keeps candidates that lie on their key's ink", "[synth][candidates]") {
    DensityParams dp;
    const GridSpec g = GridSpec::for_canvas(400, 400, dp);
    // A rough bundle: five arcs of one circle, 0 to 2 px apart.
    std::vector<Stroke> key;
    for (int k = 0; k < 5; ++k) key.push_back(test::arc_stroke(k, {200, 200}, 100 + 0.5 * k, 0.3 * k, 0.3 * k + 1.5, 40));
    const SegmentIndex ink = key_ink_index(key);
    CandidateParams off;
    off.max_ink_offset = PaperRules::max_ink_offset;
    const auto all = generate_candidates({key[2], 2, &ink}, g, dp, off, 77);
    size_t loose = 0;  // perturbations further than 1 px from the ink, on average
    for (const Candidate& c : all) {
        double sum = 0;
        for (const Vec2& p : c.points) sum += ink.distance(p);
        loose += sum / double(c.points.size()) > 1.0;
    }
    REQUIRE(loose > 0);  // the paper's candidates leave the ink
    for (const double tau : {0.5, 1.0}) {
        CandidateParams cp;
        cp.max_ink_offset = tau;
        const auto kept = generate_candidates({key[2], 2, &ink}, g, dp, cp, 77);
        INFO("tau " << tau);
        CHECK(kept.front().points == key[2].points);  // the key stroke always stays
        CHECK(kept.size() < all.size());
        for (const Candidate& c : kept) {
            double sum = 0;
            for (const Vec2& p : c.points) sum += ink.distance(p);
            CHECK(c.ink_offset == Approx(sum / double(c.points.size())));
            CHECK(c.ink_offset <= tau);
            // The same perturbations as without the filter, fewer of them.
            const auto same = std::find_if(all.begin(), all.end(), [&](const Candidate& a) { return a.index == c.index; });
            REQUIRE(same != all.end());
            CHECK(same->points == c.points);
        }
    }
}

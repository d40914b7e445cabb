#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "metrics/density_error.h"
#include "synth/sample_interval.h"

using namespace ib;

namespace {

// Presence of every candidate over the frames of an interval.
std::map<std::pair<int, int>, std::vector<char>> presence(const std::vector<FrameSynthesis>& frames) {
    std::map<std::pair<int, int>, std::vector<char>> p;
    for (size_t f = 0; f < frames.size(); ++f)
        for (const CandidateRef& r : frames[f].refs) {
            auto& v = p[{int(r.side), r.index}];
            v.resize(frames.size(), 0);
            v[f] = 1;
        }
    for (auto& [k, v] : p) v.resize(frames.size(), 0);
    return p;
}

double length_of_side(const FrameSynthesis& f, KeySide side) {
    double L = 0;
    for (size_t i = 0; i < f.strokes.size(); ++i)
        if (f.refs[i].side == side) L += arc_length(f.strokes[i]);
    return L;
}

}  // namespace

TEST_CASE("synthesized frames meet L*, the length ratio and E_d < 0.05", "[synth][interval][sample]") {
    for (bool paper : {false, true})
    for (const char* name : {"01_style", "02_style_change", "03_thickness"})
    for (const Strategy& st : {Strategy{0, 0, 0, false}, Strategy{3, 3, 0.05, false}, Strategy{3, 3, 0, true}}) {
        const auto sample = test::load_sample_interval(name, st, paper);
        const auto frames = sample.run(24);
        REQUIRE(frames.size() == 24);
        for (size_t f = 0; f < frames.size(); ++f) {
            const FrameSynthesis& fr = frames[f];
            INFO((paper ? "paper rules " : "default rules ") << name << " strategy " << format_strategy(st) << " frame "
                                                               << f + 1 << " t " << fr.t);
            const double L = length_of_side(fr, KeySide::First) + length_of_side(fr, KeySide::Second);
            const double E_d = density_error(fr.target_integral, fr.strokes, sample.grid, sample.params.density);
            CHECK(E_d < 0.05);
            if (paper) {
                // Total length within one stroke of L*.
                CHECK(std::fabs(L - fr.L_star) <= fr.max_candidate_length);
                if (st.delta_a == 0) {
                    // Without kept strokes, L(Ŝ1) / L(Ŝ) follows (1-t) L(S1) / L* within one stroke.
                    CHECK(L >= fr.L_star);
                    const double target_first = (1 - fr.t) * fr.key_length[0] / fr.L_star * L;
                    CHECK(std::fabs(length_of_side(fr, KeySide::First) - target_first) <= fr.max_candidate_length);
                }
            } else {
                // The balanced budget: within half a stroke of L*, and each
                // key's share within one stroke of (1-t) L(S1), t L(S2),
                // plus the slack kept strokes have (10% of L*).
                CHECK(std::fabs(L - fr.L_star) <= 0.5 * fr.max_candidate_length);
                CHECK(std::fabs(length_of_side(fr, KeySide::First) - (1 - fr.t) * fr.key_length[0]) <=
                      fr.max_candidate_length + 0.1 * fr.L_star);
                // One candidate per key stroke.
                std::set<std::pair<int, int>> key_strokes;
                for (const CandidateRef& r : fr.refs) CHECK(key_strokes.insert({int(r.side), r.key_stroke}).second);
            }
        }
    }
}

TEST_CASE("every output stroke is a candidate of the interval, faded near the keys, or its β-perturbation",
          "[synth][interval][sample]") {
    const Strategy st{3, 3, 0.05, false};
    for (double fade : {0.0, 0.25}) {
        auto sample = test::load_sample_interval("01_style", st);
        sample.params.key_fade = fade;
        const auto frames = sample.run(12);
        size_t kept = 0, faded = 0;
        for (const FrameSynthesis& fr : frames) {
            // a = min(1, d / key_fade), d the time to the candidate's own key.
            auto amount = [&](KeySide side) {
                const double d = side == KeySide::First ? fr.t : 1 - fr.t;
                return fade > 0 ? std::min(1.0, d / fade) : 1.0;
            };
            for (size_t i = 0; i < fr.strokes.size(); ++i) {
                const CandidateRef r = fr.refs[i];
                const Candidate& c = sample.candidates[int(r.side)][size_t(r.index)];
                const Stroke& key = sample.strokes[int(r.side)][size_t(c.key_stroke_index)];
                const Stroke& s = fr.strokes[i];
                CHECK(s.from.key == int(r.side));
                CHECK(s.from.key_stroke == c.key_stroke_id);
                CHECK(s.from.candidate == c.index);
                REQUIRE(s.points.size() == c.points.size());
                const double a = amount(r.side);
                faded += a < 1;
                std::vector<Vec2> expected(c.points.size());
                for (size_t k = 0; k < c.points.size(); ++k) expected[k] = key.points[k] + a * (c.points[k] - key.points[k]);
                if (!fr.kept[i]) {
                    for (size_t k = 0; k < c.points.size(); ++k) {
                        CHECK(s.points[k].x == Approx(expected[k].x).margin(1e-9));  // identity warp
                        CHECK(s.points[k].y == Approx(expected[k].y).margin(1e-9));
                    }
                    continue;
                }
                ++kept;
                // (I + L)(x - x_m) + x_m with |L_ij| <= β.
                const size_t m = c.points.size() / 2;
                CHECK(s.points[m].x == Approx(expected[m].x).margin(1e-9));
                for (size_t k = 0; k < c.points.size(); ++k) {
                    const Vec2 d = expected[k] - expected[m];
                    const double bound = st.beta * (std::fabs(d.x) + std::fabs(d.y)) + 1e-9;
                    CHECK(std::fabs(s.points[k].x - expected[k].x) <= bound);
                    CHECK(std::fabs(s.points[k].y - expected[k].y) <= bound);
                }
            }
        }
        INFO("fade " << fade);
        CHECK(kept > 0);
        CHECK((faded > 0) == (fade > 0));
    }
}

TEST_CASE("Δa keeps appearing strokes, Δd keeps disappearing ones away", "[synth][interval][sample]") {
    for (int delta : {2, 3, 5}) {
        // Δa is the paper's guarantee; the balanced budget may let a kept
        // stroke go when its key already holds its share of L*.
        const Strategy st{delta, delta, 0.0, false};
        const auto sample = test::load_sample_interval("01_style", st, true);
        const auto frames = sample.run(24);
        const auto p = presence(frames);
        size_t runs_checked = 0, gaps_checked = 0;
        for (const auto& [ref, v] : p) {
            const int n = int(v.size());
            for (int f = 0; f < n; ++f) {
                if (!v[f] || (f > 0 && v[f - 1])) continue;
                int end = f;
                while (end + 1 < n && v[end + 1]) ++end;
                // A stroke appearing after the first frame lives at least Δa
                // frames, unless the interval ends first.
                if (f > 0 && end + 1 < n) {
                    CHECK(end - f + 1 >= delta);
                    ++runs_checked;
                }
                // After it disappears, it stays away at least Δd frames.
                if (end + 1 < n) {
                    int next = end + 1;
                    while (next < n && !v[next]) ++next;
                    if (next < n) {
                        CHECK(next - end - 1 >= delta);
                        ++gaps_checked;
                    }
                }
            }
        }
        INFO("delta " << delta);
        CHECK(runs_checked > 10);
        CHECK(gaps_checked > 0);
    }
}

TEST_CASE("{0,0,0} synthesizes every frame independently", "[synth][interval][sample]") {
    const auto sample = test::load_sample_interval("01_style", Strategy{0, 0, 0, false});
    const auto frames = sample.run(9);
    for (size_t f : {size_t(0), size_t(4), size_t(8)}) {
        const double t = frames[f].t;
        const IdentityWarp identity;
        const auto alone = synthesize_interval(sample.interval(identity), {t}, sample.params, 5);
        REQUIRE(alone.size() == 1);
        CHECK(alone[0].refs == frames[f].refs);
    }
}

TEST_CASE("a strategy with Δa carries strokes over; {0,0,0} flickers more", "[synth][interval][sample]") {
    auto flickers = [](const std::vector<FrameSynthesis>& frames) {
        // Reappearances after a gap of 1 or 2 frames (paper Sec. 4.1, k = 2, 3).
        size_t n = 0;
        for (const auto& [ref, v] : presence(frames))
            for (size_t f = 2; f < v.size(); ++f)
                if (v[f] && !v[f - 1] && (v[f - 2] || (f >= 3 && !v[f - 2] && v[f - 3]))) ++n;
        return n;
    };
    const auto none = test::load_sample_interval("01_style", Strategy{0, 0, 0, false}).run(24);
    const auto kept = test::load_sample_interval("01_style", Strategy{3, 3, 0.05, false}).run(24);
    CHECK(flickers(kept) == 0);
    CHECK(flickers(none) > 0);
}

TEST_CASE("synthesized thickness follows the thickness map", "[synth][interval]") {
    // Key 1 strokes 2 px wide, key 2 the same strokes 6 px wide.
    test::SampleInterval s;
    s.grid = GridSpec::for_canvas(400, 400, s.params.density);
    s.params.strategy = Strategy{0, 0, 0, false};
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 6; ++i) {
            Stroke st = test::line_stroke(i, {100, 190.0 + 4 * i}, {300, 192.0 + 4 * i}, 50, k == 0 ? 2.0 : 6.0);
            s.strokes[k].push_back(st);
            s.candidates[k].push_back({i, i, 0, st.points});
        }
    s.params.rule.budget = LengthBudget::Balanced;  // A* alone
    s.params.ink_diagnostics = true;
    const auto frames = s.run(3);  // t = 1/4, 1/2, 3/4
    for (const FrameSynthesis& f : frames) {
        const double expected = 2 + 4 * f.t;
        REQUIRE(!f.strokes.empty());
        for (const Stroke& st : f.strokes) CHECK(st.width(st.size() / 2) == Approx(expected).epsilon(1e-6));
    }
    // The ink budget: key 2's 6-px strokes 4 px apart overlap, so the keys'
    // interpolated ink is less than the middle frame's 4-px strokes render;
    // one factor thins every stroke of a frame towards the keys' ink, by 10%
    // at most (docs/method.md, "The ink budget").
    s.params.rule.budget = LengthBudget::Ink;
    const auto matched = s.run(3);
    REQUIRE(matched.size() == frames.size());
    double thinnest = 1;
    for (size_t i = 0; i < matched.size(); ++i) {
        const FrameSynthesis& f = matched[i];
        REQUIRE(f.strokes.size() == frames[i].strokes.size());
        const double factor = f.strokes[0].thickness / frames[i].strokes[0].thickness;
        CHECK(factor <= 1);
        CHECK(factor >= 1 / 1.1 - 1e-12);
        thinnest = std::min(thinnest, factor);
        for (size_t k = 0; k < f.strokes.size(); ++k) {
            CHECK(f.strokes[k].points == frames[i].strokes[k].points);
            CHECK(f.strokes[k].thickness == Approx(factor * frames[i].strokes[k].thickness).epsilon(1e-12));
        }
        if (frames[i].ink_ratio > 1.05) CHECK(f.ink_ratio < frames[i].ink_ratio);  // thinned towards the keys
        if (std::fabs(frames[i].ink_ratio - 1) < 0.02) CHECK(factor == 1);           // within the slack: as drawn
    }
    CHECK(thinnest < 0.95);
}

TEST_CASE("frames prepared ahead on a second thread are the same frames", "[synth][interval][sample]") {
    // Two threads: warp, D* and the key-coverage diagnostic of neighbouring
    // frames run beside the selection; every figure of every frame must be
    // bit-identical to one thread's.
    for (const char* sample : {"01_style", "04_moving"}) {
        const test::SampleInterval s = test::load_sample_interval(sample, Strategy{3, 3, 0.05, false});
        const std::vector<FrameSynthesis> one = s.run(9, 5, 1), two = s.run(9, 5, 2);
        REQUIRE(one.size() == two.size());
        for (size_t f = 0; f < one.size(); ++f) {
            INFO(sample << " frame " << f);
            CHECK(one[f].refs == two[f].refs);
            CHECK(one[f].kept == two[f].kept);
            REQUIRE(one[f].strokes.size() == two[f].strokes.size());
            for (size_t i = 0; i < one[f].strokes.size(); ++i) {
                CHECK(one[f].strokes[i].points == two[f].strokes[i].points);
                CHECK(one[f].strokes[i].pressure == two[f].strokes[i].pressure);
                CHECK(one[f].strokes[i].thickness == two[f].strokes[i].thickness);
            }
            CHECK(one[f].flow == two[f].flow);
            CHECK(one[f].target_integral == two[f].target_integral);
            CHECK(one[f].L_star == two[f].L_star);
            CHECK(one[f].key_coverage == two[f].key_coverage);
            CHECK(one[f].part_coverage == two[f].part_coverage);
            CHECK(one[f].key_median_length == two[f].key_median_length);
            CHECK(one[f].median_length == two[f].median_length);
        }
    }
}

// Tight inbetweens (docs/method.md, "Tight inbetweens"): on two-key rough
// drawings of known curves, every inbetween's ink lies about as close to the
// curves as its keys' ink does, no feature is lost, and the looseness
// diagnostic ranks frames as the distance to the true curve does.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "app/sequence.h"
#include "core/rng.h"
#include "geom/ink.h"
#include "support.h"

using namespace ib;

namespace {

using Curve = std::function<Vec2(double)>;  // u in [0, 1]

struct Sketch {
    Curve curve;
    bool closed = true;
    int strokes = 1;       // rough strokes along it
    double length = 90;    // mean stroke length, px
    double offset = 3;     // spread of a stroke's normal offset, px
    double wobble = 1.5;   // amplitude of its slow wobble, px
};

std::vector<Vec2> sampled(const Curve& c, int n = 2000) {
    std::vector<Vec2> p;
    for (int i = 0; i <= n; ++i) p.push_back(c(double(i) / n));
    return p;
}

// Rough strokes along a curve, as roughgen draws them: starts stratified
// along it, each stroke offset along the normal and wobbling.
void draw(const Sketch& s, uint64_t seed, Layer& layer) {
    const std::vector<Vec2> base = sampled(s.curve);
    const std::vector<double> arc = cumulative_length(base);
    const double total = arc.back();
    auto at = [&](double a, Vec2& normal) {
        a = s.closed ? std::fmod(std::fmod(a, total) + total, total) : std::clamp(a, 0.0, total);
        size_t i = size_t(std::upper_bound(arc.begin(), arc.end(), a) - arc.begin());
        i = std::clamp<size_t>(i, 1, base.size() - 1);
        const Vec2 d = base[i] - base[i - 1];
        const double len = std::max(1e-12, glm::length(d));
        normal = Vec2(-d.y, d.x) / len;
        return base[i - 1] + (a - arc[i - 1]) / len * d;
    };
    Rng rng(seed);
    for (int k = 0; k < s.strokes; ++k) {
        const double L = s.strokes == 1 ? std::min(s.length, total) : s.length * rng.uniform(0.6, 1.4);
        const double slot = (k + rng.uniform()) / s.strokes;
        const double start = s.closed ? slot * total : slot * (total - L);
        const double off = s.offset * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5) * 2;
        const double phase = rng.uniform(0, 2 * M_PI);
        Stroke st;
        st.id = int(layer.strokes.size());
        st.thickness = 2;
        const int n = std::max(3, int(std::ceil(L / 4)) + 1);
        for (int i = 0; i < n; ++i) {
            const double u = double(i) / (n - 1);
            Vec2 normal;
            const Vec2 p = at(start + u * L, normal);
            st.points.push_back(p + normal * (off + s.wobble * std::sin(2 * M_PI * u + phase)));
            st.pressure.push_back(0.3 + 0.7 * std::sin(M_PI * u));
        }
        layer.strokes.push_back(std::move(st));
    }
}

struct TrueScene {
    std::string name;
    std::vector<Sketch> parts;  // each a feature that must stay
};

Curve circle(Vec2 c, double r) {
    return [=](double u) { return c + r * Vec2(std::cos(2 * M_PI * u), std::sin(2 * M_PI * u)); };
}

std::vector<TrueScene> true_scenes() {
    Sketch tight{circle({256, 256}, 150), true, 14, 90, 1.0, 0.5};
    Sketch blob{[](double u) {
                    const double a = 2 * M_PI * u;
                    const double r = 150 * (1 + 0.08 * std::cos(3 * a + 1) + 0.05 * std::cos(5 * a + 2));
                    return Vec2(256, 256) + r * Vec2(std::cos(a), std::sin(a));
                },
                true, 26, 90, 3.0, 1.5};
    Sketch outline{circle({256, 256}, 170), true, 27, 100, 3.0, 1.5};
    Sketch eye_l{circle({200, 210}, 18), true, 1, 110, 1.0, 0.5};
    Sketch eye_r{circle({312, 210}, 18), true, 1, 110, 1.0, 0.5};
    Sketch mouth{[](double u) { return Vec2(196 + 120 * u, 320 + 20 * (1 - (2 * u - 1) * (2 * u - 1))); }, false, 1, 120,
                 1.0, 0.5};
    return {{"tight circle", {tight}}, {"blob", {blob}}, {"face", {outline, eye_l, eye_r, mouth}}};
}

Scene two_key_scene(const TrueScene& s) {
    SceneSpec spec;
    for (int k = 0; k < 2; ++k) {
        Drawing d;
        d.width = d.height = 512;
        d.layers.emplace_back();
        for (size_t p = 0; p < s.parts.size(); ++p) draw(s.parts[p], hash_key({uint64_t(k), p, 0x7469u}), d.layers[0]);
        spec.keys.push_back(std::move(d));
        spec.key_paths.push_back(s.name + " key " + std::to_string(k + 1));
    }
    spec.key_frames = evenly_spaced_frames(2, 9);
    Warnings w;
    return assemble_scene(spec, w);
}

double distance_to(const std::vector<Stroke>& strokes, const SegmentIndex& truth) {
    std::vector<const std::vector<Vec2>*> lines;
    for (const Stroke& s : strokes) lines.push_back(&s.points);
    return mean_ink_distance(lines, truth);
}

struct Measured {
    std::vector<double> truth_ratio;  // per inbetween: its distance to the curves over the keys' (interpolated by t)
    std::vector<double> looseness;
    double min_feature_coverage = 1;  // least share of a feature's curve within 8 px of a frame's ink
};

Measured measure(const TrueScene& ts, Scene scene, double ink_offset, double consensus = 0) {
    scene.params.candidates.max_ink_offset = ink_offset;
    scene.params.rule.consensus = consensus;
    std::vector<std::vector<Vec2>> curves;
    for (const Sketch& s : ts.parts) curves.push_back(sampled(s.curve));
    std::vector<const std::vector<Vec2>*> lines;
    for (const auto& c : curves) lines.push_back(&c);
    const SegmentIndex truth(lines, 32, 4);
    Warnings w;
    RunRequest o;
    o.metrics = true;
    o.threads = 2;
    const SequenceResult r = run_sequence(scene, o);
    const double key_distance[2] = {distance_to(r.frames.front().drawing.layers[0].strokes, truth),
                                    distance_to(r.frames.back().drawing.layers[0].strokes, truth)};
    Measured m;
    for (const OutputFrame& f : r.frames) {
        const LayerFrame& lf = f.layers[0];
        if (lf.state != LayerState::Inbetween) continue;
        const double t = lf.synthesis.t;
        const std::vector<Stroke>& strokes = f.drawing.layers[0].strokes;
        m.truth_ratio.push_back(distance_to(strokes, truth) / ((1 - t) * key_distance[0] + t * key_distance[1]));
        m.looseness.push_back(lf.synthesis.looseness);
        std::vector<const std::vector<Vec2>*> ink;
        for (const Stroke& s : strokes) ink.push_back(&s.points);
        const SegmentIndex near(ink, kCoverageRadius);
        for (const auto& c : curves) {
            const double on = double(std::count_if(c.begin(), c.end(), [&](const Vec2& p) { return near.near(p); }));
            m.min_feature_coverage = std::min(m.min_feature_coverage, on / double(c.size()));
        }
    }
    return m;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

std::vector<double> ranks(const std::vector<double>& v) {
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (size_t k = 0; k < order.size(); ++k) r[order[k]] = double(k);
    return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
    const std::vector<double> ra = ranks(a), rb = ranks(b);
    const double ma = mean(ra), mb = mean(rb);
    double cov = 0, va = 0, vb = 0;
    for (size_t i = 0; i < ra.size(); ++i) {
        cov += (ra[i] - ma) * (rb[i] - mb);
        va += (ra[i] - ma) * (ra[i] - ma);
        vb += (rb[i] - mb) * (rb[i] - mb);
    }
    return cov / std::sqrt(va * vb);
}

}  // namespace

TEST_CASE("inbetweens lie as close to the true curves as their keys, every feature kept", "[app][tightness]") {
    for (const TrueScene& ts : true_scenes()) {
        const Scene scene = two_key_scene(ts);
        const Measured tight = measure(ts, scene, CandidateParams{}.max_ink_offset);
        const Measured paper = measure(ts, scene, PaperRules::max_ink_offset);
        const Measured consensus = measure(ts, scene, CandidateParams{}.max_ink_offset, 4.0);
        INFO(ts.name);
        for (size_t f = 0; f < tight.truth_ratio.size(); ++f) {
            INFO("inbetween " << f + 1);
            CHECK(tight.truth_ratio[f] <= 1.15);
        }
        CHECK(tight.min_feature_coverage >= 0.9);
        // Ranking key strokes by the other key's ink (--consensus 4) keeps
        // every feature and the frames at least as close to the curves.
        CHECK(consensus.min_feature_coverage >= 0.9);
        CHECK(*std::max_element(consensus.truth_ratio.begin(), consensus.truth_ratio.end()) <= 1.15);
        // The paper's candidates (no ink filter) are looser on average.
        CHECK(mean(paper.truth_ratio) > mean(tight.truth_ratio) + 0.05);
        std::printf("%-13s distance to the curve / keys': ink filter %.3f mean, %.3f max; with consensus %.3f, %.3f; "
                    "paper's candidates %.3f mean\n",
                    ts.name.c_str(), mean(tight.truth_ratio),
                    *std::max_element(tight.truth_ratio.begin(), tight.truth_ratio.end()), mean(consensus.truth_ratio),
                    *std::max_element(consensus.truth_ratio.begin(), consensus.truth_ratio.end()), mean(paper.truth_ratio));
    }
}

TEST_CASE("the ink budget brings every inbetween's ink to its keys', moving no stroke", "[app][tightness][metrics]") {
    for (const TrueScene& ts : true_scenes()) {
        Scene scene = two_key_scene(ts);
        Warnings w;
        RunRequest o;
        o.metrics = true;
        scene.params.rule.budget = LengthBudget::Balanced;
        const SequenceResult balanced = run_sequence(scene, o);
        scene.params.rule.budget = LengthBudget::Ink;
        const SequenceResult ink = run_sequence(scene, o);
        INFO(ts.name);
        REQUIRE(ink.frames.size() == balanced.frames.size());
        double worst_balanced = 0, worst_ink = 0;
        for (size_t f = 0; f < ink.frames.size(); ++f) {
            const LayerFrame& a = balanced.frames[f].layers[0];
            const LayerFrame& b = ink.frames[f].layers[0];
            if (b.state != LayerState::Inbetween) continue;
            INFO("frame " << f);
            const std::vector<Stroke>& sa = balanced.frames[f].drawing.layers[0].strokes;
            const std::vector<Stroke>& sb = ink.frames[f].drawing.layers[0].strokes;
            REQUIRE(sa.size() == sb.size());
            // The same strokes, one width factor for the frame (one part).
            const double factor = sb[0].thickness / sa[0].thickness;
            for (size_t i = 0; i < sa.size(); ++i) {
                CHECK(sb[i].points == sa[i].points);
                CHECK(sb[i].pressure == sa[i].pressure);
                CHECK(sb[i].thickness == Approx(factor * sa[i].thickness).epsilon(1e-12));
            }
            CHECK(std::fabs(b.synthesis.ink_ratio - 1) <= 0.05);
            worst_balanced = std::max(worst_balanced, std::fabs(a.synthesis.ink_ratio - 1));
            worst_ink = std::max(worst_ink, std::fabs(b.synthesis.ink_ratio - 1));
        }
        CHECK(worst_ink <= worst_balanced);
        std::printf("%-13s |ink ratio - 1| at most: balanced budget %.3f, ink budget %.3f\n", ts.name.c_str(),
                    worst_balanced, worst_ink);
    }
}

TEST_CASE("looseness ranks frames as the distance to the true curve does", "[app][tightness][metrics]") {
    for (const TrueScene& ts : true_scenes()) {
        const Scene scene = two_key_scene(ts);
        std::vector<double> looseness, truth, mean_looseness, mean_truth;
        for (const double tau : {PaperRules::max_ink_offset, 2.0, 1.0, 0.5}) {
            const Measured m = measure(ts, scene, tau);
            looseness.insert(looseness.end(), m.looseness.begin(), m.looseness.end());
            truth.insert(truth.end(), m.truth_ratio.begin(), m.truth_ratio.end());
            mean_looseness.push_back(mean(m.looseness));
            mean_truth.push_back(mean(m.truth_ratio));
        }
        INFO(ts.name);
        const double rho = spearman(looseness, truth);
        CHECK(rho >= 0.6);  // measured 0.69 (blob) to 0.92; the rest is which key strokes a frame holds
        // Looser rules, looser frames, by both measures.
        CHECK(ranks(mean_looseness) == ranks(mean_truth));
        std::printf("%-13s Spearman(looseness, distance to the curve) over %zu frames: %.3f\n", ts.name.c_str(),
                    truth.size(), rho);
    }
}

// Parity of the GL backend with the CPU reference (built only with GL).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "app/sequence.h"
#include "density/gl/gl_density.h"
#include "gl/context.h"
#include "synth/sample_interval.h"

using namespace ib;

namespace {

double relative_l1(const DensityMap& a, const DensityMap& b) {
    double diff = 0, norm = 0;
    for (size_t c = 0; c < a.value.size(); ++c) {
        diff += std::fabs(a.value[c] - b.value[c]);
        norm += std::fabs(a.value[c]);
    }
    return norm > 0 ? diff / norm : diff;
}

}  // namespace

TEST_CASE("GL maps match the CPU maps (relative L1 < 1e-3)", "[density][gl]") {
    auto ctx = gl::create_context(gl::ContextKind::Auto);
    for (const char* name : {"01_style", "03_thickness", "06_table2"}) {
        const auto sample = test::load_sample_interval(name, Strategy{0, 0, 0, false});
        CpuDensityEngine cpu(sample.grid, sample.params.density);
        GlDensityEngine gpu(*ctx, sample.grid, sample.params.density);
        // D* and A* at t = 0.4, then one stroke subtracted.
        for (int k = 0; k < 2; ++k)
            for (const Stroke& s : sample.strokes[k]) {
                cpu.stamp(s.points, k == 0 ? 0.6 : 0.4, s.thickness);
                gpu.stamp(s.points, k == 0 ? 0.6 : 0.4, s.thickness);
            }
        DensityMap dc, ac, dg, ag;
        cpu.read(dc, ac);
        gpu.read(dg, ag);
        INFO(name);
        CHECK(relative_l1(dc, dg) < 1e-3);
        CHECK(relative_l1(ac, ag) < 1e-3);
        // A single stroke's density D_S.
        CpuDensityEngine one_cpu(sample.grid, sample.params.density);
        GlDensityEngine one_gpu(*ctx, sample.grid, sample.params.density);
        one_cpu.stamp(sample.strokes[0][3].points, 1.0, 0.0);
        one_gpu.stamp(sample.strokes[0][3].points, 1.0, 0.0);
        one_cpu.read(dc, ac);
        one_gpu.read(dg, ag);
        CHECK(relative_l1(dc, dg) < 1e-3);
        // Covered densities of every candidate, before and after subtractions.
        std::vector<const std::vector<Vec2>*> pts;
        for (int k = 0; k < 2; ++k)
            for (const Candidate& c : sample.candidates[k]) pts.push_back(&c.points);
        std::vector<char> eligible(pts.size(), 1);
        eligible[1] = 0;
        auto cc = cpu.coverage(pts, eligible), cg = gpu.coverage(pts, eligible);
        for (int round = 0; round < 2; ++round) {
            const auto& a = cc->covered();
            const auto& b = cg->covered();
            const double cmax = *std::max_element(a.begin(), a.end());
            // float32 on the GL side: relative to the largest C, candidates agree to 1e-5 on
            // average, 5e-3 at worst (a point on a cell edge can land in the neighbouring cell).
            double worst = 0, mean = 0;
            for (size_t i = 0; i < a.size(); ++i) {
                const double e = std::fabs(a[i] - b[i]) / cmax;
                worst = std::max(worst, e);
                mean += e;
            }
            mean /= double(a.size());
            INFO("round " << round << " worst " << worst << " mean " << mean);
            CHECK(worst < 5e-3);
            CHECK(mean < 1e-5);
            CHECK(b[1] == 0);
            for (size_t s = 0; s < 5; ++s) {
                cc->subtract(*pts[10 * s]);
                cg->subtract(*pts[10 * s]);
            }
        }
    }
}

TEST_CASE("GL and CPU backends pick the same strokes (>= 99%)", "[density][gl][samples]") {
    auto ctx = gl::create_context(gl::ContextKind::Auto);
    size_t picks = 0, same = 0;
    for (const char* name : {"01_style", "02_style_change", "03_thickness", "06_table2"})
        for (const Selection selection : {Selection::Exact, Selection::Batched}) {
            // {0,0,0}: every frame starts from the same state on both backends.
            auto sample = test::load_sample_interval(name, Strategy{0, 0, 0, false});
            sample.params.selection = selection;
            sample.params = resolve(sample.params);
            const auto cpu = sample.run(24);
            GlDensityEngine engine(*ctx, sample.grid, sample.params.density);
            const IdentityWarp identity;
            std::vector<double> times;
            for (int f = 1; f <= 24; ++f) times.push_back(f / 25.0);
            const auto gpu = synthesize_interval(sample.interval(identity), times, sample.params, 5, {&engine, 1, nullptr});
            for (size_t f = 0; f < cpu.size(); ++f) {
                // The same strokes: the picks of one backend found among the other's.
                std::vector<std::pair<int, int>> a, b;
                for (const CandidateRef& r : cpu[f].refs) a.emplace_back(int(r.side), r.index);
                for (const CandidateRef& r : gpu[f].refs) b.emplace_back(int(r.side), r.index);
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                std::vector<std::pair<int, int>> common;
                std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
                picks += std::max(a.size(), b.size());
                same += common.size();
            }
        }
    const double share = double(same) / double(picks);
    std::printf("GL vs CPU: %zu of %zu picks the same (%.2f%%)\n", same, picks, 100 * share);
    // Measured: 8021 of 8053 (99.6%): float32 against double flips near-ties
    // between candidates that lie on the same ink (docs/performance.md).
    CHECK(share >= 0.99);
}

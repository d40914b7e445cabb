// The paper's findings on temporal strategies (Sec. 4.4), on the bundled samples.
#include <catch2/catch.hpp>

#include <map>

#include "app/evaluate.h"
#include "app/scene.h"
#include "app/scene_file.h"
#include "core/error.h"
#include "support.h"

using namespace ib;

namespace {

struct Means {
    double E_f = 0, E_p = 0, E_s = 0, E_m = 0, E_d_max = 0, E_p_sd = 0;
};

Means means(const PlotSeries& s) {
    Means m;
    std::vector<double> ep;
    for (const MetricsRow& r : s.rows) {
        m.E_f += r.E_f;
        m.E_s += r.E_s;
        m.E_m += r.E_m;
        m.E_d_max = std::max(m.E_d_max, r.E_d);
        if (r.frame > s.rows.front().frame) ep.push_back(r.E_p);  // the first inbetween always pops
    }
    const double n = double(s.rows.size());
    m.E_f /= n;
    m.E_s /= n;
    m.E_m /= n;
    double mean = 0;
    for (double x : ep) mean += x;
    mean /= double(ep.size());
    for (double x : ep) m.E_p_sd += (x - mean) * (x - mean);
    m.E_p_sd = std::sqrt(m.E_p_sd / double(ep.size()));
    m.E_p = mean;
    return m;
}

}  // namespace

TEST_CASE("strategy evaluation reproduces the paper's findings on the samples", "[app][evaluate][samples]") {
    const auto strategies = parse_strategy_list("0,0,0;3,3,0;3,3,0,sync;3,3,0.05;3,3,0.2;crossfade");
    double sum_f_none = 0, sum_f_kept = 0;
    int flickering = 0;
    for (const char* name : {"01_style", "02_style_change", "03_thickness", "04_moving"}) {
        Warnings w;
        Scene scene = load_scene_file(test::source_path(std::string("samples/") + name + "/scene.json"), w);
        // The paper's findings, on the paper's method (--paper).
        use_paper_rules(scene.params);
        RunRequest o;
        o.threads = 2;
        std::map<std::string, Means> m;
        std::map<std::string, size_t> rows;
        for (const PlotSeries& s : evaluate_strategies(scene, strategies, o)) {
            m[s.label] = means(s);
            rows[s.label] = s.rows.size();
        }
        INFO(name);
        CHECK(rows["crossfade"] == rows["{0,0,0}"]);
        // E_d < 0.05 on every synthesized frame, whatever the strategy...
        for (const char* s : {"{0,0,0}", "{3,3,0}", "{3,3,0,sync}", "{3,3,0.05}", "{3,3,0.2}"}) CHECK(m[s].E_d_max < 0.05);
        // ... while cross-fading draws both keys: E_d near 1.
        CHECK(m["crossfade"].E_d_max > 0.5);
        // Flickering: {0,0,0} much higher than {3,3,β} wherever it flickers at all.
        if (m["{0,0,0}"].E_f > 0.01) {
            ++flickering;
            CHECK(m["{0,0,0}"].E_f > 1.5 * m["{3,3,0.05}"].E_f);
        }
        sum_f_none += m["{0,0,0}"].E_f;
        sum_f_kept += m["{3,3,0.05}"].E_f;
        // Synchronized lifetimes make popping come in bursts (spread of E_p
        // over the frames, averaged over three seeds).
        double sd_sync = 0, sd_desync = 0;
        for (uint64_t seed : {1, 2, 3}) {
            Scene s2 = scene;
            s2.seed = seed;
            const auto pair = evaluate_strategies(s2, parse_strategy_list("3,3,0;3,3,0,sync"), o);
            sd_desync += means(pair[0]).E_p_sd;
            sd_sync += means(pair[1]).E_p_sd;
        }
        CHECK(sd_sync > sd_desync);
        // Raising β breaks the smoothness of kept strokes and adds motion incoherence.
        CHECK(m["{3,3,0.2}"].E_s < m["{3,3,0}"].E_s);
        CHECK(m["{3,3,0.2}"].E_m > m["{3,3,0}"].E_m);
    }
    CHECK(flickering >= 1);  // the per-scene flicker check above ran somewhere
    CHECK(sum_f_none > 2 * sum_f_kept);
}

TEST_CASE("strategy lists parse", "[app][evaluate]") {
    const auto s = parse_strategy_list("0,0,0; 3,3,0.05,sync ;crossfade");
    REQUIRE(s.size() == 3);
    CHECK(s[1].strategy == Strategy{3, 3, 0.05, true});
    CHECK(s[2].crossfade);
    CHECK_THROWS_AS(parse_strategy_list("3,3"), Error);
    CHECK_THROWS_AS(parse_strategy_list(";"), Error);
}

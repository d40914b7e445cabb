#include <catch2/catch.hpp>

#include <tinyxml2.h>

#include "metrics/plot.h"

using namespace ib;

TEST_CASE("the metrics plot is one deterministic SVG with a panel per metric and a line per series",
          "[metrics][plot]") {
    std::vector<PlotSeries> series(2);
    for (int s = 0; s < 2; ++s) {
        series[size_t(s)].label = s ? "{3,3,0.05}" : "crossfade & <baseline>";
        for (long f = 1; f <= 5; ++f) {
            MetricsRow r;
            r.frame = f;
            r.E_f = 0.1 * double(f) * (s + 1);
            r.E_d = 0.01 * double(f);
            series[size_t(s)].rows.push_back(r);
        }
    }
    const std::string svg = metrics_plot_svg(series, "walk");
    CHECK(svg == metrics_plot_svg(series, "walk"));
    tinyxml2::XMLDocument doc;
    REQUIRE(doc.Parse(svg.c_str()) == tinyxml2::XML_SUCCESS);
    CHECK(std::string(doc.RootElement()->Name()) == "svg");
    CHECK(svg.find("crossfade &amp; &lt;baseline&gt;") != std::string::npos);  // labels escaped
    for (const char* panel : {"E_f", "E_p", "E_s", "E_m", "E_d"}) CHECK(svg.find(panel) != std::string::npos);
    CHECK(svg != metrics_plot_svg({series[0]}, "walk"));
}

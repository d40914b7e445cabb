// What `check` reports: its summary line, a JUnit XML report for CI and the
// review page (docs/check.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/check.h"
#include "app/check_bounds.h"

namespace ib {

struct Scene;

// "check: 26 frames, 24 identical, 2 within tolerance, 0 differ; bounds ok".
std::string check_summary(const FolderCheck& folders, const std::vector<BoundCheck>& bounds);

// JUnit XML (the schema GitLab, Jenkins and GitHub test reporters read): a
// suite "frames" with one test case per file and a suite "bounds" with one
// per bound; differences are failures carrying the numbers.
std::string check_junit_xml(const FolderCheck& folders, const std::vector<BoundCheck>& bounds);

// The check as a flipbook page (app/flipbook.h): every frame SVG of either
// folder in frame order (the run's in scene.output.directory), approved and
// new, its verdict, the scene's keys marked, and the run's metrics with the bounds.
// With `pngs`, a frame whose PNG differs from the approved one (beyond
// identical bytes) also shows the difference's heat map (difference_heat_map).
// The run's metrics rows and the bounds they were checked against.
struct ReportMetrics {
    const std::vector<MetricsRow>& rows;
    const MetricsBounds& bounds;
};
struct ReportPngs {
    PngReader read;                                   // null: no heat maps
    std::function<std::string(const Image&)> encode;  // PNG bytes
    int pixel_level = CheckTolerance{}.pixel_level;
};
std::string check_report_html(const FolderCheck& folders, const std::string& approved_dir, const Scene& scene,
                              const ReportMetrics& metrics, const std::string& summary, const ReportPngs& pngs = {});

}  // namespace ib

// `inbetween check`: a run's files against approved ("golden") ones, as a
// studio's CI asks after a change of tool, options or pipeline (docs/check.md).
// Identical bytes pass at once; frames that differ are compared as drawings
// (strokes in order: count, geometry within a tolerance in px, width,
// colour), PNGs by pixels, the metrics CSV by cell with a relative
// tolerance. Bounds on the run's metrics (the bundled samples' bounds.json
// is the model) are checked apart.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "metrics/report.h"
#include "render/image.h"

namespace ib {

struct Scene;

struct CheckTolerance {
    double geometry = 0.5;       // px a stroke's points may move
    double width = 0.01;         // relative change of a stroke's width
    double metrics = 1e-6;       // relative change of a metrics cell (of max(1, |a|, |b|))
    int pixel_level = 16;        // per channel, 0-255
    double pixel_share = 0.002;  // share of pixels allowed beyond pixel_level
};

enum class Verdict { Identical, WithinTolerance, Differs };

struct FileCheck {
    std::string name;  // file name in both folders
    Verdict verdict = Verdict::Identical;
    std::string detail;  // what differs, with the numbers (empty when identical)
};

struct FolderCheck {
    std::vector<FileCheck> files;      // in both folders, by name
    std::vector<std::string> missing;  // approved, not made by the run
    std::vector<std::string> extra;    // made by the run, not approved
    size_t not_compared = 0;           // made by the run, not approved, with `partial`
    size_t count(Verdict v) const;
    bool ok() const;  // nothing differs, missing or extra
};

// Reads a PNG as RGBA (render/image_codec); null: PNGs compare by bytes only.
using PngReader = std::function<Image(const std::string& path)>;

// One file of both folders, by its extension (.svg, .json: drawings; .png;
// .csv: metrics; others by bytes). An approved file that does not read as
// its kind is an Input error naming it.
FileCheck compare_file(const std::string& name, const std::string& approved, const std::string& made,
                       const CheckTolerance& tolerance, const PngReader& read_png);

// Every regular, non-hidden file of the two folders. With `partial` the
// approved folder holds a selection of the run's files: the others are not
// compared (not_compared), instead of being "extra". A missing or
// unreadable approved folder is an Input error.
FolderCheck compare_folders(const std::string& approved_dir, const std::string& made_dir,
                            const CheckTolerance& tolerance, const PngReader& read_png, bool partial = false);

// Bounds on a run's metrics (a bounds file: docs/check.md); absent members
// are not checked.
struct MetricsBounds {
    std::optional<long> frames, inbetween_rows, key_rows;
    std::optional<long> review_max;  // the most frames the review may flag (docs/metrics.md, "Review")
    std::optional<double> E_d_max, E_f_mean_max, key_coverage_min, part_coverage_min;
    std::optional<std::pair<double, double>> ink_ratio_range;
};
MetricsBounds parse_metrics_bounds(const std::string& text, const std::string& path);

struct BoundCheck {
    std::string name;    // e.g. "E_d_max"
    bool ok = true;
    std::string detail;  // the run's value against the bound
};
std::vector<BoundCheck> check_bounds(const MetricsBounds& bounds, const std::vector<MetricsRow>& rows,
                                     size_t frame_count);

// "check: 26 frames, 24 identical, 2 within tolerance, 0 differ; bounds ok".
std::string check_summary(const FolderCheck& folders, const std::vector<BoundCheck>& bounds);

// JUnit XML (the schema GitLab, Jenkins and GitHub test reporters read): a
// suite "frames" with one test case per file and a suite "bounds" with one
// per bound; differences are failures carrying the numbers.
std::string check_junit_xml(const FolderCheck& folders, const std::vector<BoundCheck>& bounds);

// The check as a flipbook page (app/flipbook.h): every frame SVG of either
// folder in frame order (the run's in scene.output.directory), approved and
// new, its verdict, the scene's keys marked, and the run's metrics with the bounds.
std::string check_report_html(const FolderCheck& folders, const std::string& approved_dir, const Scene& scene,
                              const std::vector<MetricsRow>& rows, const MetricsBounds& bounds,
                              const std::string& summary);

// Replaces `dir` with a folder holding exactly `files` (name, content): the
// new folder is written beside it, then swapped in with one rename
// (renameat2 RENAME_EXCHANGE), so a failure or a kill leaves the old one.
void replace_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace ib

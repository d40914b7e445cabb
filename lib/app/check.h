// `inbetween check`: a run's files against approved ("golden") ones, as a
// studio's CI asks after a change of tool, options or pipeline (docs/check.md).
// Identical bytes pass at once; frames that differ are compared as drawings
// the way a person sees them (stroke counts, colours and widths, and
// nearest-ink distances both ways within a tolerance in px, whatever the
// strokes' order), PNGs by pixels, the metrics CSV by cell with a relative
// tolerance. Bounds on the run's metrics: app/check_bounds.h; the JUnit
// report and the review page: app/check_report.h.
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

// Where two PNGs of one size differ, for a person: the approved image
// faded to a light grey, pixels that differ by up to `pixel_level` (per
// channel) in orange, those beyond it in red, brighter the more they differ.
Image difference_heat_map(const Image& approved, const Image& made, int pixel_level);

// The rows of a metrics report CSV (docs/metrics.md) as far as `check`'s
// page plots them: frame, kind, E_d, E_f, key_coverage and ink_ratio;
// cells that are not numbers read as NaN.
std::vector<MetricsRow> metrics_rows_of_csv(const std::string& text);

}  // namespace ib

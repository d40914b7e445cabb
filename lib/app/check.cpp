#include "app/check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "core/number_format.h"
#include "core/text.h"
#include "geom/proximity.h"
#include "geom/resample.h"
#include "io/drawing_file.h"
#include "io/text_file.h"

namespace ib {

namespace fs = std::filesystem;

size_t FolderCheck::count(Verdict v) const {
    return size_t(std::count_if(files.begin(), files.end(), [v](const FileCheck& f) { return f.verdict == v; }));
}

bool FolderCheck::ok() const { return missing.empty() && extra.empty() && count(Verdict::Differs) == 0; }

namespace {

std::string px(double v) { return format_fixed(v, 2) + " px"; }

// How far one layer's ink lies from another's, as a person sees it: the
// nearest-ink distance of points every half pixel or less along either
// drawing's centre lines to the other's, weighted by the arc length each
// stands for, whatever order or direction the strokes are in.
struct InkDistance {
    double max = 0;           // px (capped at kInkSearch)
    double beyond_share = 0;  // share of both drawings' ink further than the tolerance
};

constexpr double kInkSearch = 256;  // px: a distance further than this reads as "over 256 px"
constexpr double kInkStep = 0.5;    // px between the points measured along a centre line, at most

InkDistance ink_distance(const std::vector<Stroke>& want, const std::vector<Stroke>& got, double tolerance) {
    InkDistance d;
    double length = 0, beyond = 0;
    const auto one_way = [&](const std::vector<Stroke>& from, const std::vector<Stroke>& to) {
        std::vector<const std::vector<Vec2>*> lines;
        for (const Stroke& s : to) lines.push_back(&s.points);
        const SegmentIndex other(lines, kInkSearch, 4.0);
        std::vector<WeightedPoint> samples;
        for (const Stroke& s : from) {
            samples.clear();
            resample_weighted(s.points, kInkStep, samples);
            if (samples.empty() && !s.points.empty()) samples.push_back({s.points.front(), 1.0});  // a dot: 1 px
            for (const WeightedPoint& w : samples) {
                const double dist = other.distance(w.p);
                length += w.weight;
                if (dist > tolerance) beyond += w.weight;
                d.max = std::max(d.max, dist);
            }
        }
    };
    one_way(got, want);
    one_way(want, got);
    d.beyond_share = length > 0 ? beyond / length : 0;
    return d;
}

// A stroke's colour (packed RGBA) and width; sorted, a drawing's looks
// compare as multisets.
struct Look {
    uint32_t rgba = 0;
    double width = 0;
    bool operator<(const Look& o) const { return std::tie(rgba, width) < std::tie(o.rgba, o.width); }
};

std::vector<Look> looks_of(const std::vector<Stroke>& strokes) {
    std::vector<Look> looks;
    for (const Stroke& s : strokes)
        looks.push_back({uint32_t(s.color.r) << 24 | uint32_t(s.color.g) << 16 | uint32_t(s.color.b) << 8 | s.color.a,
                         s.thickness});
    std::sort(looks.begin(), looks.end());
    return looks;
}

std::string distance_text(double d) { return d >= kInkSearch ? "over " + px(kInkSearch) : px(d); }

Drawing read_frame(const std::string& path, bool approved) {
    Warnings ignored;
    try {
        return read_drawing_file(path, ignored);
    } catch (const Error& e) {
        if (!approved) throw;
        throw Error(ErrorKind::Input, FileLoc{path}, std::string("is not a frame this tool reads: ") + e.what());
    }
}

// Drawings, layer by layer: the same stroke count, the same colours and
// widths (as multisets: stroke order does not matter), and ink within the
// tolerance of the approved ink both ways.
FileCheck compare_drawings(FileCheck c, const Drawing& want, const Drawing& got, const CheckTolerance& tol) {
    c.verdict = Verdict::Differs;
    if (want.layers.size() != got.layers.size()) {
        c.detail = std::to_string(got.layers.size()) + " layers, approved " + std::to_string(want.layers.size());
        return c;
    }
    double moved = 0, widened = 0;
    for (size_t l = 0; l < want.layers.size(); ++l) {
        const auto &ws = want.layers[l].strokes, &gs = got.layers[l].strokes;
        const std::string layer = want.layers.size() > 1 ? "layer " + std::to_string(l) + ": " : "";
        if (ws.size() != gs.size()) {
            c.detail = layer + std::to_string(gs.size()) + " strokes, approved " + std::to_string(ws.size());
            return c;
        }
        const InkDistance ink = ink_distance(ws, gs, tol.geometry);
        if (ink.max > tol.geometry) {
            c.detail = layer + format_fixed(100 * ink.beyond_share, 1) + "% of the ink moved more than " +
                       px(tol.geometry) + " (up to " + distance_text(ink.max) + ")";
            return c;
        }
        const auto want_looks = looks_of(ws), got_looks = looks_of(gs);
        for (size_t i = 0; i < ws.size(); ++i) {
            const Look &want_look = want_looks[i], &got_look = got_looks[i];
            if (want_look.rgba != got_look.rgba) {
                c.detail = layer + "the strokes' colours changed";
                return c;
            }
            const double w = std::fabs(got_look.width - want_look.width) / std::max(want_look.width, 1e-9);
            if (w > tol.width) {
                c.detail = layer + "a stroke's width is " + format_fixed(got_look.width, 3) + ", approved " +
                           format_fixed(want_look.width, 3);
                return c;
            }
            widened = std::max(widened, w);
        }
        moved = std::max(moved, ink.max);
    }
    c.verdict = Verdict::WithinTolerance;
    c.detail = "the ink moved up to " + px(moved) + ", widths changed up to " + format_fixed(100 * widened, 2) + "%";
    return c;
}

std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::string field;
        bool quoted = false;
        for (char ch : line) {
            if (ch == '"') quoted = !quoted;
            else if (ch == ',' && !quoted) fields.push_back(std::exchange(field, {}));
            else field += ch;
        }
        fields.push_back(field);
        rows.push_back(std::move(fields));
    }
    return rows;
}

// Metrics CSVs: same header and rows; numbers within a relative tolerance.
FileCheck compare_csv(FileCheck c, const std::string& want_text, const std::string& got_text, const CheckTolerance& tol) {
    const auto want = csv_cells(want_text), got = csv_cells(got_text);
    c.verdict = Verdict::Differs;
    if (want.empty() || got.empty() || want[0] != got[0]) {
        c.detail = "the columns differ";
        return c;
    }
    if (want.size() != got.size()) {
        c.detail = std::to_string(got.size() - 1) + " rows, approved " + std::to_string(want.size() - 1);
        return c;
    }
    double worst = 0;
    for (size_t r = 1; r < want.size(); ++r)
        for (size_t k = 0; k < want[r].size(); ++k) {
            const std::string& column = k < want[0].size() ? want[0][k] : std::to_string(k);
            const std::string where = "row " + std::to_string(r) + ", " + column;
            if (k >= got[r].size()) {
                c.detail = where + ": missing";
                return c;
            }
            if (want[r][k] == got[r][k]) continue;
            const auto a = parse_number(want[r][k]), b = parse_number(got[r][k]);
            if (!a || !b) {
                c.detail = where + ": \"" + got[r][k] + "\", approved \"" + want[r][k] + "\"";
                return c;
            }
            const double rel = std::fabs(*a - *b) / std::max({1.0, std::fabs(*a), std::fabs(*b)});
            if (rel > tol.metrics) {
                c.detail = where + ": " + got[r][k] + ", approved " + want[r][k];
                return c;
            }
            worst = std::max(worst, rel);
        }
    c.verdict = Verdict::WithinTolerance;
    c.detail = "cells changed up to " + format_shortest(worst) + " (relative)";
    return c;
}

FileCheck compare_png(FileCheck c, const std::string& approved, const std::string& made, const CheckTolerance& tol,
                      const PngReader& read_png) {
    c.verdict = Verdict::Differs;
    if (!read_png) {
        c.detail = "the PNG's bytes differ (no image reader in this build)";
        return c;
    }
    Image want;
    try {
        want = read_png(approved);
    } catch (const Error& e) {
        throw Error(ErrorKind::Input, FileLoc{approved}, std::string("is not a PNG this tool reads: ") + e.what());
    }
    const Image got = read_png(made);
    if (want.width != got.width || want.height != got.height) {
        c.detail = std::to_string(got.width) + "x" + std::to_string(got.height) + " pixels, approved " +
                   std::to_string(want.width) + "x" + std::to_string(want.height);
        return c;
    }
    size_t beyond = 0;
    for (size_t p = 0; p + 3 < want.rgba.size(); p += 4) {
        int d = 0;
        for (size_t ch = 0; ch < 4; ++ch) d = std::max(d, std::abs(int(want.rgba[p + ch]) - int(got.rgba[p + ch])));
        beyond += d > tol.pixel_level;
    }
    const double share = want.rgba.empty() ? 0 : double(beyond) / double(want.rgba.size() / 4);
    c.detail = format_fixed(100 * share, 3) + "% of pixels differ by more than " + std::to_string(tol.pixel_level) +
               " (tolerance " + format_fixed(100 * tol.pixel_share, 3) + "%)";
    if (share <= tol.pixel_share) c.verdict = Verdict::WithinTolerance;
    return c;
}

std::set<std::string> listed_files(const std::string& dir, bool approved) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw Error(approved ? ErrorKind::Input : ErrorKind::Internal, FileLoc{dir},
                    approved ? "is not a folder of approved frames" : "the run's folder is missing");
    std::set<std::string> names;
    for (fs::directory_iterator it(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (!it->is_regular_file(ec))
            throw Error(ErrorKind::Input, FileLoc{it->path().string()}, "is not a file (approved folders hold files only)");
        names.insert(name);
    }
    if (ec) throw Error(ErrorKind::Input, FileLoc{dir}, "cannot read: " + ec.message());
    return names;
}


}  // namespace

// The rows of a metrics report (its plotted columns: frame, kind, E_d, E_f,
// key_coverage, ink_ratio); cells that are not numbers read as NaN.
std::vector<MetricsRow> metrics_rows_of_csv(const std::string& text) {
    const auto cells = csv_cells(text);
    std::vector<MetricsRow> rows;
    if (cells.empty()) return rows;
    const auto column = [&](const std::string& name) {
        const auto it = std::find(cells[0].begin(), cells[0].end(), name);
        return it == cells[0].end() ? std::string::npos : size_t(it - cells[0].begin());
    };
    const size_t frame = column("frame"), kind = column("kind"), e_d = column("E_d"), e_f = column("E_f"),
                 coverage = column("key_coverage"), ink = column("ink_ratio");
    const auto value = [&](const std::vector<std::string>& row, size_t k) {
        const std::optional<double> v = k < row.size() ? parse_number(row[k]) : std::nullopt;
        return v ? *v : NAN;
    };
    for (size_t i = 1; i < cells.size(); ++i) {
        const double f = value(cells[i], frame);
        if (!std::isfinite(f)) continue;
        MetricsRow r;
        r.frame = long(f);
        r.key = kind < cells[i].size() && cells[i][kind] == "key";
        r.E_d = value(cells[i], e_d);
        r.E_f = value(cells[i], e_f);
        r.key_coverage = value(cells[i], coverage);
        r.ink_ratio = value(cells[i], ink);
        rows.push_back(r);
    }
    return rows;
}

Image difference_heat_map(const Image& approved, const Image& made, int pixel_level) {
    Image heat(approved.width, approved.height);
    for (size_t p = 0; p + 3 < approved.rgba.size() && p + 3 < made.rgba.size(); p += 4) {
        int d = 0;
        for (size_t ch = 0; ch < 4; ++ch) d = std::max(d, std::abs(int(approved.rgba[p + ch]) - int(made.rgba[p + ch])));
        uint8_t* out = &heat.rgba[p];
        if (d == 0) {  // the approved image, faded: luminance pulled three quarters of the way to white
            const int lum = (299 * approved.rgba[p] + 587 * approved.rgba[p + 1] + 114 * approved.rgba[p + 2]) / 1000;
            out[0] = out[1] = out[2] = uint8_t(255 - (255 - lum) / 4);
        } else if (d <= pixel_level) {
            out[0] = 255, out[1] = 200, out[2] = 120;  // within the level: orange
        } else {
            const int k = std::min(255, 96 + d);  // beyond: red, darker the more
            out[0] = uint8_t(k), out[1] = 0, out[2] = 0;
        }
        out[3] = 255;
    }
    return heat;
}

FileCheck compare_file(const std::string& name, const std::string& approved, const std::string& made,
                       const CheckTolerance& tolerance, const PngReader& read_png) {
    FileCheck c;
    c.name = name;
    const std::string want = read_text_file(approved), got = read_text_file(made);
    if (want == got) return c;
    const std::string ext = lower_extension(name);
    if (ext == ".svg" || ext == ".json")
        return compare_drawings(c, read_frame(approved, true), read_frame(made, false), tolerance);
    if (ext == ".csv") return compare_csv(c, want, got, tolerance);
    if (ext == ".png") return compare_png(c, approved, made, tolerance, read_png);
    c.verdict = Verdict::Differs;
    c.detail = "the bytes differ";
    return c;
}

FolderCheck compare_folders(const std::string& approved_dir, const std::string& made_dir,
                            const CheckTolerance& tolerance, const PngReader& read_png, bool partial) {
    const std::set<std::string> approved = listed_files(approved_dir, true), made = listed_files(made_dir, false);
    FolderCheck out;
    for (const std::string& n : approved)
        if (!made.count(n)) out.missing.push_back(n);
    for (const std::string& n : made) {
        if (!approved.count(n)) {
            if (partial) ++out.not_compared;
            else out.extra.push_back(n);
            continue;
        }
        out.files.push_back(compare_file(n, (fs::path(approved_dir) / n).string(), (fs::path(made_dir) / n).string(),
                                         tolerance, read_png));
    }
    return out;
}

}  // namespace ib

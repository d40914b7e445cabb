#include "app/check_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <tinyxml2.h>

#include "app/flipbook.h"
#include "app/outputs.h"
#include "app/scene.h"
#include "core/error.h"
#include "core/text.h"
#include "io/svg_reader.h"
#include "io/text_file.h"

namespace ib {

namespace fs = std::filesystem;

std::string check_summary(const FolderCheck& f, const std::vector<BoundCheck>& bounds) {
    const size_t broken = size_t(std::count_if(bounds.begin(), bounds.end(), [](const BoundCheck& b) { return !b.ok; }));
    const size_t files = f.files.size() + f.missing.size() + f.extra.size();
    std::string s = "check: " + std::to_string(files) + (files == 1 ? " file, " : " files, ") +
                    std::to_string(f.count(Verdict::Identical)) + " identical, " +
                    std::to_string(f.count(Verdict::WithinTolerance)) + " within tolerance, " +
                    std::to_string(f.count(Verdict::Differs)) + " differ";
    if (!f.missing.empty()) s += ", " + std::to_string(f.missing.size()) + " missing";
    if (!f.extra.empty()) s += ", " + std::to_string(f.extra.size()) + " not approved";
    if (f.not_compared) s += " (" + std::to_string(f.not_compared) + " more not compared)";
    if (!bounds.empty()) s += broken ? "; " + std::to_string(broken) + " bounds broken" : "; bounds ok";
    return s;
}

std::string check_junit_xml(const FolderCheck& f, const std::vector<BoundCheck>& bounds) {
    struct Case {
        std::string name, failure;
    };
    std::vector<Case> frames, limits;
    for (const FileCheck& c : f.files)
        frames.push_back({c.name, c.verdict == Verdict::Differs ? c.detail : std::string()});
    for (const std::string& n : f.missing) frames.push_back({n, "approved, but the run did not make it"});
    for (const std::string& n : f.extra) frames.push_back({n, "made by the run, but not approved"});
    for (const BoundCheck& b : bounds) limits.push_back({b.name, b.ok ? std::string() : b.detail});
    const auto failures = [](const std::vector<Case>& cases) {
        return std::count_if(cases.begin(), cases.end(), [](const Case& c) { return !c.failure.empty(); });
    };
    tinyxml2::XMLDocument doc;
    doc.InsertEndChild(doc.NewDeclaration());  // <?xml version="1.0" encoding="UTF-8"?>
    tinyxml2::XMLElement* root = doc.NewElement("testsuites");
    doc.InsertEndChild(root);
    root->SetAttribute("name", "inbetween check");
    root->SetAttribute("tests", int64_t(frames.size() + limits.size()));
    root->SetAttribute("failures", int64_t(failures(frames) + failures(limits)));
    root->SetAttribute("errors", 0);
    for (const auto& [name, cases] : {std::make_pair("frames", &frames), std::make_pair("bounds", &limits)}) {
        tinyxml2::XMLElement* suite = root->InsertNewChildElement("testsuite");
        suite->SetAttribute("name", name);
        suite->SetAttribute("tests", int64_t(cases->size()));
        suite->SetAttribute("failures", int64_t(failures(*cases)));
        suite->SetAttribute("errors", 0);
        suite->SetAttribute("skipped", 0);
        for (const Case& c : *cases) {
            tinyxml2::XMLElement* test = suite->InsertNewChildElement("testcase");
            test->SetAttribute("classname", (std::string("inbetween.check.") + name).c_str());
            test->SetAttribute("name", c.name.c_str());
            if (c.failure.empty()) continue;
            tinyxml2::XMLElement* failure = test->InsertNewChildElement("failure");
            failure->SetAttribute("message", c.failure.c_str());
            failure->SetAttribute("type", std::string(name) == "bounds" ? "bound" : "difference");
            failure->SetText(c.failure.c_str());
        }
    }
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    return printer.CStr();
}

namespace {

// The heat map of a PNG that differs, as a data: URI ("" when the two do
// not read or differ in size: the verdict's detail says so).
std::string heat_map_uri(const std::string& name, const std::string& approved_dir, const std::string& made_dir,
                         const ReportPngs& pngs) {
    try {
        const Image want = pngs.read((fs::path(approved_dir) / name).string());
        const Image got = pngs.read((fs::path(made_dir) / name).string());
        if (want.width != got.width || want.height != got.height) return "";
        return "data:image/png;base64," + base64(pngs.encode(difference_heat_map(want, got, pngs.pixel_level)));
    } catch (const Error&) {
        return "";
    }
}

// How bad a verdict is, for the worse of a frame's drawing and PNG.
int verdict_rank(const std::string& v) {
    return v == "identical" ? 0 : v == "within" ? 1 : v == "differs" ? 2 : 3;  // 3: missing, extra
}

// Per frame: the worst value of a metric over the frame's layers.
FlipbookPlot plot_of(const std::string& name, const std::vector<MetricsRow>& rows, double (*value)(const MetricsRow&),
                     bool lowest) {
    FlipbookPlot p;
    p.name = name;
    for (const MetricsRow& r : rows) {
        if (r.key) continue;
        const double v = value(r);
        if (!std::isfinite(v)) continue;  // a cell an approved report lacks
        if (!p.points.empty() && p.points.back().first == r.frame) {
            double& w = p.points.back().second;
            w = lowest ? std::min(w, v) : std::max(w, v);
        } else {
            p.points.emplace_back(r.frame, v);
        }
    }
    return p;
}

}  // namespace

std::string check_report_html(const FolderCheck& folders, const std::string& approved_dir, const Scene& scene,
                              const ReportMetrics& metrics, const std::string& summary, const ReportPngs& pngs) {
    const std::vector<MetricsRow>& rows = metrics.rows;  // named, not bound: lambdas below capture them
    const MetricsBounds& bounds = metrics.bounds;
    const std::string& made_dir = scene.output.directory;
    std::vector<long> key_frames;
    for (const LayerTrack& t : scene.layers)
        for (const LayerKey& k : t.keys) key_frames.push_back(k.frame);
    struct Entry {
        std::string name, verdict, detail;
        bool approved = false, made = false;
    };
    std::vector<std::pair<long, Entry>> entries;
    std::map<long, std::string> heat_maps;          // frame -> data: URI
    std::map<long, std::pair<std::string, std::string>> png_verdicts;  // frame -> a PNG's (verdict, detail)
    const FrameNaming naming = frame_naming(scene.output);
    const auto add = [&](const std::string& name, const std::string& verdict, const std::string& detail, bool approved,
                         bool made) {
        const std::optional<long> frame = naming.frame_of(name);
        if (frame && lower_extension(name) == ".svg") entries.push_back({*frame, Entry{name, verdict, detail, approved, made}});
        if (!frame || lower_extension(name) != ".png" || verdict == "identical") return;
        png_verdicts[*frame] = {verdict, "PNG: " + detail};
        if (approved && made && pngs.read)
            if (std::string uri = heat_map_uri(name, approved_dir, made_dir, pngs); !uri.empty()) heat_maps[*frame] = uri;
    };
    for (const FileCheck& f : folders.files)
        add(f.name, f.verdict == Verdict::Identical ? "identical" : f.verdict == Verdict::WithinTolerance ? "within" : "differs",
            f.detail, true, true);
    for (const std::string& n : folders.missing) add(n, "missing", "approved, but the run did not make it", true, false);
    for (const std::string& n : folders.extra) add(n, "extra", "made by the run, but not approved", false, true);
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    Flipbook book;
    book.title = "inbetween check: " + approved_dir;
    book.summary = summary;
    for (const auto& [frame, e] : entries) {
        FlipbookFrame f;
        f.frame = frame;
        f.key = std::find(key_frames.begin(), key_frames.end(), frame) != key_frames.end();
        if (e.made) f.svg = read_text_file((fs::path(made_dir) / e.name).string());
        f.review = svg_review_reasons(f.svg);
        if (e.approved) f.approved_svg = read_text_file((fs::path(approved_dir) / e.name).string());
        f.verdict = e.verdict;
        f.detail = e.detail;
        if (auto h = heat_maps.find(frame); h != heat_maps.end()) f.heat_map = h->second;
        // A frame whose drawing matches but whose PNG does not shows the PNG's verdict.
        if (auto p = png_verdicts.find(frame); p != png_verdicts.end() && verdict_rank(p->second.first) > verdict_rank(f.verdict)) {
            f.verdict = p->second.first;
            f.detail = p->second.second;
        }
        book.frames.push_back(std::move(f));
    }
    // The approved report's series beside the run's, where it is approved.
    std::vector<MetricsRow> approved;
    std::error_code ec;
    const fs::path approved_csv = fs::path(approved_dir) / "metrics.csv";
    if (fs::is_regular_file(approved_csv, ec)) approved = metrics_rows_of_csv(read_text_file(approved_csv.string()));
    const auto series = [&](const std::string& name, double (*value)(const MetricsRow&), bool lowest) {
        FlipbookPlot p = plot_of(name, rows, value, lowest);
        p.approved = plot_of(name, approved, value, lowest).points;
        return p;
    };
    FlipbookPlot e_d = series("E_d (max over layers)", [](const MetricsRow& r) { return r.E_d; }, false);
    e_d.high = bounds.E_d_max;
    FlipbookPlot e_f = series("E_f (bound: on the mean)", [](const MetricsRow& r) { return r.E_f; }, false);
    e_f.high = bounds.E_f_mean_max;
    FlipbookPlot coverage = series("key coverage", [](const MetricsRow& r) { return r.key_coverage; }, true);
    coverage.low = bounds.key_coverage_min;
    FlipbookPlot ink = series("ink ratio", [](const MetricsRow& r) { return r.ink_ratio; }, false);
    if (bounds.ink_ratio_range) {
        ink.low = bounds.ink_ratio_range->first;
        ink.high = bounds.ink_ratio_range->second;
    }
    for (FlipbookPlot* p : {&e_d, &e_f, &coverage, &ink})
        if (!p->points.empty()) book.plots.push_back(std::move(*p));
    return flipbook_html(book);
}

}  // namespace ib

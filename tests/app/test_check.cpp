#include <catch2/catch.hpp>

#include "support.h"

#include <filesystem>
#include <fstream>

#include "app/check_report.h"
#include "io/atomic_file.h"
#include "core/error.h"
#include "io/text_file.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {
fs::path fresh_folder(const std::string& name) {
    return test::temp_folder("check_" + name);
}
void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
std::string drawing_json(double dx, double thickness) {
    return R"({"format":"inbetween-drawing","version":1,"canvas":{"width":100,"height":100},"layers":[{"strokes":[)"
           R"({"id":0,"thickness":)" + std::to_string(thickness) + R"(,"points":[[)" + std::to_string(10 + dx) +
           R"(,10],[50,50],[90,20]]}]}]})";
}
MetricsRow row(double e_d, double e_f, double coverage, double ink, bool key = false) {
    MetricsRow r;
    r.E_d = e_d;
    r.E_f = e_f;
    r.key_coverage = coverage;
    r.part_coverage_min = coverage;
    r.has_ink = true;
    r.ink_ratio = ink;
    r.key = key;
    return r;
}
}  // namespace

TEST_CASE("check: drawings compare stroke by stroke within a tolerance in px", "[app][check]") {
    const fs::path d = fresh_folder("drawings");
    write(d / "a.json", drawing_json(0, 2));
    write(d / "same.json", drawing_json(0, 2));
    write(d / "moved.json", drawing_json(1.5, 2));
    write(d / "wider.json", drawing_json(0, 2.5));
    CheckTolerance tol;
    CHECK(compare_file("f.json", (d / "a.json").string(), (d / "same.json").string(), tol, {}).verdict ==
          Verdict::Identical);
    const FileCheck moved = compare_file("f.json", (d / "a.json").string(), (d / "moved.json").string(), tol, {});
    CHECK(moved.verdict == Verdict::Differs);
    CHECK_THAT(moved.detail, Catch::Contains("of the ink moved more than 0.5 px (up to 1.5 px)"));
    tol.geometry = 2;
    CHECK(compare_file("f.json", (d / "a.json").string(), (d / "moved.json").string(), tol, {}).verdict ==
          Verdict::WithinTolerance);
    const FileCheck wider = compare_file("f.json", (d / "a.json").string(), (d / "wider.json").string(), tol, {});
    CHECK(wider.verdict == Verdict::Differs);
    CHECK_THAT(wider.detail, Catch::Contains("width is 2.5, approved 2"));
}

TEST_CASE("check: a drawing with its strokes reordered and reversed is within tolerance", "[app][check]") {
    const fs::path d = fresh_folder("order");
    const auto drawing = [](const std::string& strokes) {
        return R"({"format":"inbetween-drawing","version":1,"canvas":{"width":100,"height":100},"layers":[{"strokes":[)" +
               strokes + "]}]}";
    };
    const std::string a = R"({"id":0,"thickness":2,"points":[[10,10],[50,50],[90,20]]})";
    const std::string b = R"({"id":1,"thickness":3,"points":[[10,80],[40,70]]})";
    const std::string b_reversed = R"({"id":1,"thickness":3,"points":[[40,70],[25,75],[10,80]]})";
    const std::string b_moved = R"({"id":1,"thickness":3,"points":[[10,82],[40,72]]})";
    write(d / "approved.json", drawing(a + "," + b));
    write(d / "shuffled.json", drawing(b_reversed + "," + a));
    write(d / "moved.json", drawing(b_moved + "," + a));
    const CheckTolerance tol;
    const FileCheck shuffled = compare_file("f.json", (d / "approved.json").string(), (d / "shuffled.json").string(), tol, {});
    CHECK(shuffled.verdict == Verdict::WithinTolerance);
    CHECK_THAT(shuffled.detail, Catch::Contains("the ink moved up to 0 px"));
    const FileCheck moved = compare_file("f.json", (d / "approved.json").string(), (d / "moved.json").string(), tol, {});
    CHECK(moved.verdict == Verdict::Differs);
    // Stroke b is 31.6 px of the 138.2 px of ink each way: 22.9% moved, by 2 px at most.
    CHECK(moved.detail == "22.9% of the ink moved more than 0.5 px (up to 2 px)");
}

TEST_CASE("check: metrics CSVs compare cell by cell with a relative tolerance", "[app][check]") {
    const fs::path d = fresh_folder("csv");
    write(d / "a.csv", "frame,E_d,layer_name\n1,0.5,body\n");
    write(d / "b.csv", "frame,E_d,layer_name\n1,0.5000001,body\n");
    write(d / "c.csv", "frame,E_d,layer_name\n1,0.6,body\n");
    write(d / "d.csv", "frame,E_d,layer_name\n1,0.5,head\n");
    const CheckTolerance tol;
    CHECK(compare_file("m.csv", (d / "a.csv").string(), (d / "b.csv").string(), tol, {}).verdict ==
          Verdict::WithinTolerance);
    const FileCheck c = compare_file("m.csv", (d / "a.csv").string(), (d / "c.csv").string(), tol, {});
    CHECK(c.verdict == Verdict::Differs);
    CHECK_THAT(c.detail, Catch::Contains("row 1, E_d: 0.6, approved 0.5"));
    CHECK(compare_file("m.csv", (d / "a.csv").string(), (d / "d.csv").string(), tol, {}).verdict == Verdict::Differs);
}

TEST_CASE("check: folders list missing and unapproved files", "[app][check]") {
    const fs::path a = fresh_folder("approved"), m = fresh_folder("made");
    write(a / "frame_0.json", drawing_json(0, 2));
    write(a / "frame_1.json", drawing_json(0, 2));
    write(m / "frame_0.json", drawing_json(0, 2));
    write(m / "frame_2.json", drawing_json(0, 2));
    write(m / ".inbetween-host-1-0.tmp", "ignored");
    const FolderCheck f = compare_folders(a.string(), m.string(), {}, {});
    CHECK(f.files.size() == 1);
    CHECK(f.missing == std::vector<std::string>{"frame_1.json"});
    CHECK(f.extra == std::vector<std::string>{"frame_2.json"});
    CHECK_FALSE(f.ok());
    CHECK(check_summary(f, {}) == "check: 3 files, 1 identical, 0 within tolerance, 0 differ, 1 missing, 1 not approved");
    CHECK_THROWS_AS(compare_folders((a / "nowhere").string(), m.string(), {}, {}), Error);
}

TEST_CASE("check: bounds on the run's metrics report their numbers", "[app][check]") {
    const MetricsBounds b = parse_metrics_bounds(
        R"({"inbetween_rows": 2, "key_rows": 1, "E_d_max": 0.05, "E_f_mean_max": 0.1, "key_coverage_min": 0.9,
            "ink_ratio_range": [0.9, 1.1], "golden_frames": [1]})",
        "bounds.json");
    const std::vector<MetricsRow> good = {row(0.01, 0.1, 0.95, 1.0), row(0.02, 0.0, 0.99, 1.05), row(0, 0, 1, 1, true)};
    for (const BoundCheck& c : check_bounds(b, good, 3)) CHECK(c.ok);
    const std::vector<MetricsRow> bad = {row(0.06, 0.3, 0.8, 1.2), row(0.02, 0.0, 0.99, 1.05), row(0, 0, 1, 1, true)};
    size_t broken = 0;
    for (const BoundCheck& c : check_bounds(b, bad, 3)) {
        broken += !c.ok;
        if (c.name == "E_d_max") CHECK(c.detail == "max E_d 0.06, bound 0.05");
        if (c.name == "ink_ratio_range") CHECK(c.detail == "ink ratio 1.05 to 1.2, bounds 0.9 to 1.1");
    }
    CHECK(broken == 4);
    CHECK_THROWS_AS(parse_metrics_bounds(R"({"E_d_maks": 1})", "bounds.json"), Error);
    // A part that lost its strokes fails the part bound, not the whole's.
    const MetricsBounds parts = parse_metrics_bounds(R"({"key_coverage_min": 0.9, "part_coverage_min": 0.8})", "b.json");
    std::vector<MetricsRow> dropped = good;
    dropped[1].part_coverage_min = 0.25;
    for (const BoundCheck& c : check_bounds(parts, dropped, 3)) {
        CHECK(c.ok == (c.name != "part_coverage_min"));
        if (c.name == "part_coverage_min") CHECK(c.detail == "least part coverage 0.25, bound 0.8");
    }
    CHECK(check_bounds(parts, dropped, 3).size() == 2);
    CHECK_THROWS_AS(parse_metrics_bounds(R"({"ink_ratio_range": [2, 1]})", "bounds.json"), Error);
}

TEST_CASE("check: review_max bounds the frames the review flags, counting a frame once", "[app][check][review]") {
    const MetricsBounds b = parse_metrics_bounds(R"({"review_max": 1})", "bounds.json");
    std::vector<MetricsRow> rows = {row(0, 0, 1, 1), row(0, 0, 1, 1), row(0, 0, 1, 1), row(0, 0, 1, 1, true)};
    rows[0].frame = 3, rows[1].frame = 3, rows[2].frame = 4;
    rows[0].review = rows[1].review = true;  // two layers of frame 3
    std::vector<BoundCheck> c = check_bounds(b, rows, 4);
    REQUIRE(c.size() == 1);
    CHECK(c[0].ok);
    CHECK(c[0].detail == "1 frames flagged for review, at most 1 (3)");
    rows[2].review = true;
    c = check_bounds(b, rows, 4);
    CHECK_FALSE(c[0].ok);
    CHECK(c[0].detail == "2 frames flagged for review, at most 1 (3, 4)");
    CHECK_THROWS_AS(parse_metrics_bounds(R"({"review_max": -1})", "bounds.json"), Error);
}

TEST_CASE("check: JUnit XML escapes names and counts failures", "[app][check]") {
    FolderCheck f;
    f.files.push_back({"a<b>.svg", Verdict::Differs, "stroke 0 moved 2 px & more"});
    f.files.push_back({"c.svg", Verdict::Identical, ""});
    const std::string xml = check_junit_xml(f, {{"E_d_max", true, "ok"}});
    CHECK_THAT(xml, Catch::Contains(R"(tests="3" failures="1")"));
    CHECK_THAT(xml, Catch::Contains("a&lt;b&gt;.svg"));
    CHECK_THAT(xml, Catch::Contains("moved 2 px &amp; more"));
    CHECK(xml.find("a<b>") == std::string::npos);
}

TEST_CASE("check: replace_folder swaps the whole folder at once", "[app][check]") {
    const fs::path base = fresh_folder("replace");
    const fs::path d = base / "gold";
    replace_folder(d.string(), {{"x.svg", "one"}});
    CHECK(read_text_file((d / "x.svg").string()) == "one");
    replace_folder(d.string(), {{"y.svg", "two"}});
    CHECK_FALSE(fs::exists(d / "x.svg"));
    CHECK(read_text_file((d / "y.svg").string()) == "two");
    size_t entries = 0;
    for (const auto& e : fs::directory_iterator(base)) entries += bool(e.path().filename().string().size());
    CHECK(entries == 1);  // no staging folder left
}

TEST_CASE("check: a PNG difference's heat map marks the pixels that differ", "[app][check]") {
    Image a(4, 2, 0, 0, 0), b = a;
    b.pixel(1, 0)[0] = 10;   // within the level
    b.pixel(2, 1)[1] = 200;  // beyond it
    const Image heat = difference_heat_map(a, b, 16);
    REQUIRE(heat.width == 4);
    CHECK(int(heat.pixel(0, 0)[0]) == int(heat.pixel(0, 0)[1]));  // unchanged: grey
    CHECK(int(heat.pixel(0, 0)[0]) > 180);                         // faded black
    CHECK(int(heat.pixel(1, 0)[0]) == 255);                        // orange
    CHECK(int(heat.pixel(1, 0)[2]) == 120);
    CHECK(int(heat.pixel(2, 1)[0]) == 255);                        // red: 96 + 200, capped
    CHECK(int(heat.pixel(2, 1)[1]) == 0);
}

// SVG reading against an independent SVG implementation, on resvg's
// conformance files in ../shared/data/resvg-tests (docs/formats.md, "SVG
// conformance"). Each file is read as a key and written back as a frame SVG
// (what `inbetween convert FILE.svg OUT.svg` does); librsvg then renders the
// original and ours with one user stylesheet that turns every fill off and
// strokes every element 1 px wide without scaling, so the two pictures show
// centre lines only. Ours must lie within 0.5 px of librsvg's and cover it.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "io/drawing_file.h"
#include "io/text_file.h"
#include "render/image_codec.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {

constexpr double kZoom = 4;  // rendered at 4x, so 0.5 px is 2 pixels

const char* kCentreLines =
    "* { fill: none !important; stroke: black !important; stroke-width: 1px !important;"
    " vector-effect: non-scaling-stroke !important; stroke-opacity: 1 !important;"
    " stroke-dasharray: none !important; stroke-linecap: round !important;"
    " stroke-linejoin: round !important; marker: none !important; }\n";

bool have_rsvg() { return std::system("rsvg-convert --version > /dev/null 2>&1") == 0; }

// librsvg draws `svg` as centre lines (the stylesheet in `dir`) into `png`.
bool rsvg(const std::string& svg, const fs::path& dir, double zoom, const std::string& png) {
    std::ostringstream cmd;
    cmd << "rsvg-convert -z " << zoom << " -s '" << (dir / "centre_lines.css").string() << "' '" << svg << "' -o '" << png
        << "' 2>/dev/null";
    return std::system(cmd.str().c_str()) == 0;
}

// Ink: pixels at least a quarter covered.
std::vector<bool> ink_of(const Image& img) {
    std::vector<bool> ink(size_t(img.width) * size_t(img.height));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) ink[size_t(y) * size_t(img.width) + size_t(x)] = img.pixel(x, y)[3] >= 64;
    return ink;
}

// Squared distance from each pixel to the nearest ink pixel: the exact
// separable transform of Felzenszwalb and Huttenlocher (2012), rows then columns.
std::vector<double> squared_distance_to(const std::vector<bool>& ink, int w, int h) {
    const double inf = 1e20;
    std::vector<double> d(ink.size());
    for (size_t i = 0; i < ink.size(); ++i) d[i] = ink[i] ? 0 : inf;
    auto pass = [&](size_t first, size_t stride, int n) {
        const size_t len = size_t(n);
        std::vector<double> f(len), z(len + 1);
        std::vector<int> v(len);
        for (int q = 0; q < n; ++q) f[size_t(q)] = d[first + size_t(q) * stride];
        int k = 0;
        v[0] = 0;
        z[0] = -inf;
        z[1] = inf;
        for (int q = 1; q < n; ++q) {
            double s = 0;
            while (true) {
                const int p = v[size_t(k)];
                s = ((f[size_t(q)] + double(q) * q) - (f[size_t(p)] + double(p) * p)) / (2.0 * (q - p));
                if (s > z[size_t(k)] || k == 0) break;
                --k;
            }
            if (s <= z[size_t(k)]) {  // k == 0 and the parabola at v[0] is hidden
                v[0] = q;
                z[1] = inf;
                continue;
            }
            ++k;
            v[size_t(k)] = q;
            z[size_t(k)] = s;
            z[size_t(k) + 1] = inf;
        }
        k = 0;
        for (int q = 0; q < n; ++q) {
            while (z[size_t(k) + 1] < q) ++k;
            const int p = v[size_t(k)];
            d[first + size_t(q) * stride] = double(q - p) * (q - p) + f[size_t(p)];
        }
    };
    for (int y = 0; y < h; ++y) pass(size_t(y) * size_t(w), 1, w);
    for (int x = 0; x < w; ++x) pass(size_t(x), size_t(w), h);
    return d;
}

// Largest distance (pixels) from an ink pixel of `a` to the nearest ink pixel of `b`.
double farthest(const std::vector<bool>& a, const std::vector<bool>& b, int w, int h) {
    const std::vector<double> d = squared_distance_to(b, w, h);
    double worst = 0;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i]) worst = std::max(worst, d[i]);
    return std::sqrt(worst);
}

struct Verdict {
    bool pass = false;
    std::string why;  // for a failure
};

// Ours as librsvg draws it (centre lines), at `zoom`; a failure sets `why`.
bool render_ours(const std::string& svg, const fs::path& dir, double zoom, std::string& png, std::string& why) {
    const std::string ours = (dir / "ours.svg").string();
    try {
        Warnings w;
        const Drawing d = read_drawing_file(svg, w);
        std::ofstream(ours) << drawing_file_text(d, DrawingFormat::Svg);
    } catch (const Error& e) {
        why = std::string("read error: ") + e.what();
        return false;
    }
    png = (dir / "ours.png").string();
    if (!rsvg(ours, dir, zoom, png)) {
        why = "librsvg cannot read ours";
        return false;
    }
    return true;
}

Verdict verdict(double extra, double missing, double tolerance) {
    std::ostringstream why;
    why.precision(3);
    why << "ink off by " << extra << " px, missing by " << missing << " px";
    return {extra <= tolerance && missing <= tolerance, why.str()};
}

// Ours against librsvg's centre lines of the original, both ways.
Verdict check_file(const std::string& svg, const fs::path& dir, const ImageCodec& codec) {
    std::string png, why;
    if (!render_ours(svg, dir, kZoom, png, why)) return {false, why};
    const std::string a = (dir / "reference.png").string();
    if (!rsvg(svg, dir, kZoom, a)) return {false, "librsvg fails"};
    const Image ref = codec.read_image(a), img = codec.read_image(png);
    if (ref.width != img.width || ref.height != img.height)
        return {false, "canvas " + std::to_string(img.width) + "x" + std::to_string(img.height) + " (librsvg " +
                           std::to_string(ref.width) + "x" + std::to_string(ref.height) + ") at 4x"};
    const auto ink_ref = ink_of(ref), ink_ours = ink_of(img);
    // 0.5 px, plus half a rendered pixel for antialiasing.
    return verdict(farthest(ink_ours, ink_ref, img.width, img.height) / kZoom,
                   farthest(ink_ref, ink_ours, img.width, img.height) / kZoom, 0.5 + 0.5 / kZoom);
}

// Where librsvg is what differs: ours against resvg's reference PNG (fills
// included, so only one way): our centre lines lie on its ink.
Verdict check_against_png(const std::string& svg, const fs::path& dir, const ImageCodec& codec) {
    const Image ref = codec.read_image(svg.substr(0, svg.size() - 4) + ".png");
    Warnings w;
    const double zoom = double(ref.width) / read_drawing_file(svg, w).width;
    std::string png, why;
    if (!render_ours(svg, dir, zoom, png, why)) return {false, why};
    const Image img = codec.read_image(png);
    if (ref.width != img.width || ref.height != img.height) return {false, "canvas differs from the reference PNG"};
    // 0.5 px, plus our line's half width and antialiasing beyond the edge of a fill.
    return verdict(farthest(ink_of(img), ink_of(ref), img.width, img.height) / zoom, 0, 0.5 + 1.5 / zoom);
}

// Files librsvg 2.54 draws differently, each with its kind and reason
// (tests/io/svg_conformance_exceptions.txt): "resvg" files are checked
// against resvg's reference PNG instead; "dot" files only differ by dots
// the stylesheet's round caps draw at zero-length subpaths; "font" files
// depend on a font's glyph metrics, which a reader without fonts cannot know.
struct Exception {
    std::string kind, reason;
};
std::map<std::string, Exception> exceptions() {
    std::map<std::string, Exception> out;
    std::istringstream in(read_text_file(test::source_path("tests/io/svg_conformance_exceptions.txt")));
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const size_t a = line.find('\t'), b = line.find('\t', a + 1);
        out[line.substr(0, a)] = {line.substr(a + 1, b - a - 1), line.substr(b + 1)};
    }
    return out;
}

}  // namespace

TEST_CASE("SVG conformance: resvg's shape, path and transform files read as librsvg draws them",
          "[io][svg][shared][conformance][fp-unsafe]") {
    const auto files = test::shared_files("resvg-tests", ".svg");
    if (files.empty() || !have_rsvg()) {
        test::skip("../shared/data/resvg-tests or rsvg-convert is absent");
        return;
    }
    const fs::path dir = test::temp_folder("svg_conformance");
    std::ofstream(dir / "centre_lines.css") << kCentreLines;
    const ImageCodec codec;
    const auto exceptions_ = exceptions();
    const fs::path root = fs::path(INBETWEEN_SHARED_DIR) / "data" / "resvg-tests";
    std::ofstream report(dir / "report.tsv");
    int passed = 0, against_png = 0;
    for (const std::string& f : files) {
        const std::string name = fs::relative(f, root).string();
        const Verdict v = check_file(f, dir, codec);
        report << name << "\t" << (v.pass ? "pass" : "FAIL") << "\t" << v.why << "\n";
        passed += v.pass;
        INFO(name << ": " << v.why);
        const auto known = exceptions_.find(name);
        if (known == exceptions_.end()) {
            CHECK(v.pass);
            continue;
        }
        CHECK_FALSE(v.pass);  // passes now: take it off the list
        if (known->second.kind == "resvg") {
            const Verdict p = check_against_png(f, dir, codec);
            INFO("against resvg's PNG: " << p.why);
            CHECK(p.pass);
            against_png += p.pass;
        }
    }
    WARN(passed << " of " << files.size() << " files match librsvg, " << against_png
                << " others resvg's reference PNG; report in " << (dir / "report.tsv").string());
    fs::remove(dir / "ours.svg");
}

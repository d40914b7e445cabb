// Helpers shared by the tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "geom/stroke.h"

namespace ib::test {

// This process's scratch folder, under the system's temporary folder and
// named after the process, so two suites running at once (a developer's and
// CI's) never share one; tests/main.cpp removes it when every test passed.
inline std::filesystem::path temp_root() {
    return std::filesystem::temp_directory_path() / ("inbetween-tests-" + std::to_string(::getpid()));
}
// A fresh, empty folder for one test, in temp_root().
inline std::filesystem::path temp_folder(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path d = temp_root() / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// The reference of the proximity queries: distance from p to the segment ab,
// by projection.
inline double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + u * ab));
}

inline std::string source_path(const std::string& relative) { return std::string(INBETWEEN_SOURCE_DIR) + "/" + relative; }

// Marks the running test case skipped (data or a tool it needs is absent):
// says why, and the test executable then exits 77, which ctest reports as
// skipped (SKIP_RETURN_CODE), never as passed. The caller returns at once.
// Defined in tests/main.cpp.
void skip(const std::string& why);

// The files with `extension` under ../shared/data/FOLDER, sorted; empty when
// it is absent (tests then skip).
inline std::vector<std::string> shared_files(const std::string& folder, const std::string& extension) {
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    const fs::path dir = fs::path(INBETWEEN_SHARED_DIR) / "data" / folder;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == extension) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// The Frite documents (.xml) under ../shared/data/frite.
inline std::vector<std::string> frite_documents() { return shared_files("frite", ".xml"); }

// What a reader's call `f` fails with: the message of the Input error it
// throws, "no error", or "not an input error: ..." for another kind.
template <class F>
std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.kind() == ErrorKind::Input ? std::string(e.what()) : "not an input error: " + std::string(e.what());
    }
    return "no error";
}

// A straight stroke from a to b with n points and constant pressure.
inline Stroke line_stroke(int id, Vec2 a, Vec2 b, int n, double thickness = 2.0) {
    Stroke s;
    s.id = id;
    for (int i = 0; i < n; ++i) s.points.push_back(a + (b - a) * (double(i) / (n - 1)));
    s.pressure.assign(size_t(n), 1.0);
    s.thickness = thickness;
    return s;
}

// An arc of a circle (centre c, radius r, angles a0..a1 radians) with n points.
inline Stroke arc_stroke(int id, Vec2 c, double r, double a0, double a1, int n, double thickness = 2.0) {
    Stroke s;
    s.id = id;
    for (int i = 0; i < n; ++i) {
        const double a = a0 + (a1 - a0) * i / (n - 1);
        s.points.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    }
    s.pressure.assign(size_t(n), 1.0);
    s.thickness = thickness;
    return s;
}


// Frite's point key: the Cantor pairing of (stroke id, point index).
inline long frite_point_key(long stroke, long point) { return (stroke + point) * (stroke + point + 1) / 2 + point; }

// A Frite document of two keys (frames 0 and 10, no groups): on the first,
// stroke 0 always shows, stroke 1 appears at t = 0.5 and stroke 2
// disappears at t = 0.5, as its <strokevisibility> says (`extra` is
// appended inside that element); the second holds strokes 0 and 1 (what
// appeared stays). Strokes are lines at y = -30, 0, 30 from the centre.
inline std::string frite_visibility_document(const std::string& extra = "") {
    std::string strokes, second, visibility;
    for (int id = 0; id < 3; ++id) {
        std::string s = "<stroke id=\"" + std::to_string(id) + "\" size=\"10\" thickness=\"2\">";
        for (int i = 0; i < 10; ++i) s += std::to_string(-40 + 8 * i) + " " + std::to_string(-30 + 30 * id) + " 0 1 ";
        s += "</stroke>";
        strokes += s;
        if (id < 2) second += s;
        for (int i = 0; id > 0 && i < 10; ++i)
            visibility += std::to_string(frite_point_key(id, i)) + (id == 1 ? " 0.5 " : " -0.5 ");
    }
    return "<!DOCTYPE FriteDocument>\n<document><editor width=\"200\" height=\"100\"><layer name=\"l\" id=\"1\">"
           "<vectorkeyframe frame=\"0\"><strokes size=\"3\">" + strokes + "</strokes><strokevisibility>" + visibility +
           extra + "</strokevisibility></vectorkeyframe><vectorkeyframe frame=\"10\"><strokes size=\"2\">" + second +
           "</strokes></vectorkeyframe></layer></editor></document>";
}

}  // namespace ib::test

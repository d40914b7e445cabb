#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/warp_json.h"

using namespace ib;

namespace {

// One unit of two quads side by side; `second` gives the second key's
// vertices, `extra` more of the unit's members.
std::string lattice(const std::string& first, const std::string& second, const std::string& extra = "") {
    return R"({"format": "inbetween-lattice", "version": 1, "units": [{"cell": 10, "quads": [[0, 1, 4, 3], [1, 2, 5, 4]],
             "first": )" + first + R"(, "second": )" + second + extra + "}]}";
}
const std::string kGrid = "[[0, 0], [10, 0], [20, 0], [0, 10], [10, 10], [20, 10]]";
// The second key's quad 1 turned over: vertices 2 and 5 pulled left of 1 and 4.
const std::string kFolded = "[[0, 0], [10, 0], [4, 0], [0, 10], [10, 10], [4, 10]]";

std::string error_of(const std::string& text) {
    try {
        parse_lattice_json(text, "l.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("a lattice folded on either key is refused, naming the quad, unless the unit declares the fold",
          "[io][lattice]") {
    CHECK(parse_lattice_json(lattice(kGrid, kGrid), "l.json").second_key_folds.empty());
    CHECK(error_of(lattice(kFolded, kGrid)).find("l.json:/units/0/quads/1: on the first key is turned over") !=
          std::string::npos);
    const std::string second = error_of(lattice(kGrid, kFolded));
    CHECK(second.find("l.json:/units/0/quads/1: on the second key is turned over") != std::string::npos);
    CHECK(second.find("\"folds\"") != std::string::npos);
    // Declared: read, the fold kept, and noted for the run's warning.
    const LatticeFile f = parse_lattice_json(lattice(kGrid, kFolded, R"(, "folds": [1])"), "l.json");
    CHECK(f.units[0].folds == std::vector<int>{1});
    REQUIRE(f.second_key_folds.size() == 1);
    CHECK(f.second_key_folds[0].rfind("l.json:/units/0/quads/1: quad 1 on the second key is turned over", 0) == 0);
    // A quad declared that is not folded, or that is not there, is refused.
    CHECK(error_of(lattice(kGrid, kFolded, R"(, "folds": [0, 1])")).find("l.json:/units/0/folds/0: quad 0 is not folded") !=
          std::string::npos);
    CHECK(error_of(lattice(kGrid, kFolded, R"(, "folds": [2])")).find("l.json:/units/0/folds/0") != std::string::npos);
    // The writer keeps the declaration: written and read back, the same.
    const std::string written = write_lattice_json(f);
    CHECK(written.find("\"folds\": [1]") != std::string::npos);
    CHECK(parse_lattice_json(written, "w.json").units[0].folds == std::vector<int>{1});
}

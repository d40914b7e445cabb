#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/warp_json.h"

using namespace ib;

namespace {

// One unit of two quads side by side; `second` gives the second key's vertices.
std::string lattice(const std::string& first, const std::string& second) {
    return R"({"format": "inbetween-lattice", "version": 1, "units": [{"cell": 10, "quads": [[0, 1, 4, 3], [1, 2, 5, 4]],
             "first": )" + first + R"(, "second": )" + second + "}]}";
}
const std::string kGrid = "[[0, 0], [10, 0], [20, 0], [0, 10], [10, 10], [20, 10]]";

}  // namespace

TEST_CASE("a lattice folded on its first key is refused, on its second key noted with the quad", "[io][lattice]") {
    CHECK(parse_lattice_json(lattice(kGrid, kGrid), "l.json").second_key_folds.empty());
    // The second key's quad 1 turned over: vertices 2 and 5 pulled left of 1 and 4.
    const std::string folded = "[[0, 0], [10, 0], [4, 0], [0, 10], [10, 10], [4, 10]]";
    const LatticeFile f = parse_lattice_json(lattice(kGrid, folded), "l.json");
    REQUIRE(f.second_key_folds.size() == 1);
    CHECK(f.second_key_folds[0].rfind("l.json:/units/0/quads/1: quad 1 on the second key is turned over", 0) == 0);
    try {
        parse_lattice_json(lattice(folded, kGrid), "l.json");
        FAIL("a first-key fold was accepted");
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find("l.json:/units/0/quads/1: on the first key is turned over") != std::string::npos);
    }
}

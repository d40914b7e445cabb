#include <catch2/catch.hpp>

#include "core/diagnostics.h"

using namespace ib;

TEST_CASE("warnings and notes are kept once each, in first-seen order, each warning with its code",
          "[core][diagnostics]") {
    Warnings a;
    a.add("code", "layer 2 has no strokes");
    a.add("code", "lattice refit");
    a.add("code", "layer 2 has no strokes");
    a.note("registered 3 intervals");
    CHECK(a.list() == std::vector<std::string>{"layer 2 has no strokes", "lattice refit"});
    CHECK(a.notes() == std::vector<std::string>{"registered 3 intervals"});
    a.add("code", "lattice refit");
    a.add("empty-key", "key 4 empty");
    a.note("registered 3 intervals");
    CHECK(a.list() == std::vector<std::string>{"layer 2 has no strokes", "lattice refit", "key 4 empty"});
    CHECK(a.notes().size() == 1);
    CHECK(a.codes() == std::vector<std::string>{"code", "code", "empty-key"});  // each warning keeps its code
}

#include <catch2/catch.hpp>

#include "app/limits.h"
#include "app/scene.h"
#include "core/error.h"

using namespace ib;

namespace {
Scene scene_with_frames(long first, long last) {
    Scene s;
    s.width = s.height = 100;
    s.first_frame = first;
    s.last_frame = last;
    return s;
}
ErrorKind kind_of(const Scene& s, const ResourceLimits& l) {
    try {
        check_limits(s, l);
    } catch (const Error& e) {
        return e.kind();
    }
    return ErrorKind::Internal;  // "no error"
}
}  // namespace

TEST_CASE("limits: the frame count is the output range's", "[app][limits]") {
    ResourceLimits limits;
    Scene s = scene_with_frames(0, 20000);
    CHECK(kind_of(s, limits) == ErrorKind::Limit);
    s.output.first_frame = 5000;  // a farm job of a long scene
    s.output.last_frame = 5100;
    CHECK_NOTHROW(check_limits(s, limits));
}

TEST_CASE("limits: density grid cells, raised by --limit or a larger cell", "[app][limits]") {
    ResourceLimits limits;
    Scene s = scene_with_frames(0, 10);
    s.width = s.height = 100000;  // 8 px grid cells: 12,536 x 12,536 cells
    try {
        check_limits(s, limits);
        FAIL("no limit error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Limit);
        CHECK_THAT(e.what(), Catch::Contains("--limit grid-cells=N") && Catch::Contains("--cell"));
    }
    s.params.density.lattice_cell = 128;
    CHECK_NOTHROW(check_limits(s, limits));
    s.params.density.lattice_cell = 32;
    set_limit(limits, "grid-cells=200000000");
    CHECK_NOTHROW(check_limits(s, limits));
}

TEST_CASE("limits: set_limit takes NAME=positive integer", "[app][limits]") {
    ResourceLimits limits;
    set_limit(limits, "lattice-quads=7");
    CHECK(limits.lattice_quads == 7);
    CHECK_THROWS_AS(set_limit(limits, "lattice-quads=0"), Error);
    CHECK_THROWS_AS(set_limit(limits, "lattice-quads=1e3"), Error);
    CHECK_THROWS_AS(set_limit(limits, "no-such-limit=3"), Error);
}

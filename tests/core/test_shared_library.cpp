#include <catch2/catch.hpp>

#include "core/error.h"
#include "core/shared_library.h"

using namespace ib;

TEST_CASE("a shared library opens the first candidate that loads and finds its symbols", "[core][library]") {
    const SharedLibrary libm("the maths library", {"libinbetween-no-such.so", "libm.so.6"});
    CHECK(libm.path() == "libm.so.6");
    REQUIRE(libm.find("cos") != nullptr);
    CHECK(libm.get<double (*)(double)>("cos")(0.0) == 1.0);
    CHECK(libm.find("no_such_symbol_here") == nullptr);
    try {
        libm.get<void (*)()>("no_such_symbol_here");
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Usage);
        CHECK_THAT(std::string(e.what()), Catch::Contains("no_such_symbol_here"));
    }
    try {
        const SharedLibrary none("the PNG module", {"libinbetween-no-such.so"});
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Usage);
        CHECK_THAT(std::string(e.what()), Catch::Contains("the PNG module") && Catch::Contains("libinbetween-no-such.so"));
    }
}

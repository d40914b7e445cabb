#include <catch2/catch.hpp>

#include "core/check.h"

using namespace ib;

TEST_CASE("IB_CHECK throws an internal error naming the condition and where", "[core][check]") {
    CHECK_NOTHROW([] { IB_CHECK(1 + 1 == 2); }());
    try {
        IB_CHECK(1 + 1 == 3);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Internal);
        CHECK_THAT(std::string(e.what()), Catch::Contains("check failed: 1 + 1 == 3") &&
                                              Catch::Contains("test_check.cpp:"));
    }
}

#include <catch2/catch.hpp>

#include "app/output_options.h"
#include "app/run_request.h"

using namespace ib;

TEST_CASE("output formats turn on by name, and file prefixes must be plain names", "[app][output]") {
    OutputOptions o;
    CHECK(o.svg);
    CHECK_FALSE(o.png);
    CHECK(enable_output_format(o, "png"));
    CHECK(enable_output_format(o, "html"));
    CHECK(o.png);
    CHECK(o.html);
    CHECK_FALSE(enable_output_format(o, "gif"));  // a GIF has its own option
    CHECK(file_prefix_problem("frame").empty());
    CHECK(file_prefix_problem("walk take 2").empty());
    for (const char* bad : {"", ".", "..", "a/b", "a\\b", "tab\there"}) {
        INFO(bad);
        CHECK_FALSE(file_prefix_problem(bad).empty());
    }
    const RunRequest request;
    CHECK(request.frames.contains(LONG_MIN));  // the whole scene unless a range is asked for
    CHECK(request.frames.contains(LONG_MAX));
}

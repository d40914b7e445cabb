// Test main. Builds with assertions on (no NDEBUG: Debug, and the sanitizer
// build) trap floating-point faults (as libigl's tests do), so a NaN, a
// division by zero or an overflow aborts where it is born. The trap is armed
// per test case, around the project's own code: not in test cases tagged
// [gl] or [render] (Mesa's llvmpipe raises FP exceptions of its own), nor in
// [fp-unsafe] ones, which feed third-party parsers numbers that overflow on
// purpose (strtod on "1e999" raises FE_OVERFLOW and returns inf, correctly).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#if !defined(NDEBUG) && defined(__GLIBC__)
#include <fenv.h>

namespace {

bool traps_allowed(const Catch::TestCaseInfo& info) {
    for (const std::string& tag : info.tags)
        if (tag == "gl" || tag == "render" || tag == "fp-unsafe") return false;
    return true;
}

class FpTrapListener : public Catch::TestEventListenerBase {
public:
    using TestEventListenerBase::TestEventListenerBase;
    void testCaseStarting(const Catch::TestCaseInfo& info) override {
        std::feclearexcept(FE_ALL_EXCEPT);
        if (traps_allowed(info)) feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    }
    void testCaseEnded(const Catch::TestCaseStats&) override {
        fedisableexcept(FE_ALL_EXCEPT);
        std::feclearexcept(FE_ALL_EXCEPT);
    }
};

}  // namespace

CATCH_REGISTER_LISTENER(FpTrapListener)
#endif

#include <cstdio>
#include <filesystem>
#include <string>

#include "support.h"

namespace {
// Test cases of this process that skipped (test::skip).
int& skipped_count() {
    static int count = 0;
    return count;
}
}  // namespace

namespace ib::test {
void skip(const std::string& why) {
    std::fprintf(stderr, "skipped: %s\n", why.c_str());
    WARN("skipped: " << why);
    ++skipped_count();
}
}  // namespace ib::test

// 77 (ctest: skipped) when every test case that ran passed and one skipped.
// This process's scratch folder (test::temp_folder) is removed when every
// test case passed, and kept for a look when one failed.
int main(int argc, char* argv[]) {
    const int failures = Catch::Session().run(argc, argv);
    if (failures == 0) {
        std::error_code ec;
        std::filesystem::remove_all(ib::test::temp_root(), ec);
    }
    return failures == 0 && skipped_count() > 0 ? 77 : failures;
}

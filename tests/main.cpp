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

int main(int argc, char* argv[]) { return Catch::Session().run(argc, argv); }

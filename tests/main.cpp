// Test main. Debug builds trap floating-point faults (as libigl's tests do),
// so a NaN or division by zero aborts where it is born.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#if !defined(NDEBUG) && defined(__GLIBC__)
#include <fenv.h>
#endif

int main(int argc, char* argv[]) {
#if !defined(NDEBUG) && defined(__GLIBC__)
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
#endif
    return Catch::Session().run(argc, argv);
}

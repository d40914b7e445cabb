#include <catch2/catch.hpp>

#include <vector>

#include "core/simd.h"

namespace {

IB_INLINE_INTO_CLONES double weighted(double w, double x) { return w * x * x; }

// A loop of the kind the stamps are: compiled for AVX2 and the baseline.
IB_SIMD_CLONES double cloned_sum(const std::vector<double>& x) {
    double sum = 0;
    for (size_t i = 0; i < x.size(); ++i) sum += weighted(0.5, x[i]);
    return sum;
}

double plain_sum(const std::vector<double>& x) {
    double sum = 0;
    for (size_t i = 0; i < x.size(); ++i) sum += 0.5 * x[i] * x[i];
    return sum;
}

}  // namespace

TEST_CASE("a function with SIMD clones computes the baseline's bits", "[core][simd]") {
    std::vector<double> x;
    for (int i = 0; i < 1000; ++i) x.push_back(0.001 * i * i - 0.37 * i);
    // In order, without contraction: the clone the loader picks sums alike.
    CHECK(cloned_sum(x) == plain_sum(x));
}

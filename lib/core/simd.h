// Run-time choice of a vector instruction set for the few loops that are
// most of a frame (the Gaussian stamps, docs/performance.md). A function
// marked IB_SIMD_CLONES is compiled twice, for AVX2 and for the baseline
// x86-64, and the loader picks the one the processor runs (GCC's
// target_clones, an ifunc). The build turns floating-point contraction off
// (CMakeLists.txt: no fused multiply-add), so both clones compute the same
// bits and the output does not depend on the machine. A clone only
// vectorizes what is compiled inside it: the loop templates it calls are
// marked IB_INLINE_INTO_CLONES so that they are.
#pragma once

// ThreadSanitizer instruments the clones' ifunc resolvers, which the loader
// runs before the sanitizer's runtime is up: no clones under it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__SANITIZE_THREAD__)
#define IB_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define IB_SIMD_CLONES
#endif
#if defined(__GNUC__)
#define IB_INLINE_INTO_CLONES inline __attribute__((always_inline))
#else
#define IB_INLINE_INTO_CLONES inline
#endif

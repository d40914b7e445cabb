// Randomness keyed by the work item, never by the thread (pbrt's
// SetSequence(Hash(...)) idea): every random decision draws from an Rng seeded
// with hash(seed, key, layer, stroke, ...), so results do not depend on thread
// count, frame range or evaluation order.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace ib {

// SplitMix64 finalizer: a fast, well-mixed 64-bit bijection.
constexpr uint64_t mix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// Order-sensitive hash of a list of integers.
inline uint64_t hash_key(std::initializer_list<uint64_t> parts) {
    uint64_t h = 0x243f6a8885a308d3ull;
    for (uint64_t p : parts) h = mix64(h ^ mix64(p));
    return h;
}

// Small deterministic generator (SplitMix64 stream); same sequence on every
// platform, unlike std::uniform_real_distribution.
class Rng {
public:
    explicit Rng(uint64_t state) : state_(state) {}

    uint64_t next_u64() {
        state_ += 0x9e3779b97f4a7c15ull;
        uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return double(next_u64() >> 11) * 0x1.0p-53; }
    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Uniform integer in [0, n); n > 0.
    uint64_t below(uint64_t n) { return uint64_t(uniform() * double(n)) % n; }

private:
    uint64_t state_;
};

}  // namespace ib

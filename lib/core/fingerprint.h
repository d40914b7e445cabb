// A content fingerprint: FNV-1a over bytes, 64 bits. For telling edited
// inputs from unchanged ones (--changed-only's manifest, registration's keys
// drawn alike), not against adversaries: a match that matters is confirmed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace ib {

class Fingerprint {
public:
    Fingerprint& add_bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ull;
        return *this;
    }
    // A string and a separator after it: ("ab", "c") differs from ("a", "bc").
    Fingerprint& add(const std::string& s) {
        add_bytes(s.data(), s.size());
        h_ = (h_ ^ 0xff) * 0x100000001b3ull;
        return *this;
    }
    Fingerprint& add(long v) { return add(std::to_string(v)); }
    // The bits of a double (so -0 and 0 differ, as their bytes do).
    Fingerprint& add_bits(double v) { return add_bytes(&v, sizeof v); }

    uint64_t value() const { return h_; }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
        return buf;
    }

private:
    uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace ib

#include "core/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace ib {

// Writers format only finite numbers; anything else is a bug upstream
// (readers reject non-finite input), reported rather than written.
static void require_finite(double v) {
    if (!std::isfinite(v)) throw Error(ErrorKind::Internal, "a non-finite number reached a writer");
}

std::string format_shortest(double v) {
    require_finite(v);
    if (v == 0) return "0";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    if (r.ec != std::errc()) throw Error(ErrorKind::Internal, "number formatting failed");
    return std::string(buf, r.ptr);
}

std::string format_fixed(double v, int decimals) {
    require_finite(v);
    // Fixed notation of the largest double has 309 digits before the point.
    char buf[400];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, std::min(decimals, 60));
    if (r.ec != std::errc()) throw Error(ErrorKind::Internal, "number formatting failed");
    std::string s(buf, r.ptr);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

}  // namespace ib

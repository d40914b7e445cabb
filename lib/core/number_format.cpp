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

void append_fixed(std::string& out, double v, int decimals) {
    require_finite(v);
    // Fixed notation of the largest double has 309 digits before the point.
    char buf[400];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, std::min(decimals, 60));
    if (r.ec != std::errc()) throw Error(ErrorKind::Internal, "number formatting failed");
    const char* const start = buf;
    const char* end = r.ptr;
    if (std::find(start, end, '.') != end) {
        while (end[-1] == '0') --end;
        if (end[-1] == '.') --end;
    }
    if (end - start == 2 && buf[0] == '-' && buf[1] == '0') {
        out += '0';
        return;
    }
    out.append(start, end);
}

std::string format_fixed(double v, int decimals) {
    std::string s;
    append_fixed(s, v, decimals);
    return s;
}

}  // namespace ib

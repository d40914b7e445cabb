// Locale-independent, deterministic number formatting for every writer.
#pragma once

#include <string>

namespace ib {

// Shortest decimal text that reads back as exactly `v` ("0.1", "12", "-3.25").
std::string format_shortest(double v);

// `v` rounded to `decimals` places, trailing zeros removed ("1.5", "2", "-0" -> "0").
std::string format_fixed(double v, int decimals);
// The same text appended to `out` (no temporary string: writers of long paths).
void append_fixed(std::string& out, double v, int decimals);

}  // namespace ib

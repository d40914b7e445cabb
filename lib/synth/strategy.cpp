#include "synth/strategy.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "core/number_format.h"

namespace ib {

std::optional<Strategy> parse_strategy(const std::string& text, std::string& error) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        std::string p = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        while (!p.empty() && p.front() == ' ') p.erase(p.begin());
        while (!p.empty() && p.back() == ' ') p.pop_back();
        parts.push_back(p);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (parts.size() != 3 && parts.size() != 4) {
        error = "expected Δd,Δa,β or Δd,Δa,β,sync (e.g. 3,3,0.05), got \"" + text + "\"";
        return std::nullopt;
    }
    Strategy s;
    auto integer = [&](const std::string& p, int& out, const char* name) {
        auto r = std::from_chars(p.data(), p.data() + p.size(), out);
        if (r.ec != std::errc() || r.ptr != p.data() + p.size() || out < 0 || out > 10000) {
            error = std::string(name) + " must be a whole number of frames >= 0, got \"" + p + "\"";
            return false;
        }
        return true;
    };
    if (!integer(parts[0], s.delta_d, "Δd") || !integer(parts[1], s.delta_a, "Δa")) return std::nullopt;
    auto r = std::from_chars(parts[2].data(), parts[2].data() + parts[2].size(), s.beta);
    if (r.ec != std::errc() || r.ptr != parts[2].data() + parts[2].size() || !std::isfinite(s.beta) || s.beta < 0 ||
        s.beta > 1) {
        error = "β must be a number in [0, 1], got \"" + parts[2] + "\"";
        return std::nullopt;
    }
    if (parts.size() == 4) {
        if (parts[3] != "sync") {
            error = "the fourth field may only be \"sync\", got \"" + parts[3] + "\"";
            return std::nullopt;
        }
        s.sync = true;
    }
    return s;
}

std::string format_strategy(const Strategy& s) {
    return std::to_string(s.delta_d) + "," + std::to_string(s.delta_a) + "," + format_shortest(s.beta) +
           (s.sync ? ",sync" : "");
}

}  // namespace ib

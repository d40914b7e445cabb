#include "synth/strategy.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "core/number_format.h"
#include "core/rng.h"
#include "synth/candidates.h"

namespace ib {

Parsed<Strategy> parse_strategy(const std::string& text) {
    struct Field {
        std::string text;
        size_t offset;  // in `text`
    };
    std::vector<Field> parts;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        const size_t end = comma == std::string::npos ? text.size() : comma;
        size_t a = start, b = end;
        while (a < b && text[a] == ' ') ++a;
        while (b > a && text[b - 1] == ' ') --b;
        parts.push_back({text.substr(a, b - a), a});
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (parts.size() != 3 && parts.size() != 4)
        return ParseError{0, "expected Δd,Δa,β or Δd,Δa,β,sync (e.g. 3,3,0.05), got \"" + text + "\""};
    Strategy s;
    auto whole = [](const std::string& p, int& out) {
        auto r = std::from_chars(p.data(), p.data() + p.size(), out);
        return r.ec == std::errc() && r.ptr == p.data() + p.size() && out >= 0 && out <= 10000;
    };
    for (int k = 0; k < 2; ++k)
        if (!whole(parts[size_t(k)].text, k == 0 ? s.delta_d : s.delta_a))
            return ParseError{parts[size_t(k)].offset, std::string(k == 0 ? "Δd" : "Δa") +
                                                           " must be a whole number of frames >= 0, got \"" +
                                                           parts[size_t(k)].text + "\""};
    const std::string& beta = parts[2].text;
    auto r = std::from_chars(beta.data(), beta.data() + beta.size(), s.beta);
    if (r.ec != std::errc() || r.ptr != beta.data() + beta.size() || !std::isfinite(s.beta) || s.beta < 0 || s.beta > 1)
        return ParseError{parts[2].offset, "β must be a number in [0, 1], got \"" + beta + "\""};
    if (parts.size() == 4) {
        if (parts[3].text != "sync")
            return ParseError{parts[3].offset, "the fourth field may only be \"sync\", got \"" + parts[3].text + "\""};
        s.sync = true;
    }
    return s;
}

std::string format_strategy(const Strategy& s) {
    return std::to_string(s.delta_d) + "," + std::to_string(s.delta_a) + "," + format_shortest(s.beta) +
           (s.sync ? ",sync" : "");
}

StrategyState::StrategyState(const Strategy& strategy, uint64_t seed, std::vector<size_t> key_stroke_slot,
                             size_t key_stroke_slots)
    : strategy_(strategy),
      seed_(seed),
      slot_(std::move(key_stroke_slot)),
      history_(slot_.size()),
      key_history_(key_stroke_slots) {}

std::vector<Vec2> StrategyState::perturbed(size_t g, int fi, const std::vector<Vec2>& points,
                                           double max_mean) const {
    if (!(strategy_.beta > 0)) return points;
    Rng rng(hash_key({seed_, 0x6265u /* "be" */, uint64_t(fi), g}));
    const double b = strategy_.beta;
    double L[4] = {rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b)};
    // The mean displacement about the middle point, bounded by max_mean.
    if (max_mean < std::numeric_limits<double>::infinity() && !points.empty()) {
        const Vec2 xm = points[points.size() / 2];
        double moved = 0;
        for (const Vec2& x : points) {
            const Vec2 d = x - xm;
            moved += glm::length(Vec2(L[0] * d.x + L[1] * d.y, L[2] * d.x + L[3] * d.y));
        }
        moved /= double(points.size());
        if (moved > max_mean)
            for (double& l : L) l *= max_mean / moved;
    }
    return linear_perturbation(points, L);
}

void StrategyState::update(int fi, const std::vector<char>& shown) {
    for (size_t g = 0; g < history_.size(); ++g) {
        History& h = history_[g];
        if (shown[g]) {
            if (!h.present) {
                int lifetime = strategy_.delta_a - 1;  // further frames it must stay
                if (fi == 0 && !strategy_.sync && strategy_.delta_a > 0) {
                    // Desynchronized start: initial lifetimes in [0, Δa).
                    Rng rng(hash_key({seed_, 0x6c69u /* "li" */, g}));
                    lifetime = int(rng.below(uint64_t(strategy_.delta_a)));
                }
                h.forced_until = fi + lifetime;
            }
            h.last_present = fi;
        }
        h.present = shown[g] != 0;
    }
    for (History& kh : key_history_) kh.present = false;
    for (size_t g = 0; g < history_.size(); ++g) {
        if (!shown[g]) continue;
        History& kh = key_history_[slot_[g]];
        kh.present = true;
        kh.last_present = fi;
    }
}

}  // namespace ib

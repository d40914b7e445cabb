// Temporal strategies {Δd, Δa, β} (paper Sec. 3.4).
#pragma once

#include <optional>
#include <string>

namespace ib {

struct Strategy {
    int delta_d = 3;     // Δd: a disappearing stroke stays away at least Δd frames
    int delta_a = 3;     // Δa: an appearing stroke is kept at least Δa frames
    double beta = 0.05;  // β: linear-perturbation amplitude of kept strokes
    bool sync = false;   // first-frame lifetimes all Δa (the paper's "sync" variant)

    bool operator==(const Strategy& o) const {
        return delta_d == o.delta_d && delta_a == o.delta_a && beta == o.beta && sync == o.sync;
    }
};

// Parses "Δd,Δa,β" or "Δd,Δa,β,sync" (e.g. "3,3,0.05"); nullopt with a
// reason in `error` when malformed.
std::optional<Strategy> parse_strategy(const std::string& text, std::string& error);
std::string format_strategy(const Strategy& s);

}  // namespace ib

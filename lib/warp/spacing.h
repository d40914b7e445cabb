// Spacing: a spacing curve maps the linear time of a frame within its
// interval, s = (f - F0) / (F1 - F0), to the interpolation time t
// (docs/formats.md, "Timing").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geom/stroke.h"

namespace ib {

class Spacing {
public:
    enum class Kind { Linear, EaseIn, EaseOut, EaseInOut, Curve };

    Spacing() = default;
    static Spacing linear() { return Spacing(); }
    static Spacing ease(Kind k);
    // A monotone cubic through (s, t) knots with s and t increasing from
    // (0, 0) to (1, 1). Slopes are given (Frite stores them) or, when empty,
    // chosen by Fritsch-Carlson so that the curve stays monotone.
    static Spacing curve(std::vector<Vec2> knots, std::vector<double> slopes = {});

    double operator()(double s) const;
    Kind kind() const { return kind_; }
    const std::vector<Vec2>& knots() const { return knots_; }
    const std::vector<double>& slopes() const { return slopes_; }
    std::string name() const;

private:
    Kind kind_ = Kind::Linear;
    std::vector<Vec2> knots_;
    std::vector<double> slopes_;
};

// "linear", "ease-in", "ease-out", "ease-in-out"; nullopt otherwise.
std::optional<Spacing> spacing_from_name(const std::string& name);

// Checks knots for Spacing::curve; returns an error text or "".
std::string check_spacing_knots(const std::vector<Vec2>& knots, const std::vector<double>& slopes);

}  // namespace ib

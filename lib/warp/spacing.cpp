#include "warp/spacing.h"

#include <algorithm>
#include <cmath>

namespace ib {

Spacing Spacing::ease(Kind k) {
    Spacing s;
    s.kind_ = k;
    return s;
}

std::string check_spacing_knots(const std::vector<Vec2>& knots, const std::vector<double>& slopes) {
    if (knots.size() < 2) return "a spacing curve needs at least 2 knots";
    if (!slopes.empty() && slopes.size() != knots.size()) return "one slope per knot";
    for (size_t i = 1; i < knots.size(); ++i) {
        if (!(knots[i].x > knots[i - 1].x)) return "knot times must increase";
        if (knots[i].y < knots[i - 1].y) return "knot values must not decrease";
    }
    for (double m : slopes)
        if (!(m >= 0) || !std::isfinite(m)) return "slopes must be finite and >= 0";
    return "";
}

Spacing Spacing::curve(std::vector<Vec2> knots, std::vector<double> slopes) {
    Spacing s;
    s.kind_ = Kind::Curve;
    const size_t n = knots.size();
    if (slopes.empty()) {
        // Fritsch-Carlson: secant averages, limited so no overshoot.
        std::vector<double> delta(n - 1);
        for (size_t i = 0; i + 1 < n; ++i) delta[i] = (knots[i + 1].y - knots[i].y) / (knots[i + 1].x - knots[i].x);
        slopes.assign(n, 0.0);
        slopes[0] = delta[0];
        slopes[n - 1] = delta[n - 2];
        for (size_t i = 1; i + 1 < n; ++i)
            slopes[i] = (delta[i - 1] * delta[i] <= 0) ? 0.0 : 0.5 * (delta[i - 1] + delta[i]);
        for (size_t i = 0; i + 1 < n; ++i) {
            if (delta[i] == 0) {
                slopes[i] = slopes[i + 1] = 0;
                continue;
            }
            const double a = slopes[i] / delta[i], b = slopes[i + 1] / delta[i];
            const double h = a * a + b * b;
            if (h > 9) {
                const double tau = 3 / std::sqrt(h);
                slopes[i] = tau * a * delta[i];
                slopes[i + 1] = tau * b * delta[i];
            }
        }
    }
    s.knots_ = std::move(knots);
    s.slopes_ = std::move(slopes);
    return s;
}

double Spacing::operator()(double s) const {
    s = std::clamp(s, 0.0, 1.0);
    switch (kind_) {
        case Kind::Linear: return s;
        case Kind::EaseIn: return s * s;
        case Kind::EaseOut: return 1 - (1 - s) * (1 - s);
        case Kind::EaseInOut: return s * s * (3 - 2 * s);
        case Kind::Curve: break;
    }
    const auto& k = knots_;
    if (s <= k.front().x) return k.front().y;
    if (s >= k.back().x) return k.back().y;
    const size_t i = size_t(std::upper_bound(k.begin(), k.end(), s, [](double a, const Vec2& b) { return a < b.x; }) -
                            k.begin()) - 1;
    const double h = k[i + 1].x - k[i].x, u = (s - k[i].x) / h;
    // Cubic Hermite with the knots' slopes.
    const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
    const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
    return h00 * k[i].y + h10 * h * slopes_[i] + h01 * k[i + 1].y + h11 * h * slopes_[i + 1];
}

std::string Spacing::name() const {
    switch (kind_) {
        case Kind::Linear: return "linear";
        case Kind::EaseIn: return "ease-in";
        case Kind::EaseOut: return "ease-out";
        case Kind::EaseInOut: return "ease-in-out";
        case Kind::Curve: return "curve";
    }
    return "linear";
}

std::optional<Spacing> spacing_from_name(const std::string& name) {
    if (name == "linear") return Spacing::linear();
    if (name == "ease-in") return Spacing::ease(Spacing::Kind::EaseIn);
    if (name == "ease-out") return Spacing::ease(Spacing::Kind::EaseOut);
    if (name == "ease-in-out") return Spacing::ease(Spacing::Kind::EaseInOut);
    return std::nullopt;
}

}  // namespace ib

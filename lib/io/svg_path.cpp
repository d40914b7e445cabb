#include "io/svg_path.h"

#include <charconv>
#include <cmath>

#include <glm/geometric.hpp>

namespace ib {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

// Cursor over the path data; helpers consume and return bool (lunasvg style).
struct Scanner {
    std::string_view s;
    size_t i = 0;

    bool done() const { return i >= s.size(); }
    void skip_space() {
        while (!done() && is_space(s[i])) ++i;
    }
    void skip_space_comma() {
        skip_space();
        if (!done() && s[i] == ',') {
            ++i;
            skip_space();
        }
    }
    bool number(double& out) {
        skip_space();
        const size_t start = i;
        size_t j = i;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        size_t digits = 0;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j, ++digits;
        if (j < s.size() && s[j] == '.') {
            ++j;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j, ++digits;
        }
        if (digits == 0) return false;
        if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
            size_t k = j + 1;
            if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
            if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
                while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
                j = k;
            }
        }
        // from_chars rejects a leading '+'.
        const size_t from = s[start] == '+' ? start + 1 : start;
        auto r = std::from_chars(s.data() + from, s.data() + j, out);
        // Coordinates beyond 1e15 px are not drawings, and would overflow
        // the arc and flattening arithmetic.
        if (r.ec != std::errc() || !std::isfinite(out) || std::fabs(out) > 1e15) return false;
        i = j;
        skip_space_comma();
        return true;
    }
    bool flag(bool& out) {
        skip_space();
        if (done() || (s[i] != '0' && s[i] != '1')) return false;
        out = s[i] == '1';
        ++i;
        skip_space_comma();
        return true;
    }
    bool starts_number() {
        skip_space();
        if (done()) return false;
        const char c = s[i];
        return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
    }
};

bool is_command(char c) {
    switch (c) {
        case 'M': case 'm': case 'L': case 'l': case 'H': case 'h': case 'V': case 'v':
        case 'C': case 'c': case 'S': case 's': case 'Q': case 'q': case 'T': case 't':
        case 'A': case 'a': case 'Z': case 'z':
            return true;
        default:
            return false;
    }
}

// An SVG elliptical arc from p0 to p1 (the A command's parameters).
struct Arc {
    Vec2 p0;
    double rx, ry, phi_deg;
    bool large, sweep;
    Vec2 p1;
};

// Appends the cubic pieces of an SVG elliptical arc (SVG 1.1 appendix F.6).
void arc_to_cubics(Arc arc, std::vector<PathCommand>& out) {
    const Vec2 p0 = arc.p0, p1 = arc.p1;
    double rx = arc.rx, ry = arc.ry;
    const double phi_deg = arc.phi_deg;
    const bool large = arc.large, sweep = arc.sweep;
    if (p0 == p1) return;
    rx = std::fabs(rx);
    ry = std::fabs(ry);
    if (rx == 0 || ry == 0) {
        out.push_back({PathCommand::LineTo, {}, {}, p1});
        return;
    }
    const double phi = phi_deg * M_PI / 180.0, cp = std::cos(phi), sp = std::sin(phi);
    const Vec2 d = 0.5 * (p0 - p1);
    const Vec2 q(cp * d.x + sp * d.y, -sp * d.x + cp * d.y);
    // Radii too small to reach p1 are scaled up (F.6.6): rx sqrt(lambda),
    // computed from the radii's ratio so that tiny radii (1e-300) neither
    // underflow nor overflow.
    if (std::hypot(q.x / rx, q.y / ry) > 1) {
        const double ratio = rx / ry;
        rx = std::hypot(q.x, q.y * ratio);
        ry = std::hypot(q.x / ratio, q.y);
    }
    const double num = rx * rx * ry * ry - rx * rx * q.y * q.y - ry * ry * q.x * q.x;
    const double den = rx * rx * q.y * q.y + ry * ry * q.x * q.x;
    double coef = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
    if (large == sweep) coef = -coef;
    const Vec2 cq(coef * rx * q.y / ry, -coef * ry * q.x / rx);
    const Vec2 mid = 0.5 * (p0 + p1);
    const Vec2 c(cp * cq.x - sp * cq.y + mid.x, sp * cq.x + cp * cq.y + mid.y);
    auto angle = [](Vec2 u, Vec2 v) {
        return std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y);
    };
    const Vec2 u((q.x - cq.x) / rx, (q.y - cq.y) / ry), v((-q.x - cq.x) / rx, (-q.y - cq.y) / ry);
    const double theta1 = angle(Vec2(1, 0), u);
    double dtheta = angle(u, v);
    if (!sweep && dtheta > 0) dtheta -= 2 * M_PI;
    if (sweep && dtheta < 0) dtheta += 2 * M_PI;
    const int pieces = std::max(1, int(std::ceil(std::fabs(dtheta) / (M_PI / 2) - 1e-9)));
    const double step = dtheta / pieces;
    const double k = 4.0 / 3.0 * std::tan(step / 4);
    auto point = [&](double a) {
        const double x = rx * std::cos(a), y = ry * std::sin(a);
        return Vec2(cp * x - sp * y + c.x, sp * x + cp * y + c.y);
    };
    auto deriv = [&](double a) {
        const double x = -rx * std::sin(a), y = ry * std::cos(a);
        return Vec2(cp * x - sp * y, sp * x + cp * y);
    };
    double a = theta1;
    for (int n = 0; n < pieces; ++n) {
        const double b = a + step;
        const Vec2 e = n + 1 == pieces ? p1 : point(b);
        out.push_back({PathCommand::CubicTo, point(a) + k * deriv(a), e - k * deriv(b), e});
        a = b;
    }
}

}  // namespace

namespace {

// The normalizer: one command's numbers read from the scanner, turned into
// absolute MoveTo / LineTo / CubicTo / Close (H/V as lines, S/Q/T as cubics,
// arcs as cubic pieces), with the current point and the reflected control
// point S and T need. Returns an error message, empty on success.
struct Normalizer {
    Vec2 cur{0, 0}, start{0, 0}, last_ctrl{0, 0};
    char last_cmd = 0;  // previous command letter, upper case

    std::string command(char up, bool rel, Scanner& sc, std::vector<PathCommand>& out) {
        const Vec2 base = rel ? cur : Vec2(0, 0);
        double v[7];
        auto read = [&](int n) {
            for (int k = 0; k < n; ++k)
                if (!sc.number(v[k])) return false;
            return true;
        };
        auto cubic = [&](Vec2 c1, Vec2 c2, Vec2 p, Vec2 ctrl) {
            out.push_back({PathCommand::CubicTo, c1, c2, p});
            last_ctrl = ctrl;
            cur = p;
        };
        auto line = [&](Vec2 p) {
            cur = p;
            out.push_back({PathCommand::LineTo, {}, {}, cur});
        };
        switch (up) {
            case 'M':
                if (!read(2)) return "expected 2 numbers after moveto";
                cur = start = base + Vec2(v[0], v[1]);
                out.push_back({PathCommand::MoveTo, {}, {}, cur});
                break;
            case 'L':
                if (!read(2)) return "expected 2 numbers after lineto";
                line(base + Vec2(v[0], v[1]));
                break;
            case 'H':
                if (!read(1)) return "expected a number after horizontal lineto";
                line(Vec2(rel ? cur.x + v[0] : v[0], cur.y));
                break;
            case 'V':
                if (!read(1)) return "expected a number after vertical lineto";
                line(Vec2(cur.x, rel ? cur.y + v[0] : v[0]));
                break;
            case 'C': {
                if (!read(6)) return "expected 6 numbers after curveto";
                const Vec2 c2 = base + Vec2(v[2], v[3]);
                cubic(base + Vec2(v[0], v[1]), c2, base + Vec2(v[4], v[5]), c2);
                break;
            }
            case 'S': {
                if (!read(4)) return "expected 4 numbers after smooth curveto";
                const Vec2 c1 = (last_cmd == 'C' || last_cmd == 'S') ? 2.0 * cur - last_ctrl : cur;
                const Vec2 c2 = base + Vec2(v[0], v[1]);
                cubic(c1, c2, base + Vec2(v[2], v[3]), c2);
                break;
            }
            case 'Q': {
                if (!read(4)) return "expected 4 numbers after quadratic curveto";
                const Vec2 q = base + Vec2(v[0], v[1]), p = base + Vec2(v[2], v[3]);
                cubic(cur + 2.0 / 3.0 * (q - cur), p + 2.0 / 3.0 * (q - p), p, q);
                break;
            }
            case 'T': {
                if (!read(2)) return "expected 2 numbers after smooth quadratic curveto";
                const Vec2 q = (last_cmd == 'Q' || last_cmd == 'T') ? 2.0 * cur - last_ctrl : cur;
                const Vec2 p = base + Vec2(v[0], v[1]);
                cubic(cur + 2.0 / 3.0 * (q - cur), p + 2.0 / 3.0 * (q - p), p, q);
                break;
            }
            case 'A': {
                bool large = false, sweep = false;
                if (!sc.number(v[0]) || !sc.number(v[1]) || !sc.number(v[2]) || !sc.flag(large) ||
                    !sc.flag(sweep) || !sc.number(v[3]) || !sc.number(v[4]))
                    return "expected rx ry angle large-arc-flag sweep-flag x y after arc";
                const Vec2 p = base + Vec2(v[3], v[4]);
                arc_to_cubics({cur, v[0], v[1], v[2], large, sweep, p}, out);
                cur = p;
                break;
            }
            case 'Z':
                out.push_back({PathCommand::Close, {}, {}, start});
                cur = start;
                sc.skip_space_comma();
                break;
        }
        last_cmd = up;
        return {};
    }
};

}  // namespace

// The tokenizer: command letters as written, and implicit repetition of the
// previous command (after M/m as L/l); each command goes to the normalizer.
Parsed<std::vector<PathCommand>> parse_svg_path(std::string_view data) {
    std::vector<PathCommand> commands;
    Scanner sc{data};
    Normalizer norm;
    char cmd = 0;
    auto fail = [&](const std::string& what) -> Parsed<std::vector<PathCommand>> {
        return {ParseError{sc.i, what}, std::move(commands)};
    };
    while (true) {
        sc.skip_space();
        if (sc.done()) break;
        const char c = data[sc.i];
        if (is_command(c)) {
            cmd = c;
            ++sc.i;
        } else if (cmd != 0 && sc.starts_number() && cmd != 'Z' && cmd != 'z') {
            if (cmd == 'M') cmd = 'L';
            else if (cmd == 'm') cmd = 'l';
        } else {
            return fail(std::string("unexpected character '") + c + "'");
        }
        if (commands.empty() && cmd != 'M' && cmd != 'm') return fail("path data must start with a moveto");
        const bool rel = std::islower(static_cast<unsigned char>(cmd));
        const std::string error = norm.command(char(std::toupper(static_cast<unsigned char>(cmd))), rel, sc, commands);
        if (!error.empty()) return fail(error);
    }
    return commands;
}

// At most 2^10 = 1024 segments per cubic: a hostile path cannot turn a few
// bytes into millions of points, and a curve needing more (control points
// ~1e5 px off its chord) is drawn slightly coarser than the tolerance.
constexpr int kMaxFlattenDepth = 10;

// A cubic Bézier segment: end points and control points.
struct Cubic {
    Vec2 p0, c1, c2, p3;
};

static void flatten_cubic(const Cubic& cubic, double tol, int depth, std::vector<Vec2>& out) {
    const Vec2 &p0 = cubic.p0, &c1 = cubic.c1, &c2 = cubic.c2, &p3 = cubic.p3;
    // Flat when both control points lie within tol of the chord.
    const Vec2 d = p3 - p0;
    const double len2 = glm::dot(d, d);
    auto dist = [&](Vec2 c) {
        if (len2 == 0) return glm::distance(c, p0);
        return std::fabs((c.x - p0.x) * d.y - (c.y - p0.y) * d.x) / std::sqrt(len2);
    };
    if (depth >= kMaxFlattenDepth || std::max(dist(c1), dist(c2)) <= tol) {
        out.push_back(p3);
        return;
    }
    const Vec2 a = 0.5 * (p0 + c1), b = 0.5 * (c1 + c2), c = 0.5 * (c2 + p3);
    const Vec2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), m = 0.5 * (ab + bc);
    flatten_cubic({p0, a, ab, m}, tol, depth + 1, out);
    flatten_cubic({m, bc, c, p3}, tol, depth + 1, out);
}

std::vector<std::vector<Vec2>> flatten_path(const std::vector<PathCommand>& commands, double tolerance) {
    std::vector<std::vector<Vec2>> subpaths;
    Vec2 cur(0, 0);
    for (const PathCommand& c : commands) {
        switch (c.kind) {
            case PathCommand::MoveTo:
                subpaths.push_back({c.p});
                break;
            case PathCommand::LineTo:
            case PathCommand::Close:
                if (subpaths.empty()) subpaths.push_back({cur});
                subpaths.back().push_back(c.p);
                break;
            case PathCommand::CubicTo:
                if (subpaths.empty()) subpaths.push_back({cur});
                flatten_cubic({cur, c.c1, c.c2, c.p}, tolerance, 0, subpaths.back());
                break;
        }
        cur = c.p;
        // SVG: after Z a new segment without moveto starts at the subpath start.
        if (c.kind == PathCommand::Close) subpaths.push_back({c.p});
    }
    // Drop degenerate subpaths (a lone moveto, or the empty remainder after a final Z).
    std::vector<std::vector<Vec2>> kept;
    for (auto& s : subpaths)
        if (s.size() >= 2) kept.push_back(std::move(s));
    return kept;
}

}  // namespace ib

#include "geom/outline_centre_line.h"

#include <algorithm>
#include <cmath>

#include "geom/resample.h"

namespace ib {
namespace {

double signed_area(const std::vector<Vec2>& ring) {
    double a = 0;
    for (size_t i = 0; i < ring.size(); ++i) {
        const Vec2& p = ring[i];
        const Vec2& q = ring[(i + 1) % ring.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return a / 2;
}

// Turning at each point of a closed ring (radians, positive the way it winds).
std::vector<double> turning_angles(const std::vector<Vec2>& ring, double orientation) {
    const size_t n = ring.size();
    std::vector<double> turn(n);
    for (size_t i = 0; i < n; ++i) {
        const Vec2 a = ring[i] - ring[(i + n - 1) % n], b = ring[(i + 1) % n] - ring[i];
        turn[i] = orientation * std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
    }
    return turn;
}

// The turning summed over the 2h+1 points around each point (a sliding window).
std::vector<double> window_sums(const std::vector<double>& turn, int h) {
    const size_t n = turn.size();
    auto at = [&](std::ptrdiff_t i) { return turn[size_t((i % std::ptrdiff_t(n) + std::ptrdiff_t(n)) % std::ptrdiff_t(n))]; };
    std::vector<double> out(n);
    double sum = 0;
    for (int d = -h; d <= h; ++d) sum += at(d);
    for (size_t i = 0; i < n; ++i) {
        out[i] = sum;
        sum += at(std::ptrdiff_t(i) + h + 1) - at(std::ptrdiff_t(i) - h);
    }
    return out;
}

// The centroid of the (positive) turning within ±h of `peak`: the cap's
// middle, also where a flat end's two corners make a plateau of window sums.
size_t turning_centroid(const std::vector<double>& turn, size_t peak, int h) {
    const size_t n = turn.size();
    double sum = 0, moment = 0;
    for (int d = -h; d <= h; ++d) {
        const double t = std::max(0.0, turn[size_t(std::ptrdiff_t(peak + n) + d) % n]);
        sum += t;
        moment += t * d;
    }
    const std::ptrdiff_t shift = sum > 0 ? std::ptrdiff_t(std::lround(moment / sum)) : 0;
    return size_t(std::ptrdiff_t(peak + n) + shift) % n;
}

// The points of the ring from index `from` forward to `to`, both included.
std::vector<Vec2> ring_side(const std::vector<Vec2>& ring, size_t from, size_t to) {
    std::vector<Vec2> side;
    for (size_t i = from;; i = (i + 1) % ring.size()) {
        side.push_back(ring[i]);
        if (i == to) break;
    }
    return side;
}

// Drops the cap ends: centre points closer to the tip than half the median width.
void trim_caps(CentreLine& c) {
    const double half = median_of(c.widths) / 2;
    size_t first = 0, last = c.points.size() - 1;
    while (first + 2 < last && glm::length(c.points[first] - c.points.front()) < half) ++first;
    while (last > first + 2 && glm::length(c.points[last] - c.points.back()) < half) --last;
    c.points = std::vector<Vec2>(c.points.begin() + std::ptrdiff_t(first), c.points.begin() + std::ptrdiff_t(last) + 1);
    c.widths = std::vector<double>(c.widths.begin() + std::ptrdiff_t(first), c.widths.begin() + std::ptrdiff_t(last) + 1);
}

}  // namespace

bool outline_centre_line(const std::vector<Vec2>& outline, CentreLine& out, std::string& why) {
    std::vector<Vec2> closed = outline;
    if (closed.size() < 3) {
        why = "fewer than 3 points";
        return false;
    }
    if (closed.front() != closed.back()) closed.push_back(closed.front());
    const double perimeter = arc_length(closed);
    const size_t n = size_t(std::clamp(std::ceil(perimeter), 32.0, 4096.0));
    std::vector<Vec2> ring = resample_uniform(closed, n + 1);
    ring.pop_back();  // the closing point
    const double step = perimeter / double(n);
    const double area = signed_area(ring);
    if (!(std::fabs(area) > 0)) {
        why = "no area";
        return false;
    }
    // Width estimate: a stroke of length L and width w has area ~ L w and perimeter ~ 2 L.
    const double width = 2 * std::fabs(area) / perimeter;
    // Clamped as a double first: a degenerate outline (a scale of 1e-98 on
    // one axis) can put width / step far beyond what an int holds.
    const int h = int(std::clamp(std::ceil(0.75 * M_PI * width / 2 / step), 1.0, double(n / 8)));
    const std::vector<double> turn = turning_angles(ring, area > 0 ? 1.0 : -1.0);
    const std::vector<double> turning = window_sums(turn, h);
    const size_t cap1 = size_t(std::max_element(turning.begin(), turning.end()) - turning.begin());
    size_t cap2 = cap1;
    for (size_t i = 0; i < n; ++i) {
        const size_t apart = std::min((i + n - cap1) % n, (cap1 + n - i) % n);
        if (apart >= n / 4 && (cap2 == cap1 || turning[i] > turning[cap2])) cap2 = i;
    }
    if (cap2 == cap1 || turning[cap1] < 0.5 * M_PI || turning[cap2] < 0.5 * M_PI) {
        why = "it has no two stroke ends (it is a filled region, not a brush stroke)";
        return false;
    }
    const size_t tip1 = turning_centroid(turn, cap1, h), tip2 = turning_centroid(turn, cap2, h);
    const std::vector<Vec2> a = ring_side(ring, tip1, tip2);
    std::vector<Vec2> b = ring_side(ring, tip2, tip1);
    std::reverse(b.begin(), b.end());
    const size_t m = size_t(std::clamp(std::ceil(std::max(arc_length(a), arc_length(b)) / 2), 2.0, 2048.0));
    const std::vector<Vec2> ua = resample_uniform(a, m), ub = resample_uniform(b, m);
    out.points.clear();
    out.widths.clear();
    for (size_t k = 0; k < m; ++k) {
        out.points.push_back((ua[k] + ub[k]) * 0.5);
        out.widths.push_back(glm::length(ua[k] - ub[k]));
    }
    trim_caps(out);
    // A stroke is longer than it is wide; a wider outline is a filled region
    // unless it is small enough to be a dot.
    const BBox box = bbox(ring);
    if (median_of(out.widths) > 0.5 * arc_length(out.points) && glm::length(box.hi - box.lo) > kMaxDotSize) {
        why = "it is as wide as it is long (a filled region, not a brush stroke)";
        return false;
    }
    return true;
}

bool polygon_contains(const std::vector<Vec2>& poly, Vec2 p) {
    bool inside = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2 &a = poly[i], &b = poly[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

}  // namespace ib

#include "geom/ink.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "geom/resample.h"

namespace ib {

namespace {

constexpr int kTile = 16;  // pixels per tile side

// A pixel of the canvas: its alpha, and for the stroke being added (the
// one tagged `stroke`) the alpha before it and its coverage so far, so that
// a stroke composites once whatever number of its segments cover the pixel.
struct Pixel {
    float alpha = 0, before = 0, cover = 0;
    uint32_t stroke = 0;  // 0: none yet; strokes are numbered from 1
};

// Pixels in sparse square tiles, created on first touch.
class TiledImage {
public:
    Pixel& at(int64_t x, int64_t y) {
        const int64_t tx = floor_div(x), ty = floor_div(y);
        const int64_t key = tx * 0x1000000 + ty;
        if (!last_ || key != last_key_) {  // neighbouring pixels share a tile: look it up once
            std::vector<Pixel>& tile = tiles_[key];
            if (tile.empty()) tile.resize(kTile * kTile);
            last_ = tile.data();
            last_key_ = key;
        }
        return last_[size_t((y - ty * kTile) * kTile + (x - tx * kTile))];
    }
    const std::unordered_map<int64_t, std::vector<Pixel>>& tiles() const { return tiles_; }

private:
    static int64_t floor_div(int64_t v) { return v >= 0 ? v / kTile : -((-v + kTile - 1) / kTile); }
    std::unordered_map<int64_t, std::vector<Pixel>> tiles_;  // rehashing moves no vector's data
    Pixel* last_ = nullptr;
    int64_t last_key_ = 0;
};

// Coverage of a pixel whose centre lies d px from the centre line of a
// stroke of half-width r: the share of a 1-px box across an edge, and for
// hairlines (r < ½) their width's share of the pixel.
double edge_coverage(double d, double r) {
    if (r >= 0.5) return std::clamp(r + 0.5 - d, 0.0, 1.0);
    return 2 * r * std::clamp(1.0 - d, 0.0, 1.0);
}

// The x range, on the line y = yc, of the points within R of segment ab
// (a capsule: convex, so the range is the hull of its two end discs' and
// its band's), widened by a hair so that rounding loses no pixel the
// distance test would keep. False when the line misses it.
bool capsule_row(Vec2 a, Vec2 b, double R, double yc, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const Vec2& e : {a, b}) {
        const double dy = yc - e.y;
        if (dy * dy >= R * R) continue;
        const double half = std::sqrt(R * R - dy * dy);
        lo = std::min(lo, e.x - half);
        hi = std::max(hi, e.x + half);
    }
    const Vec2 ab = b - a;
    const double len = glm::length(ab);
    if (len > 0) {
        // Points a + s ab/len + w n/len with s in [0, len], |w| <= R; on
        // the line, x is linear in (s, w): the band's range is that of its
        // four corners' crossings, found by clipping the band to the row.
        double band_lo = -std::numeric_limits<double>::infinity(), band_hi = -band_lo;
        auto clip = [&](double k, double c, double min, double max) {  // min <= k x + c <= max
            if (k == 0) {
                if (c < min || c > max) band_lo = std::numeric_limits<double>::infinity();
                return;
            }
            double x0 = (min - c) / k, x1 = (max - c) / k;
            if (x0 > x1) std::swap(x0, x1);
            band_lo = std::max(band_lo, x0);
            band_hi = std::min(band_hi, x1);
        };
        const double dy = yc - a.y;
        clip(ab.x, ab.y * dy - ab.x * a.x, 0, len * len);            // 0 <= (p - a) . ab <= |ab|^2
        clip(-ab.y, ab.x * dy + ab.y * a.x, -R * len, R * len);       // |ab x (p - a)| <= R |ab|
        if (band_lo <= band_hi) {
            lo = std::min(lo, band_lo);
            hi = std::max(hi, band_hi);
        }
    }
    if (!(lo <= hi)) return false;
    const double hair = 1e-6 * (1 + std::fabs(lo) + std::fabs(hi));
    lo -= hair;
    hi += hair;
    return true;
}

// A stroke's centre line in pixels: points and half-widths.
struct Outline {
    std::vector<Vec2> p;
    std::vector<double> r;
};

// Drops points that lie within `tolerance` px of the chord between their kept
// neighbours, half-width within `tolerance` of the chord's interpolated one
// (at most 16 points per chord, so the check stays cheap).
void simplify(Outline& o, double tolerance) {
    const size_t n = o.p.size();
    if (n < 3) return;
    auto fits = [&](size_t i, size_t m) {
        const Vec2 ab = o.p[m] - o.p[i];
        const double len2 = glm::dot(ab, ab);
        for (size_t q = i + 1; q < m; ++q) {
            const double u = len2 > 0 ? std::clamp(glm::dot(o.p[q] - o.p[i], ab) / len2, 0.0, 1.0) : 0.0;
            if (glm::length(o.p[q] - (o.p[i] + u * ab)) > tolerance) return false;
            if (std::fabs(o.r[q] - (o.r[i] + u * (o.r[m] - o.r[i]))) > tolerance) return false;
        }
        return true;
    };
    // In place: the w-th kept point is written over index w <= j, and
    // fits() only reads indices >= i, the last kept point's.
    size_t i = 0, w = 1;
    while (i + 1 < n) {
        size_t j = i + 1;
        while (j + 1 < n && j + 1 - i <= 16 && fits(i, j + 1)) ++j;
        o.p[w] = o.p[j];
        o.r[w] = o.r[j];
        ++w;
        i = j;
    }
    o.p.resize(w);
    o.r.resize(w);
}

// One stroke composited "over" the image, A <- A + a c (1 - A), with c its
// coverage of the pixel (the max over its segments: round joins and caps)
// and a its opacity. Returns the alpha it added.
double composite_stroke(const Outline& o, float opacity, uint32_t id, TiledImage& image) {
    double added = 0;
    const size_t n = o.p.size();
    for (size_t i = 0; i < std::max<size_t>(n, 2) - 1; ++i) {
        const size_t j = std::min(i + 1, n - 1);
        const Vec2 a = o.p[i], b = o.p[j];
        const double ra = o.r[i], rb = o.r[j];
        const Vec2 ab = b - a;
        const double len2 = glm::dot(ab, ab);
        const double inv_len2 = len2 > 1e-200 ? 1 / len2 : 0.0;  // a dot: u = 0
        const double outside2 = std::max(1.0, (std::max(ra, rb) + 0.5) * (std::max(ra, rb) + 0.5));  // no coverage beyond
        const double R = std::sqrt(outside2);
        const int64_t y0 = int64_t(std::floor(std::min(a.y, b.y) - R)), y1 = int64_t(std::ceil(std::max(a.y, b.y) + R));
        for (int64_t y = y0; y <= y1; ++y) {
            double lo, hi;  // pixel centres of this row within R of the segment
            if (!capsule_row(a, b, R, double(y) + 0.5, lo, hi)) continue;
            const int64_t x0 = int64_t(std::floor(lo - 0.5)), x1 = int64_t(std::ceil(hi - 0.5));
            for (int64_t x = x0; x <= x1; ++x) {
                const Vec2 c(double(x) + 0.5, double(y) + 0.5);
                const double u = std::clamp(glm::dot(c - a, ab) * inv_len2, 0.0, 1.0);
                const Vec2 off = c - (a + u * ab);
                const double d2 = glm::dot(off, off);
                if (d2 >= outside2) continue;
                const float cov = float(edge_coverage(std::sqrt(d2), ra + u * (rb - ra)));
                if (!(cov > 0)) continue;
                Pixel& p = image.at(x, y);
                if (p.stroke != id) {
                    p.stroke = id;
                    p.before = p.alpha;
                    p.cover = 0;
                }
                if (!(cov > p.cover)) continue;
                p.cover = cov;
                const float alpha = p.before + opacity * cov * (1 - p.before);
                added += double(alpha - p.alpha);
                p.alpha = alpha;
            }
        }
    }
    return added;
}

}  // namespace

double ink_scale_for(const std::vector<const Stroke*>& strokes, double max_pixels) {
    double pixels = 0;  // about what composite_stroke visits at scale 1
    for (const Stroke* s : strokes) {
        if (s->points.size() == 1) pixels += (s->width(0) + 2) * (s->width(0) + 2);  // a dot
        for (size_t i = 0; i + 1 < s->points.size(); ++i) {
            const double reach = std::max(s->width(i), s->width(i + 1)) + 2;
            pixels += (glm::distance(s->points[i], s->points[i + 1]) + reach) * reach;
        }
    }
    return pixels > max_pixels ? std::sqrt(max_pixels / pixels) : 1.0;
}

struct InkCanvas::Pixels {
    TiledImage image;
    uint32_t strokes = 0;
    Outline outline;  // the stroke being added
};

InkCanvas::InkCanvas(double scale, double tolerance)
    : scale_(scale), tolerance_(tolerance), pixels_(std::make_unique<Pixels>()) {}
InkCanvas::~InkCanvas() = default;

double InkCanvas::add(const Stroke& s, double width_scale) { return add_along(s, s.points, width_scale); }

double InkCanvas::add(const Stroke& s, const std::vector<Vec2>& points) { return add_along(s, points, 1.0); }

double InkCanvas::add_along(const Stroke& s, const std::vector<Vec2>& points, double width_scale) {
    if (points.empty()) return 0.0;
    Outline& o = pixels_->outline;
    o.p.resize(points.size());
    o.r.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        o.p[i] = points[i] * scale_;
        o.r[i] = 0.5 * (i < s.size() ? s.width(i) : s.thickness) * width_scale * scale_;
    }
    if (tolerance_ > 0) simplify(o, tolerance_);
    const float opacity = float(s.color.a) / 255.0f;
    const double added = composite_stroke(o, opacity, ++pixels_->strokes, pixels_->image) / (scale_ * scale_);
    ink_ += added;
    return added;
}

double InkCanvas::summed_ink() const {
    // Summed tile by tile in key order, so the total does not depend on the
    // hash map's layout.
    std::vector<std::pair<int64_t, double>> sums;
    for (const auto& [key, tile] : pixels_->image.tiles()) {
        double t = 0;
        for (const Pixel& p : tile) t += p.alpha;
        sums.push_back({key, t});
    }
    std::sort(sums.begin(), sums.end());
    double sum = 0;
    for (const auto& [key, t] : sums) sum += t;
    return sum / (scale_ * scale_);
}

double rendered_ink(const std::vector<const Stroke*>& strokes, double scale) {
    InkCanvas canvas(scale);
    for (const Stroke* s : strokes) canvas.add(*s);
    return canvas.summed_ink();
}

double mean_ink_distance(const std::vector<const std::vector<Vec2>*>& polylines, const SegmentIndex& index,
                         double step) {
    std::vector<WeightedPoint> samples;
    double weighted = 0, total = 0;
    for (const std::vector<Vec2>* line : polylines) {
        samples.clear();
        resample_weighted(*line, step, samples);
        for (const WeightedPoint& w : samples) {
            weighted += w.weight * index.distance(w.p);
            total += w.weight;
        }
    }
    return total > 0 ? weighted / total : 0.0;
}

}  // namespace ib

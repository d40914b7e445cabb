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
    static constexpr int kShift = 4;  // kTile = 2^kShift
    static_assert(kTile == 1 << kShift, "tiles are a power of two wide");

    // The tile holding pixel (tx * kTile, ty * kTile), created blank on first use.
    Pixel* tile(int64_t tx, int64_t ty) {
        std::vector<Pixel>& tile = tiles_[tx * 0x1000000 + ty];
        if (tile.empty()) {
            if (spare_.empty()) {
                tile.resize(kTile * kTile);
            } else {
                tile = std::move(spare_.back());
                spare_.pop_back();
                std::fill(tile.begin(), tile.end(), Pixel{});
            }
        }
        return tile.data();
    }
    const std::unordered_map<int64_t, std::vector<Pixel>>& tiles() const { return tiles_; }

    // Blank again; the tiles' memory is kept for the next picture (no
    // allocation, no page faults: a budget renders a few pictures a frame).
    void clear() {
        for (auto& entry : tiles_) spare_.push_back(std::move(entry.second));
        tiles_.clear();
    }
    // Blank, its memory given back.
    void release() {
        tiles_ = {};
        spare_ = {};
    }

private:
    std::unordered_map<int64_t, std::vector<Pixel>> tiles_;  // rehashing moves no vector's data
    std::vector<std::vector<Pixel>> spare_;
};

// One row of pixels, walked left to right: a tile is looked up when the
// walk enters it, not at every pixel (an arithmetic shift floors negative
// coordinates too; shifting a negative value left would be undefined, so
// tile origins are multiplied back).
class TileRow {
public:
    TileRow(TiledImage& image, int64_t y)
        : image_(image), ty_(y >> TiledImage::kShift), offset_(size_t((y - ty_ * kTile) * kTile)) {}
    Pixel& at(int64_t x) {
        const int64_t tx = x >> TiledImage::kShift;
        if (!tile_ || tx != tx_) {
            tile_ = image_.tile(tx, ty_);
            tx_ = tx;
        }
        return tile_[offset_ + size_t(x - tx * kTile)];
    }

private:
    TiledImage& image_;
    int64_t ty_, tx_ = 0;
    size_t offset_;
    Pixel* tile_ = nullptr;
};

// Coverage of a pixel whose centre lies d px from the centre line of a
// stroke of half-width r: the share of a 1-px box across an edge, and for
// hairlines (r < ½) their width's share of the pixel.
double edge_coverage(double d, double r) {
    if (r >= 0.5) return std::clamp(r + 0.5 - d, 0.0, 1.0);
    return 2 * r * std::clamp(1.0 - d, 0.0, 1.0);
}

// The points within R of segment ab (a capsule), row by row. The range on a
// row is the hull of its two end discs' and its band's, widened by a hair
// so that rounding loses no pixel the distance test would keep; what is
// constant along the segment is computed once.
class CapsuleRows {
public:
    CapsuleRows(Vec2 a, Vec2 b, double R) : a_(a), b_(b), R_(R), R2_(R * R), ab_(b - a), len_(glm::length(ab_)) {
        // The band: points a + s ab/len + w n/len, s in [0, len], |w| <= R,
        // i.e. 0 <= (p - a) . ab <= |ab|^2 and |ab x (p - a)| <= R |ab|;
        // on a row each is linear in x, with slopes ab.x and -ab.y.
        inv_along_ = ab_.x != 0 ? 1 / ab_.x : 0.0;
        inv_across_ = ab_.y != 0 ? -1 / ab_.y : 0.0;
    }

    // False when the row y = yc misses the capsule.
    bool row(double yc, double& lo, double& hi) const {
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (const Vec2& e : {a_, b_}) {
            const double dy = yc - e.y;
            if (dy * dy >= R2_) continue;
            const double half = std::sqrt(R2_ - dy * dy);
            lo = std::min(lo, e.x - half);
            hi = std::max(hi, e.x + half);
        }
        if (len_ > 0) {
            double band_lo = -std::numeric_limits<double>::infinity(), band_hi = -band_lo;
            const double dy = yc - a_.y;
            clip(ab_.x, inv_along_, ab_.y * dy - ab_.x * a_.x, 0, len_ * len_, band_lo, band_hi);
            clip(-ab_.y, inv_across_, ab_.x * dy + ab_.y * a_.x, -R_ * len_, R_ * len_, band_lo, band_hi);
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

private:
    // Narrows [lo, hi] to the x with min <= k x + c <= max (inv_k = 1 / k).
    static void clip(double k, double inv_k, double c, double min, double max, double& lo, double& hi) {
        if (k == 0) {
            if (c < min || c > max) lo = std::numeric_limits<double>::infinity();
            return;
        }
        double x0 = (min - c) * inv_k, x1 = (max - c) * inv_k;
        if (x0 > x1) std::swap(x0, x1);
        lo = std::max(lo, x0);
        hi = std::min(hi, x1);
    }

    Vec2 a_, b_;
    double R_, R2_;
    Vec2 ab_;
    double len_, inv_along_, inv_across_;
};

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
        // Rows and pixels whose centres (y + ½, x + ½) lie within R, give or
        // take a hair: the others have no coverage.
        const double top = std::min(a.y, b.y) - R - 0.5, bottom = std::max(a.y, b.y) + R - 0.5;
        const double hair = 1e-6 * (1 + std::fabs(top) + std::fabs(bottom));
        const int64_t y0 = int64_t(std::ceil(top - hair)), y1 = int64_t(std::floor(bottom + hair));
        const CapsuleRows capsule(a, b, R);
        for (int64_t y = y0; y <= y1; ++y) {
            double lo, hi;  // pixel centres of this row within R of the segment
            if (!capsule.row(double(y) + 0.5, lo, hi)) continue;
            const int64_t x0 = int64_t(std::ceil(lo - 0.5)), x1 = int64_t(std::floor(hi - 0.5));
            TileRow row(image, y);
            for (int64_t x = x0; x <= x1; ++x) {
                const Vec2 c(double(x) + 0.5, double(y) + 0.5);
                const double u = std::clamp(glm::dot(c - a, ab) * inv_len2, 0.0, 1.0);
                const Vec2 off = c - (a + u * ab);
                const double d2 = glm::dot(off, off);
                if (d2 >= outside2) continue;
                const float cov = float(edge_coverage(std::sqrt(d2), ra + u * (rb - ra)));
                if (!(cov > 0)) continue;
                Pixel& p = row.at(x);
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

void InkCanvas::reset(double scale, double tolerance) {
    scale_ = scale;
    tolerance_ = tolerance;
    pixels_->image.clear();
    pixels_->strokes = 0;
    ink_ = 0;
}

void InkCanvas::release() {
    pixels_->image.release();
    pixels_->strokes = 0;
    ink_ = 0;
}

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

#include "geom/ink.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "geom/resample.h"

namespace ib {

namespace {

constexpr int kTile = 16;  // pixels per tile side (a stroke's tiles are cleared and scanned: small ones waste little)

// Pixels in sparse square tiles, created on first touch.
class TiledImage {
public:
    float& at(int64_t x, int64_t y) {
        const int64_t tx = floor_div(x), ty = floor_div(y);
        const int64_t key = tx * 0x1000000 + ty;
        if (!last_ || key != last_key_) {  // neighbouring pixels share a tile: look it up once
            std::vector<float>& tile = tiles_[key];
            if (tile.empty()) tile.assign(kTile * kTile, 0.0f);
            last_ = tile.data();
            last_key_ = key;
        }
        return last_[size_t((y - ty * kTile) * kTile + (x - tx * kTile))];
    }
    std::unordered_map<int64_t, std::vector<float>>& tiles() {
        last_ = nullptr;  // the caller may add tiles
        return tiles_;
    }

private:
    static int64_t floor_div(int64_t v) { return v >= 0 ? v / kTile : -((-v + kTile - 1) / kTile); }
    std::unordered_map<int64_t, std::vector<float>> tiles_;  // rehashing moves no vector's data
    float* last_ = nullptr;
    int64_t last_key_ = 0;
};

// Coverage of a pixel whose centre lies d px from the centre line of a
// stroke of half-width r: the share of a 1-px box across an edge, and for
// hairlines (r < ½) their width's share of the pixel.
double edge_coverage(double d, double r) {
    if (r >= 0.5) return std::clamp(r + 0.5 - d, 0.0, 1.0);
    return 2 * r * std::clamp(1.0 - d, 0.0, 1.0);
}

// One stroke's coverage (max over its segments: round joins and caps) into `cover`.
void cover_stroke(const Stroke& s, double scale, TiledImage& cover) {
    const size_t n = s.points.size();
    for (size_t i = 0; i < std::max<size_t>(n, 2) - 1; ++i) {
        const size_t j = std::min(i + 1, n - 1);
        const Vec2 a = s.points[i] * scale, b = s.points[j] * scale;
        const double ra = 0.5 * s.width(i) * scale, rb = 0.5 * s.width(j) * scale;
        const double reach = std::max(ra, rb) + 1;
        const int64_t x0 = int64_t(std::floor(std::min(a.x, b.x) - reach)), x1 = int64_t(std::ceil(std::max(a.x, b.x) + reach));
        const int64_t y0 = int64_t(std::floor(std::min(a.y, b.y) - reach)), y1 = int64_t(std::ceil(std::max(a.y, b.y) + reach));
        const Vec2 ab = b - a;
        const double len2 = glm::dot(ab, ab);
        for (int64_t y = y0; y <= y1; ++y)
            for (int64_t x = x0; x <= x1; ++x) {
                const Vec2 c(double(x) + 0.5, double(y) + 0.5);
                const double u = len2 > 1e-200 ? std::clamp(glm::dot(c - a, ab) / len2, 0.0, 1.0) : 0.0;
                const double d = glm::length(c - (a + u * ab));
                const double cov = edge_coverage(d, ra + u * (rb - ra));
                if (cov <= 0) continue;
                float& v = cover.at(x, y);
                v = std::max(v, float(cov));
            }
    }
}

}  // namespace

double ink_scale_for(const std::vector<const Stroke*>& strokes, double max_pixels) {
    double pixels = 0;  // about what cover_stroke visits at scale 1
    for (const Stroke* s : strokes) {
        if (s->points.size() == 1) pixels += (s->width(0) + 2) * (s->width(0) + 2);  // a dot
        for (size_t i = 0; i + 1 < s->points.size(); ++i) {
            const double reach = std::max(s->width(i), s->width(i + 1)) + 2;
            pixels += (glm::distance(s->points[i], s->points[i + 1]) + reach) * reach;
        }
    }
    return pixels > max_pixels ? std::sqrt(max_pixels / pixels) : 1.0;
}

double rendered_ink(const std::vector<const Stroke*>& strokes, double scale) {
    TiledImage alpha;
    for (const Stroke* s : strokes) {
        if (s->points.empty()) continue;
        TiledImage cover;
        cover_stroke(*s, scale, cover);
        const float opacity = float(s->color.a) / 255.0f;
        // "Over": A <- A + a (1 - A), pixel by pixel of the stroke's tiles.
        for (auto& [key, tile] : cover.tiles()) {
            std::vector<float>& out = alpha.tiles()[key];
            if (out.empty()) out.assign(kTile * kTile, 0.0f);
            for (size_t p = 0; p < tile.size(); ++p)
                if (tile[p] > 0) out[p] += opacity * tile[p] * (1 - out[p]);
        }
    }
    // Summed tile by tile in key order, so the total does not depend on the
    // hash map's layout.
    std::vector<std::pair<int64_t, double>> sums;
    for (auto& [key, tile] : alpha.tiles()) {
        double t = 0;
        for (float v : tile) t += v;
        sums.push_back({key, t});
    }
    std::sort(sums.begin(), sums.end());
    double sum = 0;
    for (const auto& [key, t] : sums) sum += t;
    return sum / (scale * scale);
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

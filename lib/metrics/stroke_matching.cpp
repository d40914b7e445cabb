#include "metrics/stroke_matching.h"

#include <algorithm>
#include <tuple>

#include "core/check.h"

namespace ib {

double stroke_distance(const TrackedStroke& a, const TrackedStroke& b) {
    IB_CHECK(a.points.size() == b.points.size());
    if (a.points.empty()) return 0;
    double sum = 0;
    for (size_t i = 0; i < a.points.size(); ++i) sum += glm::distance(a.points[i], b.points[i]);
    return sum / double(a.points.size());
}

std::vector<int> match_strokes(const std::vector<TrackedStroke>& a, const std::vector<TrackedStroke>& b) {
    std::vector<std::tuple<double, int, int>> pairs;
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j)
            if (a[i].side == b[j].side && a[i].key_stroke == b[j].key_stroke &&
                a[i].points.size() == b[j].points.size())
                pairs.emplace_back(stroke_distance(a[i], b[j]), int(i), int(j));
    std::sort(pairs.begin(), pairs.end());
    std::vector<int> match(a.size(), -1);
    std::vector<char> used(b.size(), 0);
    for (const auto& pair : pairs) {
        const int i = std::get<1>(pair), j = std::get<2>(pair);
        if (match[size_t(i)] >= 0 || used[size_t(j)]) continue;
        match[size_t(i)] = j;
        used[size_t(j)] = 1;
    }
    return match;
}

}  // namespace ib

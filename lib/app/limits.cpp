#include "app/limits.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "app/scene.h"
#include "core/error.h"
#include "core/number_format.h"
#include "density/density_engine.h"
#include "density/grid.h"
#include "core/text.h"

namespace ib {

namespace {

struct Named {
    const char* name;
    long ResourceLimits::*field;
};
constexpr Named kLimits[] = {
    {"points-per-stroke", &ResourceLimits::points_per_stroke},
    {"strokes-per-key", &ResourceLimits::strokes_per_key},
    {"frames", &ResourceLimits::frames},
    {"candidate-points-per-key", &ResourceLimits::candidate_points_per_key},
    {"lattice-quads", &ResourceLimits::lattice_quads},
    {"grid-cells", &ResourceLimits::grid_cells},
};

// Points a stroke has once its long segments are subdivided to max_segment.
double subdivided_points(const Stroke& s, double max_segment) {
    double n = double(s.points.size());
    for (size_t i = 1; i < s.points.size(); ++i)
        n += std::floor(glm::distance(s.points[i - 1], s.points[i]) / max_segment);
    return n;
}

}  // namespace

Error limit_exceeded(const std::string& where, const std::string& what, double value, long limit, const char* name) {
    return Error(ErrorKind::Limit, FileLoc{where},
                 what + " (" + std::to_string(long(std::min(value, 9e18))) + ") exceeds the limit of " +
                     std::to_string(limit) + " (raise it with --limit " + name + "=N)");
}

void set_limit(ResourceLimits& limits, const std::string& assignment) {
    const size_t eq = assignment.find('=');
    const std::string name = assignment.substr(0, eq);
    for (const Named& n : kLimits) {
        if (name != n.name) continue;
        const std::string value = eq == std::string::npos ? "" : assignment.substr(eq + 1);
        const std::optional<long> v = parse_integer(value);
        if (!v || *v <= 0)
            throw Error(ErrorKind::Usage, "--limit " + name + ": expected a positive integer, got \"" + value + "\"");
        limits.*n.field = *v;
        return;
    }
    throw Error(ErrorKind::Usage, "--limit: unknown limit \"" + name +
                                      "\" (points-per-stroke, strokes-per-key, frames, candidate-points-per-key, lattice-quads, grid-cells)");
}

void check_key_limits(const std::vector<Stroke>& strokes, const std::string& source, const std::string& layer,
                      double max_segment, double candidates_per_stroke, const ResourceLimits& limits) {
    if (double(strokes.size()) > double(limits.strokes_per_key))
        throw limit_exceeded(source, "layer \"" + layer + "\": stroke count", double(strokes.size()),
                             limits.strokes_per_key, "strokes-per-key");
    double points = 0;
    for (const Stroke& s : strokes) {
        const double p = subdivided_points(s, max_segment);
        if (p > double(limits.points_per_stroke))
            throw limit_exceeded(source, "stroke " + std::to_string(s.id) + ": points after subdivision", p,
                                 limits.points_per_stroke, "points-per-stroke");
        points += p;
    }
    const double n = candidates_per_stroke + 1;
    if (n * points > double(limits.candidate_points_per_key))
        throw limit_exceeded(source, "layer \"" + layer + "\": candidate points (N + 1 = " + std::to_string(long(n)) +
                                         " per key point)",
                             n * points, limits.candidate_points_per_key, "candidate-points-per-key");
}

void check_limits(const Scene& scene, const RunRequest& request) {
    const ResourceLimits& limits = request.limits;
    const double frames = frames_to_make(scene, request).count();
    if (frames > double(limits.frames)) throw limit_exceeded("", "the run's frame count", frames, limits.frames, "frames");
    // Each synthesis job holds a few density maps of the grid (Sec. 3.2).
    const GridSpec grid = density_grid(scene);
    const double cells = double(grid.nx) * double(grid.ny);
    // Cells are indexed by 32-bit integers (CpuDensityEngine), whatever the limit.
    const long max_cells = std::min<long>(limits.grid_cells, kMaxGridCells);
    if (cells > double(max_cells))
        throw Error(ErrorKind::Limit, "a " + std::to_string(long(scene.width)) + "x" + std::to_string(long(scene.height)) +
                                          " canvas with lattice cell " + format_shortest(scene.params.density.lattice_cell) +
                                          " px needs a density grid of " + std::to_string(grid.nx) + "x" +
                                          std::to_string(grid.ny) + " cells, over the limit of " +
                                          std::to_string(max_cells) +
                                          " (use a larger --cell, or raise it with --limit grid-cells=N)");
    for (const LayerTrack& t : scene.layers) {
        for (const LayerKey& k : t.keys)
            check_key_limits(k.strokes, k.source, t.name, scene.max_segment, double(scene.params.candidates.per_stroke),
                             limits);
        for (const IntervalSpec& iv : t.intervals) {
            if (!iv.lattice) continue;
            for (size_t u = 0; u < iv.lattice->unit_count(); ++u) {
                const double quads = double(iv.lattice->unit(u).lattice.quads.size());
                if (quads > double(limits.lattice_quads))
                    throw limit_exceeded("", "layer \"" + t.name + "\": lattice quads", quads, limits.lattice_quads,
                                   "lattice-quads");
            }
        }
    }
}

}  // namespace ib

#include "app/auto_register.h"

#include <algorithm>
#include <memory>

#include "app/limits.h"
#include "app/run_plan.h"
#include "app/scene.h"
#include "core/number_format.h"
#include "warp/lattice_warp.h"

namespace ib {

std::optional<RegisterMode> parse_register_mode(const std::string& name) {
    if (name == "auto") return RegisterMode::Auto;
    if (name == "none") return RegisterMode::None;
    return std::nullopt;
}

namespace {

std::string interval_name(const LayerTrack& track, size_t i) {
    const std::string keys = "keys " + std::to_string(i) + " and " + std::to_string(i + 1);
    return track.name.empty() ? keys : "layer \"" + track.name + "\", " + keys;
}

bool has_points(const std::vector<Stroke>& strokes) {
    for (const Stroke& s : strokes)
        if (!s.points.empty()) return true;
    return false;
}

// Keys without a lattice are taken as they are: warn when their bounding
// boxes say they are not registered.
void warn_if_unregistered(const LayerTrack& track, size_t i, double cell, Warnings& warnings) {
    BBox a, b;
    for (const Stroke& s : track.keys[i].strokes)
        for (const Vec2& p : s.points) a.add(p);
    for (const Stroke& s : track.keys[i + 1].strokes)
        for (const Vec2& p : s.points) b.add(p);
    if (a.empty() || b.empty()) return;
    const double shift = std::max(glm::length(a.lo - b.lo), glm::length(a.hi - b.hi));
    if (shift > 2 * cell)
        warnings.add("unregistered", interval_name(track, i) + ": no lattice, and the keys' bounding boxes differ by " +
                     std::to_string(int(shift)) + " px; they are inbetweened as if registered (give a lattice)");
}

// A lattice none of whose units moves registers nothing (a Frite document of
// keys only: every group has its lattice, never deformed onto the next key).
bool still(const LatticeWarp& lattice) {
    for (size_t u = 0; u < lattice.unit_count(); ++u) {
        const Lattice& l = lattice.unit(u).lattice;
        for (size_t v = 0; v < l.first.size(); ++v)
            if (glm::distance(l.first[v], l.second[v]) > 1e-9) return false;
    }
    return true;
}

}  // namespace

std::string registration_problem(const RegistrationFit& fit, double cell) {
    if (!poor_fit(fit, cell)) return {};
    return "the keys do not register (" + format_fixed(fit.mean, 1) + " px mean, " + format_fixed(fit.p95, 1) +
           " px 95th percentile); they may not show the same drawing (give a lattice, or check the keys)";
}

Registration register_layer_interval(const LayerTrack& track, size_t interval, double cell,
                                     long max_lattice_quads) {
    RegistrationParams params;
    params.cell = 0.5 * cell;  // twice as fine as the scene's lattice: articulated parts follow
    const double quads = double(registration_quads(track.keys[interval].strokes, params));
    if (quads > double(max_lattice_quads))
        throw limit_exceeded(track.keys[interval].source,
                             interval_name(track, interval) + ": the registration lattice's quad count", quads,
                             max_lattice_quads, "lattice-quads");
    return register_keys(track.keys[interval].strokes, track.keys[interval + 1].strokes, params);
}

void register_intervals(Scene& scene, const RegistrationRequest& request, Warnings& warnings) {
    const RegisterMode mode = request.mode;
    const double cell = scene.params.density.lattice_cell;
    for (LayerTrack& track : scene.layers)
        for (size_t i = 0; i < track.intervals.size(); ++i) {
            IntervalSpec& spec = track.intervals[i];
            if (spec.hold || (spec.lattice && !still(*spec.lattice))) continue;
            // Needed when the run makes one of its inbetweens, or its second
            // key (whose metrics row measures the pop into it).
            if (!interval_needed(request.frames, track.keys[i].frame, track.keys[i + 1].frame, true)) continue;
            if (!has_points(track.keys[i].strokes) || !has_points(track.keys[i + 1].strokes)) continue;
            if (mode == RegisterMode::None) {
                warn_if_unregistered(track, i, cell, warnings);
                continue;
            }
            IntervalRegistration& record = spec.registration.emplace();
            RegistrationParams params;
            record.in_place = record.fit = in_place_fit(track.keys[i].strokes, track.keys[i + 1].strokes, params);
            // In place, nothing to fit: the keys' ink lies together, or one
            // key's ink lies on the other's and the rest is drawn on or taken
            // away (roots that grow, a line that goes: a fit would drag the
            // drawing onto the new ink).
            if (std::min(record.in_place.forward, record.in_place.backward) <= kInPlaceCells * cell) continue;
            const Registration r = register_layer_interval(track, i, cell, request.max_lattice_quads);
            record.fit = r.fit;
            record.used = r.fit.mean < kRegistrationGain * r.identity_fit.mean;
            if (record.used) {
                spec.lattice = std::make_shared<LatticeWarp>(std::vector<LatticeUnit>{{r.lattice, Spacing::linear(), {}}});
                // Every stroke follows the fitted lattice (a still lattice's
                // groups are dropped); key-2 ink beyond it follows its nearest quad.
                spec.stroke_unit[0].clear();
                spec.stroke_unit[1].clear();
                spec.require_unit = false;
                spec.allow_outside = true;
            }
            const std::string problem = registration_problem(record.used ? r.stiff_fit : r.identity_fit, cell);
            if (!problem.empty()) warnings.add("registration-poor", interval_name(track, i) + ": " + problem);
        }
}

}  // namespace ib

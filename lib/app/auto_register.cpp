#include "app/auto_register.h"

#include <algorithm>
#include <map>
#include <memory>

#include "app/limits.h"
#include "app/run_plan.h"
#include "app/scene.h"
#include "core/fingerprint.h"
#include "core/job_pool.h"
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
void warn_if_unregistered(const LayerTrack& track, size_t i, double lattice_cell, Warnings& warnings) {
    BBox a, b;
    for (const Stroke& s : track.keys[i].strokes)
        for (const Vec2& p : s.points) a.add(p);
    for (const Stroke& s : track.keys[i + 1].strokes)
        for (const Vec2& p : s.points) b.add(p);
    if (a.empty() || b.empty()) return;
    const double shift = std::max(glm::length(a.lo - b.lo), glm::length(a.hi - b.hi));
    if (shift > 2 * lattice_cell)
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

std::string registration_problem(const RegistrationFit& fit, double lattice_cell) {
    if (!poor_fit(fit, lattice_cell)) return {};
    return "the keys do not register (" + format_fixed(fit.mean, 1) + " px mean, " + format_fixed(fit.p95, 1) +
           " px 95th percentile); they may not show the same drawing (give a lattice, or check the keys)";
}

Registration register_layer_interval(const LayerTrack& track, size_t interval, double lattice_cell,
                                     long max_lattice_quads, int threads) {
    RegistrationParams params;
    params.cell = 0.5 * lattice_cell;  // twice as fine as the scene's lattice: articulated parts follow
    params.threads = threads;
    const double quads = double(registration_quads(track.keys[interval].strokes, params));
    if (quads > double(max_lattice_quads))
        throw limit_exceeded(track.keys[interval].source,
                             interval_name(track, interval) + ": the registration lattice's quad count", quads,
                             max_lattice_quads, "lattice-quads");
    return register_keys(track.keys[interval].strokes, track.keys[interval + 1].strokes, params);
}

namespace {

// One interval to register, and the fit it gets.
struct PendingFit {
    size_t layer = 0, interval = 0;
    size_t fit = 0;  // index into the distinct fits
};

// The fit of one pair of keys: in place, and the lattice when they are apart.
struct PairFit {
    IntervalRegistration record;
    std::optional<Registration> registration;  // when fitted
};

// Whether two keys' strokes have the same points (what a fit reads).
bool same_points(const std::vector<Stroke>& a, const std::vector<Stroke>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i].points != b[i].points) return false;
    return true;
}

// A fingerprint of a key's points, for finding keys drawn alike.
uint64_t points_hash(const std::vector<Stroke>& strokes) {
    Fingerprint f;
    for (const Stroke& s : strokes) {
        f.add(long(s.points.size()));
        for (const Vec2& p : s.points) f.add_bits(p.x).add_bits(p.y);
    }
    return f.value();
}

PairFit fit_pair(const LayerTrack& track, size_t i, double lattice_cell, long max_lattice_quads, int threads) {
    PairFit f;
    RegistrationParams params;
    f.record.in_place = f.record.fit = in_place_fit(track.keys[i].strokes, track.keys[i + 1].strokes, params);
    // In place, nothing to fit: the keys' ink lies together, or one key's
    // ink lies on the other's and the rest is drawn on or taken away (roots
    // that grow, a line that goes: a fit would drag the drawing onto the new ink).
    if (std::min(f.record.in_place.forward, f.record.in_place.backward) <= kInPlaceCells * lattice_cell) return f;
    f.registration = register_layer_interval(track, i, lattice_cell, max_lattice_quads, threads);
    f.record.fit = f.registration->fit;
    f.record.used = f.registration->fit.mean < kRegistrationGain * f.registration->identity_fit.mean;
    return f;
}

// The intervals `request` asks to register, each with the index of its
// distinct pair of keys (keys drawn alike, as in a cycle, are fitted once).
std::vector<PendingFit> pending_fits(const Scene& scene, RegisterMode mode, const RunRequest& request,
                                     std::vector<std::pair<size_t, size_t>>& distinct, Warnings& warnings) {
    std::vector<PendingFit> pending;
    std::map<std::pair<uint64_t, uint64_t>, std::vector<size_t>> by_hash;  // -> indices into distinct
    const double lattice_cell = scene.params.density.lattice_cell;
    for (const RunJob& job : needed_intervals(scene, request)) {
        const size_t l = job.layer, i = job.index;
        const LayerTrack& track = scene.layers[l];
        const IntervalSpec& spec = track.intervals[i];
        if (spec.hold || (spec.lattice && !still(*spec.lattice))) continue;
        if (!has_points(track.keys[i].strokes) || !has_points(track.keys[i + 1].strokes)) continue;
        if (mode == RegisterMode::None) {
            warn_if_unregistered(track, i, lattice_cell, warnings);
            continue;
        }
        std::vector<size_t>& same = by_hash[{points_hash(track.keys[i].strokes), points_hash(track.keys[i + 1].strokes)}];
        size_t fit = distinct.size();
        for (size_t d : same) {
            const LayerTrack& t = scene.layers[distinct[d].first];
            const size_t k = distinct[d].second;
            if (same_points(t.keys[k].strokes, track.keys[i].strokes) &&
                same_points(t.keys[k + 1].strokes, track.keys[i + 1].strokes))
                fit = d;
        }
        if (fit == distinct.size()) {
            same.push_back(fit);
            distinct.emplace_back(l, i);
        }
        pending.push_back({l, i, fit});
    }
    return pending;
}

}  // namespace

void register_intervals(Scene& scene, RegisterMode mode, Warnings& warnings, const RunRequest& request) {
    std::vector<std::pair<size_t, size_t>> distinct;  // (layer, interval) of each distinct pair of keys
    const std::vector<PendingFit> pending = pending_fits(scene, mode, request, distinct, warnings);
    // The distinct fits on the pool, in parallel; each depends on its keys
    // alone. Fewer fits than threads: each fit takes its share of them.
    const double lattice_cell = scene.params.density.lattice_cell;
    std::vector<PairFit> fits(distinct.size());
    const int per_fit = std::max(1, request.threads / int(std::max<size_t>(1, distinct.size())));
    JobPool pool(distinct.size(), request.threads, [&](size_t d) {
        fits[d] = fit_pair(scene.layers[distinct[d].first], distinct[d].second, lattice_cell, request.limits.lattice_quads,
                           per_fit);
    });
    pool.start();
    pool.join();
    // One warp per distinct fit, shared by the intervals that use it (its
    // ARAP precomputation is made once).
    std::vector<std::shared_ptr<const LatticeWarp>> warps(fits.size());
    for (const PendingFit& p : pending) {
        LayerTrack& track = scene.layers[p.layer];
        IntervalSpec& spec = track.intervals[p.interval];
        const PairFit& f = fits[p.fit];
        spec.registration = f.record;
        if (!f.registration) continue;
        if (f.record.used) {
            std::shared_ptr<const LatticeWarp>& warp = warps[p.fit];
            if (!warp)
                warp = std::make_shared<LatticeWarp>(std::vector<LatticeUnit>{{f.registration->lattice, Spacing::linear(), {}}});
            spec.lattice = warp;
            // Every stroke follows the fitted lattice (a still lattice's
            // groups are dropped); key-2 ink beyond it follows its nearest quad.
            spec.stroke_unit[0].clear();
            spec.stroke_unit[1].clear();
            spec.require_unit = false;
            spec.allow_outside = true;
        }
        const std::string problem =
            registration_problem(f.record.used ? f.registration->stiff_fit : f.registration->identity_fit, lattice_cell);
        if (!problem.empty()) warnings.add("registration-poor", interval_name(track, p.interval) + ": " + problem);
    }
}

}  // namespace ib

// Registration of a scene's intervals that have no lattice (docs/method.md,
// "Automatic registration"): with RegisterMode::Auto each layer's interval
// gets a lattice fitted from its two keys' strokes (warp/registration), kept
// when it brings the keys' ink clearly closer than leaving them in place. A
// given lattice (file, scene, Frite group) always wins. With None, or where a
// fit is poor, a warning says that the keys are inbetweened as they are.
#pragma once

#include <climits>

#include <optional>
#include <string>

#include "app/frame_range.h"
#include "app/run_request.h"
#include "core/diagnostics.h"
#include "warp/registration.h"

namespace ib {

struct Scene;
struct LayerTrack;

// What automatic registration did for one interval (IntervalSpec::registration).
struct IntervalRegistration {
    RegistrationFit fit;       // of the fitted lattice
    RegistrationFit in_place;  // of the keys as they are
    bool used = false;         // the fitted lattice warps the interval
};

enum class RegisterMode { Auto, None };
std::optional<RegisterMode> parse_register_mode(const std::string& name);

// A fitted lattice is used when the keys in place are further apart than
// kInPlaceCells lattice cells (mean residual both ways, and each one way;
// rough keys drawn in place are 2 to 3 px apart) and the fit brings them
// below kRegistrationGain of that.
// Otherwise the keys are taken as registered: fitting a drawing that did not
// move only trades its rough noise for sliding (sample 03, a circle: E_s
// 0.23 -> 0.66 with the fit).
constexpr double kInPlaceCells = 0.125;
constexpr double kRegistrationGain = 0.8;

// Fits a lattice to each interval the request needs (needed_intervals:
// the same as its run synthesizes; each interval's fit depends on its keys
// alone, so a farm job's are those of the whole run) that has none, or one
// that never moves; with RegisterMode::None, only warns where the keys seem
// apart. Keys drawn alike (the same points, as in a cycle) are fitted once;
// fits run on the request's threads (the result does not depend on them).
// Throws a Limit error (the request's lattice-quads) before a fit that would
// exceed it.
void register_intervals(Scene& scene, RegisterMode mode, Warnings& warnings, const RunRequest& request = {});

// Why a fit is poor ("the keys do not register (...)"), empty when it is not.
std::string registration_problem(const RegistrationFit& fit, double lattice_cell);

// The fitted registration of one layer's interval, as register_intervals
// makes it (for `inbetween register`), on up to `threads` threads (the fit
// does not depend on them); a Limit error (naming the layer and keys)
// before fitting a lattice of more than max_lattice_quads.
Registration register_layer_interval(const LayerTrack& track, size_t interval, double lattice_cell,
                                     long max_lattice_quads = LONG_MAX, int threads = 1);

}  // namespace ib

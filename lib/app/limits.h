// Resource limits (docs/cli.md, "Limits"): checked on a scene before any
// candidate or frame memory is committed, so a hostile or careless input
// gets a Limit error (exit code 5) naming the limit, not a hang or an
// out-of-memory kill. Each can be raised with --limit NAME=VALUE.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "geom/stroke.h"

namespace ib {

struct Scene;
struct RunRequest;

struct ResourceLimits {
    long points_per_stroke = 100000;           // points of one key stroke, after subdivision
    long strokes_per_key = 50000;              // strokes of one layer of one key
    long frames = 10000;                       // frames of one run (first to last)
    long candidate_points_per_key = 10000000;  // N x points of one layer of one key
    long lattice_quads = 40000;                // quads of one lattice unit
    long grid_cells = 16000000;                // cells of the density grid (canvas and margin)
};

// Sets one limit from "NAME=VALUE" (names as in the struct, '-' for '_');
// a Usage error for an unknown name or a value that is not a positive integer.
void set_limit(ResourceLimits& limits, const std::string& assignment);

// The Limit error for `what` (at `where`, a file or empty) of `value` over
// `limit`, saying how to raise it (--limit NAME=N).
Error limit_exceeded(const std::string& where, const std::string& what, double value, long limit, const char* name);

// Throws a Limit error when one key layer's strokes (read from `source`)
// exceed strokes-per-key, points-per-stroke (after subdivision to
// max_segment) or, with `candidates_per_stroke` N, candidate-points-per-key.
void check_key_limits(const std::vector<Stroke>& strokes, const std::string& source, const std::string& layer,
                      double max_segment, double candidates_per_stroke, const ResourceLimits& limits);

// Throws a Limit error naming the first limit a run of the scene would
// exceed (the request's limits, for its frames).
void check_limits(const Scene& scene, const RunRequest& request);

}  // namespace ib

// Command line of the inbetween executable (docs/cli.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/auto_register.h"
#include "app/parameter_table.h"
#include "app/rerun_manifest.h"
#include "app/scene.h"

namespace ib::cli {

// Exit codes (docs/cli.md).
enum ExitCode {
    kOk = 0,
    kDiffers = 1,  // `check`: a file differs from the approved one, or a bound is broken
    kUsage = 2,
    kInput = 3,
    kOutput = 4,
    kLimit = 5,
    kReview = 6,  // --strict: the run flagged a frame for review (its files are written)
    kInternal = 70,  // a bug (sysexits' EX_SOFTWARE)
};

struct Options {
    std::vector<std::string> inputs;
    bool quiet = false;
    bool verbose = false;  // also the notes: what was read and knowingly left unused
    bool progress = false;  // progress also when stderr is not a terminal
    bool stats = false;
    bool strict = false;  // exit kReview when the review flags a frame
    std::string log = "text";  // --log text | json (NDJSON events on stderr)
    int threads = 1;
    // Set only when given on the command line (they override a scene file).
    long inbetweens = -1;
    std::string output;
    std::vector<std::string> formats;
    std::string name;
    std::string frames;
    long frame_offset = 0;  // added to every key frame
    long interval = -1;  // --interval K: farm job K's frames
    bool changed_only = false;  // --changed-only: make the intervals whose inputs changed since the last run
    bool plan = false;   // `inbetween plan INPUTS`: print the farm jobs
    bool stdout_closed = false;  // not an option: main() found fd 1 closed at start
    std::string register_mode = "auto";  // --register auto | none
    // `inbetween register KEY1 KEY2 -o LATTICE [--layer NAME]`.
    bool register_command = false;
    std::vector<std::string> register_keys;
    std::string register_layer;
    std::string strategy;
    // The parameter table's options (app/parameter_table.h): their text as
    // given, by flag, and the values of those given, in table order.
    std::map<std::string, std::string> parameter_text;
    GivenParameters parameters;
    std::vector<std::string> lattices;
    std::string timing;
    bool extend_lattice = false;
    // `inbetween convert IN OUT`: a drawing to another format, or a Frite document to a JSON scene.
    bool convert = false;
    std::string convert_input, convert_output;
    // Metrics report.
    std::string metrics;  // CSV path, or "-" for stdout
    std::vector<std::string> limits;  // NAME=VALUE
    bool paper = false;
    std::string backend;
    bool sheet = false;
    int gif_fps = 0;
    std::string gl;
    bool timings = false;
    // `inbetween check INPUTS --golden DIR`.
    bool check = false;
    std::string golden, bounds, report;
    double tolerance = -1;
    bool update = false;
    bool partial = false;  // --partial: the approved folder holds a selection of the run's files
    // `inbetween evaluate INPUTS --strategies ...`.
    bool evaluate = false;
    std::string strategies = "0,0,0;3,3,0;3,3,0.02;3,3,0.05;3,3,0,sync;crossfade";
    std::string plot;      // SVG figure; default OUTPUT/evaluate.svg
    std::string eval_csv;  // all rows, with a strategy column
};

// Parses argv. Returns true to go on; false when the run is over (help or
// version printed, exit code in `exit_code`, or a usage error printed).
bool parse(int argc, char** argv, Options& options, int& exit_code);

// --register's mode (a Usage error for another name).
RegisterMode register_mode(const Options& options);

// The program's name and version, as --version prints it.
extern const char* const kVersion;

// What the options ask a run to make (--frames, --backend, --gl, -j,
// --limit), measured or not: the request make_scene completes.
RunRequest run_request(const Options& options, bool metrics);

// Builds the scene from the options (loading the inputs: key drawings, a
// scene file or a Frite document) and registers the intervals `request`
// needs, after narrowing its frames to --interval's job or, with
// --changed-only, to the intervals whose inputs changed since the manifest
// in its output folder (`manifest` receives the scene's).
Scene make_scene(const Options& options, Warnings& warnings, RunRequest& request, RerunManifest* manifest = nullptr);

}  // namespace ib::cli

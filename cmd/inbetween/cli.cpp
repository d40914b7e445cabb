#include "cli.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "app/auto_register.h"
#include "app/scene_file.h"
#include "app/limits.h"
#include "app/farm.h"
#include "app/frite_scene.h"
#include "app/sequence.h"
#include "event_log.h"
#include "core/error.h"
#include "io/frite_reader.h"
#include "io/text_file.h"
#include "core/text.h"

namespace ib::cli {

namespace fs = std::filesystem;

const char* const kVersion = "inbetween 0.1.0";

// CLI11's Range lets NaN through (every comparison with it is false).
static const CLI::Validator kFinite(
    [](std::string& text) {
        const std::optional<double> v = parse_number(text);
        return v && std::isfinite(*v) ? std::string() : "not a finite number: " + text;
    },
    "FINITE");

// --format's list, split here rather than by CLI11, which drops empty items
// ("svg,,png" would pass as "svg,png").
static const CLI::Validator kFormatList(
    [](std::string& text) {
        size_t start = 0;
        for (;;) {
            const size_t comma = text.find(',', start);
            const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (item != "svg" && item != "json" && item != "png" && item != "html")
                return item.empty() ? "an empty item in \"" + text + "\""
                                    : "\"" + item + "\" is not one of svg, json, png, html";
            if (comma == std::string::npos) return std::string();
            start = comma + 1;
        }
    },
    "LIST");

// The parameter table's options (app/parameter_table.h): each row with a
// flag, its text checked by the row.
using ParameterOptions = std::vector<std::pair<const Parameter*, CLI::Option*>>;

static ParameterOptions add_parameter_options(CLI::App& app, Options& o) {
    ParameterOptions options;
    for (const Parameter& p : parameter_table()) {
        if (!*p.flag) continue;
        if (p.kind == ParameterKind::Flag) {
            options.emplace_back(&p, app.add_flag(p.flag)->description(p.help));
            continue;
        }
        const CLI::Validator check(
            [&p](std::string& text) {
                const Parsed<double> v = p.parse(text);
                return v ? std::string() : v.error().message;
            },
            "");
        CLI::Option* option = app.add_option(p.flag, o.parameter_text[p.flag], parameter_help(p))->check(check);
        options.emplace_back(&p, option->type_name(p.kind == ParameterKind::Choice ? "{" + p.values() + "}" : p.values()));
    }
    return options;
}

// The table's options the command line gave, in table order.
static GivenParameters given_parameters(const Options& o, const ParameterOptions& options) {
    GivenParameters given;
    for (const auto& [p, option] : options) {
        if (option->count() == 0) continue;
        given.emplace_back(p, p->kind == ParameterKind::Flag ? 1.0 : *p->parse(o.parameter_text.at(p->flag)));
    }
    return given;
}

struct Subcommands {
    CLI::App *convert, *evaluate, *plan, *check, *reg;
};

static Subcommands add_subcommands(CLI::App& app, Options& o) {
    CLI::App* convert = app.add_subcommand(
        "convert", "Convert a drawing between .svg, .json and .scap (by extension), or write a Frite document as a "
                   "JSON scene folder (scene.json, drawings and lattices)");
    convert->add_option("input", o.convert_input, "A drawing (.svg, .json, .scap) or a Frite document (.xml)")->required();
    convert->add_option("output", o.convert_output,
                        "The drawing file to write (.svg, .json, .scap), or the scene folder for a Frite document")
        ->required();
    convert->fallthrough();  // -q and friends may follow the subcommand
    CLI::App* evaluate = app.add_subcommand(
        "evaluate", "Run several temporal strategies on the same inputs and seed; print a summary, plot the metrics");
    evaluate->add_option("inputs", o.inputs, "Key drawings, a scene file or a Frite document")->required();
    evaluate->add_option("--strategies", o.strategies,
                         "Semicolon-separated: Δd,Δa,β[,sync] or crossfade (default: the paper's set and crossfade)");
    evaluate->add_option("--plot", o.plot, "SVG figure of the metrics over time (default OUTPUT/evaluate.svg)");
    evaluate->add_option("--csv", o.eval_csv, "CSV of every row, with a strategy column");
    evaluate->fallthrough();
    CLI::App* plan = app.add_subcommand(
        "plan", "Print the scene's independent farm jobs, one per line: INDEX<TAB>FIRST-LAST (docs/farm.md)");
    plan->add_option("inputs", o.inputs, "Key drawings, a scene file or a Frite document")->required();
    plan->fallthrough();
    CLI::App* check = app.add_subcommand(
        "check", "Run the inputs as a normal run would and compare its files with approved ones (docs/check.md); "
                 "exit 0 when they match, 1 when a file differs or a bound is broken");
    check->add_option("inputs", o.inputs, "Key drawings, a scene file or a Frite document")->required();
    check->add_option("--golden", o.golden, "The folder of approved files")->required();
    check->add_option("--tolerance", o.tolerance, "How far a stroke may move, px (default 0.5)")
        ->check(kFinite)
        ->check(CLI::Range(0.0, 1e6));
    check->add_option("--bounds", o.bounds, "Bounds on the run's metrics (JSON, docs/check.md)");
    check->add_flag("--update", o.update, "Replace the approved files with this run's (all at once)");
    check->add_flag("--partial", o.partial,
                    "The approved folder holds a selection of the run's files: compare (and --update) only those");
    check->add_option("--report", o.report, "Write junit.xml into this folder");
    check->fallthrough();
    CLI::App* reg = app.add_subcommand(
        "register", "Fit a lattice that carries KEY1's strokes onto KEY2's and write it as a lattice file (-o, default lattice.json)");
    reg->add_option("keys", o.register_keys, "Two key drawings (.json, .svg or .scap)")->expected(2)->required();
    reg->add_option("--layer", o.register_layer, "The layer to register (default: the only one)");
    reg->fallthrough();
    return {convert, evaluate, plan, check, reg};
}

// What a run makes and writes: frames, formats, names, ranges.
static void add_output_options(CLI::App& app, Options& o) {
    app.add_option("-n,--inbetweens", o.inbetweens, "Inbetween frames between consecutive keys (default 24)")
        ->check(CLI::Range(0L, 100000L));
    app.add_option("-o,--output", o.output,
                   "Output folder (default out), or a frame pattern in one: shot/frame.####.png, frame.%04d.svg, "
                   "frame.@@@@.png (its extension picks the format when --format is absent)");
    app.add_option("--format", o.formats, "Comma-separated output formats: svg, json, png, html (a flipbook page of the shot) (default svg)")
        ->check(kFormatList);
    app.add_option("--gl", o.gl, "OpenGL context for PNG and --backend gl: auto (default), osmesa or egl")
        ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
    app.add_flag("--sheet", o.sheet, "Also write NAME_sheet.png: an onion-skin contact sheet (keys grey, frames black)");
    app.add_option("--gif", o.gif_fps, "Also write NAME.gif, the frames as an animated GIF at this frame rate")
        ->check(CLI::Range(1, 100));
    app.add_option("--name", o.name, "File name prefix: frames are NAME_NNNN.ext (default frame)");
    app.add_option("--frames", o.frames,
                   "Only make and write these frames: comma-separated A, A-B, A-BxN (every Nth) or A- "
                   "(the same bytes as in a whole run)");
    app.add_option("--frame-offset", o.frame_offset,
                   "Add N to every frame number (keys on the command line then start at N, e.g. 1001); --frames "
                   "counts in these numbers")
        ->check(CLI::Range(0L, 99999999L));
    app.add_option("--interval", o.interval,
                   "Only make and write farm job K: key interval K's frames (inbetween plan lists them)")
        ->check(CLI::Range(0L, 100000000L))
        ->excludes("--frames");
    app.add_flag("--changed-only", o.changed_only,
                 "Make again only the intervals whose keys, lattices, timing or options changed since the last run "
                 "into this folder (a manifest there records them); leave every other frame file untouched")
        ->excludes("--frames")
        ->excludes("--interval");
}

// How a run synthesizes and reports: strategy, backend, the parameter table, inputs' registration, stderr.
static ParameterOptions add_run_options(CLI::App& app, Options& o) {
    app.add_option("--strategy", o.strategy, "Temporal strategy Δd,Δa,β[,sync] (default 3,3,0.05)");
    app.add_option("--backend", o.backend,
                   "Density maps and covered densities on the cpu (default), with OpenGL (gl), or auto: gl where EGL "
                   "reaches a hardware GPU, else cpu")
        ->check(CLI::IsMember({"cpu", "gl", "auto"}));
    app.add_option("--limit", o.limits,
                   "Raise or lower a resource limit: NAME=N (points-per-stroke, strokes-per-key, frames, "
                   "candidate-points-per-key, lattice-quads, grid-cells; docs/cli.md)");
    app.add_flag("--paper", o.paper, "The paper's literal rules: " + paper_options_text());
    ParameterOptions table_options = add_parameter_options(app, o);
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    o.threads = int(hw);
    app.add_option("-j,--threads", o.threads, "Worker threads (default: all cores); output does not depend on it")
        ->check(CLI::Range(1, 1024));
    app.add_option("--lattice", o.lattices,
                   "Lattice file (docs/formats.md): one for every interval, or one per interval in order")
        ->take_all();
    app.add_option("--timing", o.timing, "Spacing of every interval: linear, ease-in, ease-out, ease-in-out");
    app.add_option("--register", o.register_mode,
                   "Keys without a lattice: auto (default: fit one per layer and interval, docs/method.md) or none "
                   "(inbetween them where they are)");
    app.add_flag("--extend-lattice", o.extend_lattice,
                 "Extrapolate key-stroke points that lie outside their lattice instead of failing");
    app.add_option("--metrics", o.metrics, "Write the metrics report as CSV to FILE (or - for stdout)");
    app.add_flag("--timings", o.timings, "Add each frame's synthesis time to the metrics report (not reproducible)");
    app.add_flag("-q,--quiet", o.quiet, "No progress or warnings on stderr");
    app.add_flag("-v,--verbose", o.verbose, "Also list what inputs hold that inbetween knowingly does not use");
    app.add_flag("--progress", o.progress, "Show per-frame progress on stderr even when it is not a terminal");
    app.add_flag("--stats", o.stats, "Print candidate counts and timings on stderr");
    app.add_option("--log", o.log,
                   "What stderr carries: text (default: lines for a person) or json (one JSON event per line, "
                   "docs/cli.md)")
        ->check(CLI::IsMember({"text", "json"}));
    app.add_flag("--strict", o.strict,
                 "Exit with code 6 when the review flags any frame (the frames are written; docs/metrics.md)");
    return table_options;
}

// The command line did not parse: one error line (an event with --log json,
// if it is there) and a summary.
static void report_usage_error(int argc, char** argv, const CLI::ParseError& e) {
    bool json = false;
    for (int i = 1; i < argc; ++i)
        json |= std::string(argv[i]) == "--log=json" ||
                (i + 1 < argc && std::string(argv[i]) == "--log" && std::string(argv[i + 1]) == "json");
    EventLog log(json, false, false);
    log.failure("usage", std::string(e.what()) + " (see inbetween --help)", kUsage);
    log.summary(kUsage, 0);
}

bool parse(int argc, char** argv, Options& o, int& exit_code) {
    CLI::App app{"inbetween: synthesizes rough inbetween frames between rough key drawings\n"
                 "(Chen et al., Efficient Interpolation of Rough Line Drawings, PG 2023).",
                 "inbetween"};
    app.set_version_flag("--version", kVersion);
    app.add_option("inputs", o.inputs,
                   "Key drawings (.json, .svg or .scap) in order, or one scene file (.json, \"format\": \"inbetween-scene\"), "
                   "or one Frite document (.xml)");
    const Subcommands sub = add_subcommands(app, o);
    add_output_options(app, o);
    const ParameterOptions table_options = add_run_options(app, o);
    try {
        app.parse(argc, argv);
        o.convert = sub.convert->parsed();
        o.evaluate = sub.evaluate->parsed();
        o.plan = sub.plan->parsed();
        o.register_command = sub.reg->parsed();
        o.check = sub.check->parsed();
        o.parameters = given_parameters(o, table_options);
        if (!o.convert && !o.register_command && o.inputs.empty()) throw CLI::RequiredError("inputs");
    } catch (const CLI::CallForHelp& e) {
        app.exit(e);  // prints the help of the (sub)command asked for
        exit_code = kOk;
        return false;
    } catch (const CLI::CallForVersion&) {
        std::cout << kVersion << "\n";
        exit_code = kOk;
        return false;
    } catch (const CLI::ParseError& e) {
        exit_code = kUsage;
        report_usage_error(argc, argv, e);
        return false;
    }
    return true;
}

// -o: a folder, or a frame pattern in a folder ("shot/frame.####.png"),
// whose extension picks the format when --format is absent.
static void apply_output_path(const Options& o, OutputOptions& out) {
    out.directory_refused.reset();
    const fs::path path = o.output;
    const std::string file = path.filename().string();
    if (!has_frame_pattern(file)) {
        out.directory = o.output;
        return;
    }
    if (!o.name.empty()) throw Error(ErrorKind::Usage, "--name: -o names the frames with a pattern already");
    const std::string problem = use_frame_pattern(out, file, !o.formats.empty());
    if (!problem.empty()) throw Error(ErrorKind::Usage, "-o: " + problem);
    out.directory = path.has_parent_path() ? path.parent_path().string() : ".";
}

// Options that apply to the scene whatever it was built from.
static void apply_output_and_synthesis_options(const Options& o, SceneSettings& settings) {
    OutputOptions& out = settings.output;
    if (!o.output.empty()) apply_output_path(o, out);
    if (out.directory_refused) throw *out.directory_refused;
    if (!o.formats.empty()) {  // each list checked by kFormatList
        out.svg = out.json = false;
        for (const std::string& list : o.formats)
            for (size_t start = 0; start <= list.size();) {
                const size_t comma = std::min(list.find(',', start), list.size());
                enable_output_format(out, list.substr(start, comma - start));
                start = comma + 1;
            }
    }
    if (o.sheet) out.sheet = true;
    if (o.gif_fps > 0) out.gif_fps = o.gif_fps;
    if (!o.name.empty()) {
        const std::string problem = file_prefix_problem(o.name);
        if (!problem.empty()) throw Error(ErrorKind::Usage, "--name: " + problem);
        out.name = o.name;
        out.pattern.reset();  // the command line's name over a scene file's pattern
    }
    if (!o.strategy.empty()) {
        const Parsed<Strategy> parsed = parse_strategy(o.strategy);
        if (!parsed) throw Error(ErrorKind::Usage, "--strategy: " + parsed.error().message);
        settings.params.strategy = *parsed;
    }
    if (o.paper) apply_paper_values(settings);
    if (const Parameter* refused = apply_parameters(settings, o.parameters))
        throw Error(ErrorKind::Usage, std::string(refused->flag) + " " + refused->text(refused->get(settings)) + ": " +
                                          kBatchedRuleOnly);
}

RegisterMode register_mode(const Options& o) {
    const auto mode = parse_register_mode(o.register_mode);
    if (!mode) throw Error(ErrorKind::Usage, "--register: expected auto or none");
    return *mode;
}

// --register: intervals without a lattice get a fitted one (auto) or none;
// only those the run makes frames of (a farm job pays for its own interval),
// and none for `plan`, which needs only the key frames.
static void register_unregistered(const Options& o, Scene& scene, const RunRequest& request, Warnings& warnings) {
    if (o.plan) return;
    // The limits first: registration's work grows with the points too, and a
    // scene the run would refuse must not be fitted first.
    check_limits(scene, request);
    register_intervals(scene, register_mode(o), warnings, request);
}

// --interval K: the frames of farm job K.
static void select_interval(const Options& o, const Scene& scene, RunRequest& request) {
    if (o.interval < 0) return;
    const std::vector<FarmJob> jobs = farm_jobs(scene);
    if (size_t(o.interval) >= jobs.size())
        throw Error(ErrorKind::Usage, "--interval " + std::to_string(o.interval) + ": the scene has " +
                                          std::to_string(jobs.size()) + " intervals (0 to " +
                                          std::to_string(jobs.size() - 1) + ")");
    request.frames = FrameSet({jobs[size_t(o.interval)].first_frame, jobs[size_t(o.interval)].last_frame});
}

// --changed-only: the frames of the intervals whose inputs changed since the
// manifest in the output folder (before registration: a fitted lattice is
// made from the keys, which the manifest holds already).
static void select_changed(const Options& o, const Scene& scene, RunRequest& request, RerunManifest* manifest) {
    if (!o.changed_only || !manifest) return;
    const OutputOptions& out = scene.output;
    if (out.html || out.sheet || out.gif_fps > 0 || !o.metrics.empty())
        throw Error(ErrorKind::Usage, "--changed-only writes frame files only; --metrics, --sheet, --gif and the html "
                                      "page need every frame (run without --changed-only)");
    *manifest = scene_manifest(scene, farm_jobs(scene), std::string(kVersion) + ", --register " + o.register_mode);
    std::optional<RerunManifest> before;
    std::error_code ec;
    const std::string path = manifest_path(out);
    if (fs::is_regular_file(path, ec)) before = parse_manifest(read_text_file(path));
    const FrameNaming naming = frame_naming(out);
    const fs::path dir = out.directory;
    const std::pair<bool, const char*> formats[] = {{out.svg, "svg"}, {out.json, "json"}, {out.png, "png"}};
    request.frames = changed_frames(*manifest, before, [&](long f) {
        for (const auto& [wanted, ext] : formats)
            if (wanted && !fs::is_regular_file(dir / naming.file_name(f, scene.last_frame, ext), ec)) return false;
        return true;
    });
}

// What every scene gets, whatever it was built from: the frame offset, the
// command line's options, the frames to make, then registration of those.
static void finish_scene(const Options& o, Scene& scene, RunRequest& request, Warnings& warnings,
                         RerunManifest* manifest) {
    shift_frames(scene, o.frame_offset);
    apply_output_and_synthesis_options(o, scene);
    select_interval(o, scene, request);
    select_changed(o, scene, request, manifest);
    register_unregistered(o, scene, request, warnings);
}

RunRequest run_request(const Options& o, bool metrics) {
    RunRequest request;
    if (!o.frames.empty()) {
        const Parsed<FrameSet> frames = parse_frame_list(o.frames);
        if (!frames) throw Error(ErrorKind::Usage, "--frames: " + frames.error().message);
        request.frames = *frames;
    }
    request.metrics = metrics;
    if (!o.backend.empty()) request.backend = *parse_backend(o.backend);  // CLI11 checked the name
    if (!o.gl.empty()) request.gl = o.gl;
    request.threads = o.threads;
    for (const std::string& l : o.limits) set_limit(request.limits, l);
    return request;
}

Scene make_scene(const Options& o, Warnings& warnings, RunRequest& request, RerunManifest* manifest) {
    if (o.inputs.size() == 1 && is_frite_file(o.inputs[0])) {
        if (o.inbetweens >= 0 || !o.lattices.empty() || !o.timing.empty())
            throw Error(ErrorKind::Usage, "-n, --lattice and --timing do not apply to a Frite document (it has its own)");
        Scene scene = scene_from_frite(read_frite(o.inputs[0], warnings), o.inputs[0]);
        finish_scene(o, scene, request, warnings, manifest);
        return scene;
    }
    // `plan` needs the keys' frames, not their strokes: it reads no drawing.
    // A farm job (--interval K) draws keys K and K + 1 only: the others are
    // read as outlines (their canvas and layers).
    KeyReading read_key{o.plan ? key_without_strokes : read_drawing_file, std::nullopt};
    if (o.interval >= 0 && !o.plan) read_key.only = {size_t(o.interval), size_t(o.interval) + 1};
    Scene scene;
    if (o.inputs.size() == 1) {
        if (!is_scene_file(o.inputs[0])) {
            // A malformed file: its own parse error (line:col) says more than
            // the usage message.
            read_drawing_file(o.inputs[0], warnings);
            throw Error(ErrorKind::Usage,
                        o.inputs[0] + ": give two or more key drawings, one scene file or one Frite document");
        }
        scene = load_scene_file(o.inputs[0], warnings, read_key);
        if (o.inbetweens >= 0) respace_keys(scene, o.inbetweens);
        if (o.extend_lattice)
            for (LayerTrack& t : scene.layers)
                for (IntervalSpec& iv : t.intervals) iv.allow_outside = true;
    } else {
        SceneSpec spec;
        for (const std::string& path : o.inputs) {
            if (is_scene_file(path) || is_frite_file(path))
                throw Error(ErrorKind::Usage, path + ": a scene file or Frite document must be the only input");
            spec.key_paths.push_back(path);
            spec.keys.push_back(read_key(spec.keys.size(), path, warnings));
        }
        spec.key_frames = evenly_spaced_frames(spec.keys.size(), o.inbetweens >= 0 ? o.inbetweens : 24);
        spec.extend_lattice = o.extend_lattice;
        scene = assemble_scene(spec, warnings);
    }
    if (!o.timing.empty()) {
        auto s = spacing_from_name(o.timing);
        if (!s) throw Error(ErrorKind::Usage, "--timing: expected linear, ease-in, ease-out or ease-in-out");
        set_timing(scene, *s);
    }
    if (!o.lattices.empty()) set_lattices(scene, o.lattices, warnings);
    finish_scene(o, scene, request, warnings, manifest);
    return scene;
}

}  // namespace ib::cli

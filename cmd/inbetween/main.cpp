// inbetween: command line -> options -> scene -> frames -> files -> exit code.
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <memory>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <iostream>
#include <unistd.h>

#include <filesystem>

#include "app/auto_register.h"
#include "app/check_report.h"
#include "app/limits.h"
#include "app/evaluate.h"
#include "app/farm.h"
#include "app/frite_scene.h"
#include "app/metrics_rows.h"
#include "app/outputs.h"
#include "app/review.h"
#include "app/scene_writer.h"
#include "app/sequence.h"
#include "cli.h"
#include "event_log.h"
#include "core/error.h"
#include "core/number_format.h"
#include "io/atomic_file.h"
#include "io/drawing_file.h"
#include "io/text_file.h"
#include "io/warp_json.h"
#ifdef INBETWEEN_HAVE_GL
#include "render/image_codec.h"
#endif

namespace {

int exit_code_for(ib::ErrorKind kind) {
    switch (kind) {
        case ib::ErrorKind::Usage: return ib::cli::kUsage;
        case ib::ErrorKind::Input: return ib::cli::kInput;
        case ib::ErrorKind::Output: return ib::cli::kOutput;
        case ib::ErrorKind::Internal: return ib::cli::kInternal;
        case ib::ErrorKind::Limit: return ib::cli::kLimit;
    }
    return ib::cli::kInternal;
}

// What a command's body works with: its warnings, the log, and how many
// files it wrote (for the log's summary).
struct Command {
    ib::Warnings warnings;
    ib::cli::EventLog log;
    size_t files_written = 0;
};

// The inputs a command names, for the log's start event.
std::vector<std::string> command_inputs(const ib::cli::Options& options) {
    if (options.convert) return {options.convert_input};
    if (options.register_command) return options.register_keys;
    return options.inputs;
}

// Runs `body(command)` with the error handling every command shares: an
// ib::Error becomes its one line (or error event) and exit code; warnings
// (and with --verbose the notes) are logged after a success, never after a
// failure; with --log json the command's start and summary events frame it.
template <class Body>
int guarded(const ib::cli::Options& options, const char* name, Body&& body) {
    Command command{{}, ib::cli::EventLog(options.log == "json", options.quiet, options.verbose)};
    ib::cli::EventLog& log = command.log;
    log.start(name, command_inputs(options), options.threads);
    int code = ib::cli::kInternal;
    try {
        code = body(command);
        log.warnings(command.warnings);
    } catch (const ib::Error& e) {
        code = exit_code_for(e.kind());
        log.error(e, code);
    } catch (const std::bad_alloc&) {
        code = ib::cli::kLimit;
        log.failure("limit", "out of memory (a resource limit: use smaller inputs, fewer frames or --candidates)", code);
    } catch (const std::exception& e) {
        code = ib::cli::kInternal;
        log.failure("internal", std::string("internal error: ") + e.what(), code);
    }
    log.summary(code, command.files_written);
    return code;
}

// Text for stdout, checked: a closed stdout, a full disk or a broken pipe
// is an output error (exit 4), never a silent success.
void write_stdout(const ib::cli::Options& options, const std::string& text) {
    if (options.stdout_closed) throw ib::Error(ib::ErrorKind::Output, ib::FileLoc{"stdout"}, "cannot write: it is closed");
    errno = 0;
    const size_t n = std::fwrite(text.data(), 1, text.size(), stdout);
    if (n != text.size() || std::fflush(stdout) != 0 || std::ferror(stdout))
        throw ib::Error(ib::ErrorKind::Output, ib::FileLoc{"stdout"},
                        std::string("cannot write: ") + (errno ? std::strerror(errno) : "write failed"));
}

// `inbetween convert INPUT OUTPUT`: a Frite document to a scene folder, or
// a drawing to another drawing format (docs/cli.md).
int convert(const ib::cli::Options& options) {
    return guarded(options, "convert", [&](Command& command) {
        ib::Warnings& warnings = command.warnings;
        const std::string& in = options.convert_input;
        const std::string& out = options.convert_output;
        if (ib::is_frite_file(in)) {
            const ib::Scene scene = ib::scene_from_frite(ib::read_frite(in, warnings), in);
            const auto files = ib::scene_files(scene, out);
            ib::refuse_overwriting_inputs(files, {in});
            command.files_written = ib::write_outputs(out, files).size();
            return int(ib::cli::kOk);
        }
        if (!ib::drawing_format_for(in))
            throw ib::Error(ib::ErrorKind::Usage, ib::FileLoc{in},
                            "not a drawing (.svg, .json, .scap) or Frite document (.xml)");
        const auto format = ib::drawing_format_for(out);
        if (!format)
            throw ib::Error(ib::ErrorKind::Usage, ib::FileLoc{out}, "output format unknown: name it .svg, .json or .scap");
        std::error_code ec;
        if (std::filesystem::equivalent(in, out, ec))
            throw ib::Error(ib::ErrorKind::Usage, ib::FileLoc{out}, "output is the input file; name another file");
        const ib::Drawing drawing = ib::read_drawing_file(in, warnings);
        if (*format == ib::DrawingFormat::Scap && drawing.layers.size() > 1)
            warnings.add("scap-layers", out + ": .scap has no layers; the " + std::to_string(drawing.layers.size()) +
                         " layers' strokes are written in order, the layer index as cluster id");
        ib::write_file_atomic(out, ib::drawing_file_text(drawing, *format));
        command.files_written = 1;
        return int(ib::cli::kOk);
    });
}

// `inbetween evaluate INPUTS --strategies ...`.
int evaluate(const ib::cli::Options& options) {
    return guarded(options, "evaluate", [&](Command& command) {
        ib::RunRequest request = ib::cli::run_request(options, true);
        const ib::Scene scene = ib::cli::make_scene(options, command.warnings, request);
        const auto strategies = ib::parse_strategy_list(options.strategies);
        request.backend = ib::resolve_backend(request.backend);
        const auto runs = ib::evaluate_strategies(scene, strategies, request);
        std::vector<std::pair<std::string, std::string>> files;
        const std::string plot = options.plot.empty() ? scene.output.directory + "/evaluate.svg" : options.plot;
        files.emplace_back(plot, ib::metrics_plot_svg(runs, "inbetween evaluate: seed " + std::to_string(scene.seed)));
        if (!options.eval_csv.empty()) {
            std::string csv;
            for (size_t i = 0; i < runs.size(); ++i) {
                const std::string part = ib::metrics_csv(ib::all_rows(runs[i]), options.timings);
                const size_t eol = part.find('\n');
                if (i == 0) csv += "strategy," + part.substr(0, eol + 1);
                size_t pos = eol + 1;
                while (pos < part.size()) {
                    const size_t next = part.find('\n', pos);
                    csv += "\"" + runs[i].label + "\"," + part.substr(pos, next - pos + 1);
                    pos = next + 1;
                }
            }
            files.emplace_back(options.eval_csv, csv);
        }
        std::vector<std::string> inputs = ib::scene_inputs(scene);
        inputs.insert(inputs.end(), options.inputs.begin(), options.inputs.end());
        inputs.insert(inputs.end(), options.lattices.begin(), options.lattices.end());
        ib::refuse_overwriting_inputs(files, inputs);
        const std::string folder = std::filesystem::path(plot).parent_path().string();
        command.files_written = ib::write_outputs(folder.empty() ? "." : folder, files).size();
        write_stdout(options, ib::summary_table(runs));
        return int(ib::cli::kOk);
    });
}

// `inbetween plan INPUTS`: the farm jobs on stdout.
int plan(const ib::cli::Options& options) {
    return guarded(options, "plan", [&](Command& command) {
        ib::RunRequest request = ib::cli::run_request(options, false);
        const ib::Scene scene = ib::cli::make_scene(options, command.warnings, request);
        write_stdout(options, ib::farm_plan_text(ib::farm_jobs(scene)));
        return int(ib::cli::kOk);
    });
}

// One layer of a key drawing: the named one, or the only one.
const std::vector<ib::Stroke>& layer_strokes(const ib::Drawing& d, const std::string& name, const std::string& path) {
    if (name.empty()) {
        if (d.layers.size() != 1)
            throw ib::Error(ib::ErrorKind::Usage, ib::FileLoc{path},
                            "has " + std::to_string(d.layers.size()) + " layers: name one with --layer");
        return d.layers[0].strokes;
    }
    for (const ib::Layer& l : d.layers)
        if (l.name == name) return l.strokes;
    throw ib::Error(ib::ErrorKind::Usage, ib::FileLoc{path}, "has no layer \"" + name + "\"");
}

// `inbetween register KEY1 KEY2 -o LATTICE [--layer NAME]`.
int register_command(const ib::cli::Options& options) {
    return guarded(options, "register", [&](Command& command) {
        ib::Warnings& warnings = command.warnings;
        ib::LayerTrack track;
        track.name = options.register_layer;
        track.keys.resize(2);
        track.intervals.resize(1);
        ib::ResourceLimits limits;
        for (const std::string& l : options.limits) ib::set_limit(limits, l);
        for (size_t k = 0; k < 2; ++k) {
            const std::string& path = options.register_keys[k];
            track.keys[k].file = track.keys[k].source = path;
            track.keys[k].strokes = layer_strokes(ib::read_drawing_file(path, warnings), options.register_layer, path);
            // The fit samples the ink every few px, as a run subdivides it.
            ib::check_key_limits(track.keys[k].strokes, path, options.register_layer, ib::Scene{}.max_segment, 0, limits);
            size_t points = 0;
            for (const ib::Stroke& st : track.keys[k].strokes) points += st.points.size();
            if (points < 2)  // nothing to fit a lattice to: an identity would be a guess
                throw ib::Error(ib::ErrorKind::Input, ib::FileLoc{path},
                                points == 0 ? "has no strokes to register" : "has one point: nothing to register");
        }
        ib::SceneSettings settings;  // --cell (or its default); the other parameters do not apply
        ib::apply_parameters(settings, options.parameters);
        const double cell = settings.params.density.lattice_cell;
        const ib::Registration r = ib::register_layer_interval(track, 0, cell, limits.lattice_quads, options.threads);
        const std::string problem = ib::registration_problem(r.stiff_fit, cell);
        if (!problem.empty()) warnings.add("registration-poor", problem);
        ib::LatticeFile file;
        file.units.push_back({ib::LatticeUnit{r.lattice, ib::Spacing::linear(), {}}, {}, {}, {}});
        const std::string path = options.output.empty() ? "lattice.json" : options.output;
        if (path == "-") {  // -o -: the lattice on stdout, for a pipe
            write_stdout(options, ib::write_lattice_json(file));
        } else {
            const std::vector<std::pair<std::string, std::string>> files = {{path, ib::write_lattice_json(file)}};
            ib::refuse_overwriting_inputs(files, options.register_keys);
            const std::string folder = std::filesystem::path(path).parent_path().string();
            command.files_written = ib::write_outputs(folder.empty() ? "." : folder, files).size();
        }
        if (options.stats)
            command.log.stats("registration " + ib::format_fixed(r.fit.mean, 2) + " px mean, " +
                              ib::format_fixed(r.fit.p95, 2) + " px p95 (in place " + ib::format_fixed(r.identity_fit.mean, 2) +
                              ", " + ib::format_fixed(r.identity_fit.p95, 2) + "); " +
                              std::to_string(r.lattice.quads.size()) + " quads");
        return int(ib::cli::kOk);
    });
}

// --stats: what automatic registration did.
void print_registration_stats(ib::cli::EventLog& log, const ib::Scene& scene) {
    size_t checked = 0, used = 0;
    double worst = 0;
    for (const ib::LayerTrack& t : scene.layers)
        for (const ib::IntervalSpec& iv : t.intervals) {
            if (!iv.registration) continue;
            ++checked;
            used += iv.registration->used;
            worst = std::max(worst, iv.registration->used ? iv.registration->fit.mean : iv.registration->in_place.mean);
        }
    if (checked > 0)
        log.stats("registration checked " + std::to_string(checked) + " intervals without a lattice, fitted one to " +
                  std::to_string(used) + " (worst residual " + ib::format_fixed(worst, 2) + " px mean)");
}

// Per frame on a terminal (or with --progress): done/total, elapsed time and
// an estimate of the time left.
std::function<void(size_t, size_t)> progress_printer() {
    const auto started = std::chrono::steady_clock::now();
    return [started](size_t done, size_t total) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const double left = done > 0 ? elapsed * double(total - done) / double(done) : 0.0;
        std::fprintf(stderr, "\rinbetween: frame %zu/%zu, %.1f s, about %.1f s left   ", done, total, elapsed, left);
        if (done == total) std::fprintf(stderr, "\n");
    };
}

// --stats: what the run did and how long synthesis took.
void print_run_stats(ib::cli::EventLog& log, const ib::cli::Options& options, const ib::Scene& scene,
                     const ib::SequenceStats& stats, size_t files) {
    const double per_frame =
        stats.inbetween_frames ? stats.synthesis_seconds * 1e3 / double(stats.inbetween_frames) : 0.0;
    log.stats(std::to_string(stats.key_strokes) + " key strokes, " + std::to_string(stats.candidates) + " candidates, " +
              std::to_string(stats.inbetween_frames) + " inbetweens, candidates " +
              ib::format_fixed(stats.candidate_seconds * 1e3, 1) + " ms, synthesis " + ib::format_fixed(per_frame, 2) +
              " ms/frame (" + std::to_string(options.threads) + " threads, " + (stats.gl_backend ? "gl" : "cpu") +
              " backend), " + std::to_string(files) + " files");
    print_registration_stats(log, scene);
}

// The time a frame's layers took to synthesize.
double frame_seconds(const ib::OutputFrame& frame) {
    double s = 0;
    for (const ib::LayerFrame& l : frame.layers) s += l.synthesis.seconds;
    return s;
}

// A run's frames into `scene.output.directory` as they are made; the files
// land together once the run has succeeded, the report with them
// (`metrics_path`: a file, "-" for stdout, empty for none).
struct RunResult {
    ib::SequenceStats stats;
    std::vector<ib::MetricsRow> rows;
    std::vector<std::string> written;
    // The inbetween frames written, and the review's verdict on each.
    std::vector<long> reviewed;
    std::vector<ib::Review> reviews;
    bool flagged() const {
        return std::any_of(reviews.begin(), reviews.end(), [](const ib::Review& r) { return r.flagged(); });
    }
};
// The frames whose stale files a run removes: its own, and with
// --changed-only also those beyond the scene (it may have become shorter).
ib::FrameSet owned_frames(const ib::Scene& scene, const ib::FrameSet& frames, bool changed_only) {
    if (!changed_only) return frames;
    std::vector<ib::FrameSpan> spans = frames.spans();
    if (scene.first_frame > LONG_MIN) spans.push_back({LONG_MIN, scene.first_frame - 1, 1});
    if (scene.last_frame < LONG_MAX) spans.push_back({scene.last_frame + 1, LONG_MAX, 1});
    return *ib::FrameSet::of_spans(spans);
}

// With --changed-only, `manifest` is written with the frames.
// `request` measures the frames when `metrics_path` names a report.
RunResult run_scene(const ib::cli::Options& options, const ib::Scene& scene, const ib::RunRequest& request,
                    const std::string& metrics_path, ib::cli::EventLog& log, const ib::RerunManifest* manifest = nullptr) {
    const bool show_progress = !log.json() && (options.progress || (!options.quiet && ::isatty(STDERR_FILENO)));
    ib::RunRequest run_options = request;
    run_options.backend = ib::resolve_backend(request.backend);
    if (show_progress) run_options.progress = progress_printer();
    std::vector<std::string> inputs = ib::scene_inputs(scene);
    inputs.insert(inputs.end(), options.inputs.begin(), options.inputs.end());
    inputs.insert(inputs.end(), options.lattices.begin(), options.lattices.end());
    ib::OutputFolder folder(scene.output.directory, inputs);
    folder.own_frames(ib::frame_naming(scene.output), owned_frames(scene, request.frames, manifest != nullptr));
    std::vector<std::string> frame_paths;  // the files of the frame being written
    ib::FrameFiles files(scene, run_options, [&](const std::string& path, std::string&& content) {
        folder.write(path, content);
        frame_paths.push_back(path);
    });
    RunResult result;
    result.stats = ib::run_sequence(
        scene, run_options,
        [&](ib::OutputFrame&& frame) {
            frame_paths.clear();
            files.add(frame);
            if (!frame_paths.empty()) log.frame(frame.info.frame, frame_paths, frame_seconds(frame) * 1e3, frame.info.review_reasons);
            if (run_options.metrics) ib::append_metrics_rows(frame, result.rows);
            if (frame.reviewed) {
                result.reviewed.push_back(frame.info.frame);
                result.reviews.push_back(frame.review);
            }
        });
    files.finish();
    std::string report;
    if (run_options.metrics) {
        report = ib::metrics_csv(result.rows, options.timings);
        if (metrics_path != "-") folder.write(metrics_path, report);
    }
    // stdout cannot be staged: written before the files land, so a
    // failure there leaves the folder as it was.
    if (metrics_path == "-") write_stdout(options, report);
    if (manifest) folder.write(ib::manifest_path(scene.output), ib::manifest_json(*manifest));
    result.written = folder.commit();
    return result;
}

// The review's verdict: the summary line, or a review event listing the flagged frames.
void log_review(ib::cli::EventLog& log, const RunResult& r) {
    std::vector<std::vector<std::string>> reasons;
    for (const ib::Review& review : r.reviews) reasons.push_back(review.texts());
    log.review(ib::review_summary(r.reviewed, r.reviews), r.reviewed, reasons);
}

// --changed-only: which intervals are made again.
void log_changed(ib::cli::EventLog& log, const ib::RerunManifest& manifest, const ib::FrameSet& frames) {
    std::vector<size_t> changed;
    for (size_t j = 0; j < manifest.jobs.size(); ++j)
        if (frames.overlaps(manifest.jobs[j].first_frame, manifest.jobs[j].last_frame)) changed.push_back(j);
    log.changed(changed, manifest.jobs.size());
}

int run(const ib::cli::Options& options) {
    return guarded(options, "run", [&](Command& command) {
        ib::RerunManifest manifest;
        ib::RunRequest request = ib::cli::run_request(options, !options.metrics.empty());
        const ib::Scene scene = ib::cli::make_scene(options, command.warnings, request, &manifest);
        if (options.changed_only) log_changed(command.log, manifest, request.frames);
        const RunResult r = run_scene(options, scene, request, options.metrics, command.log,
                                      options.changed_only ? &manifest : nullptr);
        command.files_written = r.written.size();
        if (options.stats) print_run_stats(command.log, options, scene, r.stats, r.written.size());
        if (!r.reviewed.empty()) log_review(command.log, r);
        return int(options.strict && r.flagged() ? ib::cli::kReview : ib::cli::kOk);
    });
}

// A private temporary folder, removed with everything in it at the end of its scope.
class TemporaryFolder {
public:
    TemporaryFolder() {
        // mkdtemp replaces the six X with a unique suffix.
        std::string pattern = (std::filesystem::temp_directory_path() / "inbetween-check-XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            throw ib::Error(ib::ErrorKind::Output, ib::FileLoc{pattern},
                            std::string("cannot create a temporary folder: ") + std::strerror(errno));
        path_ = pattern;
    }
    ~TemporaryFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// What differs: one line each on stderr (unless --quiet), or a
// "difference" event each with --log json.
void print_check_details(ib::cli::EventLog& log, const ib::FolderCheck& folders,
                         const std::vector<ib::BoundCheck>& bounds) {
    for (const ib::FileCheck& f : folders.files)
        if (f.verdict == ib::Verdict::Differs) log.difference(f.name, "differs: " + f.detail);
    for (const std::string& n : folders.missing) log.difference(n, "is approved, but the run did not make it");
    for (const std::string& n : folders.extra) log.difference(n, "was made by the run, but is not approved");
    for (const ib::BoundCheck& b : bounds)
        if (!b.ok) log.difference("bound " + b.name, "broken: " + b.detail);
}

// The run's files as (name, content), for --update.
std::vector<std::pair<std::string, std::string>> folder_files(const std::string& dir) {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.')
            files.emplace_back(e.path().filename().string(), ib::read_text_file(e.path().string()));
    std::sort(files.begin(), files.end());
    return files;
}

// `inbetween check INPUTS --golden DIR`: the inputs run as a normal run
// would, into a temporary folder, compared with the approved files
// (docs/check.md). Exit 0 when everything matches, 1 when something differs
// or a bound is broken.
int check_command(const ib::cli::Options& options) {
    return guarded(options, "check", [&](Command& command) {
        std::error_code ec;
        const bool approved_metrics = std::filesystem::is_regular_file(
            std::filesystem::path(options.golden) / "metrics.csv", ec);
        // The report is compared when it is approved; a first --update approves it too.
        const bool first_approval = !std::filesystem::exists(options.golden, ec) || std::filesystem::is_empty(options.golden, ec);
        const bool keep_metrics = approved_metrics || (options.update && first_approval);
        const bool need_rows = keep_metrics || !options.bounds.empty();
        ib::RunRequest request = ib::cli::run_request(options, need_rows);
        ib::Scene scene = ib::cli::make_scene(options, command.warnings, request);
        const TemporaryFolder tmp;
        scene.output.directory = (std::filesystem::path(tmp.path()) / "run").string();
        const std::string metrics = need_rows ? (std::filesystem::path(scene.output.directory) / "metrics.csv").string() : "";
        ib::MetricsBounds bounds;
        if (!options.bounds.empty()) bounds = ib::parse_metrics_bounds(ib::read_text_file(options.bounds), options.bounds);
        const RunResult r = run_scene(options, scene, request, metrics, command.log);
        if (!keep_metrics && !metrics.empty()) std::filesystem::remove(metrics, ec);
        if (options.update) {
            auto files = folder_files(scene.output.directory);
            if (options.partial) {  // the same selection, this run's bytes
                std::error_code ec;
                files.erase(std::remove_if(files.begin(), files.end(),
                                           [&](const auto& f) {
                                               return !std::filesystem::is_regular_file(
                                                   std::filesystem::path(options.golden) / f.first, ec);
                                           }),
                            files.end());
            }
            ib::replace_folder(options.golden, files);
            write_stdout(options, "check: " + std::to_string(files.size()) + " files approved in " + options.golden + "\n");
            return int(ib::cli::kOk);
        }
        ib::CheckTolerance tolerance;
        if (options.tolerance >= 0) tolerance.geometry = options.tolerance;
        ib::PngReader read_png;
        ib::ReportPngs pngs;
#ifdef INBETWEEN_HAVE_GL
        std::shared_ptr<ib::ImageCodec> codec;
        read_png = [&codec](const std::string& path) {
            if (!codec) codec = std::make_shared<ib::ImageCodec>();
            return codec->read_image(path);
        };
        pngs.read = read_png;
        pngs.encode = [&codec](const ib::Image& image) {
            if (!codec) codec = std::make_shared<ib::ImageCodec>();
            return codec->encode_png(image, "the heat map");
        };
        pngs.pixel_level = tolerance.pixel_level;
#endif
        const ib::FolderCheck folders = ib::compare_folders(options.golden, scene.output.directory, tolerance, read_png,
                                                               options.partial);
        size_t frame_files = 0;
        for (const std::string& w : r.written) frame_files += w != metrics;
        const std::vector<ib::BoundCheck> bound_checks =
            options.bounds.empty() ? std::vector<ib::BoundCheck>{} : ib::check_bounds(bounds, r.rows, frame_files);
        print_check_details(command.log, folders, bound_checks);
        const std::string summary = ib::check_summary(folders, bound_checks);
        if (!options.report.empty()) {
            const std::filesystem::path report = options.report;
            ib::write_outputs(options.report,
                              {{(report / "junit.xml").string(), ib::check_junit_xml(folders, bound_checks)},
                               {(report / "index.html").string(),
                                ib::check_report_html(folders, options.golden, scene, {r.rows, bounds}, summary, pngs)}});
        }
        write_stdout(options, summary + "\n");
        const bool bounds_ok = std::all_of(bound_checks.begin(), bound_checks.end(), [](const ib::BoundCheck& b) { return b.ok; });
        return folders.ok() && bounds_ok ? int(ib::cli::kOk) : int(ib::cli::kDiffers);
    });
}

}  // namespace

int main(int argc, char** argv) {
    // A closed stdout is held on /dev/null, so no file the run opens can land
    // on fd 1; writing to it is then an error (write_stdout).
    const bool stdout_closed = ::fcntl(STDOUT_FILENO, F_GETFD) < 0 && errno == EBADF;
    if (stdout_closed) {
        const int fd = ::open("/dev/null", O_WRONLY);
        if (fd >= 0 && fd != STDOUT_FILENO) {
            ::dup2(fd, STDOUT_FILENO);
            ::close(fd);
        }
    }
    ib::cli::Options options;
    int exit_code = 0;
    if (!ib::cli::parse(argc, argv, options, exit_code)) return exit_code;
    options.stdout_closed = stdout_closed;
    if (options.convert) return convert(options);
    if (options.plan) return plan(options);
    if (options.register_command) return register_command(options);
    if (options.check) return check_command(options);
    return options.evaluate ? evaluate(options) : run(options);
}

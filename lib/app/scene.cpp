#include "app/scene.h"

#include "app/parameter_table.h"

#include <climits>
#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "core/text.h"
#include "density/grid.h"
#include "io/drawing_json.h"
#include "io/json_value.h"
#include "io/warp_json.h"
#include "io/text_file.h"

namespace ib {

namespace fs = std::filesystem;

bool is_scene_file(const std::string& path) {
    if (lower_extension(path) != ".json") return false;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    return json_declares_format(read_text_file(path), "inbetween-scene");
}

std::vector<long> evenly_spaced_frames(size_t key_count, long inbetweens) {
    std::vector<long> frames;
    for (size_t i = 0; i < key_count; ++i) frames.push_back(long(i) * (inbetweens + 1));
    return frames;
}

// "strategy": "3,3,0.05" or an object of the strategy's rows.
static void read_strategy(const JsonValue& v, SceneSettings& settings) {
    if (v.is_string()) {
        const Parsed<Strategy> parsed = parse_strategy(v.string());
        if (!parsed) v.fail(parsed.error().message);
        settings.params.strategy = *parsed;
        return;
    }
    JsonObject o(v);
    read_parameter_section(o, ParameterSection::Strategy, settings);
    o.finish();
}

static void read_parameters(const JsonValue& v, SceneSettings& settings) {
    JsonObject o(v);
    read_parameter_section(o, ParameterSection::Parameters, settings);
    o.finish();
}

static void read_output(const JsonValue& v, SceneSettings& scene, const fs::path& base) {
    JsonObject o(v);
    read_parameter_section(o, ParameterSection::Output, scene);
    if (o.has("directory")) {
        // Inside the scene's folder (lexically: no absolute path, no ".."
        // out of it), so a scene from elsewhere writes only beside itself.
        const JsonValue dv = o.get("directory");
        const fs::path d = fs::path(dv.string()).lexically_normal();
        scene.output.directory = (base / d).string();
        if (d.is_absolute() || d.has_root_name() || (!d.empty() && *d.begin() == ".."))
            scene.output.directory_refused =
                Error(ErrorKind::Input, dv.loc(),
                      "\"" + dv.string() + "\" leaves the scene's folder; name a folder inside it, or give -o");
    }
    if (o.has("formats")) {
        const JsonValue f = o.get("formats");
        scene.output.svg = scene.output.json = false;
        for (size_t i = 0; i < f.array_size(); ++i) {
            const std::string name = f.at(i).string();
            if (!enable_output_format(scene.output, name))
                f.at(i).fail("unknown output format \"" + name + "\" (expected \"svg\", \"json\", \"png\" or \"html\")");
        }
    }
    if (o.has("name")) {
        const JsonValue n = o.get("name");
        const std::string problem = file_prefix_problem(n.string());
        if (!problem.empty()) n.fail(problem);
        scene.output.name = n.string();
    }
    if (o.has("pattern")) {  // frame names as -o's pattern (docs/cli.md, "Frame names")
        const JsonValue pv = o.get("pattern");
        if (o.has("name")) pv.fail("give \"name\" or \"pattern\", not both");
        const std::string problem = use_frame_pattern(scene.output, pv.string(), o.has("formats"));
        if (!problem.empty()) pv.fail(problem);
    }
    o.finish();
}


// A scene file's settings, in either form: its seed, strategy, parameters
// and output.
static void read_settings(JsonObject& root, const fs::path& base, SceneSettings& settings) {
    read_parameter_section(root, ParameterSection::Top, settings);
    if (root.has("strategy")) read_strategy(root.get("strategy"), settings);
    if (root.has("parameters")) read_parameters(root.get("parameters"), settings);
    if (root.has("output")) read_output(root.get("output"), settings, base);
}

static std::string relative_to(const fs::path& base, const std::string& p) {
    const fs::path path = p;
    return (path.is_absolute() ? path : base / path).string();
}

static Scene load_layered_scene(JsonObject& root, const fs::path& base, Warnings& warnings, DrawingReader read_key);

Drawing key_without_strokes(const std::string& path, Warnings&) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw Error(ErrorKind::Input, FileLoc{path}, "cannot open: No such file or directory");
    if (!fs::is_regular_file(st)) throw Error(ErrorKind::Input, FileLoc{path}, "is a directory or device, not a drawing");
    Drawing d;
    d.width = d.height = 1;
    d.layers.emplace_back();
    return d;
}

Scene load_scene_file(const std::string& path, Warnings& warnings, DrawingReader read_key) {
    return parse_scene(read_text_file(path), path, warnings, read_key);
}

Scene parse_scene(const std::string& text, const std::string& path, Warnings& warnings, DrawingReader read_key) {
    const nlohmann::json j = parse_json(text, path);
    JsonObject root(JsonValue(j, path));
    root.expect_format("inbetween-scene", 1);
    const fs::path base = fs::path(path).parent_path();
    if (root.has("layers")) return load_layered_scene(root, base, warnings, read_key);
    SceneSpec scene;
    const JsonValue keys = root.get("keys");
    if (keys.array_size() < 2) keys.fail("a scene needs at least 2 keys");
    bool any_frame = false, all_frames = true;
    for (size_t i = 0; i < keys.array_size(); ++i) {
        JsonObject k(keys.at(i));
        scene.key_paths.push_back(relative_to(base, k.get("drawing").string()));
        if (k.has("frame")) {
            any_frame = true;
            scene.key_frames.push_back(k.get("frame").integer_in(0, 99999999));
        } else {
            all_frames = false;
        }
        k.finish();
    }
    if (any_frame && !all_frames) keys.fail("either every key has a \"frame\" or none has");
    if (root.has("inbetweens")) {
        const JsonValue n = root.get("inbetweens");
        if (any_frame) n.fail("\"inbetweens\" and key \"frame\" numbers are exclusive");
        if (n.is_array()) {
            if (n.array_size() != keys.array_size() - 1)
                n.fail("expected " + std::to_string(keys.array_size() - 1) + " counts, one per interval");
            long f = 0;
            scene.key_frames.push_back(0);
            for (size_t i = 0; i < n.array_size(); ++i) {
                f += n.at(i).integer_in(0, 100000) + 1;
                scene.key_frames.push_back(f);
            }
        } else {
            scene.key_frames = evenly_spaced_frames(keys.array_size(), n.integer_in(0, 100000));
        }
    } else if (!any_frame) {
        root.value().fail("give the keys \"frame\" numbers or the scene an \"inbetweens\" count");
    }
    const size_t nintervals = keys.array_size() - 1;
    scene.interval_spacing.assign(nintervals, Spacing::linear());
    scene.interval_lattice.assign(nintervals, {});
    if (root.has("timing")) {
        const Spacing s = parse_spacing(root.get("timing"));
        scene.interval_spacing.assign(nintervals, s);
    }
    if (root.has("intervals")) {
        const JsonValue iv = root.get("intervals");
        if (iv.array_size() != nintervals)
            iv.fail("expected " + std::to_string(nintervals) + " intervals, one per pair of consecutive keys");
        for (size_t i = 0; i < nintervals; ++i) {
            JsonObject o(iv.at(i));
            if (o.has("timing")) scene.interval_spacing[i] = parse_spacing(o.get("timing"));
            if (o.has("lattice")) scene.interval_lattice[i][""] = relative_to(base, o.get("lattice").string());
            if (o.has("lattices")) {
                const JsonValue m = o.get("lattices");
                JsonObject lo(m);
                for (auto it = m.raw().begin(); it != m.raw().end(); ++it)
                    scene.interval_lattice[i][it.key()] = relative_to(base, lo.get(it.key()).string());
                lo.finish();
            }
            o.finish();
        }
    }
    scene.extend_lattice = root.boolean_or("extend_lattice", false);
    read_settings(root, base, scene);
    root.finish();
    for (const std::string& k : scene.key_paths) scene.keys.push_back(read_key(k, warnings));
    return assemble_scene(scene, warnings);
}

static Scene load_layered_scene(JsonObject& root, const fs::path& base, Warnings& warnings, DrawingReader read_key) {
    Scene scene;
    {
        JsonObject canvas(root.get("canvas"));
        scene.width = canvas.get("width").number_in(1, kMaxCanvasSize);
        scene.height = canvas.get("height").number_in(1, kMaxCanvasSize);
        canvas.finish();
    }
    const bool extend = root.boolean_or("extend_lattice", false);
    const JsonValue layers = root.get("layers");
    bool any = false;
    long first = 0, last = 0;
    for (size_t l = 0; l < layers.array_size(); ++l) {
        JsonObject lo(layers.at(l));
        LayerTrack track;
        track.name = lo.string_or("name", "");
        const JsonValue keys = lo.get("keys");
        for (size_t k = 0; k < keys.array_size(); ++k) {
            JsonObject ko(keys.at(k));
            LayerKey key;
            key.frame = ko.get("frame").integer_in(0, 99999999);
            key.key_index = int(k);
            const JsonValue dv = ko.get("drawing");
            key.source = relative_to(base, dv.string());
            const Drawing d = read_key(key.source, warnings);
            if (d.layers.size() > 1) dv.fail("a layer's key drawing must have one layer, this one has " + std::to_string(d.layers.size()));
            if (!d.layers.empty()) key.strokes = d.layers[0].strokes;
            if (!track.keys.empty() && key.frame <= track.keys.back().frame)
                ko.value().fail("key frames must increase within a layer");
            ko.finish();
            track.keys.push_back(std::move(key));
        }
        const size_t nintervals = track.keys.empty() ? 0 : track.keys.size() - 1;
        track.intervals.resize(nintervals);
        for (IntervalSpec& iv : track.intervals) iv.allow_outside = extend;
        if (lo.has("intervals")) {
            const JsonValue iv = lo.get("intervals");
            if (iv.array_size() != nintervals)
                iv.fail("expected " + std::to_string(nintervals) + " intervals, one per pair of consecutive keys");
            for (size_t i = 0; i < nintervals; ++i) {
                JsonObject o(iv.at(i));
                if (o.has("timing")) track.intervals[i].spacing = parse_spacing(o.get("timing"));
                if (o.has("lattice")) load_interval_lattice(relative_to(base, o.get("lattice").string()), track.intervals[i], warnings);
                track.intervals[i].hold = o.boolean_or("hold", false);
                o.finish();
            }
        }
        lo.finish();
        if (!track.keys.empty()) {
            const long f0 = track.keys.front().frame, f1 = track.keys.back().frame;
            first = any ? std::min(first, f0) : f0;
            last = any ? std::max(last, f1) : f1;
            any = true;
        }
        scene.layers.push_back(std::move(track));
    }
    if (!any) layers.fail("no layer has keys");
    scene.first_frame = first;
    scene.last_frame = last;
    if (root.has("frames")) {
        const JsonValue fr = root.get("frames");
        if (fr.array_size() != 2) fr.fail("expected [first, last]");
        scene.first_frame = fr.at(0).integer_in(0, 99999999);
        scene.last_frame = fr.at(1).integer_in(scene.first_frame, 99999999);
    }
    read_settings(root, base, scene);
    root.finish();
    return scene;
}

void respace_keys(Scene& scene, long inbetweens) {
    long last = 0;
    for (LayerTrack& t : scene.layers) {
        for (size_t k = 0; k < t.keys.size(); ++k) t.keys[k].frame = long(k) * (inbetweens + 1);
        if (!t.keys.empty()) last = std::max(last, t.keys.back().frame);
    }
    scene.first_frame = 0;
    scene.last_frame = last;
}

void shift_frames(Scene& scene, long offset) {
    if (offset == 0) return;
    for (LayerTrack& t : scene.layers)
        for (LayerKey& k : t.keys) k.frame += offset;
    scene.first_frame += offset;
    scene.last_frame += offset;
}

void set_timing(Scene& scene, const Spacing& spacing) {
    for (LayerTrack& t : scene.layers)
        for (IntervalSpec& iv : t.intervals) iv.spacing = spacing;
}

void set_lattices(Scene& scene, const std::vector<std::string>& files, Warnings& warnings) {
    for (LayerTrack& t : scene.layers) {
        if (files.size() != 1 && files.size() != t.intervals.size())
            throw Error(ErrorKind::Usage, "--lattice: give one file, or one per interval (" +
                                              std::to_string(t.intervals.size()) + ")");
        for (size_t i = 0; i < t.intervals.size(); ++i) {
            IntervalSpec& iv = t.intervals[i];
            iv.stroke_unit[0].clear();
            iv.stroke_unit[1].clear();
            load_interval_lattice(files[files.size() == 1 ? 0 : i], iv, warnings);
        }
    }
}

// Lattice units of one interval, with their key-stroke assignments.
void load_interval_lattice(const std::string& path, IntervalSpec& spec, Warnings& warnings) {
    LatticeFile file = read_lattice_file(path);
    if (!file.second_key_folds.empty())  // one warning a file: the first fold, and how many
        warnings.add("lattice-fold", file.second_key_folds.front() +
                                         (file.second_key_folds.size() > 1
                                              ? " (and " + std::to_string(file.second_key_folds.size() - 1) + " more quads)"
                                              : ""));
    std::vector<LatticeUnit> units;
    for (int side = 0; side < 2; ++side)
        for (int id : file.still_strokes[side]) spec.stroke_unit[side][id] = -1;
    for (size_t u = 0; u < file.units.size(); ++u) {
        for (int id : file.units[u].first_strokes) spec.stroke_unit[0][id] = int(u);
        for (int id : file.units[u].second_strokes) spec.stroke_unit[1][id] = int(u);
        units.push_back(std::move(file.units[u].unit));
    }
    spec.require_unit = true;
    spec.lattice = std::make_shared<LatticeWarp>(std::move(units));
    spec.lattice_source = path;
}

// Which layer of each key forms track l: by name when every key names its
// layers uniquely with the first key's names (in any order), else by
// position, with a warning where the names at a position differ.
static std::vector<std::vector<int>> layer_pairing(const SceneSpec& spec, size_t layer_count, Warnings& warnings) {
    auto names_of = [](const Drawing& d) {
        std::vector<std::string> n;
        for (const Layer& l : d.layers) n.push_back(l.name);
        return n;
    };
    const std::vector<std::string> first = names_of(spec.keys.front());
    std::vector<std::string> sorted_first = first;
    std::sort(sorted_first.begin(), sorted_first.end());
    const bool first_unique = std::adjacent_find(sorted_first.begin(), sorted_first.end()) == sorted_first.end() &&
                              std::find(first.begin(), first.end(), "") == first.end();
    std::vector<std::vector<int>> pairing(spec.keys.size(), std::vector<int>(layer_count, -1));
    for (size_t k = 0; k < spec.keys.size(); ++k) {
        const std::vector<std::string> names = names_of(spec.keys[k]);
        std::vector<std::string> sorted = names;
        std::sort(sorted.begin(), sorted.end());
        const bool by_name = k > 0 && first_unique && sorted == sorted_first && names != first;
        for (size_t l = 0; l < layer_count; ++l) {
            if (by_name) {
                pairing[k][l] = int(std::find(names.begin(), names.end(), first[l]) - names.begin());
                continue;
            }
            if (l >= names.size()) continue;
            pairing[k][l] = int(l);
            if (k > 0 && l < first.size() && !names[l].empty() && !first[l].empty() && names[l] != first[l])
                warnings.add("layer-names", spec.key_paths[k] + ": layer " + std::to_string(l) + " is \"" + names[l] +
                             "\" here and \"" + first[l] + "\" in the first key; paired by position");
        }
    }
    return pairing;
}

Scene assemble_scene(const SceneSpec& spec, Warnings& warnings) {
    if (spec.keys.size() < 2) throw Error(ErrorKind::Usage, "need at least two key drawings");
    if (spec.key_frames.size() != spec.keys.size()) throw Error(ErrorKind::Internal, "one frame number per key");
    for (size_t i = 1; i < spec.key_frames.size(); ++i)
        if (spec.key_frames[i] <= spec.key_frames[i - 1])
            throw Error(ErrorKind::Input, FileLoc{spec.key_paths[i]},
                        "key frame " + std::to_string(spec.key_frames[i]) + " does not come after key frame " +
                            std::to_string(spec.key_frames[i - 1]));
    Scene scene;
    const Drawing& first = spec.keys.front();
    scene.width = first.width;
    scene.height = first.height;
    for (size_t k = 1; k < spec.keys.size(); ++k)
        if (spec.keys[k].width != first.width || spec.keys[k].height != first.height)
            warnings.add("canvas-differs", spec.key_paths[k] + ": canvas differs from the first key's; using " +
                         std::to_string(int(first.width)) + "x" + std::to_string(int(first.height)));
    static_cast<SceneSettings&>(scene) = spec;
    scene.first_frame = spec.key_frames.front();
    scene.last_frame = spec.key_frames.back();

    size_t layer_count = 0;
    for (const Drawing& d : spec.keys) layer_count = std::max(layer_count, d.layers.size());
    const size_t nintervals = spec.keys.size() - 1;
    const std::vector<std::vector<int>> pairing = layer_pairing(spec, layer_count, warnings);
    for (size_t l = 0; l < layer_count; ++l) {
        LayerTrack track;
        for (size_t k = 0; k < spec.keys.size(); ++k) {
            const Drawing& d = spec.keys[k];
            const int dl = pairing[k][l];
            if (track.name.empty() && dl >= 0) track.name = d.layers[size_t(dl)].name;
            LayerKey key;
            key.frame = spec.key_frames[k];
            key.key_index = int(k);
            key.source = spec.key_paths[k];
            if (dl >= 0) key.strokes = d.layers[size_t(dl)].strokes;
            track.keys.push_back(std::move(key));
        }
        track.intervals.resize(nintervals);
        for (size_t i = 0; i < nintervals; ++i) {
            IntervalSpec& iv = track.intervals[i];
            iv.spacing = i < spec.interval_spacing.size() ? spec.interval_spacing[i] : Spacing::linear();
            iv.allow_outside = spec.extend_lattice;
            if (i >= spec.interval_lattice.size()) continue;
            const auto& files = spec.interval_lattice[i];
            auto it = files.find(track.name);
            if (it == files.end()) it = files.find("");
            if (it != files.end()) load_interval_lattice(it->second, iv, warnings);
        }
        scene.layers.push_back(std::move(track));
    }
    return scene;
}

void validate_scene(const Scene& scene) {
    const DensityParams& d = scene.params.density;
    if (!(d.lattice_cell > 0) || !(d.stamp_step() > 0))
        throw Error(ErrorKind::Usage, "lattice cell and resample step must be positive");
    if (!(scene.width > 0 && scene.height > 0)) throw Error(ErrorKind::Input, "the scene has no canvas size");
    for (const LayerTrack& t : scene.layers) {
        if (t.intervals.size() + 1 != t.keys.size() && !t.keys.empty())
            throw Error(ErrorKind::Internal, "one interval per pair of keys");
        for (size_t k = 1; k < t.keys.size(); ++k)
            if (t.keys[k].frame <= t.keys[k - 1].frame)
                throw Error(ErrorKind::Input, FileLoc{t.keys[k].source}, "key frames must increase");
    }
}

}  // namespace ib

namespace ib {

GridSpec density_grid(const Scene& scene) {
    return GridSpec::for_canvas(scene.width, scene.height, scene.params.density);
}

FrameSet frames_to_make(const Scene& scene) {
    return scene.output.frames.within({scene.first_frame, scene.last_frame});
}

IntervalWarp interval_warp(const IntervalSpec& spec, const Warp& identity) {
    IntervalWarp reg;
    static_cast<StrokeBinding&>(reg) = spec;
    reg.warp = spec.lattice ? static_cast<const Warp*>(spec.lattice.get()) : &identity;
    return reg;
}

}  // namespace ib

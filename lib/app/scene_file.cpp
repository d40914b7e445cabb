#include "app/scene_file.h"

#include <filesystem>

#include "app/parameter_table.h"
#include "core/error.h"
#include "core/text.h"
#include "io/drawing_json.h"
#include "io/drawing_outline.h"
#include "io/json_value.h"
#include "io/text_file.h"
#include "io/warp_json.h"

namespace ib {

namespace fs = std::filesystem;

bool is_scene_file(const std::string& path) {
    if (lower_extension(path) != ".json") return false;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    return json_declares_format(read_text_file(path), "inbetween-scene");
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

// The "intervals" array of `o`, one per pair of consecutive keys.
static JsonValue intervals_of(JsonObject& o, size_t nintervals) {
    const JsonValue iv = o.get("intervals");
    if (iv.array_size() != nintervals)
        iv.fail("expected " + std::to_string(nintervals) + " intervals, one per pair of consecutive keys");
    return iv;
}

static std::string relative_to(const fs::path& base, const std::string& p) {
    const fs::path path = p;
    return (path.is_absolute() ? path : base / path).string();
}

static Scene load_layered_scene(JsonObject& root, const fs::path& base, Warnings& warnings, DrawingReader read_key);

Drawing KeyReading::operator()(size_t key, const std::string& path, Warnings& warnings) const {
    if (only && (key < only->first || key > only->second)) return read_drawing_outline(path, warnings);
    return read(path, warnings);
}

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

Scene load_scene_file(const std::string& path, Warnings& warnings, const KeyReading& reading) {
    return parse_scene(read_text_file(path), path, warnings, reading);
}

Scene parse_scene(const std::string& text, const std::string& path, Warnings& warnings, const KeyReading& reading) {
    const nlohmann::json j = parse_json(text, path);
    JsonObject root(JsonValue(j, path));
    root.expect_format("inbetween-scene", 1);
    const fs::path base = fs::path(path).parent_path();
    if (root.has("layers")) return load_layered_scene(root, base, warnings, reading.read);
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
        const JsonValue iv = intervals_of(root, nintervals);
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
    for (size_t k = 0; k < scene.key_paths.size(); ++k) scene.keys.push_back(reading(k, scene.key_paths[k], warnings));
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
            key.file = key.source = relative_to(base, dv.string());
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
            const JsonValue iv = intervals_of(lo, nintervals);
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

}  // namespace ib

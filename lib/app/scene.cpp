#include "app/scene.h"

#include <climits>
#include <filesystem>

#include "core/error.h"
#include "io/drawing_json.h"
#include "io/json_value.h"
#include "io/svg_reader.h"
#include "io/text_file.h"

namespace ib {

namespace fs = std::filesystem;

static std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

Drawing load_drawing(const std::string& path, Warnings& warnings) {
    const std::string text = read_text_file(path);
    const std::string ext = lower_extension(path);
    bool svg = ext == ".svg";
    if (ext != ".svg" && ext != ".json") {
        const size_t first = text.find_first_not_of(" \t\r\n");
        svg = first != std::string::npos && text[first] == '<';
    }
    if (svg) return parse_drawing_svg(text, path, SvgReadOptions{}, warnings);
    return parse_drawing_json(text, path);
}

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

static void read_strategy(const JsonValue& v, Strategy& s) {
    if (v.is_string()) {
        std::string error;
        auto parsed = parse_strategy(v.string(), error);
        if (!parsed) v.fail(error);
        s = *parsed;
        return;
    }
    JsonObject o(v);
    s.delta_d = int(o.has("delta_d") ? o.get("delta_d").integer_in(0, 10000) : s.delta_d);
    s.delta_a = int(o.has("delta_a") ? o.get("delta_a").integer_in(0, 10000) : s.delta_a);
    s.beta = o.has("beta") ? o.get("beta").number_in(0, 1) : s.beta;
    s.sync = o.boolean_or("sync", s.sync);
    o.finish();
}

static void read_parameters(const JsonValue& v, Scene& scene) {
    JsonObject o(v);
    SynthesisParams& p = scene.params;
    if (o.has("lattice_cell")) p.density.lattice_cell = o.get("lattice_cell").number_in(1, 4096);
    if (o.has("resample_step")) p.density.resample_step = o.get("resample_step").number_in(0.1, 100);
    if (o.has("candidates_per_stroke")) p.candidates.per_stroke = int(o.get("candidates_per_stroke").integer_in(0, 10000));
    if (o.has("perturbation")) p.candidates.linear_range = o.get("perturbation").number_in(0, 1);
    if (o.has("slide_fraction")) p.candidates.slide_fraction = o.get("slide_fraction").number_in(0, 1);
    if (o.has("min_coverage")) p.candidates.min_coverage = o.get("min_coverage").number_in(0, 1);
    if (o.has("max_segment")) scene.max_segment = o.get("max_segment").number_in(0.1, 1000);
    o.finish();
}

static void read_output(const JsonValue& v, Scene& scene, const fs::path& base) {
    JsonObject o(v);
    if (o.has("directory")) {
        const fs::path d = o.get("directory").string();
        scene.output.directory = (d.is_absolute() ? d : base / d).string();
    }
    if (o.has("formats")) {
        const JsonValue f = o.get("formats");
        scene.output.svg = scene.output.json = false;
        for (size_t i = 0; i < f.array_size(); ++i) {
            const std::string name = f.at(i).string();
            if (name == "svg") scene.output.svg = true;
            else if (name == "json") scene.output.json = true;
            else f.at(i).fail("unknown output format \"" + name + "\" (expected \"svg\" or \"json\")");
        }
    }
    if (o.has("name")) scene.output.name = o.get("name").string();
    o.finish();
}

Scene load_scene_file(const std::string& path, Warnings& warnings) {
    const std::string text = read_text_file(path);
    const nlohmann::json j = parse_json(text, path);
    JsonObject root(JsonValue(j, path));
    root.expect_format("inbetween-scene", 1);
    const fs::path base = fs::path(path).parent_path();
    Scene scene;
    const JsonValue keys = root.get("keys");
    if (keys.array_size() < 2) keys.fail("a scene needs at least 2 keys");
    bool any_frame = false, all_frames = true;
    for (size_t i = 0; i < keys.array_size(); ++i) {
        JsonObject k(keys.at(i));
        const JsonValue d = k.get("drawing");
        const fs::path p = d.string();
        scene.key_paths.push_back((p.is_absolute() ? p : base / p).string());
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
    if (root.has("seed")) scene.seed = uint64_t(root.get("seed").integer_in(0, (1L << 53)));
    if (root.has("strategy")) read_strategy(root.get("strategy"), scene.params.strategy);
    if (root.has("parameters")) read_parameters(root.get("parameters"), scene);
    if (root.has("output")) read_output(root.get("output"), scene, base);
    root.finish();
    for (const std::string& k : scene.key_paths) scene.keys.push_back(load_drawing(k, warnings));
    return scene;
}

void validate_scene(const Scene& scene) {
    if (scene.keys.size() < 2) throw Error(ErrorKind::Usage, "need at least two key drawings");
    if (scene.key_frames.size() != scene.keys.size()) throw Error(ErrorKind::Internal, "one frame number per key");
    for (size_t i = 1; i < scene.key_frames.size(); ++i)
        if (scene.key_frames[i] <= scene.key_frames[i - 1])
            throw Error(ErrorKind::Input, FileLoc{scene.key_paths[i]},
                        "key frame " + std::to_string(scene.key_frames[i]) + " does not come after key frame " +
                            std::to_string(scene.key_frames[i - 1]));
    const DensityParams& d = scene.params.density;
    if (!(d.lattice_cell > 0) || !(d.resample_step > 0))
        throw Error(ErrorKind::Usage, "lattice cell and resample step must be positive");
}

}  // namespace ib

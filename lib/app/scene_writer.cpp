#include "app/scene_writer.h"

#include <filesystem>

#include "app/parameter_table.h"
#include "io/drawing_json.h"
#include "io/warp_json.h"

namespace ib {

namespace fs = std::filesystem;

std::string settings_json(const SceneSettings& settings) {
    nlohmann::ordered_json o;
    for (const ParameterSection s : {ParameterSection::Top, ParameterSection::Strategy, ParameterSection::Parameters,
                                     ParameterSection::Output})
        o.push_back(parameter_section_json(settings, s));
    return o.dump();
}

std::string interval_lattice_json(const IntervalSpec& iv) {
    LatticeFile lf;
    // A scene's lattices were read (folds declared), registered (fold-free)
    // or are an author's (a Frite document's): its folds are kept, declared.
    for (size_t u = 0; u < iv.lattice->unit_count(); ++u)
        lf.units.push_back({iv.lattice->unit(u), {}, {}, second_key_folds(iv.lattice->unit(u).lattice)});
    for (int side = 0; side < 2; ++side)
        for (const auto& [id, unit] : iv.stroke_unit[side]) {
            if (unit < 0) lf.still_strokes[side].push_back(id);
            else (side == 0 ? lf.units[size_t(unit)].first_strokes : lf.units[size_t(unit)].second_strokes).push_back(id);
        }
    return write_lattice_json(lf);
}

std::string key_drawing_json(const Scene& scene, const LayerTrack& track, size_t key) {
    Drawing d;
    d.width = scene.width;
    d.height = scene.height;
    d.layers.push_back(Layer{track.name, track.keys[key].strokes});
    return drawing_to_json(d);
}

// One layer of the layered form; its key drawings and lattices go to `files`.
static nlohmann::ordered_json layer_json(const Scene& scene, size_t l, const fs::path& folder,
                                         std::vector<std::pair<std::string, std::string>>& files) {
    const LayerTrack& t = scene.layers[l];
    nlohmann::ordered_json layer = {{"name", t.name}, {"keys", nlohmann::ordered_json::array()},
                                    {"intervals", nlohmann::ordered_json::array()}};
    for (size_t k = 0; k < t.keys.size(); ++k) {
        const std::string name = "layer" + std::to_string(l) + "_key" + std::to_string(k) + ".json";
        files.emplace_back((folder / name).string(), key_drawing_json(scene, t, k));
        layer["keys"].push_back({{"drawing", name}, {"frame", t.keys[k].frame}});
    }
    for (size_t i = 0; i < t.intervals.size(); ++i) {
        const IntervalSpec& iv = t.intervals[i];
        // The timing as lattice files write it (io/warp_json), read back.
        nlohmann::ordered_json interval = {{"timing", nlohmann::ordered_json::parse(spacing_json(iv.spacing))}};
        if (iv.hold) interval["hold"] = true;
        if (iv.lattice) {
            const std::string name = "layer" + std::to_string(l) + "_interval" + std::to_string(i) + ".lattice.json";
            files.emplace_back((folder / name).string(), interval_lattice_json(iv));
            interval["lattice"] = name;
        }
        layer["intervals"].push_back(std::move(interval));
    }
    return layer;
}

std::vector<std::pair<std::string, std::string>> scene_files(const Scene& scene, const std::string& folder) {
    std::vector<std::pair<std::string, std::string>> files;
    files.emplace_back((fs::path(folder) / "scene.json").string(), "");
    nlohmann::ordered_json o = {{"format", "inbetween-scene"},
                                {"version", 1},
                                {"canvas", {{"width", scene.width}, {"height", scene.height}}},
                                {"frames", {scene.first_frame, scene.last_frame}}};
    o.update(parameter_section_json(scene, ParameterSection::Top));
    o["strategy"] = parameter_section_json(scene, ParameterSection::Strategy);
    o["parameters"] = parameter_section_json(scene, ParameterSection::Parameters);
    o["layers"] = nlohmann::ordered_json::array();
    for (size_t l = 0; l < scene.layers.size(); ++l) o["layers"].push_back(layer_json(scene, l, folder, files));
    bool extend = false;
    for (const LayerTrack& t : scene.layers)
        for (const IntervalSpec& iv : t.intervals) extend = extend || iv.allow_outside;
    if (extend) o["extend_lattice"] = true;
    // Names from the keys may hold invalid UTF-8: written replaced, not thrown on.
    files.front().second = o.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
    return files;
}

}  // namespace ib

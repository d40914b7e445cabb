#include "app/scene_writer.h"

#include <cmath>

#include <filesystem>

#include "io/drawing_json.h"
#include "core/number_format.h"
#include "io/warp_json.h"
#include "synth/strategy.h"

namespace ib {

namespace fs = std::filesystem;

static std::string quoted(const std::string& s) { return json_quoted(s); }

std::string scene_parameters_json(const Scene& scene) {
    const SynthesisParams& p = scene.params;
    return std::string("{\"lattice_cell\": ") + format_shortest(p.density.lattice_cell) +
         (p.density.resample_step > 0 ? ", \"resample_step\": " + format_shortest(p.density.resample_step) : "") +
         ", \"candidates_per_stroke\": " + std::to_string(p.candidates.per_stroke) +
         ", \"perturbation\": " + format_shortest(p.candidates.linear_range) +
         ", \"slide_fraction\": " + format_shortest(p.candidates.slide_fraction) +
         ", \"min_coverage\": " + format_shortest(p.candidates.min_coverage) +
         ", \"filter_level\": " + format_shortest(p.candidates.filter_level) +
         ", \"ink_offset\": " + (std::isfinite(p.candidates.max_ink_offset) ? format_shortest(p.candidates.max_ink_offset)
                                                                              : std::string("\"off\"")) +
         ", \"coverage\": \"" + coverage_criterion_name(effective_rule(p).criterion) + "\"" +
         ", \"budget\": \"" + length_budget_name(effective_rule(p).budget) + "\"" +
         ", \"key_fade\": " + format_shortest(p.key_fade) +
         ", \"consensus\": " + format_shortest(effective_rule(p).consensus) +
         ", \"max_segment\": " + format_shortest(scene.max_segment) +
         ", \"selection\": \"" + selection_name(p.selection) + "\"" +
         ", \"batch_gamma\": " + format_shortest(p.batch.gamma) + ", \"batch_omega\": " + format_shortest(p.batch.omega) + "}";
}

std::string interval_lattice_json(const IntervalSpec& iv) {
    LatticeFile lf;
    for (size_t u = 0; u < iv.lattice->unit_count(); ++u) lf.units.push_back({iv.lattice->unit(u), {}, {}});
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

std::vector<std::pair<std::string, std::string>> scene_files(const Scene& scene, const std::string& folder) {
    std::vector<std::pair<std::string, std::string>> files;
    files.emplace_back((fs::path(folder) / "scene.json").string(), "");
    std::string o = "{\n  \"format\": \"inbetween-scene\",\n  \"version\": 1,\n";
    o += "  \"canvas\": {\"width\": " + format_shortest(scene.width) + ", \"height\": " + format_shortest(scene.height) + "},\n";
    o += "  \"frames\": [" + std::to_string(scene.first_frame) + ", " + std::to_string(scene.last_frame) + "],\n";
    o += "  \"seed\": " + std::to_string(scene.seed) + ",\n";
    o += "  \"strategy\": " + quoted(format_strategy(scene.params.strategy)) + ",\n";
    o += "  \"parameters\": " + scene_parameters_json(scene) + ",\n";
    o += "  \"layers\": [";
    for (size_t l = 0; l < scene.layers.size(); ++l) {
        const LayerTrack& t = scene.layers[l];
        o += l ? ",\n    {" : "\n    {";
        o += "\"name\": " + quoted(t.name) + ",\n     \"keys\": [";
        for (size_t k = 0; k < t.keys.size(); ++k) {
            const std::string name = "layer" + std::to_string(l) + "_key" + std::to_string(k) + ".json";
            files.emplace_back((fs::path(folder) / name).string(), key_drawing_json(scene, t, k));
            o += (k ? ", " : "") + std::string("{\"drawing\": ") + quoted(name) + ", \"frame\": " + std::to_string(t.keys[k].frame) + "}";
        }
        o += "],\n     \"intervals\": [";
        for (size_t i = 0; i < t.intervals.size(); ++i) {
            const IntervalSpec& iv = t.intervals[i];
            o += i ? ",\n       {" : "\n       {";
            o += "\"timing\": " + spacing_json(iv.spacing);
            if (iv.hold) o += ", \"hold\": true";
            if (iv.lattice) {
                const std::string name = "layer" + std::to_string(l) + "_interval" + std::to_string(i) + ".lattice.json";
                files.emplace_back((fs::path(folder) / name).string(), interval_lattice_json(iv));
                o += ", \"lattice\": " + quoted(name);
            }
            o += "}";
        }
        o += t.intervals.empty() ? "]}" : "\n     ]}";
    }
    o += "\n  ]";
    bool extend = false;
    for (const LayerTrack& t : scene.layers)
        for (const IntervalSpec& iv : t.intervals) extend = extend || iv.allow_outside;
    if (extend) o += ",\n  \"extend_lattice\": true";
    o += "\n}\n";
    files.front().second = o;
    return files;
}

}  // namespace ib

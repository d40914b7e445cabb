#include "app/scene.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "density/grid.h"
#include "io/warp_json.h"

namespace ib {

namespace fs = std::filesystem;


std::vector<long> evenly_spaced_frames(size_t key_count, long inbetweens) {
    std::vector<long> frames;
    for (size_t i = 0; i < key_count; ++i) frames.push_back(long(i) * (inbetweens + 1));
    return frames;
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
            key.file = key.source = spec.key_paths[k];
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

FrameSet frames_to_make(const Scene& scene, const RunRequest& request) {
    return request.frames.within({scene.first_frame, scene.last_frame});
}

IntervalWarp interval_warp(const IntervalSpec& spec, const Warp& identity) {
    IntervalWarp reg;
    static_cast<StrokeBinding&>(reg) = spec;
    reg.warp = spec.lattice ? static_cast<const Warp*>(spec.lattice.get()) : &identity;
    return reg;
}

}  // namespace ib

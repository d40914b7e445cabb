#include "app/frite_scene.h"

#include <filesystem>

#include "core/error.h"
#include "core/text.h"
#include "io/text_file.h"

namespace ib {

bool is_frite_file(const std::string& path) {
    if (lower_extension(path) != ".xml") return false;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    return looks_like_frite(read_text_file(path));
}

Scene scene_from_frite(const FriteDocument& doc, const std::string& path) {
    Scene scene;
    scene.width = doc.width;
    scene.height = doc.height;
    bool any = false;
    long first = 0, last = 0;
    for (const FriteLayer& fl : doc.layers) {
        LayerTrack track;
        track.name = fl.name;
        const size_t n = fl.keys.size();
        if (n == 0) {
            scene.layers.push_back(std::move(track));
            continue;
        }
        const bool end_marker = n >= 2 && fl.keys.back().strokes.empty();
        for (size_t k = 0; k < n; ++k) {
            LayerKey key;
            key.frame = fl.keys[k].frame;
            key.key_index = int(k);
            key.file = path;
            key.source = path + ":" + std::to_string(fl.keys[k].line);
            key.strokes = fl.keys[k].strokes;
            track.keys.push_back(std::move(key));
        }
        for (size_t k = 0; k + 1 < n; ++k) {
            const FriteKey& a = fl.keys[k];
            const FriteKey& b = fl.keys[k + 1];
            IntervalSpec iv;
            iv.spacing = a.spacing;
            iv.allow_outside = true;  // Frite binds every point to a quad, extrapolating if needed
            iv.hold = end_marker && k + 2 == n;
            std::vector<LatticeUnit> units;
            for (const FriteGroup& g : a.post) {
                if (!g.has_lattice) continue;
                const int u = int(units.size());
                units.push_back(g.unit);
                for (int id : g.stroke_ids) iv.stroke_unit[0][id] = u;
                auto c = a.correspondence.find(g.id);
                if (c == a.correspondence.end()) continue;
                for (const FriteGroup& pg : b.pre)
                    if (pg.id == c->second)
                        for (int id : pg.stroke_ids) iv.stroke_unit[1][id] = u;
            }
            // Key-1 strokes of groups without lattice stay put.
            for (const FriteGroup& g : a.post)
                if (!g.has_lattice)
                    for (int id : g.stroke_ids) iv.stroke_unit[0][id] = -1;
            if (!units.empty()) iv.lattice = std::make_shared<LatticeWarp>(std::move(units));
            track.intervals.push_back(std::move(iv));
        }
        const long f0 = fl.keys.front().frame;
        const long f1 = end_marker ? fl.keys.back().frame - 1 : fl.keys.back().frame;
        first = any ? std::min(first, f0) : f0;
        last = any ? std::max(last, f1) : f1;
        any = true;
        scene.layers.push_back(std::move(track));
    }
    if (!any) throw input_error({path}, "the Frite document has no keyframes");
    scene.first_frame = first;
    scene.last_frame = std::max(first, last);
    return scene;
}

}  // namespace ib

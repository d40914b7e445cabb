#include "synth/key_embedding.h"

#include <string>

#include "core/error.h"

namespace ib {

Embedding embed_key_stroke(const IntervalWarp& reg, KeySide side, const Stroke& s, const std::string& source) {
    const Warp& warp = *reg.warp;
    const int wanted = reg.unit_for(side, s.id);
    Embedding e = warp.embed(side, s.points, wanted);
    if (e.unit < 0) {
        const int nearest = warp.nearest_unit(side, s.points);
        if (nearest >= 0) {
            e = warp.embed(side, s.points, nearest);
            if (!reg.require_unit) return e;  // unassigned (Frite): follows the nearest unit
            if (e.first_outside < 0) e.first_outside = 0;
        }
    }
    if (e.unit >= 0 && e.first_outside >= 0 && !reg.allow_outside) {
        const Vec2 p = s.points[size_t(e.first_outside)];
        throw input_error(FileLoc{source}, "stroke " + std::to_string(s.id) + " point " +
                                               std::to_string(e.first_outside) + " (" + std::to_string(p.x) + ", " +
                                               std::to_string(p.y) +
                                               ") lies outside every quad of its lattice (use --extend-lattice to extrapolate)");
    }
    return e;
}

std::vector<Embedding> embed_key_strokes(const IntervalWarp& reg, KeySide side, const std::vector<Stroke>& strokes,
                                         const std::string& source) {
    std::vector<Embedding> out;
    out.reserve(strokes.size());
    for (const Stroke& s : strokes) out.push_back(embed_key_stroke(reg, side, s, source));
    return out;
}

void warp_embedded(const FrameWarp& frame_warp, const std::vector<Embedding>& embeddings,
                   std::vector<std::vector<Vec2>>& out) {
    out.resize(embeddings.size());
    for (size_t i = 0; i < embeddings.size(); ++i) frame_warp.apply(embeddings[i], out[i]);
}

}  // namespace ib

#include "synth/frame_assembler.h"

#include <algorithm>

namespace ib {

void FrameAssembler::emit(const PartMaps& maps, size_t g, const std::vector<Vec2>& points, bool kept,
                          FrameSynthesis& out) const {
    const Stroke& key = layout_.key_stroke_of(g);
    const Candidate& cand = layout_.candidate(g);
    const int side = layout_.side_of(g);
    const VisibleRun run = runs_[side].empty() ? VisibleRun{} : runs_[side][size_t(cand.key_stroke_index)];
    const std::vector<double> cut_pressure = run.whole ? std::vector<double>() : cut_to_run(key.pressure, run);
    const std::vector<double>& pressure = run.whole ? key.pressure : cut_pressure;
    Stroke s;
    s.id = int(out.strokes.size());
    s.points = points;
    s.color = key.color;
    s.from = {layout_.key(side).key.key_index, cand.key_stroke_id, cand.index};
    std::vector<double> width(points.size());
    double max_width = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const double d = maps.target->at(points[i]);
        const double thickness = d > 1e-12 ? maps.attribute->at(points[i]) / d : key.thickness;
        width[i] = thickness * pressure[i];
        max_width = std::max(max_width, width[i]);
    }
    s.thickness = max_width > 0 ? max_width : key.thickness;
    s.pressure.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i)
        s.pressure[i] = max_width > 0 ? width[i] / max_width : pressure[i];
    std::vector<Vec2> v, before;
    now_.apply(layout_.embedding_of(g), v);
    before_.apply(layout_.embedding_of(g), before);
    for (size_t i = 0; i < v.size(); ++i) v[i] -= before[i];
    if (!run.whole) v = cut_to_run(v, run);
    out.flow.push_back(std::move(v));
    out.strokes.push_back(std::move(s));
    out.refs.push_back(layout_.ref(g));
    out.kept.push_back(kept ? 1 : 0);
}

}  // namespace ib

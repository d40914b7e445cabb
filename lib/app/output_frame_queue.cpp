#include "app/output_frame_queue.h"

#include <algorithm>

#include "geom/visibility.h"

namespace ib {

OutputFrameQueue::OutputFrameQueue(const Scene& scene, const FrameSet& frames, const KeyCandidates& keys,
                                   bool metrics)
    : scene_(scene), frames_(frames), keys_(keys), metrics_(metrics), pending_(scene.layers.size()),
      ended_(scene.layers.size()), next_(frames.next_at_or_after(LONG_MIN)) {
    for (size_t l = 0; l < scene.layers.size(); ++l) ended_[l].resize(scene.layers[l].intervals.size());
}

void OutputFrameQueue::add(size_t l, long f, LayerFrame&& part) {
    if (!frames_.contains(f)) return;
    pending_[l].emplace(f, std::move(part));
    ++held_;
}

void OutputFrameQueue::interval_done(size_t l, size_t i, const std::optional<FrameMetrics>& into_key) {
    ended_[l][i].done = true;
    if (into_key) ended_[l][i].into_key = *into_key;
}

OutputFrameQueue::Source OutputFrameQueue::layer_source(size_t l, long f) const {
    const LayerTrack& track = scene_.layers[l];
    for (size_t k = 0; k < track.keys.size(); ++k) {
        if (track.keys[k].frame == f) return {LayerState::Key, k};
        if (k + 1 < track.keys.size() && track.keys[k].frame < f && f < track.keys[k + 1].frame)
            return {track.intervals[k].hold ? LayerState::Hold : LayerState::Inbetween, k};
    }
    return {};
}

// Whether a key frame's row waits for the interval before it (metrics).
bool OutputFrameQueue::key_waits_for_metrics(size_t l, size_t k) const {
    return metrics_ && k > 0 && !scene_.layers[l].intervals[k - 1].hold;
}

bool OutputFrameQueue::next_ready() const {
    if (complete()) return false;
    for (size_t l = 0; l < scene_.layers.size(); ++l) {
        const Source src = layer_source(l, *next_);
        if (src.state == LayerState::Inbetween || src.state == LayerState::Hold) {
            if (!pending_[l].count(*next_)) return false;
        } else if (src.state == LayerState::Key && key_waits_for_metrics(l, src.key)) {
            if (!ended_[l][src.key - 1].done) return false;
        }
    }
    return true;
}

// Each layer shows a key, an inbetween, a held key or nothing.
OutputFrame OutputFrameQueue::take_next() {
    const long f = *next_;
    next_ = f == LONG_MAX ? std::nullopt : frames_.next_at_or_after(f + 1);
    ++taken_;
    OutputFrame of;
    of.info.frame = f;
    of.drawing.width = scene_.width;
    of.drawing.height = scene_.height;
    bool any_inbetween = false;
    for (size_t l = 0; l < scene_.layers.size(); ++l) {
        LayerFrameInfo info;
        Layer layer;
        layer.name = scene_.layers[l].name;
        LayerFrame lf = layer_frame(l, f, info, layer);
        any_inbetween = any_inbetween || lf.state == LayerState::Inbetween;
        if (lf.state == LayerState::Inbetween) of.review.merge(lf.review);
        of.info.layers.push_back(info);
        of.drawing.layers.push_back(std::move(layer));
        of.layers.push_back(std::move(lf));
    }
    if (any_inbetween) ++inbetween_frames_;
    of.reviewed = any_inbetween;
    of.info.review_reasons = of.review.texts();
    return of;
}

LayerFrame OutputFrameQueue::layer_frame(size_t l, long f, LayerFrameInfo& info, Layer& layer) {
    const Source src = layer_source(l, f);
    const LayerTrack& track = scene_.layers[l];
    LayerFrame lf;
    if (src.state == LayerState::Key) {
        lf = key_frame(l, src.key);
        info.is_key = true;
        info.t = src.key == 0 ? 0.0 : 1.0;
        // As the key shows at t = 0 of its own interval (stroke visibility).
        const std::vector<Stroke>& strokes = track.keys[src.key].strokes;
        layer.strokes = std::any_of(strokes.begin(), strokes.end(), has_visibility) ? visible_strokes(strokes, 0.0)
                                                                                    : strokes;
    } else if (src.state != LayerState::None) {
        auto it = pending_[l].find(f);
        lf = std::move(it->second);
        pending_[l].erase(it);
        --held_;
        info.t = lf.synthesis.t;
        layer.strokes = lf.state == LayerState::Hold ? std::move(lf.synthesis.strokes) : lf.synthesis.strokes;
        if (lf.state == LayerState::Hold) lf.synthesis = FrameSynthesis{};
    }
    if (lf.has_metrics && lf.interval >= 0)
        if (const auto& reg = track.intervals[size_t(lf.interval)].registration)
            lf.registration = reg->used ? reg->fit : reg->in_place;
    return lf;
}

// A key verbatim; with metrics, the pop into it from its interval's last inbetween.
LayerFrame OutputFrameQueue::key_frame(size_t l, size_t k) const {
    LayerFrame lf;
    lf.state = LayerState::Key;
    if (!key_waits_for_metrics(l, k)) return lf;
    lf.interval = int(k - 1);
    lf.has_metrics = true;
    lf.metrics = ended_[l][k - 1].into_key;
    std::vector<double> lengths;
    for (const Stroke& s : keys_.prepared[l][k]) lengths.push_back(arc_length(s));
    lf.key_median_length = median_of(lengths);
    return lf;
}

}  // namespace ib

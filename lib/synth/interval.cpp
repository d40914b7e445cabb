#include "synth/interval.h"

#include <chrono>
#include <future>
#include <limits>

#include "core/error.h"
#include "synth/frame_assembler.h"
#include "synth/frame_diagnostics.h"
#include "synth/frame_preparation.h"
#include "synth/frame_review.h"
#include "synth/ink_budget.h"
#include "synth/interval_layout.h"
#include "synth/naive_selection.h"
#include "synth/part_selection.h"
#include "synth/profile_timer.h"
#include "synth/strategy.h"

namespace ib {

namespace {

// Under the balanced budget, kept strokes of a key may exceed that key's share
// of L* by this share of L* before they are let go (a little slack keeps
// Δa's lifetimes; none would release strokes every frame as the share shrinks).
constexpr double kKeptSlack = 0.1;

// One part of the frame being synthesized: its targets and maps, and the
// strokes the strategy keeps in it (Δa, as perturbed by β).
struct PartFrame {
    size_t index = 0;
    SelectionTargets targets;
    PartMaps maps;
    std::vector<std::vector<Vec2>> kept_points;
    std::vector<size_t> kept_ids;
    double selected[2] = {0, 0};  // L(Ŝ1), L(Ŝ2) so far
};

// Stages 4-8 of the frames of one interval, in order: the state carried
// from frame to frame (the strategy's, the previous frame's warp) and the
// frame's engine. Stages 1-3 are the layout's and the preparation's.
class IntervalSynthesis {
public:
    // `cpu_engine`: `engine` itself when it is the CPU engine, so frames
    // prepared ahead (with their D*) can be loaded into it; null otherwise.
    IntervalSynthesis(const FramePreparation& preparation, const SynthesisParams& params, uint64_t seed,
                      DensityEngine& engine, CpuDensityEngine* cpu_engine, SynthesisProfile* profile)
        : layout_(preparation.layout()),
          preparation_(preparation),
          params_(params),
          engine_(engine),
          cpu_engine_(cpu_engine),
          profile_(profile),
          strategy_(params.strategy, seed, layout_.key_stroke_slot_of_candidates(), layout_.key_stroke_slots()),
          previous_warp_(layout_.warp().at(0.0)) {}

    // Stages 4-8 on a prepared frame; frames in order, fi = 0, 1, ...
    FrameSynthesis frame(int fi, PreparedFrame& pf);
    // Where the ink budget renders the frame's strokes; on one thread the
    // preparation renders I* there too, so one canvas's memory serves both.
    InkCanvas& ink_canvas() { return ink_canvas_; }

private:
    void stamp_target(const PreparedFrame& pf, PartFrame& part, FrameSynthesis& out);
    void keep_strokes(PreparedFrame& pf, int fi, PartFrame& part, std::vector<char>& eligible);
    void exclude_with_siblings(size_t g, std::vector<char>& eligible) const;
    std::vector<int> select(const PreparedFrame& pf, const PartFrame& part, const std::vector<char>& eligible,
                            double selected[2]);
    void synthesize_part(int fi, PreparedFrame& pf, PartFrame& part, std::vector<char>& eligible,
                         std::vector<char>& shown, FrameSynthesis& out);
    void warp_considered(PreparedFrame& pf, const PartFrame& part, std::vector<char>& eligible,
                         FrameSynthesis& out) const;

    const IntervalLayout& layout_;
    const FramePreparation& preparation_;
    const SynthesisParams& params_;
    DensityEngine& engine_;
    CpuDensityEngine* cpu_engine_;
    SynthesisProfile* profile_;
    StrategyState strategy_;
    // The warp at the previous frame, for the reference flow.
    std::shared_ptr<const FrameWarp> previous_warp_;
    // A part's D* and A* when stamped on the frame's engine (buffers reused).
    DensityMap stamped_target_, stamped_attribute_;
    InkCanvas ink_canvas_;  // where the ink budget renders the frame's strokes
};

// Stage 4 on the frame's engine: the part's D* stamped there, or the
// prepared one loaded; the frame's totals.
void IntervalSynthesis::stamp_target(const PreparedFrame& pf, PartFrame& part, FrameSynthesis& out) {
    if (pf.parts.empty()) {
        preparation_.stamp_part(part.index, pf, engine_, part.targets);
        engine_.read(stamped_target_, stamped_attribute_);
        part.maps = {&stamped_target_, &stamped_attribute_};
    } else {
        if (!cpu_engine_) throw Error(ErrorKind::Internal, "a frame prepared ahead needs the CPU engine");
        const PreparedFrame::PartTarget& prepared = pf.parts[part.index];
        cpu_engine_->load(prepared.target, prepared.attribute);
        part.targets = prepared.targets;
        part.maps = {&prepared.target, &prepared.attribute};
    }
    out.key_length[0] += part.targets.key_length[0];
    out.key_length[1] += part.targets.key_length[1];
    out.target_integral += part.maps.target->integral();
    out.L_star += part.targets.L_star();
}

// Stage 5: the temporal strategy (Sec. 3.4). Kept strokes (Δa) enter Ŝ
// first, perturbed by β, and are subtracted from D*; strokes that
// disappeared less than Δd frames ago are excluded. Under the share
// criterion a kept stroke also takes its key stroke's other candidates out;
// under the balanced budget a kept stroke is let go when its side already
// holds its share of L* (so frames near a key are not held by the other key).
void IntervalSynthesis::keep_strokes(PreparedFrame& pf, int fi, PartFrame& part, std::vector<char>& eligible) {
    const bool share = params_.rule.criterion == CoverageCriterion::Share;
    for (size_t g : layout_.parts()[part.index].candidates) {
        if (strategy_.kept(g, fi)) {
            preparation_.warp_candidate(pf, g);
            if (pf.cands[g].points.size() < 2) continue;  // hidden at t (stroke visibility): let go
            std::vector<Vec2> pts = strategy_.perturbed(g, fi, pf.cands[g].points, params_.candidates.max_ink_offset);
            const int side = layout_.side_of(g);
            const double length = arc_length(pts);
            if (balanced(params_.rule.budget) &&
                part.selected[side] + length > part.targets.side_target(side) + kKeptSlack * part.targets.L_star())
                continue;
            engine_.stamp(pts, -1.0, 0.0);
            part.selected[side] += length;
            part.kept_points.push_back(std::move(pts));
            part.kept_ids.push_back(g);
        } else if (strategy_.held_back(g, fi) || (share && strategy_.key_stroke_held_back(g, fi))) {
            eligible[g] = 0;
        }
    }
    for (size_t g : part.kept_ids) exclude_with_siblings(g, eligible);
}

// A shown candidate leaves the frame's selection, and under the share
// criterion so do the other candidates of its key stroke.
void IntervalSynthesis::exclude_with_siblings(size_t g, std::vector<char>& eligible) const {
    eligible[g] = 0;
    if (params_.rule.criterion != CoverageCriterion::Share) return;
    for (size_t o : layout_.siblings(g)) eligible[o] = 0;
}

// Stage 6: Algorithm 1 or 2, or the benchmark's naive reference with D*
// from scratch: the part's key strokes, then less its kept strokes.
std::vector<int> IntervalSynthesis::select(const PreparedFrame& pf, const PartFrame& part,
                                           const std::vector<char>& eligible, double selected[2]) {
    const SelectionProblem problem{pf.cands, eligible, part.targets};
    if (params_.selection != Selection::Naive) return select_part(params_, problem, engine_, selected, profile_);
    const Part& p = layout_.parts()[part.index];
    auto rebuild = [&](DensityMap& d) {
        std::fill(d.value.begin(), d.value.end(), 0.0);
        const double tp = part.targets.t;  // the part's own time
        for (int k = 0; k < 2; ++k)
            for (size_t i : p.strokes[k])
                if (pf.warped_keys[k][i].size() >= 2)
                    stamp_polyline_direct(pf.warped_keys[k][i], params_.density, k == 0 ? 1 - tp : tp, d);
        for (const auto& kp : part.kept_points) stamp_polyline_direct(kp, params_.density, -1.0, d);
    };
    return select_part_naive(problem, params_.density, engine_, selected, profile_, rebuild);
}

// Stage 3 for what the part may keep or pick (its kept strokes are warped
// already): the other candidates are never read at this frame. The longest
// and shortest of them are the frame's.
void IntervalSynthesis::warp_considered(PreparedFrame& pf, const PartFrame& part, std::vector<char>& eligible,
                                        FrameSynthesis& out) const {
    auto consider = [&](size_t g) {
        out.max_candidate_length = std::max(out.max_candidate_length, pf.cands[g].length);
        out.min_candidate_length = std::min(out.min_candidate_length, pf.cands[g].length);
    };
    for (size_t g : layout_.parts()[part.index].candidates) {
        if (!eligible[g]) continue;
        preparation_.warp_candidate(pf, g);
        if (pf.cands[g].points.size() < 2) {
            eligible[g] = 0;  // hidden at t (stroke visibility)
            continue;
        }
        consider(g);
    }
    for (size_t g : part.kept_ids) consider(g);
}

// Stages 4-7 for one part: D*, the strategy's kept strokes, the picks, the
// output strokes (and the ink budget's widths); `shown` marks its strokes.
void IntervalSynthesis::synthesize_part(int fi, PreparedFrame& pf, PartFrame& part, std::vector<char>& eligible,
                                        std::vector<char>& shown, FrameSynthesis& out) {
    PhaseTimer timer(profile_);
    const Part& p = layout_.parts()[part.index];
    stamp_target(pf, part, out);
    timer.charge(&SynthesisProfile::target_density);
    for (size_t g : p.candidates) eligible[g] = 1;
    keep_strokes(pf, fi, part, eligible);
    timer.charge(&SynthesisProfile::selection);
    warp_considered(pf, part, eligible, out);
    timer.charge(&SynthesisProfile::warping);
    const std::vector<int> picks = select(pf, part, eligible, part.selected);
    timer = PhaseTimer(profile_);
    const FrameAssembler assembler(layout_, *pf.warp, *previous_warp_, pf.runs);
    const size_t first = out.strokes.size();
    for (size_t k = 0; k < part.kept_ids.size(); ++k)
        assembler.emit(part.maps, part.kept_ids[k], part.kept_points[k], true, out);
    for (int pick : picks) assembler.emit(part.maps, size_t(pick), pf.cands[size_t(pick)].points, false, out);
    timer.charge(&SynthesisProfile::assembly);
    if (const InkBudget* ink_budget = preparation_.ink_budget()) {
        out.review.ink_drawn += ink_budget->match(part.index, pf.key_ink[part.index], out.strokes, first, ink_canvas_);
        out.review.ink_target += pf.key_ink[part.index];
        timer.charge(&SynthesisProfile::ink_budget);
    }
    for (size_t g : part.kept_ids) shown[g] = 1;
    for (int pick : picks) shown[size_t(pick)] = 1;
    for (size_t g : p.candidates) eligible[g] = 0;
    out.selected_length[0] += part.selected[0];
    out.selected_length[1] += part.selected[1];
    timer.charge(&SynthesisProfile::other);
}

FrameSynthesis IntervalSynthesis::frame(int fi, PreparedFrame& pf) {
    PhaseTimer timer(profile_);
    FrameSynthesis out;
    out.t = pf.t;
    if (profile_) ++profile_->frames;
    std::vector<char> shown(pf.cands.size(), 0);
    std::vector<char> eligible(pf.cands.size(), 0);
    out.min_candidate_length = std::numeric_limits<double>::infinity();
    timer.charge(&SynthesisProfile::other);
    for (size_t p = 0; p < layout_.parts().size(); ++p) {
        PartFrame part;
        part.index = p;
        synthesize_part(fi, pf, part, eligible, shown, out);
    }
    if (!(out.min_candidate_length < std::numeric_limits<double>::infinity())) out.min_candidate_length = 0;
    timer = PhaseTimer(profile_);
    // Stage 8: the strategy's histories; appearing strokes get their lifetime (Δa).
    strategy_.update(fi, shown);
    previous_warp_ = pf.warp;
    ink_canvas_.release();
    timer.charge(&SynthesisProfile::assembly);
    return out;
}

// The frame loop with a second thread: while frame f is synthesized, the
// helper measures frame f - 1 (stage 9) and prepares frame f + 1 (stages 3
// and 4, with its own engine for the stamps). Each stage does the same work
// on the same data as on one thread, so the frames are the same; a frame is
// handed on once measured, in order.
void synthesize_ahead(const FramePreparation& preparation, IntervalSynthesis& synthesis, const ReviewMeter* review,
                      const GridSpec& grid, const std::vector<double>& times, const FrameConsumer& consume) {
    const IntervalLayout& layout = preparation.layout();
    const SynthesisParams& params = preparation.params();
    PreparedFrame slots[2];
    CpuDensityEngine stamper(grid, params.density);
    FrameSynthesis made;  // frame f - 1, until measured
    InkCanvas helper_canvas;  // the helper thread's
    preparation.prepare(times[0], slots[0], &stamper, helper_canvas);
    auto started = std::chrono::steady_clock::now();
    for (size_t f = 0; f <= times.size(); ++f) {
        std::future<void> helper = std::async(std::launch::async, [&, f] {
            if (f > 0) {
                measure_diagnostics(layout, params, slots[(f - 1) % 2], made);
                if (review) review->measure(slots[(f - 1) % 2], made);
            }
            if (f + 1 < times.size()) {
                preparation.prepare(times[f + 1], slots[(f + 1) % 2], &stamper, helper_canvas);
                helper_canvas.release();
            }
        });
        FrameSynthesis next;
        if (f < times.size()) next = synthesis.frame(int(f), slots[f % 2]);
        helper.get();
        const auto now = std::chrono::steady_clock::now();
        if (f > 0) {
            made.seconds = std::chrono::duration<double>(now - started).count();
            consume(f - 1, std::move(made));
        }
        made = std::move(next);
        started = now;
    }
}

}  // namespace

void synthesize_interval(const IntervalInput& interval, const std::vector<double>& times,
                         const SynthesisParams& params, uint64_t seed, const FrameConsumer& consume,
                         const SynthesisResources& resources) {
    // The CPU reference unless the caller brings another engine (GL).
    std::unique_ptr<CpuDensityEngine> own_engine;
    if (!resources.engine) own_engine = std::make_unique<CpuDensityEngine>(interval.grid, params.density);
    DensityEngine& engine = resources.engine ? *resources.engine : *own_engine;
    SynthesisProfile* profile = resources.profile;
    const IntervalLayout layout(interval.first, interval.second, interval.registration);  // stages 1, 2
    const FramePreparation preparation(layout, params, profile, times.size());       // stages 3, 4
    IntervalSynthesis synthesis(preparation, params, seed, engine, own_engine.get(), profile);  // stages 4-8
    std::unique_ptr<const ReviewMeter> review;  // stages 2 and 9
    if (params.review) {
        PhaseTimer timer(profile);
        review = std::make_unique<const ReviewMeter>(layout, interval.grid, times.size());
        timer.charge(&SynthesisProfile::review);
    }
    if (resources.threads > 1 && own_engine && !profile && times.size() > 1) {
        synthesize_ahead(preparation, synthesis, review.get(), interval.grid, times, consume);
        return;
    }
    PreparedFrame pf;
    for (size_t f = 0; f < times.size(); ++f) {
        const auto started = std::chrono::steady_clock::now();
        preparation.prepare(times[f], pf, nullptr, synthesis.ink_canvas(), FramePreparation::Candidates::OnDemand);
        FrameSynthesis frame = synthesis.frame(int(f), pf);
        PhaseTimer timer(profile);
        measure_diagnostics(layout, params, pf, frame);
        timer.charge(&SynthesisProfile::diagnostics);
        if (review) review->measure(pf, frame);
        timer.charge(&SynthesisProfile::review);
        frame.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        consume(f, std::move(frame));
    }
}

std::vector<FrameSynthesis> synthesize_interval(const IntervalInput& interval, const std::vector<double>& times,
                                                const SynthesisParams& params, uint64_t seed,
                                                const SynthesisResources& resources) {
    std::vector<FrameSynthesis> frames;
    frames.reserve(times.size());
    synthesize_interval(
        interval, times, params, seed, [&](size_t, FrameSynthesis&& f) { frames.push_back(std::move(f)); },
        resources);
    return frames;
}

}  // namespace ib

#include "synth/selection.h"

#include "synth/profile_timer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ib {

int arg_max_coverage(const std::vector<FrameCandidate>& candidates, const std::vector<char>& available,
                     const std::vector<double>& covered, KeySide side) {
    int best = -1;
    double best_c = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < candidates.size(); ++i) {
        if (!available[i] || candidates[i].side != side) continue;
        if (covered[i] > best_c) {
            best_c = covered[i];
            best = int(i);
        }
    }
    return best;
}

static std::vector<const std::vector<Vec2>*> point_sets(const std::vector<FrameCandidate>& candidates) {
    std::vector<const std::vector<Vec2>*> p;
    for (const FrameCandidate& c : candidates) p.push_back(&c.points);
    return p;
}

namespace {

// Where Algorithms 1 and 2 start (line 3): every eligible candidate
// available, and their covered densities against the engine's D*.
struct SelectionStart {
    SelectionStart(const std::vector<FrameCandidate>& candidates, const std::vector<char>& eligible,
                   DensityEngine& engine)
        : available(eligible), coverage(engine.coverage(point_sets(candidates), eligible)) {}
    std::vector<char> available;
    std::unique_ptr<Coverage> coverage;
};

// The eligible candidates of each key stroke (siblings), built once per call
// so that the one-per-key-stroke rule, the length pass and the arg-max's
// groups touch only them. A candidate without a key stroke is a group of its own.
class Siblings {
public:
    Siblings(const std::vector<FrameCandidate>& candidates, const std::vector<char>& eligible)
        : group_(candidates.size(), -1) {
        std::vector<int> index[2];  // key stroke -> group, per side
        for (size_t i = 0; i < candidates.size(); ++i) {
            if (!eligible[i]) continue;
            if (candidates[i].key_stroke < 0) {
                group_[i] = int(members_.size());
                members_.push_back({int(i)});
                continue;
            }
            std::vector<int>& side = index[int(candidates[i].side)];
            const size_t k = size_t(candidates[i].key_stroke);
            if (k >= side.size()) side.resize(k + 1, -1);
            if (side[k] < 0) {
                side[k] = int(members_.size());
                members_.emplace_back();
            }
            group_[i] = side[k];
            members_[size_t(side[k])].push_back(int(i));
        }
    }
    // Eligible candidates of i's key stroke (i included); none when i is not eligible.
    const std::vector<int>& of(size_t i) const { return group_[i] < 0 ? none_ : members_[size_t(group_[i])]; }
    int group_of(size_t i) const { return group_[i]; }
    size_t groups() const { return members_.size(); }

private:
    std::vector<int> group_;
    std::vector<std::vector<int>> members_;
    std::vector<int> none_;
};

// The arg-max of Algorithm 1 line 9 under a SelectionRule: the score is C or
// C / C_0 (times the candidate's weight); under the balanced budget a
// candidate longer than twice the remaining length L* - L(Ŝ) would leave
// L(Ŝ) further from L* and is passed over. Ties go to the larger C, then the
// lowest index.
//
// Kept lazily, per side, in heaps of scores as last computed: picks only
// subtract from D*, so a candidate's C never grows within the loop and its
// last score bounds its score now. The first is recomputed
// (Coverage::refresh) until one is still at least every other bound: that
// one is the arg-max, and most candidates are never looked at again. The
// heaps have two levels: one per key stroke (its siblings, drawn over one
// another, so a pick lowers many of them at once), and one of those by their
// first. A recomputed score then sinks through two small heaps instead of one
// of every candidate, and the siblings a pick rules out leave a small heap.
// Any such bounds give the same arg-max: the order is total.
class LazyArgMax {
public:
    // Which length a pass holds a pick to: its side's share of L* left (or
    // L*'s, if less), or L*'s left. Both only fall within a frame, so a
    // candidate once too long for a pass stays too long for it.
    enum Pass { SideShare = 0, Total = 1 };

    // `groups_leave_whole`: a pick takes its siblings out too (one per key stroke).
    LazyArgMax(const std::vector<FrameCandidate>& candidates, const std::vector<char>& available,
               const std::vector<double>& initial, const Siblings& groups, const SelectionRule& rule, bool paper,
               bool groups_leave_whole)
        : candidates_(candidates), available_(available), initial_(initial), groups_(groups), rule_(rule),
          paper_(paper), groups_leave_whole_(groups_leave_whole),
          passes_(!paper && balanced(rule.budget) ? 2 : 1), covered_(initial), covered_at_(initial.size(), 0) {}

    // After each subtraction from D*: every C may have fallen.
    void subtracted() { ++version_; }

    // The best available candidate of `side` no longer than 2 * remaining
    // (when the budget is balanced), -1 if none; its C now in `covered`.
    int best(KeySide side, Pass pass, double remaining, Coverage& coverage, double& covered) {
        // Without a length test the passes differ in nothing: one heap serves.
        Heaps& hs = heaps(passes_ == 2 ? pass : 0, side);
        std::vector<Entry>& first = hs.firsts;
        while (!first.empty()) {
            const int g = first.front().group;
            Entry* h = &hs.members[hs.start[size_t(g)]];
            uint32_t& n = hs.size[size_t(g)];
            const size_t i = size_t(h[0].index);
            const bool unavailable = !available_[i];
            if (unavailable && groups_leave_whole_) n = 0;  // a sibling was picked: the group is done
            const bool gone = unavailable || (passes_ == 2 && candidates_[i].length > 2 * remaining);
            const double c = gone ? 0.0 : covered_now(i, coverage);
            if (n > 0 && (gone || !usable(i, c))) {  // C only falls: never usable again
                std::pop_heap(h, h + n, Below());
                --n;
            } else if (n > 0 && sift_down(h, n, entry(i, c, g))) {
                // The first of its group; first overall when still above the other groups' firsts.
                if (sift_down(first.data(), first.size(), h[0])) {
                    covered = c;
                    return int(i);
                }
                continue;
            }
            if (n == 0) {
                std::pop_heap(first.begin(), first.end(), Below());
                first.pop_back();
            } else {
                sift_down(first.data(), first.size(), h[0]);
            }
        }
        return -1;
    }

private:
    struct Entry {
        double score, covered;
        int index, group;
    };
    // Heap order: a below b when b ranks first (higher score, then higher C,
    // then lower index). A type, not a function pointer, so that the heap's
    // loops inline it.
    struct Below {
        bool operator()(const Entry& a, const Entry& b) const {
            if (a.score != b.score) return a.score < b.score;
            if (a.covered != b.covered) return a.covered < b.covered;
            return a.index > b.index;
        }
    };
    // One pass and side: each group's candidates in a heap of their own
    // (members[start[g] .. start[g] + size[g])), and the heap of each
    // non-empty group's first.
    struct Heaps {
        bool built = false;
        std::vector<Entry> members, firsts;
        std::vector<uint32_t> start, size;
    };
    // Built when a pass first asks, from C_0 (a bound at any time) and the
    // candidates still available.
    Heaps& heaps(int pass, KeySide side) {
        Heaps& hs = heaps_[pass][int(side)];
        if (hs.built) return hs;
        hs.built = true;
        const size_t ngroups = groups_.groups();
        hs.start.assign(ngroups + 1, 0);
        hs.size.assign(ngroups, 0);
        auto member = [&](size_t i) {
            return available_[i] && candidates_[i].side == side && usable(i, initial_[i]) && groups_.group_of(i) >= 0;
        };
        for (size_t i = 0; i < candidates_.size(); ++i)
            if (member(i)) ++hs.start[size_t(groups_.group_of(i)) + 1];
        for (size_t g = 0; g < ngroups; ++g) hs.start[g + 1] += hs.start[g];
        hs.members.resize(hs.start[ngroups]);
        for (size_t i = 0; i < candidates_.size(); ++i) {
            if (!member(i)) continue;
            const int g = groups_.group_of(i);
            hs.members[hs.start[size_t(g)] + hs.size[size_t(g)]++] = entry(i, initial_[i], g);
        }
        for (size_t g = 0; g < ngroups; ++g) {
            if (hs.size[g] == 0) continue;
            Entry* h = &hs.members[hs.start[g]];
            std::make_heap(h, h + hs.size[g], Below());
            hs.firsts.push_back(h[0]);
        }
        std::make_heap(hs.firsts.begin(), hs.firsts.end(), Below());
        return hs;
    }
    // Puts `top` in place of h's first entry and lets it sink to where the
    // heap order holds (std::push_heap's layout: children of k at 2k + 1 and
    // 2k + 2). True when it stays first.
    static bool sift_down(Entry* h, size_t n, const Entry& top) {
        const Below below;
        size_t k = 0;
        for (size_t child = 1; child < n; child = 2 * k + 1) {
            if (child + 1 < n && below(h[child], h[child + 1])) ++child;
            if (!below(top, h[child])) break;
            h[k] = h[child];
            k = child;
        }
        h[k] = top;
        return k == 0;
    }
    Entry entry(size_t i, double c, int group) const {
        const bool share = !paper_ && rule_.criterion == CoverageCriterion::Share;
        return {share ? candidates_[i].weight * c / initial_[i] : c, c, int(i), group};
    }
    // Share: any candidate on the target (C_0 > 0) may fill the budget,
    // ranked by what is left along it; Paper criterion: C > 0 (line 10),
    // which the paper's own loop checks on its arg-max instead.
    bool usable(size_t i, double c) const {
        if (paper_) return true;
        return rule_.criterion == CoverageCriterion::Share ? initial_[i] > 0 : c > 0;
    }
    // C of i against D* as it is now, summed once per subtraction at most.
    double covered_now(size_t i, Coverage& coverage) {
        if (covered_at_[i] != version_) {
            covered_[i] = coverage.refresh(i);
            covered_at_[i] = version_;
        }
        return covered_[i];
    }

    const std::vector<FrameCandidate>& candidates_;
    const std::vector<char>& available_;
    const std::vector<double>& initial_;
    const Siblings& groups_;
    const SelectionRule& rule_;
    bool paper_, groups_leave_whole_;
    int passes_;              // heaps per side: 2 under the balanced budget's length test
    Heaps heaps_[2][2];       // per Pass and side
    std::vector<double> covered_;
    std::vector<uint64_t> covered_at_;
    uint64_t version_ = 0;
};

// The balanced budget's last step: L(Ŝ) is a sum of whole strokes, so a
// pick may be swapped for a sibling (another candidate of its key stroke,
// eligible and unpicked) of another length when that brings L(Ŝ) closer to
// L*, and it lies on the target about as well (C_0 at least 90% of the
// pick's). Picks are visited in order, each swapped at most once.
void refine_lengths(const SelectionProblem& problem, const Siblings& siblings, const std::vector<double>& initial,
                    std::vector<int>& picks, double selected_length[2], Coverage& coverage) {
    const std::vector<FrameCandidate>& candidates = problem.candidates;
    const SelectionTargets& targets = problem.targets;
    std::vector<char> picked(candidates.size(), 0);
    for (int p : picks) picked[size_t(p)] = 1;
    for (int& p : picks) {
        const double gap = targets.L_star() - selected_length[0] - selected_length[1];
        const FrameCandidate& a = candidates[size_t(p)];
        int best = -1;
        double best_gap = std::fabs(gap);
        for (int i : siblings.of(size_t(p))) {
            if (picked[size_t(i)] || initial[size_t(i)] < 0.9 * initial[size_t(p)]) continue;
            const double g = std::fabs(gap - (candidates[size_t(i)].length - a.length));
            if (g < best_gap) {
                best_gap = g;
                best = i;
            }
        }
        if (best < 0) continue;
        const FrameCandidate& b = candidates[size_t(best)];
        selected_length[int(a.side)] += b.length - a.length;
        coverage.subtract(a.points, -1.0);
        coverage.subtract(b.points);
        picked[size_t(p)] = 0;
        picked[size_t(best)] = 1;
        p = best;
    }
}

}  // namespace

std::vector<int> select_strokes(const SelectionProblem& problem, DensityEngine& engine, double selected_length[2],
                                SynthesisProfile* profile, const SelectionRule& rule) {
    const auto& [candidates, eligible, targets] = problem;
    PhaseTimer timer(profile);
    const double L_star = targets.L_star();
    if (selected_length[0] + selected_length[1] >= L_star) return {};
    std::vector<char> available = eligible;
    const std::unique_ptr<Coverage> coverage = engine.lazy_coverage(point_sets(candidates), eligible);
    const std::vector<double> initial = coverage->covered();  // C_0
    std::vector<int> picks;
    const bool paper = rule.criterion == CoverageCriterion::Paper && rule.budget == LengthBudget::Paper;
    const bool one_per_key_stroke = rule.criterion == CoverageCriterion::Share;
    const Siblings siblings(candidates, eligible);
    LazyArgMax arg_max(candidates, available, initial, siblings, rule, paper, one_per_key_stroke);
    timer.charge(&SynthesisProfile::stroke_densities);
    while (selected_length[0] + selected_length[1] < L_star) {
        KeySide side = targets.side_for(rule.budget, selected_length);
        int best = -1;
        double best_c = 0;
        if (paper) {
            best = arg_max.best(side, LazyArgMax::SideShare, 0, *coverage, best_c);
        } else {
            // The balanced budget: a pick must bring its side closer to its
            // share of L*, else (both sides) L(Ŝ) closer to L*; the side
            // furthest below its share first.
            const double total_left = L_star - selected_length[0] - selected_length[1];
            const KeySide order[2] = {side, side == KeySide::First ? KeySide::Second : KeySide::First};
            for (int pass = 0; pass < 4 && best < 0; ++pass) {
                const KeySide k = order[pass % 2];
                const double left = pass < 2 ? std::min(total_left, targets.side_target(int(k)) - selected_length[int(k)])
                                             : total_left;
                best = arg_max.best(k, pass < 2 ? LazyArgMax::SideShare : LazyArgMax::Total, left, *coverage, best_c);
                side = k;
            }
        }
        timer.charge(&SynthesisProfile::selection);
        if (best < 0) break;  // fail-safe, Algorithm 1 line 7
        if (rule.criterion == CoverageCriterion::Paper && !(best_c > 0)) break;  // line 10
        if (profile) ++profile->picks;
        const FrameCandidate& s = candidates[size_t(best)];
        picks.push_back(best);
        available[size_t(best)] = 0;
        if (one_per_key_stroke)  // one candidate per key stroke and frame
            for (int i : siblings.of(size_t(best))) available[size_t(i)] = 0;
        selected_length[int(side)] += s.length;
        coverage->subtract(s.points);  // D* <- D* - D_Ŝ (line 13)
        arg_max.subtracted();
        timer.charge(&SynthesisProfile::density_update);
    }
    if (balanced(rule.budget) && rule.criterion == CoverageCriterion::Share)
        refine_lengths(problem, siblings, initial, picks, selected_length, *coverage);
    timer.charge(&SynthesisProfile::selection);
    return picks;
}

// Per side, the available candidates by decreasing C (the arg-max first,
// ties to the lowest index); C is constant within a batch.
static void order_by_coverage(const std::vector<FrameCandidate>& candidates, const std::vector<char>& available,
                              const std::vector<double>& covered, std::vector<int> order[2]) {
    for (int k = 0; k < 2; ++k) order[k].clear();
    for (size_t i = 0; i < candidates.size(); ++i)
        if (available[i]) order[int(candidates[i].side)].push_back(int(i));
    for (int k = 0; k < 2; ++k)
        std::sort(order[k].begin(), order[k].end(), [&](int a, int b) {
            const double ca = covered[size_t(a)], cb = covered[size_t(b)];
            return ca != cb ? ca > cb : a < b;
        });
}

std::vector<int> select_strokes_batched(const SelectionProblem& problem, const DensityParams& params,
                                        const BatchParams& batch, DensityEngine& engine, double selected_length[2],
                                        SynthesisProfile* profile) {
    const auto& [candidates, eligible, targets] = problem;
    PhaseTimer timer(profile);
    const double L_star = targets.L_star();
    if (selected_length[0] + selected_length[1] >= L_star) return {};
    SelectionStart start(candidates, eligible, engine);
    auto& [available, coverage] = start;
    std::vector<BBox> box(candidates.size());
    std::vector<int> picks;
    for (size_t i = 0; i < candidates.size(); ++i)
        if (available[i]) box[i] = bbox(candidates[i].points);
    // C̄ = σ√(2π) C / |S'|: the mean number of target strokes along S'.
    const double unit = params.sigma() * std::sqrt(2 * M_PI);
    timer.charge(&SynthesisProfile::stroke_densities);
    std::vector<char> considered(candidates.size());
    std::vector<int> in_batch[2];
    std::vector<int> order[2];  // per side: candidates by decreasing C (C is constant within a batch)
    while (selected_length[0] + selected_length[1] < L_star) {
        timer.charge(&SynthesisProfile::selection);
        const std::vector<double>& covered = coverage->covered();  // line 3, once per batch
        timer.charge(&SynthesisProfile::stroke_densities);
        std::fill(considered.begin(), considered.end(), 0);  // S'_r
        for (int k = 0; k < 2; ++k) in_batch[k].clear();
        order_by_coverage(candidates, available, covered, order);
        size_t cursor[2] = {0, 0};
        double batch_length[2] = {0, 0};
        std::vector<int> batch_picks;
        while (true) {
            const double with_batch[2] = {selected_length[0] + batch_length[0], selected_length[1] + batch_length[1]};
            const KeySide side = targets.side_to_pick(with_batch);
            const int k = int(side);
            int found = -1;
            while (true) {
                // arg max of C over S' \ S'_r.
                while (cursor[k] < order[k].size() &&
                       (!available[size_t(order[k][cursor[k]])] || considered[size_t(order[k][cursor[k]])]))
                    ++cursor[k];
                if (cursor[k] >= order[k].size()) break;
                const int best = order[k][cursor[k]];
                const double best_c = covered[size_t(best)];
                considered[size_t(best)] = 1;
                int overlaps = 0;  // OverlapCount(Ŝ, Ŝ_b)
                for (int j : in_batch[k]) overlaps += box[size_t(best)].overlaps(box[size_t(j)]);
                const double mean_count = unit * best_c / double(std::max<size_t>(1, candidates[size_t(best)].points.size()));
                if (double(overlaps) < batch.gamma * mean_count) {
                    found = best;
                    break;
                }
            }
            if (found < 0 || !(covered[size_t(found)] > 0)) break;
            batch_picks.push_back(found);
            in_batch[int(side)].push_back(found);
            available[size_t(found)] = 0;
            batch_length[int(side)] += candidates[size_t(found)].length;
            if (batch_length[0] + batch_length[1] >= batch.omega * L_star ||
                selected_length[0] + selected_length[1] + batch_length[0] + batch_length[1] >= L_star)
                break;
        }
        timer.charge(&SynthesisProfile::selection);
        if (batch_picks.empty()) break;
        for (int p : batch_picks) {
            selected_length[int(candidates[size_t(p)].side)] += candidates[size_t(p)].length;
            coverage->subtract(candidates[size_t(p)].points);
            picks.push_back(p);
            if (profile) ++profile->picks;
        }
        timer.charge(&SynthesisProfile::density_update);
    }
    return picks;
}

}  // namespace ib

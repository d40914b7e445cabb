// The rules of Algorithm 1 that the paper leaves literal and this tool makes
// selectable (docs/method.md, "Selection rule"), with their names as the CLI
// and scene files spell them.
#pragma once

#include <limits>
#include <optional>
#include <string>

namespace ib {

// How Algorithm 1 ranks candidates (line 9) and spends the length budget
// (lines 6 and 16). The paper's literal rules are selectable; the defaults
// were chosen by measurement on the samples and the Frite documents
// (docs/method.md, "Selection rule").
enum class CoverageCriterion {
    Paper,  // arg max C(S') = sum_i D*(x'_i); any number of candidates per key stroke
    Share,  // arg max C(S') / C_0(S'), C_0 before the frame's first pick; at most one
            // candidate per key stroke and frame
};
enum class LengthBudget {
    Paper,     // line 6's ratio test picks the side; stop once L(Ŝ) >= L*
    Balanced,  // the side furthest below its share of L* picks; a pick must bring
               // L(Ŝ) closer to L* (so short L* cannot be overshot by a long stroke)
    Ink,       // balanced, then the frame's rendered ink brought to its keys'
               // interpolated ink by one width factor per part (no stroke
               // added or dropped)
               // (docs/method.md, "The ink budget")
};
// Balanced and Ink spend L* the same way inside Algorithm 1.
inline bool balanced(LengthBudget b) { return b != LengthBudget::Paper; }
struct SelectionRule {
    CoverageCriterion criterion = CoverageCriterion::Share;
    LengthBudget budget = LengthBudget::Ink;
    // Under Share: the score is weighted by how close a candidate's key
    // stroke lies to the other key's ink, 1 / (1 + (d / consensus)²) but at
    // least consensus_floor (px; 0: no weight).
    double consensus = 0;
    double consensus_floor = 0.9;
};

// Parameters that make the whole method the paper's literal one: its
// criterion and budget, fixed candidates (no key fade), the density
// filter's "non-zero" (level 0) and stamps every 2.5 px.
struct PaperRules {
    static SelectionRule rule() { return {CoverageCriterion::Paper, LengthBudget::Paper}; }
    static constexpr double key_fade = 0.0;
    static constexpr double filter_level = 0.0;
    static constexpr double max_ink_offset = std::numeric_limits<double>::infinity();  // no ink filter
    static constexpr double resample_step = 2.5;  // stamps every 2.5 px (Sec. 3.2)
};

// "paper" | "share"; "paper" | "balanced" | "ink".
std::optional<CoverageCriterion> parse_coverage_criterion(const std::string& name);
std::optional<LengthBudget> parse_length_budget(const std::string& name);
const char* coverage_criterion_name(CoverageCriterion c);
const char* length_budget_name(LengthBudget b);

}  // namespace ib

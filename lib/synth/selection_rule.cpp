#include "synth/selection_rule.h"

#include <cmath>
#include <cstdlib>

namespace ib {

std::optional<CoverageCriterion> parse_coverage_criterion(const std::string& name) {
    if (name == "paper") return CoverageCriterion::Paper;
    if (name == "share") return CoverageCriterion::Share;
    return std::nullopt;
}

std::optional<LengthBudget> parse_length_budget(const std::string& name) {
    if (name == "paper") return LengthBudget::Paper;
    if (name == "balanced") return LengthBudget::Balanced;
    if (name == "ink") return LengthBudget::Ink;
    return std::nullopt;
}

const char* coverage_criterion_name(CoverageCriterion c) { return c == CoverageCriterion::Paper ? "paper" : "share"; }

const char* length_budget_name(LengthBudget b) {
    switch (b) {
    case LengthBudget::Paper: return "paper";
    case LengthBudget::Balanced: return "balanced";
    case LengthBudget::Ink: break;
    }
    return "ink";
}

}  // namespace ib

#include "synth/synthesis_params.h"

namespace ib {

std::optional<Selection> parse_selection(const std::string& name) {
    if (name == "exact") return Selection::Exact;
    if (name == "batched") return Selection::Batched;
    return std::nullopt;
}

const char* selection_name(Selection s) {
    switch (s) {
        case Selection::Exact: return "exact";
        case Selection::Batched: return "batched";
        case Selection::Naive: break;
    }
    return "naive";
}

SynthesisParams resolve(SynthesisParams given) {
    if (given.selection != Selection::Exact) given.rule = PaperRules::rule();
    if (given.selection == Selection::Batched) given.candidates.max_ink_offset = PaperRules::max_ink_offset;
    return given;
}

void use_paper_rules(SynthesisParams& p) {
    p.rule = PaperRules::rule();
    p.key_fade = PaperRules::key_fade;
    p.candidates.filter_level = PaperRules::filter_level;
    p.candidates.max_ink_offset = PaperRules::max_ink_offset;
    p.density.resample_step = PaperRules::resample_step;
}

}  // namespace ib

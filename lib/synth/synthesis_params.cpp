#include "synth/synthesis_params.h"

namespace ib {

std::optional<Selection> parse_selection(const std::string& name) {
    if (name == "exact") return Selection::Exact;
    if (name == "batched") return Selection::Batched;
    return std::nullopt;
}

}  // namespace ib

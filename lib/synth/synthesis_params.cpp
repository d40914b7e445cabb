#include "synth/synthesis_params.h"

namespace ib {

std::optional<Selection> parse_selection(const std::string& name) {
    if (name == "exact") return Selection::Exact;
    if (name == "batched") return Selection::Batched;
    return std::nullopt;
}

std::optional<Backend> parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::Cpu;
    if (name == "gl") return Backend::Gl;
    return std::nullopt;
}

}  // namespace ib

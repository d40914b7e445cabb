// Splits a fuzz input into files: sections separated by a line "===" (the
// fuzzer finds the separator from the seed corpus), so one input can hold a
// scene, its key drawings and its lattice.
#pragma once

#include <string>
#include <vector>

namespace ib::fuzz {

inline std::vector<std::string> sections(const std::string& text, size_t max_sections) {
    std::vector<std::string> out;
    size_t start = 0;
    while (out.size() + 1 < max_sections) {
        const size_t sep = text.find("\n===\n", start);
        if (sep == std::string::npos) break;
        out.push_back(text.substr(start, sep - start));
        start = sep + 5;
    }
    out.push_back(text.substr(start));
    return out;
}

}  // namespace ib::fuzz

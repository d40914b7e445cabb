// Every output file of a collected sequence as (path, content), in frame
// order: what FrameFiles writes, kept in memory for a test to compare.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/outputs.h"
#include "app/sequence.h"

namespace ib::test {

inline std::vector<std::pair<std::string, std::string>> render_outputs(const Scene& scene, const RunRequest& request,
                                                                      const SequenceResult& result) {
    std::vector<std::pair<std::string, std::string>> files;
    FrameFiles out(scene, request, [&](const std::string& path, std::string&& content) { files.emplace_back(path, std::move(content)); });
    for (const OutputFrame& f : result.frames) out.add(f);
    out.finish();
    return files;
}

}  // namespace ib::test

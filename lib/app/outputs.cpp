#include "app/outputs.h"

#include <filesystem>

#include "io/atomic_file.h"
#include "io/svg_writer.h"

namespace ib {

namespace fs = std::filesystem;

std::string frame_file_name(const OutputOptions& o, long frame, long max_frame, const std::string& extension) {
    const int digits = std::max<int>(4, int(std::to_string(max_frame).size()));
    std::string n = std::to_string(frame);
    if (int(n.size()) < digits) n.insert(0, size_t(digits) - n.size(), '0');
    return o.name + "_" + n + "." + extension;
}

std::vector<std::pair<std::string, std::string>> render_outputs(const Scene& scene, const SequenceResult& result) {
    std::vector<std::pair<std::string, std::string>> files;
    const OutputOptions& o = scene.output;
    const long max_frame = scene.last_frame;
    for (const OutputFrame& f : result.frames) {
        if (f.info.frame < o.first_frame || f.info.frame > o.last_frame) continue;
        const fs::path dir = o.directory;
        if (o.svg)
            files.emplace_back((dir / frame_file_name(o, f.info.frame, max_frame, "svg")).string(),
                               write_drawing_svg(f.drawing, f.info));
        if (o.json)
            files.emplace_back((dir / frame_file_name(o, f.info.frame, max_frame, "json")).string(),
                               write_drawing_json(f.drawing, &f.info));
    }
    return files;
}

std::vector<std::string> write_outputs(const std::string& directory,
                                       const std::vector<std::pair<std::string, std::string>>& files) {
    std::error_code ec;
    const bool existed = fs::exists(directory, ec);
    OutputSet out;
    try {
        make_directories(directory);
        for (const auto& [path, content] : files) out.write(path, content);
    } catch (...) {
        out.rollback();
        if (!existed) fs::remove(directory, ec);  // only when we created it and it is empty
        throw;
    }
    out.commit();
    return out.written();
}

}  // namespace ib

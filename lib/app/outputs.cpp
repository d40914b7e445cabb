#include "app/outputs.h"

#include <filesystem>

#include "io/atomic_file.h"
#include "io/svg_writer.h"
#include "core/error.h"
#ifdef INBETWEEN_HAVE_GL
#include "gl/context.h"
#include "render/stroke_renderer.h"
#endif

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
    if (o.png) {
#ifdef INBETWEEN_HAVE_GL
        gl::ContextKind kind = gl::ContextKind::Auto;
        gl::parse_context_kind(o.gl, kind);
        const std::unique_ptr<gl::Context> context = gl::create_context(kind);
        StrokeRenderer renderer(*context);
        RenderOptions ro;
        ro.scale = o.scale;
        if (o.transparent) ro.background = Color{255, 255, 255, 0};
        for (const OutputFrame& f : result.frames) {
            if (f.info.frame < o.first_frame || f.info.frame > o.last_frame) continue;
            const std::string path = (fs::path(o.directory) / frame_file_name(o, f.info.frame, max_frame, "png")).string();
            files.emplace_back(path, encode_png(renderer.render(f.drawing, ro), path));
        }
#else
        throw Error(ErrorKind::Usage, "PNG output needs the GL backend, which this build does not have");
#endif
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

#include "io/drawing_file.h"

#include "core/text.h"
#include "io/drawing_json.h"
#include "io/scap.h"
#include "io/svg_reader.h"
#include "io/svg_writer.h"
#include "io/text_file.h"

namespace ib {

std::optional<DrawingFormat> drawing_format_for(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".json") return DrawingFormat::Json;
    if (ext == ".svg") return DrawingFormat::Svg;
    if (ext == ".scap") return DrawingFormat::Scap;
    return std::nullopt;
}

Drawing read_drawing_file(const std::string& path, Warnings& warnings) {
    const std::string text = read_text_file(path);
    std::optional<DrawingFormat> format = drawing_format_for(path);
    if (!format) {
        const size_t first = text.find_first_not_of(" \t\r\n");
        format = first != std::string::npos && text[first] == '<' ? DrawingFormat::Svg : DrawingFormat::Json;
    }
    switch (*format) {
        case DrawingFormat::Svg: return parse_drawing_svg(text, path, SvgReadOptions{}, warnings);
        case DrawingFormat::Scap: return parse_drawing_scap(text, path, warnings);
        case DrawingFormat::Json: break;
    }
    return parse_drawing_json(text, path);
}

std::string drawing_file_text(const Drawing& d, DrawingFormat format) {
    switch (format) {
        case DrawingFormat::Svg: return drawing_to_svg(d, FrameInfo{});
        case DrawingFormat::Scap: return drawing_to_scap(d);
        case DrawingFormat::Json: break;
    }
    return drawing_to_json(d);
}

}  // namespace ib

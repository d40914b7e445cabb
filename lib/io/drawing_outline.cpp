#include "io/drawing_outline.h"

#include <optional>

#include <simdjson.h>

#include "io/drawing_file.h"
#include "io/text_file.h"

namespace ib {

namespace {

namespace od = simdjson::ondemand;

}  // namespace

// Any of it not where and what the format says: nullopt (the full reader then says why).
std::optional<Drawing> json_drawing_outline(const std::string& json) {
    const simdjson::padded_string text(json);
    od::parser parser;
    od::document doc;
    od::object root;
    if (parser.iterate(text).get(doc) || doc.get_object().get(root)) return std::nullopt;
    Drawing d;
    bool canvas = false, layers = false;
    for (auto field : root) {
        std::string_view key;
        if (field.unescaped_key().get(key)) return std::nullopt;
        if (key == "canvas") {
            od::object c;
            if (field.value().get_object().get(c)) return std::nullopt;
            double width = 0, height = 0;
            if (c["width"].get_double().get(width) || c["height"].get_double().get(height)) return std::nullopt;
            if (!(width >= 1 && width <= kMaxCanvasSize && height >= 1 && height <= kMaxCanvasSize)) return std::nullopt;
            d.width = width;
            d.height = height;
            canvas = true;
        } else if (key == "layers") {
            od::array a;
            if (field.value().get_array().get(a)) return std::nullopt;
            d.layers.clear();
            for (auto element : a) {
                od::object layer;
                if (element.get_object().get(layer)) return std::nullopt;
                Layer l;
                for (auto lf : layer) {
                    std::string_view k;
                    if (lf.unescaped_key().get(k)) return std::nullopt;
                    if (k != "name") continue;
                    std::string_view name;
                    if (lf.value().get_string().get(name)) return std::nullopt;
                    l.name = std::string(name);
                }
                d.layers.push_back(std::move(l));
            }
            layers = true;
        }
    }
    // Neither the strokes nor what follows the object are checked: the
    // jobs that draw this key read it in full.
    if (!canvas || !layers) return std::nullopt;
    return d;
}

Drawing read_drawing_outline(const std::string& path, Warnings& warnings) {
    const std::optional<DrawingFormat> format = drawing_format_for(path);
    if (format == DrawingFormat::Json)
        if (std::optional<Drawing> outline = json_drawing_outline(read_text_file(path))) return std::move(*outline);
    Drawing d = read_drawing_file(path, warnings);
    for (Layer& l : d.layers) l.strokes.clear();
    return d;
}

}  // namespace ib

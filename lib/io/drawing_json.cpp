#include "io/drawing_json.h"

#include <limits>
#include <set>

#include <simdjson.h>

#include "core/number_format.h"
#include "core/text.h"
#include "geom/visibility.h"
#include "io/color_parse.h"
#include "io/json_value.h"

namespace ib {

static constexpr const char* kFormat = "inbetween-drawing";
static constexpr long kVersion = 1;

static Stroke parse_stroke(const JsonValue& v, int default_id) {
    JsonObject o(v);
    Stroke s;
    // Ids are ints everywhere (lattice files list them): 2^31 and beyond
    // would wrap, and a wrapped id reads as another stroke's.
    s.id = o.has("id") ? int(o.get("id").integer_in(0, std::numeric_limits<int>::max())) : default_id;
    const JsonValue pts = o.get("points");
    const size_t n = pts.array_size();
    if (n == 0) pts.fail("stroke has no points");
    s.points.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const JsonValue p = pts.at(i);
        if (p.array_size() != 2) p.fail("expected a point [x, y]");
        // Within ±kMaxCoordinate px (geom/stroke.h).
        s.points.emplace_back(p.at(0).number_in(-kMaxCoordinate, kMaxCoordinate), p.at(1).number_in(-kMaxCoordinate, kMaxCoordinate));
    }
    if (o.has("pressure")) {
        const JsonValue pr = o.get("pressure");
        if (pr.array_size() != n)
            pr.fail("pressure has " + std::to_string(pr.array_size()) + " values for " + std::to_string(n) + " points");
        for (size_t i = 0; i < n; ++i) s.pressure.push_back(pr.at(i).number_in(0.0, 1e6));
    } else {
        s.pressure.assign(n, 1.0);
    }
    if (o.has("visibility")) {  // geom/visibility.h
        const JsonValue v = o.get("visibility");
        if (v.array_size() != n)
            v.fail("visibility has " + std::to_string(v.array_size()) + " values for " + std::to_string(n) + " points");
        for (size_t i = 0; i < n; ++i) s.visibility.push_back(v.at(i).number_in(kHiddenThreshold, kMaxThreshold));
    }
    if (o.has("thickness")) s.thickness = o.get("thickness").number_in(0.0, kMaxStrokeWidth);
    if (o.has("color")) {
        const JsonValue c = o.get("color");
        auto color = parse_color(c.string());
        if (!color) c.fail("not a colour: \"" + c.string() + "\" (" + color.error().message + ")");
        s.color = *color;
    }
    if (o.has("from")) {
        JsonObject f(o.get("from"));
        s.from.key = int(f.get("key").integer_in(0, 1 << 30));
        s.from.key_stroke = int(f.get("key_stroke").integer());
        s.from.candidate = int(f.get("candidate").integer_in(0, 1 << 30));
        f.finish();
    }
    o.finish();
    return s;
}

Drawing parse_drawing_json(const std::string& text, const std::string& filename) {
    const nlohmann::json j = parse_json(text, filename);
    JsonObject root(JsonValue(j, filename));
    root.expect_format(kFormat, kVersion);
    Drawing d;
    {
        JsonObject canvas(root.get("canvas"));
        d.width = canvas.get("width").number_in(1, kMaxCanvasSize);
        d.height = canvas.get("height").number_in(1, kMaxCanvasSize);
        canvas.finish();
    }
    if (root.has("frame")) root.get("frame").integer();
    if (root.has("review")) {  // written frames: informative only
        const JsonValue reasons = root.get("review");
        for (size_t i = 0; i < reasons.array_size(); ++i) reasons.at(i).string();
    }
    const JsonValue layers = root.get("layers");
    for (size_t li = 0; li < layers.array_size(); ++li) {
        JsonObject lo(layers.at(li));
        Layer layer;
        layer.name = lo.string_or("name", "");
        if (lo.has("t")) lo.get("t").number_in(0, 1);  // written frames: informative only
        if (lo.has("key")) lo.get("key").boolean();
        const JsonValue strokes = lo.get("strokes");
        std::set<int> ids;
        for (size_t si = 0; si < strokes.array_size(); ++si) {
            Stroke s = parse_stroke(strokes.at(si), int(si));
            if (!ids.insert(s.id).second) strokes.at(si).fail("duplicate stroke id " + std::to_string(s.id));
            layer.strokes.push_back(std::move(s));
        }
        lo.finish();
        d.layers.push_back(std::move(layer));
    }
    root.finish();
    return d;
}

// Control characters are kept, escaped as JSON does; invalid UTF-8 is not.
static void append_json_string(std::string& out, const std::string& text) {
    out += nlohmann::json(printable_utf8(text, true)).dump();
}

std::string json_quoted(const std::string& s) {
    std::string out;
    append_json_string(out, s);
    return out;
}

std::string drawing_to_json(const Drawing& d, const FrameInfo* info) {
    std::string o;
    o += "{\n  \"format\": \"";
    o += kFormat;
    o += "\",\n  \"version\": " + std::to_string(kVersion) + ",\n";
    if (info) o += "  \"frame\": " + std::to_string(info->frame) + ",\n";
    if (info && !info->review_reasons.empty()) {
        o += "  \"review\": [";
        for (size_t i = 0; i < info->review_reasons.size(); ++i) {
            if (i) o += ", ";
            append_json_string(o, info->review_reasons[i]);
        }
        o += "],\n";
    }
    o += "  \"canvas\": {\"width\": " + format_shortest(d.width) + ", \"height\": " + format_shortest(d.height) + "},\n";
    o += "  \"layers\": [";
    for (size_t li = 0; li < d.layers.size(); ++li) {
        const Layer& l = d.layers[li];
        o += li ? ",\n    {\"name\": " : "\n    {\"name\": ";
        append_json_string(o, l.name);
        if (info) {
            const LayerFrameInfo lf = info->layer(li);
            o += ", \"t\": " + format_shortest(lf.t) + ", \"key\": " + (lf.is_key ? "true" : "false");
        }
        o += ", \"strokes\": [";
        for (size_t si = 0; si < l.strokes.size(); ++si) {
            const Stroke& s = l.strokes[si];
            o += si ? ",\n      {" : "\n      {";
            o += "\"id\": " + std::to_string(s.id);
            o += ", \"thickness\": " + format_shortest(s.thickness);
            o += ", \"color\": \"" + format_color(s.color) + "\"";
            if (s.from.key >= 0) {
                o += ", \"from\": {\"key\": " + std::to_string(s.from.key) +
                     ", \"key_stroke\": " + std::to_string(s.from.key_stroke) +
                     ", \"candidate\": " + std::to_string(s.from.candidate) + "}";
            }
            o += ",\n       \"points\": [";
            for (size_t i = 0; i < s.points.size(); ++i) {
                if (i) o += ", ";
                o += "[" + format_shortest(s.points[i].x) + ", " + format_shortest(s.points[i].y) + "]";
            }
            o += "],\n       \"pressure\": [";
            for (size_t i = 0; i < s.pressure.size(); ++i) {
                if (i) o += ", ";
                o += format_shortest(s.pressure[i]);
            }
            if (!s.visibility.empty()) {
                o += "],\n       \"visibility\": [";
                for (size_t i = 0; i < s.visibility.size(); ++i) {
                    if (i) o += ", ";
                    o += format_shortest(s.visibility[i]);
                }
            }
            o += "]}";
        }
        o += l.strokes.empty() ? "]}" : "\n    ]}";
    }
    o += d.layers.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return o;
}

// Only "format" is read (simdjson On-Demand): whether the rest is well
// formed is the full reader's to say.
bool json_declares_format(const std::string& text, const std::string& format) {
    const simdjson::padded_string padded(text);
    simdjson::ondemand::parser parser;
    simdjson::ondemand::document doc;
    simdjson::ondemand::object root;
    std::string_view declared;
    if (parser.iterate(padded).get(doc) || doc.get_object().get(root)) return false;
    if (root["format"].get_string().get(declared)) return false;
    return declared == format;
}

}  // namespace ib

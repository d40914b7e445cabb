#include "io/svg_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include <tinyxml2.h>

#include "core/error.h"
#include "io/color_parse.h"
#include "io/svg_path.h"
#include "io/svg_transform.h"
#include "io/text_file.h"
#include "io/xml_error.h"

namespace ib {
namespace {

// The presentation properties we inherit down the tree.
struct Style {
    Color stroke{0, 0, 0, 255};
    double stroke_opacity = 1.0;  // multiplies the stroke colour's own alpha
    double stroke_width = 1.0;
    bool display = true;

    Color color() const {
        Color c = stroke;
        c.a = uint8_t(std::lround(double(stroke.a) * stroke_opacity));
        return c;
    }
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

// px per unit of the CSS units SVG lengths take: absolute units at 96 px
// per inch; font-relative ones at the initial font size, 16 px (em, rem)
// and half of it (ex, ch), as resvg resolves them without fonts.
double px_per_unit(std::string_view unit) {
    struct Unit {
        const char* name;
        double px;
    };
    static constexpr Unit kUnits[] = {{"px", 1},          {"in", 96},         {"cm", 96 / 2.54}, {"mm", 96 / 25.4},
                                      {"Q", 96 / 101.6},  {"pt", 96.0 / 72},  {"pc", 16},        {"em", 16},
                                      {"rem", 16},        {"ex", 8},          {"ch", 8}};
    for (const Unit& u : kUnits)
        if (unit == u.name) return u.px;
    return 0;
}

// A length: a number with an optional unit (px_per_unit) or a percentage
// of `percent_of` (0: percentages are not lengths here), in px.
bool parse_length(std::string_view s, double& out, double percent_of = 0) {
    s = trim(s);
    const char* b = s.data();
    const char* end = s.data() + s.size();
    if (!s.empty() && *b == '+') ++b;
    auto r = std::from_chars(b, end, out);
    if (r.ec != std::errc() || !std::isfinite(out)) return false;
    const std::string_view unit(r.ptr, size_t(end - r.ptr));
    if (unit.empty()) return true;
    const double scale = unit == "%" ? percent_of / 100 : px_per_unit(unit);
    out *= scale;
    return scale > 0 && std::isfinite(out);
}

class Reader {
public:
    Reader(const std::string& filename, const SvgReadOptions& o, Warnings& w)
        : file_(filename), opt_(o), warnings_(w) {}

    Drawing read(const std::string& text) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            throw input_error({file_, doc.ErrorLineNum(), 0}, xml_error_text(doc));
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (!root || std::strcmp(local_name(root), "svg") != 0)
            throw input_error({file_, root ? root->GetLineNum() : 1, 0}, "root element is not <svg>");
        Drawing d;
        Affine view = canvas(root, d);
        Style style;
        apply_style(root, style);
        Layer loose;  // shapes directly under <svg>
        for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            if (std::strcmp(local_name(e), "g") == 0) {
                Layer layer;
                layer.name = layer_name(e, d.layers.size() + (loose.strokes.empty() ? 0 : 1));
                walk(e, view, style, layer);
                d.layers.push_back(std::move(layer));
            } else {
                walk(e, view, style, loose);
            }
        }
        if (!loose.strokes.empty()) d.layers.insert(d.layers.begin(), std::move(loose));
        return d;
    }

private:
    static const char* local_name(const tinyxml2::XMLElement* e) {
        const char* n = e->Name();
        const char* colon = std::strrchr(n, ':');
        return colon ? colon + 1 : n;
    }

    FileLoc at(const tinyxml2::XMLElement* e) const { return {file_, e->GetLineNum(), 0}; }

    std::string layer_name(const tinyxml2::XMLElement* g, size_t index) const {
        if (const char* l = g->Attribute("inkscape:label")) return l;
        if (const char* id = g->Attribute("id")) return id;
        if (const char* name = g->Attribute("data-name")) return name;  // frames this tool wrote
        return "layer" + std::to_string(index);
    }

    // Canvas size and the viewBox -> canvas map (preserveAspectRatio xMidYMid meet).
    Affine canvas(const tinyxml2::XMLElement* root, Drawing& d) {
        double w = 0, h = 0;
        const char* ws = root->Attribute("width");
        const char* hs = root->Attribute("height");
        const bool has_w = ws && parse_length(ws, w) && w > 0;
        const bool has_h = hs && parse_length(hs, h) && h > 0;
        if (ws && !has_w) warnings_.add(at(root).str() + ": width \"" + ws + "\" is not a length; using the viewBox");
        if (hs && !has_h) warnings_.add(at(root).str() + ": height \"" + hs + "\" is not a length; using the viewBox");
        double vb[4] = {0, 0, 0, 0};
        bool has_vb = false;
        if (const char* v = root->Attribute("viewBox")) {
            std::string_view s(v);
            int n = 0;
            size_t i = 0;
            while (n < 4) {
                while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
                const char* b = s.data() + i;
                auto r = std::from_chars(b, s.data() + s.size(), vb[n]);
                if (r.ec != std::errc()) break;
                i = size_t(r.ptr - s.data());
                ++n;
            }
            has_vb = n == 4 && vb[2] > 0 && vb[3] > 0;
            if (!has_vb) throw input_error(at(root), std::string("malformed viewBox \"") + v + "\"");
        }
        if (!has_w) w = has_vb ? vb[2] : 0;
        if (!has_h) h = has_vb ? vb[3] : 0;
        if (!(w > 0 && h > 0)) throw input_error(at(root), "<svg> has no usable width/height or viewBox");
        if (w > kMaxCanvasSize || h > kMaxCanvasSize) throw input_error(at(root), "canvas larger than 1e6 px");
        d.width = w;
        d.height = h;
        // Percentages of the elements' lengths refer to the viewBox (user units).
        viewport_ = has_vb ? Vec2(vb[2], vb[3]) : Vec2(w, h);
        Affine m;
        if (has_vb) {
            const double s = std::min(w / vb[2], h / vb[3]);
            m.a = m.d = s;
            m.e = (w - s * vb[2]) / 2 - s * vb[0];
            m.f = (h - s * vb[3]) / 2 - s * vb[1];
        }
        return m;
    }

    // Presentation attributes and the style attribute (style wins).
    void apply_style(const tinyxml2::XMLElement* e, Style& st) {
        std::map<std::string, std::string> props;
        for (const char* name : {"stroke", "stroke-opacity", "stroke-width", "display"})
            if (const char* v = e->Attribute(name)) props[name] = v;
        if (const char* s = e->Attribute("style")) {
            std::string_view rest(s);
            while (!rest.empty()) {
                const size_t semi = rest.find(';');
                std::string_view decl = rest.substr(0, semi);
                rest = semi == std::string_view::npos ? std::string_view() : rest.substr(semi + 1);
                const size_t colon = decl.find(':');
                if (colon == std::string_view::npos) continue;
                props[std::string(trim(decl.substr(0, colon)))] = std::string(trim(decl.substr(colon + 1)));
            }
        }
        if (auto it = props.find("stroke"); it != props.end()) {
            if (auto c = parse_color(it->second)) st.stroke = *c;
        }
        if (auto it = props.find("stroke-width"); it != props.end()) {
            double w = 0;
            if (parse_length(it->second, w, percent_reference("stroke-width")) && w >= 0 && w <= kMaxStrokeWidth)
                st.stroke_width = w;
            else warnings_.add(at(e).str() + ": ignoring stroke-width \"" + it->second + "\"");
        }
        if (auto it = props.find("stroke-opacity"); it != props.end()) {
            double o = 0;
            if (parse_length(it->second, o, 1.0) && o >= 0) st.stroke_opacity = std::min(o, 1.0);
            else warnings_.add(at(e).str() + ": ignoring stroke-opacity \"" + it->second + "\"");
        }
        if (auto it = props.find("display"); it != props.end()) st.display = it->second != "none";
    }

    Affine element_transform(const tinyxml2::XMLElement* e, const Affine& parent) {
        const char* t = e->Attribute("transform");
        if (!t) return parent;
        size_t off = 0;
        auto m = parse_svg_transform(t, &off);
        if (!m) throw input_error(at(e), "malformed transform \"" + std::string(t) + "\" at byte " + std::to_string(off));
        return parent * *m;
    }

    // What 100% of a length attribute is: the viewport's width for x-like
    // names, its height for y-like ones, its normalized diagonal for r
    // (SVG 1.1, 7.10 "Units").
    double percent_reference(std::string_view name) const {
        for (const char* n : {"x", "x1", "x2", "cx", "rx", "width"})
            if (name == n) return viewport_.x;
        for (const char* n : {"y", "y1", "y2", "cy", "ry", "height"})
            if (name == n) return viewport_.y;
        return glm::length(viewport_) / std::sqrt(2.0);
    }

    double number_attr(const tinyxml2::XMLElement* e, const char* name, double fallback) {
        const char* v = e->Attribute(name);
        if (!v) return fallback;
        double x = 0;
        if (!parse_length(v, x, percent_reference(name)))
            throw input_error(at(e), std::string("attribute ") + name + "=\"" + v + "\" is not a length");
        if (!(std::fabs(x) <= kMaxCoordinate))
            throw input_error(at(e), std::string("attribute ") + name + "=\"" + v + "\" is beyond ±1e7 px");
        return x;
    }

    // Points of a points="" list (polyline, polygon).
    std::vector<Vec2> point_list(const tinyxml2::XMLElement* e) {
        std::vector<Vec2> pts;
        const char* v = e->Attribute("points");
        if (!v) return pts;
        std::string_view s(v);
        std::vector<double> nums;
        size_t i = 0;
        while (true) {
            while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
            if (i >= s.size()) break;
            double x = 0;
            const size_t from = s[i] == '+' ? i + 1 : i;
            auto r = std::from_chars(s.data() + from, s.data() + s.size(), x);
            if (r.ec != std::errc() || !std::isfinite(x)) {
                // SVG: render the points up to the error.
                warnings_.add(at(e).str() + ": malformed points list at byte " + std::to_string(i) + "; using the points before it");
                break;
            }
            i = size_t(r.ptr - s.data());
            nums.push_back(x);
        }
        for (size_t k = 0; k + 1 < nums.size(); k += 2) pts.emplace_back(nums[k], nums[k + 1]);
        return pts;
    }

    std::vector<Vec2> ellipse(double cx, double cy, double rx, double ry) {
        // Enough segments for the flattening tolerance, at most 4096.
        const double r = std::max(rx, ry);
        const double needed = std::ceil(M_PI / std::acos(std::max(-1.0, 1.0 - opt_.flatten_tolerance / std::max(r, 1e-9))));
        const int n = int(std::clamp(needed, 8.0, 4096.0));
        std::vector<Vec2> pts;
        for (int k = 0; k <= n; ++k) {
            const double a = 2 * M_PI * k / n;
            pts.emplace_back(cx + rx * std::cos(a), cy + ry * std::sin(a));
        }
        return pts;
    }

    void add_polylines(const tinyxml2::XMLElement* e, std::vector<std::vector<Vec2>> polys, const Affine& m,
                       const Style& st, Layer& layer) {
        for (auto& poly : polys) {
            Stroke s;
            s.id = int(layer.strokes.size());
            for (Vec2& p : poly) {
                p = m.apply(p);
                if (!(std::fabs(p.x) <= kMaxCoordinate && std::fabs(p.y) <= kMaxCoordinate))
                    throw input_error(at(e), "coordinates beyond ±1e7 px after transforms");
            }
            s.points = std::move(poly);
            if (!(arc_length(s.points) > 0)) continue;  // zero-length: nothing to draw
            s.pressure.assign(s.points.size(), 1.0);
            s.thickness = st.stroke_width * m.mean_scale();
            if (!(s.thickness <= kMaxStrokeWidth)) throw input_error(at(e), "stroke width beyond 1e6 px after transforms");
            s.color = st.color();
            layer.strokes.push_back(std::move(s));
        }
    }

    void walk(const tinyxml2::XMLElement* e, const Affine& parent, Style style, Layer& layer) {
        const std::string name = local_name(e);
        static const char* kSkipped[] = {"defs", "symbol", "clipPath", "mask", "pattern", "marker",
                                         "linearGradient", "radialGradient", "filter", "style", "title",
                                         "desc", "metadata", "namedview"};
        for (const char* s : kSkipped)
            if (name == s) return;
        apply_style(e, style);
        if (!style.display) return;
        const Affine m = element_transform(e, parent);
        if (name == "g" || name == "a" || name == "switch") {
            for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
                walk(c, m, style, layer);
        } else if (name == "path") {
            const char* d = e->Attribute("d");
            if (!d) return;
            PathParseResult r = parse_svg_path(d);
            // SVG's error rule: the path is drawn up to the error.
            if (!r.ok)
                warnings_.add(at(e).str() + ": malformed path data at byte " + std::to_string(r.error_offset) + ": " +
                              r.error + "; drawn up to there");
            add_polylines(e, flatten_path(r.commands, opt_.flatten_tolerance / std::max(m.mean_scale(), 1e-9)), m,
                          style, layer);
        } else if (name == "line") {
            add_polylines(e,
                          {{Vec2(number_attr(e, "x1", 0), number_attr(e, "y1", 0)),
                            Vec2(number_attr(e, "x2", 0), number_attr(e, "y2", 0))}},
                          m, style, layer);
        } else if (name == "polyline" || name == "polygon") {
            std::vector<Vec2> pts = point_list(e);
            if (name == "polygon" && pts.size() >= 2) pts.push_back(pts.front());
            add_polylines(e, {pts}, m, style, layer);
        } else if (name == "rect") {
            const double x = number_attr(e, "x", 0), y = number_attr(e, "y", 0);
            const double w = number_attr(e, "width", 0), h = number_attr(e, "height", 0);
            if (w <= 0 || h <= 0) return;
            add_polylines(e, {{Vec2(x, y), Vec2(x + w, y), Vec2(x + w, y + h), Vec2(x, y + h), Vec2(x, y)}}, m, style,
                          layer);
        } else if (name == "circle") {
            const double r = number_attr(e, "r", 0);
            if (r <= 0) return;
            add_polylines(e, {ellipse(number_attr(e, "cx", 0), number_attr(e, "cy", 0), r, r)}, m, style, layer);
        } else if (name == "ellipse") {
            const double rx = number_attr(e, "rx", 0), ry = number_attr(e, "ry", 0);
            if (rx <= 0 || ry <= 0) return;
            add_polylines(e, {ellipse(number_attr(e, "cx", 0), number_attr(e, "cy", 0), rx, ry)}, m, style, layer);
        } else {
            if (ignored_.insert(name).second)
                warnings_.add(at(e).str() + ": ignoring <" + name + "> elements (not a supported shape)");
        }
    }

    std::string file_;
    SvgReadOptions opt_;
    Warnings& warnings_;
    Vec2 viewport_{0, 0};  // the root viewBox size (or canvas), for percentages
    std::set<std::string> ignored_;
};

}  // namespace

Drawing parse_drawing_svg(const std::string& text, const std::string& filename, const SvgReadOptions& options,
                          Warnings& warnings) {
    return Reader(filename, options, warnings).read(text);
}

Drawing read_drawing_svg(const std::string& path, const SvgReadOptions& options, Warnings& warnings) {
    return parse_drawing_svg(read_text_file(path), path, options, warnings);
}

}  // namespace ib

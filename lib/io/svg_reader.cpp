#include "io/svg_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include <tinyxml2.h>

#include "core/error.h"
#include "core/number_format.h"
#include "core/text.h"
#include "geom/outline_centre_line.h"
#include "geom/visibility.h"
#include "io/color_parse.h"
#include "io/svg_length.h"
#include "io/svg_path.h"
#include "io/svg_shapes.h"
#include "io/svg_transform.h"
#include "io/xml_error.h"

namespace ib {
namespace {

// `<use>` limits: nesting depth and elements drawn through uses in all, so
// a file of a few nested uses cannot expand into billions of shapes.
constexpr int kMaxUseDepth = 16;
constexpr size_t kMaxUseInstances = 100000;

// The presentation properties we inherit down the tree.
struct Style {
    Color stroke{0, 0, 0, 255};
    bool stroke_none = false;  // stroke="none": no centre line drawn here
    bool fill = true;          // fill other than "none" (SVG's initial fill is black)
    Color fill_color{0, 0, 0, 255};
    double stroke_opacity = 1.0;  // multiplies the stroke colour's own alpha
    double stroke_width = 1.0;
    double font_size = 16;     // px, for em, ex and ch
    bool display = true;
    bool visible = true;       // visibility (inherited; a child may set it back)

    Color color() const {
        Color c = stroke;
        c.a = uint8_t(std::lround(double(stroke.a) * stroke_opacity));
        return c;
    }
};

const char* local_name(const tinyxml2::XMLElement* e) {
    const char* n = e->Name();
    const char* colon = std::strrchr(n, ':');
    return colon ? colon + 1 : n;
}

// Elements that draw nothing themselves (a <use> may draw what they hold).
bool draws_nothing(const char* name) {
    static const char* kSkipped[] = {"defs", "symbol", "clipPath", "mask", "pattern", "marker",
                                     "linearGradient", "radialGradient", "filter", "style", "title",
                                     "desc", "metadata", "namedview"};
    for (const char* s : kSkipped)
        if (std::strcmp(name, s) == 0) return true;
    return false;
}

bool is_inkscape_layer(const tinyxml2::XMLElement* e) {
    const char* mode = e->Attribute("inkscape:groupmode");
    return mode && std::strcmp(mode, "layer") == 0;
}

// The viewBox -> viewport map of preserveAspectRatio (SVG 2, 8.6): "none"
// stretches; otherwise uniform scale (meet: fit inside; slice: cover),
// aligned at xMin/xMid/xMax and yMin/yMid/yMax.
Affine view_box_map(const double vb[4], double w, double h, std::string_view aspect) {
    aspect = trim_blanks(aspect);
    Affine m;
    if (aspect.substr(0, 4) == "none") {
        m.a = w / vb[2];
        m.d = h / vb[3];
        m.e = -m.a * vb[0];
        m.f = -m.d * vb[1];
        return m;
    }
    const bool slice = aspect.find("slice") != std::string_view::npos;
    const double s = slice ? std::max(w / vb[2], h / vb[3]) : std::min(w / vb[2], h / vb[3]);
    const auto share = [&](const char* min, const char* max) {
        if (aspect.find(min) != std::string_view::npos) return 0.0;
        if (aspect.find(max) != std::string_view::npos) return 1.0;
        return 0.5;
    };
    m.a = m.d = s;
    m.e = (w - s * vb[2]) * share("xMin", "xMax") - s * vb[0];
    m.f = (h - s * vb[3]) * share("YMin", "YMax") - s * vb[1];
    return m;
}

// What the parts of one file's reading share: where messages point, the
// options, the warnings, and what relative lengths refer to (set from the
// root element).
struct ReadContext {
    std::string file;
    SvgReadOptions opt;
    Warnings& warnings;
    Vec2 viewport{0, 0};  // the root viewBox size (or canvas), for percentages
    double root_font_size = 16;

    FileLoc at(const tinyxml2::XMLElement* e) const { return {file, e->GetLineNum(), 0}; }
    // What 100% of a length attribute is: the viewport's width for x-like
    // names, its height for y-like ones, its normalized diagonal for r
    // (SVG 2, 8.9 "Units").
    LengthContext length_context(std::string_view name, double font_size) const {
        double percent_of = glm::length(viewport) / std::sqrt(2.0);
        for (const char* n : {"x", "x1", "x2", "cx", "rx", "width"})
            if (name == n) percent_of = viewport.x;
        for (const char* n : {"y", "y1", "y2", "cy", "ry", "height"})
            if (name == n) percent_of = viewport.y;
        return {percent_of, font_size, root_font_size};
    }
};

// Presentation attributes and the style attribute (style wins).
void apply_style(const ReadContext& c, const tinyxml2::XMLElement* e, Style& st) {
    std::map<std::string, std::string> props;
    for (const char* name : {"stroke", "fill", "stroke-opacity", "stroke-width", "display", "visibility", "font-size"})
        if (const char* v = e->Attribute(name)) props[name] = v;
    if (const char* s = e->Attribute("style")) {
        std::string_view rest(s);
        while (!rest.empty()) {
            const size_t semi = rest.find(';');
            std::string_view decl = rest.substr(0, semi);
            rest = semi == std::string_view::npos ? std::string_view() : rest.substr(semi + 1);
            const size_t colon = decl.find(':');
            if (colon == std::string_view::npos) continue;
            props[std::string(trim_blanks(decl.substr(0, colon)))] = std::string(trim_blanks(decl.substr(colon + 1)));
        }
    }
    const auto prop = [&](const char* name) -> const std::string* {
        auto it = props.find(name);
        return it == props.end() ? nullptr : &it->second;
    };
    if (const std::string* v = prop("font-size")) {
        if (auto px = parse_svg_length(*v, {st.font_size, st.font_size, c.root_font_size}); px && *px > 0 && *px < 1e6)
            st.font_size = *px;  // keywords (medium, larger...) keep the inherited size
    }
    if (const std::string* v = prop("stroke")) {
        if (trim_blanks(*v) == "none") st.stroke_none = true;
        else if (auto c = parse_color(*v)) st.stroke = *c, st.stroke_none = false;
    }
    if (const std::string* v = prop("fill")) {
        st.fill = trim_blanks(*v) != "none";
        if (auto c = parse_color(*v)) st.fill_color = *c;
    }
    if (const std::string* v = prop("stroke-width")) {
        const auto w = parse_svg_length(*v, c.length_context("stroke-width", st.font_size));
        if (w && *w >= 0 && *w <= kMaxStrokeWidth) st.stroke_width = *w;
        else c.warnings.add("svg-attribute", c.at(e).str() + ": ignoring stroke-width \"" + *v + "\"");
    }
    if (const std::string* v = prop("stroke-opacity")) {
        const auto o = parse_svg_length(*v, {1.0, st.font_size, c.root_font_size});
        if (o && *o >= 0) st.stroke_opacity = std::min(*o, 1.0);
        else c.warnings.add("svg-attribute", c.at(e).str() + ": ignoring stroke-opacity \"" + *v + "\"");
    }
    if (const std::string* v = prop("display")) st.display = trim_blanks(*v) != "none";
    if (const std::string* v = prop("visibility")) {
        if (trim_blanks(*v) == "visible") st.visible = true;
        else if (trim_blanks(*v) == "hidden" || trim_blanks(*v) == "collapse") st.visible = false;
    }
}

// An element's lengths and geometry in its own user space.
class ElementGeometry {
public:
    explicit ElementGeometry(ReadContext& context) : c_(context) {}

    // A length attribute; nullopt when absent or not a length (SVG 2: an
    // invalid value counts as unset, with a warning here).
    std::optional<double> length_attr(const tinyxml2::XMLElement* e, const char* name, const Style& st) {
        const char* v = e->Attribute(name);
        if (!v) return std::nullopt;
        const auto x = parse_svg_length(v, c_.length_context(name, st.font_size));
        if (!x) {
            c_.warnings.add("svg-attribute", c_.at(e).str() + ": <" + local_name(e) + "> attribute " + name + "=\"" + v +
                          "\" is not a length; ignored");
            return std::nullopt;
        }
        if (!(std::fabs(*x) <= kMaxCoordinate))
            throw input_error(c_.at(e), std::string("attribute ") + name + "=\"" + v + "\" is beyond ±1e7 px");
        return *x;
    }

    double length_or(const tinyxml2::XMLElement* e, const char* name, const Style& st, double fallback) {
        return length_attr(e, name, st).value_or(fallback);
    }

    // rx, ry and the like: SVG 2's "auto" for absent, negative or invalid values.
    std::optional<double> auto_length(const tinyxml2::XMLElement* e, const char* name, const Style& st) {
        const auto v = length_attr(e, name, st);
        return v && *v >= 0 ? v : std::nullopt;
    }

    // Points of a points="" list (polyline, polygon); an odd last number is dropped.
    std::vector<Vec2> point_list(const tinyxml2::XMLElement* e) {
        std::vector<Vec2> pts;
        const char* v = e->Attribute("points");
        if (!v) return pts;
        const Parsed<std::vector<double>> nums = parse_number_list(v);
        if (!nums)  // SVG: render the points up to the error.
            c_.warnings.add("svg-points", c_.at(e).str() + ": malformed points list at byte " + std::to_string(nums.error().offset) +
                          "; using the points before it");
        for (size_t k = 0; k + 1 < nums->size(); k += 2) pts.emplace_back((*nums)[k], (*nums)[k + 1]);
        return pts;
    }

    // The element's geometry as polylines in its own user space (empty when
    // it draws nothing).
    std::vector<std::vector<Vec2>> shape_geometry(const tinyxml2::XMLElement* e, const std::string& name,
                                                  const Style& st, const Affine& m) {
        const double tol = c_.opt.flatten_tolerance / std::max(m.mean_scale(), 1e-9);
        if (name == "path") {
            const char* d = e->Attribute("d");
            if (!d) return {};
            const Parsed<std::vector<PathCommand>> path = parse_svg_path(d);
            // SVG's error rule: the path is drawn up to the error.
            if (!path)
                c_.warnings.add("svg-path", c_.at(e).str() + ": malformed path data at byte " + std::to_string(path.error().offset) +
                                ": " + path.error().message + "; drawn up to there");
            return flatten_path(path.value(), tol);
        }
        if (name == "line")
            return {{Vec2(length_or(e, "x1", st, 0), length_or(e, "y1", st, 0)),
                     Vec2(length_or(e, "x2", st, 0), length_or(e, "y2", st, 0))}};
        if (name == "polyline" || name == "polygon") {
            std::vector<Vec2> pts = point_list(e);
            if (name == "polygon" && pts.size() >= 2) pts.push_back(pts.front());
            return {pts};
        }
        if (name == "rect") {
            const double x = length_or(e, "x", st, 0), y = length_or(e, "y", st, 0);
            const double w = length_or(e, "width", st, 0), h = length_or(e, "height", st, 0);
            if (!(w > 0 && h > 0)) return {};
            // SVG 2, 10.2: an auto radius takes the other's value; both are clamped to half the side.
            const auto rx = auto_length(e, "rx", st), ry = auto_length(e, "ry", st);
            const double rxv = std::min(rx ? *rx : ry.value_or(0), w / 2), ryv = std::min(ry ? *ry : rx.value_or(0), h / 2);
            return {rect_outline({x, y, w, h}, rxv, ryv, tol)};
        }
        if (name == "circle") {
            const double r = length_or(e, "r", st, 0);
            if (!(r > 0)) return {};
            return {ellipse_outline({length_or(e, "cx", st, 0), length_or(e, "cy", st, 0)}, r, r, tol)};
        }
        if (name == "ellipse") {
            // SVG 2, 10.4: an auto (absent or negative) radius takes the other's value.
            const auto rx = auto_length(e, "rx", st), ry = auto_length(e, "ry", st);
            const double rxv = rx ? *rx : ry.value_or(0), ryv = ry ? *ry : rx.value_or(0);
            if (!(rxv > 0 && ryv > 0)) return {};
            return {ellipse_outline({length_or(e, "cx", st, 0), length_or(e, "cy", st, 0)}, rxv, ryv, tol)};
        }
        if (ignored_.insert(name).second)
            c_.warnings.add("svg-unsupported", c_.at(e).str() + ": ignoring <" + name + "> elements (not a supported shape)");
        return {};
    }

private:
    ReadContext& c_;
    std::set<std::string> ignored_;  // unsupported element names, warned about once
};

// Strokes from an element's geometry: centre lines as drawn, brush-stroke
// outlines as their centre line, the widths a frame wrote per point.
class StrokeBuilder {
public:
    explicit StrokeBuilder(ReadContext& context) : c_(context) {}

    Stroke make_stroke(const tinyxml2::XMLElement* e, std::vector<Vec2> points, const Affine& m, const Style& st,
                       int id) const {
        Stroke s;
        s.id = id;
        for (Vec2& p : points) {
            p = m.apply(p);
            if (!(std::fabs(p.x) <= kMaxCoordinate && std::fabs(p.y) <= kMaxCoordinate))
                throw input_error(c_.at(e), "coordinates beyond ±1e7 px after transforms");
        }
        s.points = std::move(points);
        s.pressure.assign(s.points.size(), 1.0);
        s.thickness = st.stroke_width * m.mean_scale();
        if (!(s.thickness <= kMaxStrokeWidth)) throw input_error(c_.at(e), "stroke width beyond 1e6 px after transforms");
        s.color = st.color();
        return s;
    }

    void add_strokes(const tinyxml2::XMLElement* e, std::vector<std::vector<Vec2>> polys, const Affine& m,
                     const Style& st, Layer& layer) {
        for (auto& poly : polys) {
            Stroke s = make_stroke(e, std::move(poly), m, st, int(layer.strokes.size()));
            if (arc_length(s) > 0) layer.strokes.push_back(std::move(s));  // zero-length: nothing to draw
        }
    }

    // stroke="none" with a fill: each subpath is a brush-stroke outline, read
    // as its centre line with the outline's width (geom/outline_centre_line).
    // A filled region (a background, a shape with a hole) has no centre line:
    // it is skipped with a warning that says how to export lines.
    void add_outline_strokes(const tinyxml2::XMLElement* e, std::vector<std::vector<Vec2>> polys, const Affine& m,
                             const Style& st, Layer& layer) {
        const std::string skipped = ": <" + std::string(local_name(e)) + "> not read: a filled outline (stroke=\"none\") ";
        const std::string how = "; export centre lines instead (Blender Grease Pencil: SVG export with \"Normalize\" "
                                "on; Inkscape: a stroke and no fill)";
        if (has_hole(polys)) {
            c_.warnings.add("svg-region", c_.at(e).str() + skipped + "with a hole or many parts is a region, not a brush stroke" + how);
            return;
        }
        for (auto& poly : polys) {
            for (Vec2& p : poly) p = m.apply(p);
            CentreLine c;
            std::string why;
            if (!outline_centre_line(poly, c, why)) {
                c_.warnings.add("svg-region", c_.at(e).str() + skipped + "is not a brush stroke: " + why + how);
                continue;
            }
            Stroke s = make_stroke(e, std::move(c.points), Affine{}, st, int(layer.strokes.size()));
            set_checked_widths(e, s, c.widths);
            s.color = st.fill_color;
            if (arc_length(s) > 0) layer.strokes.push_back(std::move(s));
        }
    }

    // data-widths="w0 w1 ...": a frame's widths per point (io/svg_writer),
    // used when there is one per point.
    void apply_point_widths(const tinyxml2::XMLElement* e, const Affine& m, Stroke& s) const {
        const char* v = e->Attribute("data-widths");
        if (!v) return;
        const Parsed<std::vector<double>> parsed = parse_number_list(v);
        if (!parsed || parsed->size() != s.size()) return;
        std::vector<double> widths = *parsed;
        for (double& w : widths) {
            if (!(w >= 0 && w <= kMaxStrokeWidth)) return;
            w *= m.mean_scale();
        }
        set_checked_widths(e, s, widths);
    }

    // data-visibility="τ0 τ1 ...": stroke visibility thresholds, one per
    // point (geom/visibility.h); a shape drawn as one stroke only.
    void apply_point_visibility(const tinyxml2::XMLElement* e, Stroke& s) const {
        const char* v = e->Attribute("data-visibility");
        if (!v) return;
        const Parsed<std::vector<double>> parsed = parse_number_list(v);
        if (!parsed || parsed->size() != s.size())
            throw input_error(c_.at(e), "data-visibility needs one threshold per point (" + std::to_string(s.size()) +
                                            " points after flattening)");
        for (double tau : *parsed)
            if (!(tau >= kHiddenThreshold && tau <= kMaxThreshold))
                throw input_error(c_.at(e), "data-visibility threshold " + format_shortest(tau) + " is outside [-2, 1]");
        s.visibility = *parsed;
    }

    // set_widths, refusing widths beyond kMaxStrokeWidth (after transforms).
    void set_checked_widths(const tinyxml2::XMLElement* e, Stroke& s, const std::vector<double>& widths) const {
        set_widths(s, widths);
        if (!(s.thickness <= kMaxStrokeWidth)) throw input_error(c_.at(e), "stroke width beyond 1e6 px after transforms");
    }

    // One subpath inside another (a ring, a letter "O"); more than 64
    // subpaths count as a region too, which also bounds the pairwise test.
    static bool has_hole(const std::vector<std::vector<Vec2>>& polys) {
        if (polys.size() > 64) return true;
        for (size_t i = 0; i < polys.size(); ++i)
            for (size_t j = 0; j < polys.size(); ++j)
                if (i != j && polys[i].size() >= 3 && !polys[j].empty() && polygon_contains(polys[i], polys[j][0]))
                    return true;
        return false;
    }

private:
    ReadContext& c_;
};

// A group that only holds groups, and is no layer itself: Blender's
// <g id="blender_frame_1"><g id="blender_object_Stroke"> around its
// layers' groups. Its groups are the layers.
bool is_wrapper(const tinyxml2::XMLElement* g) {
    if (is_inkscape_layer(g) || g->Attribute("data-layer")) return false;
    bool groups = false;
    for (const tinyxml2::XMLElement* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const char* n = local_name(c);
        if (std::strcmp(n, "g") == 0 && !c->Attribute("data-id")) groups = true;
        else if (!draws_nothing(n)) return false;
    }
    return groups;
}

// The <svg> element: the canvas size, and the viewBox -> canvas map.
Affine read_canvas(ReadContext& c, const tinyxml2::XMLElement* root, Drawing& d) {
    const LengthContext px{0, c.root_font_size, c.root_font_size};
    const char* ws = root->Attribute("width");
    const char* hs = root->Attribute("height");
    const double pw = ws ? parse_svg_length(ws, px).value_or(0) : 0;  // 0: not a usable length
    const double ph = hs ? parse_svg_length(hs, px).value_or(0) : 0;
    const bool has_w = pw > 0, has_h = ph > 0;
    if (ws && !has_w) c.warnings.add("svg-size", c.at(root).str() + ": width \"" + ws + "\" is not a length; using the viewBox");
    if (hs && !has_h) c.warnings.add("svg-size", c.at(root).str() + ": height \"" + hs + "\" is not a length; using the viewBox");
    double vb[4] = {0, 0, 0, 0};
    bool has_vb = false;
    if (const char* v = root->Attribute("viewBox")) {
        const std::vector<double> nums = parse_number_list(v).value();  // the numbers before any error
        if (nums.size() >= 4) std::copy(nums.begin(), nums.begin() + 4, vb);
        has_vb = nums.size() >= 4 && vb[2] > 0 && vb[3] > 0;
        if (!has_vb) throw input_error(c.at(root), std::string("malformed viewBox \"") + v + "\"");
    }
    double w = has_w ? pw : has_vb ? vb[2] : 0;
    double h = has_h ? ph : has_vb ? vb[3] : 0;
    if (has_vb && has_w != has_h) {  // one side given: the other keeps the viewBox's aspect
        if (has_w) h = w * vb[3] / vb[2];
        else w = h * vb[2] / vb[3];
    }
    if (!(w > 0 && h > 0)) throw input_error(c.at(root), "<svg> has no usable width/height or viewBox");
    if (w > kMaxCanvasSize || h > kMaxCanvasSize) throw input_error(c.at(root), "canvas larger than 1e6 px");
    d.width = w;
    d.height = h;
    // Percentages of the elements' lengths refer to the viewBox (user units).
    c.viewport = has_vb ? Vec2(vb[2], vb[3]) : Vec2(w, h);
    if (!has_vb) return Affine{};
    const char* aspect = root->Attribute("preserveAspectRatio");
    return view_box_map(vb, w, h, aspect ? aspect : "xMidYMid meet");
}

// The tree walk: layers, the canvas, transforms, <use>.
class Reader {
public:
    Reader(const std::string& filename, const SvgReadOptions& o, Warnings& w)
        : c_{filename, o, w}, geometry_(c_), strokes_(c_) {}

    Drawing read(const std::string& text) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            throw input_error({c_.file, doc.ErrorLineNum(), 0}, xml_error_text(doc));
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (!root || std::strcmp(local_name(root), "svg") != 0)
            throw input_error({c_.file, root ? root->GetLineNum() : 1, 0}, "root element is not <svg>");
        index_ids(root);
        Style style;
        apply_style(c_, root, style);
        c_.root_font_size = style.font_size;
        Drawing d;
        const Affine view = read_canvas(c_, root, d);
        d.layers.emplace_back();  // shapes directly under <svg>; dropped below when it stays empty
        read_layers(root, view, style, d);
        if (d.layers[0].strokes.empty()) d.layers.erase(d.layers.begin());
        return d;
    }

private:

    // The children of <svg> (or of a wrapper group): groups are layers,
    // other shapes go to the first layer.
    void read_layers(const tinyxml2::XMLElement* parent, const Affine& m, const Style& style, Drawing& d) {
        for (const tinyxml2::XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
            if (std::strcmp(local_name(e), "g") != 0) {
                walk(e, m, style, d, 0);
            } else if (is_wrapper(e)) {
                Style inner = style;
                apply_style(c_, e, inner);
                if (inner.display) read_layers(e, element_transform(e, m), inner, d);
            } else {
                d.layers.emplace_back();
                d.layers.back().name = layer_name(e, d.layers.size() - 1 - (d.layers[0].strokes.empty() ? 1 : 0));
                walk(e, m, style, d, d.layers.size() - 1);
            }
        }
    }

    void index_ids(const tinyxml2::XMLElement* e) {
        for (; e; e = e->NextSiblingElement()) {
            if (const char* id = e->Attribute("id")) ids_.emplace(id, e);  // the first of a repeated id wins
            index_ids(e->FirstChildElement());
        }
    }

    std::string layer_name(const tinyxml2::XMLElement* g, size_t index) const {
        if (const char* l = g->Attribute("inkscape:label")) return l;
        if (const char* id = g->Attribute("id")) return id;
        if (const char* name = g->Attribute("data-name")) return name;  // frames this tool wrote
        return "layer" + std::to_string(index);
    }

    // An invalid transform is ignored (SVG 2, 8.5): the element is drawn untransformed.
    Affine element_transform(const tinyxml2::XMLElement* e, const Affine& parent) {
        const char* t = e->Attribute("transform");
        if (!t) return parent;
        const Parsed<Affine> m = parse_svg_transform(t);
        if (m) return parent * *m;
        c_.warnings.add("svg-transform", c_.at(e).str() + ": ignoring malformed transform \"" + std::string(t) + "\" (at byte " +
                        std::to_string(m.error().offset) + ": " + m.error().message + ")");
        return parent;
    }

    void walk(const tinyxml2::XMLElement* e, const Affine& parent, Style style, Drawing& d, size_t layer, int depth = 0) {
        const std::string name = local_name(e);
        if (draws_nothing(name.c_str())) return;
        apply_style(c_, e, style);
        if (!style.display) return;
        const Affine m = element_transform(e, parent);
        if (name == "g" && depth > 0 && e->Attribute("data-id")) {
            if (style.visible) read_stroke_group(e, m, style, d.layers[layer]);
        } else if (name == "g" || name == "a" || name == "switch") {
            if (depth > 0 && is_inkscape_layer(e)) {  // a sublayer: a layer of its own, "parent/child"
                d.layers.emplace_back();
                d.layers.back().name = d.layers[layer].name + "/" + layer_name(e, d.layers.size() - 1);
                layer = d.layers.size() - 1;
            }
            for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
                walk(c, m, style, d, layer, depth + 1);
        } else if (name == "use") {
            use(e, m, style, d, layer, depth);
        } else if (style.visible) {
            draw_shape(e, name, m, style, d.layers[layer]);
        }
    }

    void draw_shape(const tinyxml2::XMLElement* e, const std::string& name, const Affine& m, const Style& st, Layer& layer) {
        std::vector<std::vector<Vec2>> polys = geometry_.shape_geometry(e, name, st, m);
        const size_t before = layer.strokes.size();
        if (!st.stroke_none) strokes_.add_strokes(e, std::move(polys), m, st, layer);
        else if (st.fill && !polys.empty()) strokes_.add_outline_strokes(e, std::move(polys), m, st, layer);
        if (layer.strokes.size() == before + 1) {
            strokes_.apply_point_widths(e, m, layer.strokes.back());
            strokes_.apply_point_visibility(e, layer.strokes.back());
        } else if (layer.strokes.size() > before + 1 && e->Attribute("data-visibility")) {
            throw input_error(c_.at(e), "data-visibility on a shape of several strokes (give each its own element)");
        }
    }

    // <g data-id> of a frame: one stroke written as runs of paths of one
    // width each, which share their end points (io/svg_writer).
    void read_stroke_group(const tinyxml2::XMLElement* g, const Affine& m, const Style& style, Layer& layer) {
        std::vector<Vec2> points;
        std::vector<double> widths;
        for (const tinyxml2::XMLElement* c = g->FirstChildElement("path"); c; c = c->NextSiblingElement("path")) {
            Style st = style;
            apply_style(c_, c, st);
            for (const std::vector<Vec2>& run : geometry_.shape_geometry(c, "path", st, m)) {
                const size_t skip = !points.empty() && !run.empty() && run.front() == points.back() ? 1 : 0;
                points.insert(points.end(), run.begin() + std::ptrdiff_t(skip), run.end());
                widths.resize(points.size(), st.stroke_width * m.mean_scale());
            }
        }
        Stroke s = strokes_.make_stroke(g, std::move(points), m, style, int(layer.strokes.size()));
        if (!(arc_length(s) > 0)) return;
        strokes_.set_checked_widths(g, s, widths);
        strokes_.apply_point_widths(g, m, s);
        strokes_.apply_point_visibility(g, s);
        layer.strokes.push_back(std::move(s));
    }

    // <use href="#id" x y>: the referenced element drawn here, translated by
    // (x, y), with the use's style inherited (a <symbol> as a group).
    void use(const tinyxml2::XMLElement* e, const Affine& m, const Style& style, Drawing& d, size_t layer, int depth) {
        const char* href = e->Attribute("href");
        if (!href) href = e->Attribute("xlink:href");
        auto target = href && href[0] == '#' ? ids_.find(href + 1) : ids_.end();
        if (target == ids_.end()) {
            c_.warnings.add("svg-use", c_.at(e).str() + ": <use> refers to no element of this file (" + (href ? href : "no href") + ")");
            return;
        }
        if (active_uses_.count(target->second) || use_depth_ >= kMaxUseDepth) {
            c_.warnings.add("svg-use", c_.at(e).str() + ": <use> of \"" + href + "\" refers to itself or nests deeper than " +
                          std::to_string(kMaxUseDepth) + "; not drawn");
            return;
        }
        if (++use_instances_ > kMaxUseInstances)
            throw input_error(c_.at(e), "more than " + std::to_string(kMaxUseInstances) + " elements drawn through <use>");
        Affine shift;
        shift.e = geometry_.length_or(e, "x", style, 0);
        shift.f = geometry_.length_or(e, "y", style, 0);
        active_uses_.insert(target->second);
        ++use_depth_;
        const tinyxml2::XMLElement* t = target->second;
        if (std::strcmp(local_name(t), "symbol") == 0) {
            Style inner = style;
            apply_style(c_, t, inner);
            for (const tinyxml2::XMLElement* c = t->FirstChildElement(); c; c = c->NextSiblingElement())
                walk(c, m * shift, inner, d, layer, depth + 1);
        } else {
            walk(t, m * shift, style, d, layer, depth + 1);
        }
        --use_depth_;
        active_uses_.erase(t);
    }

    ReadContext c_;
    ElementGeometry geometry_;
    StrokeBuilder strokes_;
    std::map<std::string, const tinyxml2::XMLElement*> ids_;
    std::set<const tinyxml2::XMLElement*> active_uses_;
    int use_depth_ = 0;
    size_t use_instances_ = 0;
};

}  // namespace

Drawing parse_drawing_svg(const std::string& text, const std::string& filename, const SvgReadOptions& options,
                          Warnings& warnings) {
    return Reader(filename, options, warnings).read(text);
}

std::string svg_review_reasons(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return "";
    const char* reasons = doc.RootElement()->Attribute("data-review-reasons");
    return reasons ? reasons : "";
}

}  // namespace ib

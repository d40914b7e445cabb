#include "io/frite_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "core/error.h"
#include "core/text.h"
#include "io/text_file.h"
#include "io/xml_error.h"

namespace ib {

namespace {

using tinyxml2::XMLElement;

// Attribute and text values of Frite elements, each checked: an error names
// the element's line.
class AttributeReader {
public:
    explicit AttributeReader(std::string file) : file_(std::move(file)) {}

    double number(const XMLElement* e, const char* name) const {
        double v = 0;
        if (e->QueryDoubleAttribute(name, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v))
            throw input_error(at(e), std::string("<") + e->Name() + "> needs a numeric attribute " + name);
        return v;
    }
    // A canvas coordinate: within ±kMaxCoordinate px, as every reader bounds them.
    double coordinate(const XMLElement* e, const char* name) const {
        const double v = number(e, name);
        if (!(std::fabs(v) <= kMaxCoordinate))
            throw input_error(at(e), std::string("<") + e->Name() + "> " + name + " is beyond ±1e7 px");
        return v;
    }
    long integer(const XMLElement* e, const char* name) const {
        const std::optional<long> v = optional_integer(e, name);
        if (!v) throw input_error(at(e), std::string("<") + e->Name() + "> needs an integer attribute " + name);
        return *v;
    }

    // An integer attribute, absent -> nullopt; one that is not an integer
    // or out of range is an error (tinyxml2 saturates 1e20 to 2^63 - 1).
    std::optional<long> optional_integer(const XMLElement* e, const char* name) const {
        const char* attribute = e->Attribute(name);
        if (!attribute) return std::nullopt;
        const std::string_view text = trim_blanks(attribute);
        long v = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
            throw input_error(at(e), std::string("<") + e->Name() + "> attribute " + name + " \"" + e->Attribute(name) +
                                         "\" is not an integer in range");
        return v;
    }

    std::vector<double> numbers(const XMLElement* e) const {
        std::vector<double> v;
        const char* t = e->GetText();
        if (!t) return v;
        std::istringstream ss(t);
        std::string tok;
        while (ss >> tok) {
            char* end = nullptr;
            const double x = std::strtod(tok.c_str(), &end);
            if (*end != '\0' || !std::isfinite(x)) throw input_error(at(e), "not a number: \"" + tok + "\"");
            v.push_back(x);
        }
        return v;
    }

private:
    FileLoc at(const XMLElement* e) const { return {file_, e->GetLineNum()}; }
    std::string file_;
};

class Reader {
public:
    Reader(const std::string& file, Warnings& w) : file_(file), warnings_(w), values_(file) {}

    FriteDocument read(const std::string& text) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            throw input_error({file_, doc.ErrorLineNum(), 0}, xml_error_text(doc));
        const XMLElement* root = doc.RootElement();
        if (!root || std::strcmp(root->Name(), "document") != 0)
            throw input_error({file_, root ? root->GetLineNum() : 1}, "not a Frite document (no <document> root)");
        const XMLElement* editor = root->FirstChildElement("editor");
        if (!editor) throw input_error({file_, root->GetLineNum()}, "Frite document has no <editor>");
        FriteDocument d;
        d.width = values_.number(editor, "width");
        d.height = values_.number(editor, "height");
        if (!(d.width > 0 && d.height > 0)) throw input_error(at(editor), "editor width and height must be positive");
        if (d.width > kMaxCanvasSize || d.height > kMaxCanvasSize) throw input_error(at(editor), "editor canvas larger than 1e6 px");
        centre_ = Vec2(d.width / 2, d.height / 2);
        for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement())
            if (std::strcmp(e->Name(), "editor") != 0) ignore(e);
        for (const XMLElement* l = editor->FirstChildElement(); l; l = l->NextSiblingElement()) {
            if (std::strcmp(l->Name(), "layer") != 0) {
                ignore(l);
                continue;
            }
            d.layers.push_back(layer(l));
        }
        if (partial_)
            warnings_.add(file_ + ": some groups hold only part of a stroke; each stroke follows the group holding most of it");
        if (invisible_)
            warnings_.add(file_ + ": " + std::to_string(invisible_) + " invisible strokes ignored");
        if (!ignored_.empty())
            warnings_.add(file_ + ": " + std::to_string(ignored_.size()) +
                          " kinds of Frite element not used by inbetween were skipped (--verbose lists them)");
        return d;
    }

private:
    FileLoc at(const XMLElement* e) const { return {file_, e->GetLineNum()}; }

    // Elements inbetween knowingly does not use: one note per kind, where
    // it first appears, and one warning line for them all.
    void ignore(const XMLElement* e) {
        if (ignored_.insert(e->Name()).second)
            warnings_.note(file_ + ":" + std::to_string(e->GetLineNum()) + ": ignoring <" + e->Name() +
                           "> (not used by inbetween)");
    }

    FriteLayer layer(const XMLElement* l) {
        FriteLayer layer;
        if (const char* n = l->Attribute("name")) layer.name = n;
        for (const XMLElement* k = l->FirstChildElement(); k; k = k->NextSiblingElement()) {
            if (std::strcmp(k->Name(), "vectorkeyframe") != 0) {
                ignore(k);
                continue;
            }
            FriteKey key = keyframe(k);
            if (!layer.keys.empty() && key.frame <= layer.keys.back().frame)
                throw input_error(at(k), "keyframe " + std::to_string(key.frame) + " does not come after keyframe " +
                                             std::to_string(layer.keys.back().frame));
            layer.keys.push_back(std::move(key));
        }
        return layer;
    }

    Spacing spacing(const XMLElement* s) {
        const XMLElement* pts = s->FirstChildElement("interp_points");
        if (!pts) return Spacing::linear();
        const std::vector<double> v = values_.numbers(pts);
        std::vector<Vec2> knots;
        for (size_t i = 0; i + 1 < v.size(); i += 2) knots.emplace_back(v[i], v[i + 1]);
        std::vector<double> slopes;
        if (const XMLElement* g = s->FirstChildElement("interp_gradients")) slopes = values_.numbers(g);
        if (slopes.size() != knots.size()) slopes.clear();
        const std::string err = check_spacing_knots(knots, slopes);
        if (!err.empty() || knots.front() != Vec2(0, 0) || std::fabs(knots.back().x - 1) > 1e-6 ||
            std::fabs(knots.back().y - 1) > 1e-6) {
            warnings_.add(at(s).str() + ": spacing curve not usable (" + (err.empty() ? "must run from (0,0) to (1,1)" : err) +
                          "); using linear timing");
            return Spacing::linear();
        }
        knots.back() = Vec2(1, 1);
        return Spacing::curve(std::move(knots), std::move(slopes));
    }

    FriteKey keyframe(const XMLElement* k) {
        FriteKey key;
        key.frame = values_.integer(k, "frame");
        if (key.frame < 0 || key.frame > 99999999)
            throw input_error(at(k), "keyframe " + std::to_string(key.frame) + ": frame numbers must be in [0, 99999999]");
        key.line = k->GetLineNum();
        for (const XMLElement* e = k->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string name = e->Name();
            if (name == "strokes") {
                for (const XMLElement* s = e->FirstChildElement("stroke"); s; s = s->NextSiblingElement("stroke"))
                    if (auto st = stroke(s); !st.points.empty()) key.strokes.push_back(std::move(st));
            } else if (name == "postgroups" || name == "pregroups") {
                auto& list = name == "postgroups" ? key.post : key.pre;
                for (const XMLElement* g = e->FirstChildElement("group"); g; g = g->NextSiblingElement("group"))
                    list.push_back(group(g));
            } else if (name == "spacing") {
                key.spacing = spacing(e);
            } else if (name == "corresp") {
                const std::vector<double> v = values_.numbers(e);
                if (v.size() % 2) throw input_error(at(e), "<corresp> needs pairs of group ids");
                for (size_t i = 0; i + 1 < v.size(); i += 2) key.correspondence[int(v[i])] = int(v[i + 1]);
            } else {
                ignore(e);
            }
        }
        for (auto* list : {&key.post, &key.pre}) resolve_shared_strokes(*list);
        return key;
    }

    // A stroke split over several groups follows the one holding most of it.
    void resolve_shared_strokes(std::vector<FriteGroup>& groups) {
        std::map<int, std::pair<int, size_t>> best;  // stroke -> (points, group index)
        for (size_t g = 0; g < groups.size(); ++g)
            for (const auto& [id, n] : groups[g].points_held) {
                auto it = best.find(id);
                if (it == best.end()) {
                    best[id] = {n, g};
                } else {
                    partial_ = true;
                    if (n > it->second.first) it->second = {n, g};
                }
            }
        for (size_t g = 0; g < groups.size(); ++g) {
            std::vector<int> kept;
            for (int id : groups[g].stroke_ids)
                if (best[id].second == g && std::find(kept.begin(), kept.end(), id) == kept.end()) kept.push_back(id);
            groups[g].stroke_ids = std::move(kept);
        }
    }

    Stroke stroke(const XMLElement* s) {
        Stroke st;
        st.id = int(values_.integer(s, "id"));
        const long size = values_.integer(s, "size");
        if (s->IntAttribute("invisible", 0) != 0) {
            ++invisible_;
            return st;
        }
        if (const char* c = s->Attribute("color")) {
            // ARGB: "ffRRGGBB".
            const unsigned long v = std::strtoul(c, nullptr, 16);
            st.color = Color{uint8_t((v >> 16) & 255), uint8_t((v >> 8) & 255), uint8_t(v & 255), uint8_t((v >> 24) & 255)};
        }
        st.thickness = s->Attribute("thickness") ? values_.number(s, "thickness") : 1.0;
        if (!(st.thickness >= 0 && st.thickness <= 1e4))
            throw input_error(at(s), "stroke " + std::to_string(st.id) + ": thickness must be in [0, 1e4] px");
        const std::vector<double> v = values_.numbers(s);
        if (v.size() != size_t(size) * 4)
            throw input_error(at(s), "stroke " + std::to_string(st.id) + " has " + std::to_string(v.size()) +
                                         " numbers for size " + std::to_string(size) + " (x y interval pressure each)");
        for (size_t i = 0; i + 3 < v.size(); i += 4) {
            if (!(std::fabs(v[i]) <= kMaxCoordinate && std::fabs(v[i + 1]) <= kMaxCoordinate))
                throw input_error(at(s), "stroke " + std::to_string(st.id) + ": coordinates beyond ±1e7 px");
            st.points.push_back(Vec2(v[i], v[i + 1]) + centre_);
            st.pressure.push_back(std::max(0.0, v[i + 3]));
        }
        if (st.points.empty()) throw input_error(at(s), "stroke " + std::to_string(st.id) + " has no points");
        return st;
    }

    FriteGroup group(const XMLElement* g) {
        FriteGroup grp;
        grp.id = int(values_.integer(g, "id"));
        if (const XMLElement* strokes = g->FirstChildElement("strokes")) {
            for (const XMLElement* s = strokes->FirstChildElement("stroke"); s; s = s->NextSiblingElement("stroke")) {
                const int id = int(values_.integer(s, "id"));
                const std::vector<double> iv = values_.numbers(s);  // point intervals: from to [from to ...]
                int held = 0;
                for (size_t i = 0; i + 1 < iv.size(); i += 2)
                    held += int(std::clamp(iv[i + 1] - iv[i] + 1, 0.0, 1e6));  // counts only: clamped, never overflows
                grp.stroke_ids.push_back(id);
                grp.points_held[id] += held;
            }
        }
        for (const XMLElement* e = g->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string name = e->Name();
            if (name == "strokes") continue;
            if (name == "lattice") {
                grp.has_lattice = lattice(e, grp.unit.lattice);
            } else if (name == "spacing") {
                grp.unit.spacing = spacing(e);
            } else {
                ignore(e);
            }
        }
        return grp;
    }

    // Frite lattices: sparse grid, quad key = row * nbCols + col; a corner's
    // quadKey_k names the quad it is corner k of, with k = 2 top-left,
    // 3 top-right, 0 bottom-right, 1 bottom-left (checked against the grid
    // positions in the shared Frite documents).
    bool lattice(const XMLElement* e, Lattice& l) {
        l.cell = values_.number(e, "cellSize");
        std::map<long, std::array<int, 4>> corners_of;  // quad key -> TL TR BR BL vertex
        for (const XMLElement* q = e->FirstChildElement("quad"); q; q = q->NextSiblingElement("quad"))
            corners_of[values_.integer(q, "key")] = {-1, -1, -1, -1};
        static const int kRole[4] = {2, 3, 0, 1};  // slot k -> position in TL TR BR BL
        for (const XMLElement* c = e->FirstChildElement("corner"); c; c = c->NextSiblingElement("corner")) {
            const int v = int(l.first.size());
            l.first.push_back(Vec2(values_.coordinate(c, "coord_REF_POS_x"), values_.coordinate(c, "coord_REF_POS_y")) + centre_);
            l.second.push_back(Vec2(values_.coordinate(c, "coord_TARGET_POS_x"), values_.coordinate(c, "coord_TARGET_POS_y")) + centre_);
            for (int k = 0; k < 4; ++k) {
                const std::string attr = "quadKey_" + std::to_string(k);
                const std::optional<long> qk = values_.optional_integer(c, attr.c_str());
                if (!qk || *qk == 2147483647) continue;  // Frite writes INT_MAX for "no quad"
                auto it = corners_of.find(*qk);
                if (it != corners_of.end()) it->second[size_t(kRole[k])] = v;
            }
        }
        for (const auto& [key, q] : corners_of) {
            if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[3] < 0) {
                warnings_.add(at(e).str() + ": lattice quad " + std::to_string(key) + " lacks corners; skipped");
                continue;
            }
            l.quads.push_back({q[0], q[1], q[2], q[3]});
        }
        for (const XMLElement* x = e->FirstChildElement(); x; x = x->NextSiblingElement()) {
            const std::string name = x->Name();
            if (name != "quad" && name != "corner" && name != "transform") ignore(x);
        }
        return !l.quads.empty();
    }

    std::string file_;
    Warnings& warnings_;
    AttributeReader values_;
    Vec2 centre_{0, 0};
    std::set<std::string> ignored_;
    bool partial_ = false;
    int invisible_ = 0;
};

}  // namespace

bool looks_like_frite(const std::string& text) {
    const size_t head = std::min<size_t>(text.size(), 512);
    const std::string start = text.substr(0, head);
    return start.find("FriteDocument") != std::string::npos || start.find("<document>") != std::string::npos;
}

FriteDocument parse_frite(const std::string& text, const std::string& filename, Warnings& warnings) {
    return Reader(filename, warnings).read(text);
}

FriteDocument read_frite(const std::string& path, Warnings& warnings) {
    return parse_frite(read_text_file(path), path, warnings);
}

}  // namespace ib

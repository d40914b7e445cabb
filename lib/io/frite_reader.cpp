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
#include "core/number_format.h"
#include "core/text.h"
#include "geom/visibility.h"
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
            const std::optional<double> x = parse_number(tok);
            if (!x || !std::isfinite(*x)) throw input_error(at(e), "not a number: \"" + tok + "\"");
            v.push_back(*x);
        }
        return v;
    }

private:
    FileLoc at(const XMLElement* e) const { return {file_, e->GetLineNum()}; }
    std::string file_;
};

// What the readers of one document share: the file, its warnings, the
// checked attribute values, the canvas centre (Frite's origin) and what was
// skipped or merged, for the summary warnings.
struct FriteContext {
    FriteContext(const std::string& f, Warnings& w) : file(f), warnings(w), values(f) {}
    FileLoc at(const XMLElement* e) const { return {file, e->GetLineNum()}; }
    // Elements inbetween knowingly does not use: one note per kind, where
    // it first appears, and one warning line for them all.
    void ignore(const XMLElement* e) {
        if (ignored.insert(e->Name()).second)
            warnings.note(file + ":" + std::to_string(e->GetLineNum()) + ": ignoring <" + e->Name() +
                          "> (not used by inbetween)");
    }

    std::string file;
    Warnings& warnings;
    AttributeReader values;
    Vec2 centre{0, 0};
    std::set<std::string> ignored;
    bool partial = false;  // a stroke split over groups
    int invisible = 0;
    size_t stale_thresholds = 0;  // <strokevisibility> entries naming no point
};

// One <vectorkeyframe>: its strokes, groups with their lattices and
// spacing, and the group correspondence to the next key.
class KeyframeReader {
public:
    explicit KeyframeReader(FriteContext& context) : c_(context) {}

    FriteKey keyframe(const XMLElement* k) {
        FriteKey key;
        std::map<PointKey, double> visibility;
        const XMLElement* trajectories = nullptr;
        key.frame = c_.values.integer(k, "frame");
        if (key.frame < 0 || key.frame > 99999999)
            throw input_error(c_.at(k), "keyframe " + std::to_string(key.frame) + ": frame numbers must be in [0, 99999999]");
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
            } else if (name == "strokevisibility") {
                visibility = thresholds(e);
            } else if (name == "trajs") {
                trajectories = e;
            } else if (name == "rigidTransform") {
                if (!identity_rigid_transform(e))
                    c_.warnings.add("frite-keyframe", c_.at(e).str() + ": keyframe " + std::to_string(key.frame) +
                                    " has a rigid transform (translation, rotation or scaling curves); it is not applied");
                c_.ignore(e);
            } else if (name == "corresp") {
                const std::vector<double> v = c_.values.numbers(e);
                if (v.size() % 2) throw input_error(c_.at(e), "<corresp> needs pairs of group ids");
                for (size_t i = 0; i + 1 < v.size(); i += 2) key.correspondence[int(v[i])] = int(v[i + 1]);
            } else {
                c_.ignore(e);
            }
        }
        for (auto* list : {&key.post, &key.pre}) resolve_shared_strokes(*list);
        apply_thresholds(visibility, key.strokes);
        if (trajectories) read_trajectories(trajectories, key.post);
        return key;
    }

private:
    using PointKey = std::pair<int, size_t>;  // stroke id, point index

    // <strokevisibility>: pairs "key τ", key = Cantor pairing of (stroke id,
    // point index), as Frite's visibility tool writes them (geom/visibility.h).
    std::map<PointKey, double> thresholds(const XMLElement* e) {
        const std::vector<double> v = c_.values.numbers(e);
        if (v.size() % 2) throw input_error(c_.at(e), "<strokevisibility> needs pairs of point key and threshold");
        std::map<PointKey, double> out;
        for (size_t i = 0; i + 1 < v.size(); i += 2) {
            const double key = v[i], tau = v[i + 1];
            if (!(key >= 0 && key <= 9007199254740992.0 && key == std::floor(key)))
                throw input_error(c_.at(e), "<strokevisibility>: point key " + format_shortest(key) + " is not an integer in range");
            const auto [stroke, point] = cantor_unpair(uint64_t(key));
            if (!(tau >= kHiddenThreshold && tau <= kMaxThreshold))
                throw input_error(c_.at(e), "<strokevisibility>: threshold " + format_shortest(tau) + " of stroke " +
                                                std::to_string(stroke) + " point " + std::to_string(point) +
                                                " is outside [-2, 1]");
            if (stroke <= uint64_t(INT32_MAX)) out[{int(stroke), size_t(point)}] = tau;
        }
        return out;
    }

    // Each stroke's thresholds, one per point (0 where none is given);
    // entries naming no point of the keyframe are left (Frite keeps those of
    // strokes since erased).
    void apply_thresholds(const std::map<PointKey, double>& visibility, std::vector<Stroke>& strokes) {
        if (visibility.empty()) return;
        size_t used = 0;
        for (Stroke& st : strokes) {
            auto it = visibility.lower_bound({st.id, 0});
            if (it == visibility.end() || it->first.first != st.id) continue;
            st.visibility.assign(st.points.size(), 0.0);
            for (; it != visibility.end() && it->first.first == st.id; ++it)
                if (it->first.second < st.points.size()) {
                    st.visibility[it->first.second] = it->second;
                    ++used;
                }
            if (!has_visibility(st)) st.visibility.clear();
        }
        c_.stale_thresholds += visibility.size() - used;
    }

    // <trajs>: each hard-constrained <traj> becomes a motion path of its
    // group's unit (warp/motion_path.h). Soft ones (hardConstraint="0") only
    // draw a curve in Frite's editor.
    void read_trajectories(const XMLElement* e, std::vector<FriteGroup>& groups) {
        std::map<long, long> parent_of;
        for (const XMLElement* tr = e->FirstChildElement("traj"); tr; tr = tr->NextSiblingElement("traj")) {
            const long id = c_.values.integer(tr, "id");
            if (const std::optional<long> parent = c_.values.optional_integer(tr, "parentId")) parent_of[id] = *parent;
            if (c_.values.optional_integer(tr, "hardConstraint").value_or(0) == 0) continue;
            const long group_id = c_.values.integer(tr, "groupID");
            auto g = std::find_if(groups.begin(), groups.end(), [&](const FriteGroup& x) { return x.id == group_id; });
            if (g == groups.end() || !g->has_lattice)
                throw input_error(c_.at(tr), "trajectory " + std::to_string(id) + ": group " + std::to_string(group_id) +
                                                 " has no lattice in this keyframe");
            g->unit.paths.push_back(motion_path(tr, id, *g));
        }
        refuse_parent_cycles(e, parent_of);
    }

    MotionPath motion_path(const XMLElement* tr, long id, const FriteGroup& g) {
        MotionPath m;
        const long quad_key = c_.values.integer(tr, "quadKey");
        const auto q = g.quad_index.find(quad_key);
        const std::string which = "trajectory " + std::to_string(id);
        if (q == g.quad_index.end())
            throw input_error(c_.at(tr), which + ": quad " + std::to_string(quad_key) + " is not in group " +
                                             std::to_string(g.id) + "'s lattice");
        m.quad = q->second;
        m.u = c_.values.number(tr, "u");
        m.v = c_.values.number(tr, "v");
        const XMLElement* b = tr->FirstChildElement("bezier2D");
        const std::vector<double> p = b ? c_.values.numbers(b) : std::vector<double>();
        if (p.size() != 8) throw input_error(c_.at(b ? b : tr), which + " needs a <bezier2D> of 4 control points");
        for (size_t i = 0; i < 4; ++i) m.bezier[i] = Vec2(p[2 * i], p[2 * i + 1]) + c_.centre;
        if (const XMLElement* o = tr->FirstChildElement("localOffset"))
            if (const XMLElement* knots = o->FirstChildElement("interp_points")) {
                const std::vector<double> k = c_.values.numbers(knots);
                for (size_t i = 0; i + 1 < k.size(); i += 2) m.offset.emplace_back(k[i], k[i + 1]);
                if (std::all_of(m.offset.begin(), m.offset.end(), [](const Vec2& x) { return x.y == 0; })) m.offset.clear();
            }
        const std::string err = check_motion_path(m, g.unit.lattice.quads.size());
        if (!err.empty()) throw input_error(c_.at(tr), which + ": " + err);
        return m;
    }

    // A trajectory's parent (whose curve it shares in Frite's editor) must
    // not lead back to it.
    void refuse_parent_cycles(const XMLElement* e, const std::map<long, long>& parent_of) {
        for (const auto& [start, first_parent] : parent_of) {
            long at = first_parent;
            for (size_t steps = 0; steps <= parent_of.size(); ++steps) {
                if (at == start)
                    throw input_error(c_.at(e), "trajectory " + std::to_string(start) + " is its own ancestor (a cycle of parents)");
                const auto next = parent_of.find(at);
                if (next == parent_of.end()) break;
                at = next->second;
            }
        }
    }

    // A keyframe's global rigid motion that moves nothing: translation and
    // rotation curves at 0, scaling curves at 1 (every shared document's).
    bool identity_rigid_transform(const XMLElement* e) const {
        auto flat = [&](const XMLElement* curve, double value) {
            const XMLElement* knots = curve ? curve->FirstChildElement("interp_points") : nullptr;
            if (!knots) return true;
            const std::vector<double> v = c_.values.numbers(knots);
            for (size_t i = 1; i < v.size(); i += 2)
                if (v[i] != value) return false;
            return true;
        };
        auto flat_xy = [&](const char* name, double value) {
            const XMLElement* pair = e->FirstChildElement(name);
            return !pair || (flat(pair->FirstChildElement("X"), value) && flat(pair->FirstChildElement("Y"), value));
        };
        return flat_xy("translation", 0.0) && flat(e->FirstChildElement("rotation"), 0.0) && flat_xy("scaling", 1.0);
    }

    // Frite's pairing of a stroke id and a point index into one key.
    static std::pair<uint64_t, uint64_t> cantor_unpair(uint64_t z) {
        uint64_t w = uint64_t((std::sqrt(8.0 * double(z) + 1) - 1) / 2);
        while (w * (w + 1) / 2 > z) --w;
        while ((w + 1) * (w + 2) / 2 <= z) ++w;
        const uint64_t y = z - w * (w + 1) / 2;
        return {w - y, y};
    }

    Spacing spacing(const XMLElement* s) {
        const XMLElement* pts = s->FirstChildElement("interp_points");
        if (!pts) return Spacing::linear();
        const std::vector<double> v = c_.values.numbers(pts);
        std::vector<Vec2> knots;
        for (size_t i = 0; i + 1 < v.size(); i += 2) knots.emplace_back(v[i], v[i + 1]);
        std::vector<double> slopes;
        if (const XMLElement* g = s->FirstChildElement("interp_gradients")) slopes = c_.values.numbers(g);
        if (slopes.size() != knots.size()) slopes.clear();
        const std::string err = check_spacing_knots(knots, slopes);
        if (!err.empty() || knots.front() != Vec2(0, 0) || std::fabs(knots.back().x - 1) > 1e-6 ||
            std::fabs(knots.back().y - 1) > 1e-6) {
            c_.warnings.add("frite-spacing", c_.at(s).str() + ": spacing curve not usable (" + (err.empty() ? "must run from (0,0) to (1,1)" : err) +
                          "); using linear timing");
            return Spacing::linear();
        }
        knots.back() = Vec2(1, 1);
        return Spacing::curve(std::move(knots), std::move(slopes));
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
                    c_.partial = true;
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
        st.id = int(c_.values.integer(s, "id"));
        const long size = c_.values.integer(s, "size");
        if (s->IntAttribute("invisible", 0) != 0) {
            ++c_.invisible;
            return st;
        }
        if (const char* c = s->Attribute("color")) {
            // ARGB: "ffRRGGBB".
            const unsigned long v = std::strtoul(c, nullptr, 16);
            st.color = Color{uint8_t((v >> 16) & 255), uint8_t((v >> 8) & 255), uint8_t(v & 255), uint8_t((v >> 24) & 255)};
        }
        st.thickness = s->Attribute("thickness") ? c_.values.number(s, "thickness") : 1.0;
        if (!(st.thickness >= 0 && st.thickness <= 1e4))
            throw input_error(c_.at(s), "stroke " + std::to_string(st.id) + ": thickness must be in [0, 1e4] px");
        const std::vector<double> v = c_.values.numbers(s);
        if (v.size() != size_t(size) * 4)
            throw input_error(c_.at(s), "stroke " + std::to_string(st.id) + " has " + std::to_string(v.size()) +
                                         " numbers for size " + std::to_string(size) + " (x y interval pressure each)");
        for (size_t i = 0; i + 3 < v.size(); i += 4) {
            if (!(std::fabs(v[i]) <= kMaxCoordinate && std::fabs(v[i + 1]) <= kMaxCoordinate))
                throw input_error(c_.at(s), "stroke " + std::to_string(st.id) + ": coordinates beyond ±1e7 px");
            st.points.push_back(Vec2(v[i], v[i + 1]) + c_.centre);
            st.pressure.push_back(std::max(0.0, v[i + 3]));
        }
        if (st.points.empty()) throw input_error(c_.at(s), "stroke " + std::to_string(st.id) + " has no points");
        return st;
    }

    FriteGroup group(const XMLElement* g) {
        FriteGroup grp;
        grp.id = int(c_.values.integer(g, "id"));
        if (const XMLElement* strokes = g->FirstChildElement("strokes")) {
            for (const XMLElement* s = strokes->FirstChildElement("stroke"); s; s = s->NextSiblingElement("stroke")) {
                const int id = int(c_.values.integer(s, "id"));
                const std::vector<double> iv = c_.values.numbers(s);  // point intervals: from to [from to ...]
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
                grp.has_lattice = lattice(e, grp.unit.lattice, grp.quad_index);
            } else if (name == "spacing") {
                grp.unit.spacing = spacing(e);
            } else {
                c_.ignore(e);
            }
        }
        return grp;
    }

    // Frite lattices: sparse grid, quad key = row * nbCols + col; a corner's
    // quadKey_k names the quad it is corner k of, with k = 2 top-left,
    // 3 top-right, 0 bottom-right, 1 bottom-left (checked against the grid
    // positions in the shared Frite documents).
    bool lattice(const XMLElement* e, Lattice& l, std::map<long, int>& quad_index) {
        l.cell = c_.values.number(e, "cellSize");
        std::map<long, std::array<int, 4>> corners_of;  // quad key -> TL TR BR BL vertex
        for (const XMLElement* q = e->FirstChildElement("quad"); q; q = q->NextSiblingElement("quad"))
            corners_of[c_.values.integer(q, "key")] = {-1, -1, -1, -1};
        static const int kRole[4] = {2, 3, 0, 1};  // slot k -> position in TL TR BR BL
        for (const XMLElement* c = e->FirstChildElement("corner"); c; c = c->NextSiblingElement("corner")) {
            const int v = int(l.first.size());
            l.first.push_back(Vec2(c_.values.coordinate(c, "coord_REF_POS_x"), c_.values.coordinate(c, "coord_REF_POS_y")) + c_.centre);
            l.second.push_back(Vec2(c_.values.coordinate(c, "coord_TARGET_POS_x"), c_.values.coordinate(c, "coord_TARGET_POS_y")) + c_.centre);
            for (int k = 0; k < 4; ++k) {
                const std::string attr = "quadKey_" + std::to_string(k);
                const std::optional<long> qk = c_.values.optional_integer(c, attr.c_str());
                if (!qk || *qk == 2147483647) continue;  // Frite writes INT_MAX for "no quad"
                auto it = corners_of.find(*qk);
                if (it != corners_of.end()) it->second[size_t(kRole[k])] = v;
            }
        }
        for (const auto& [key, q] : corners_of) {
            if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[3] < 0) {
                c_.warnings.add("frite-quad", c_.at(e).str() + ": lattice quad " + std::to_string(key) + " lacks corners; skipped");
                continue;
            }
            quad_index[key] = int(l.quads.size());
            l.quads.push_back({q[0], q[1], q[2], q[3]});
        }
        for (const XMLElement* x = e->FirstChildElement(); x; x = x->NextSiblingElement()) {
            const std::string name = x->Name();
            if (name != "quad" && name != "corner" && name != "transform") c_.ignore(x);
        }
        return !l.quads.empty();
    }

    FriteContext& c_;
};

// The document: the editor's canvas and its layers of keyframes.
class Reader {
public:
    Reader(const std::string& file, Warnings& w) : c_(file, w) {}

    FriteDocument read(const std::string& text) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
            throw input_error({c_.file, doc.ErrorLineNum(), 0}, xml_error_text(doc));
        const XMLElement* root = doc.RootElement();
        if (!root || std::strcmp(root->Name(), "document") != 0)
            throw input_error({c_.file, root ? root->GetLineNum() : 1}, "not a Frite document (no <document> root)");
        const XMLElement* editor = root->FirstChildElement("editor");
        if (!editor) throw input_error({c_.file, root->GetLineNum()}, "Frite document has no <editor>");
        FriteDocument d;
        d.width = c_.values.number(editor, "width");
        d.height = c_.values.number(editor, "height");
        if (!(d.width > 0 && d.height > 0)) throw input_error(c_.at(editor), "editor width and height must be positive");
        if (d.width > kMaxCanvasSize || d.height > kMaxCanvasSize) throw input_error(c_.at(editor), "editor canvas larger than 1e6 px");
        c_.centre = Vec2(d.width / 2, d.height / 2);
        for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement())
            if (std::strcmp(e->Name(), "editor") != 0) c_.ignore(e);
        for (const XMLElement* l = editor->FirstChildElement(); l; l = l->NextSiblingElement()) {
            if (std::strcmp(l->Name(), "layer") != 0) {
                c_.ignore(l);
                continue;
            }
            d.layers.push_back(layer(l));
        }
        if (c_.partial)
            c_.warnings.add("frite-groups", c_.file + ": some groups hold only part of a stroke; each stroke follows the group holding most of it");
        if (c_.stale_thresholds)
            c_.warnings.note(c_.file + ": " + std::to_string(c_.stale_thresholds) +
                             " visibility thresholds name points no stroke of their keyframe has (left out)");
        if (c_.invisible)
            c_.warnings.add("frite-invisible", c_.file + ": " + std::to_string(c_.invisible) + " invisible strokes ignored");
        if (!c_.ignored.empty())
            c_.warnings.add("frite-ignored", c_.file + ": " + std::to_string(c_.ignored.size()) +
                          " kinds of Frite element not used by inbetween were skipped (--verbose lists them)");
        return d;
    }

private:
    FriteLayer layer(const XMLElement* l) {
        FriteLayer layer;
        if (const char* n = l->Attribute("name")) layer.name = n;
        for (const XMLElement* k = l->FirstChildElement(); k; k = k->NextSiblingElement()) {
            if (std::strcmp(k->Name(), "vectorkeyframe") != 0) {
                c_.ignore(k);
                continue;
            }
            FriteKey key = KeyframeReader(c_).keyframe(k);
            if (!layer.keys.empty() && key.frame <= layer.keys.back().frame)
                throw input_error(c_.at(k), "keyframe " + std::to_string(key.frame) + " does not come after keyframe " +
                                             std::to_string(layer.keys.back().frame));
            layer.keys.push_back(std::move(key));
        }
        return layer;
    }

    FriteContext c_;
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

#include "io/warp_json.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/number_format.h"
#include "io/text_file.h"

namespace ib {

static std::vector<Vec2> read_points(const JsonValue& v) {
    std::vector<Vec2> pts;
    for (size_t i = 0; i < v.array_size(); ++i) {
        const JsonValue p = v.at(i);
        if (p.array_size() != 2) p.fail("expected a point [x, y]");
        // Beyond ±1e7 px a lattice is no registration (and its ARAP system cannot be factored).
        pts.emplace_back(p.at(0).number_in(-kMaxCoordinate, kMaxCoordinate), p.at(1).number_in(-kMaxCoordinate, kMaxCoordinate));
    }
    return pts;
}

Spacing parse_spacing(const JsonValue& v) {
    if (v.is_string()) {
        auto s = spacing_from_name(v.string());
        if (!s) v.fail("unknown timing \"" + v.string() + "\" (expected linear, ease-in, ease-out, ease-in-out or a curve)");
        return *s;
    }
    JsonObject o(v);
    const JsonValue k = o.get("knots");
    std::vector<Vec2> knots = read_points(k);
    std::vector<double> slopes;
    if (o.has("slopes")) {
        const JsonValue s = o.get("slopes");
        for (size_t i = 0; i < s.array_size(); ++i) slopes.push_back(s.at(i).number());
    }
    o.finish();
    const std::string err = check_spacing_knots(knots, slopes);
    if (!err.empty()) k.fail(err);
    if (knots.front() != Vec2(0, 0) || knots.back() != Vec2(1, 1)) k.fail("knots must run from [0, 0] to [1, 1]");
    return Spacing::curve(std::move(knots), std::move(slopes));
}

std::string spacing_json(const Spacing& s) {
    if (s.kind() != Spacing::Kind::Curve) return "\"" + s.name() + "\"";
    std::string o = "{\"knots\": [";
    for (size_t i = 0; i < s.knots().size(); ++i)
        o += (i ? ", [" : "[") + format_shortest(s.knots()[i].x) + ", " + format_shortest(s.knots()[i].y) + "]";
    o += "], \"slopes\": [";
    for (size_t i = 0; i < s.slopes().size(); ++i) o += (i ? ", " : "") + format_shortest(s.slopes()[i]);
    return o + "]}";
}

// [[x, y], ...] of a vector or array of points.
template <class Points>
static std::string points_json(const Points& pts) {
    std::string s = "[";
    for (size_t i = 0; i < pts.size(); ++i)
        s += (i ? ", [" : "[") + format_shortest(pts[i].x) + ", " + format_shortest(pts[i].y) + "]";
    return s + "]";
}

// A unit's "paths": lattice points that follow curves (warp/motion_path.h).
static std::vector<MotionPath> read_paths(const JsonValue& v, size_t quads) {
    std::vector<MotionPath> paths;
    for (size_t i = 0; i < v.array_size(); ++i) {
        JsonObject o(v.at(i));
        MotionPath m;
        m.quad = int(o.get("quad").integer_in(0, long(quads) - 1));
        m.u = o.get("u").number_in(0, 1);
        m.v = o.get("v").number_in(0, 1);
        const JsonValue b = o.get("bezier");
        const std::vector<Vec2> control = read_points(b);
        if (control.size() != 4) b.fail("expected 4 control points");
        std::copy(control.begin(), control.end(), m.bezier.begin());
        if (o.has("offset")) m.offset = read_points(o.get("offset"));
        const std::string problem = check_motion_path(m, quads);
        if (!problem.empty()) v.at(i).fail(problem);
        o.finish();
        paths.push_back(std::move(m));
    }
    return paths;
}

static std::string paths_json(const std::vector<MotionPath>& paths) {
    std::string s = "[";
    for (size_t i = 0; i < paths.size(); ++i) {
        const MotionPath& m = paths[i];
        s += i ? ",\n       {" : "\n       {";
        s += "\"quad\": " + std::to_string(m.quad) + ", \"u\": " + format_shortest(m.u) + ", \"v\": " + format_shortest(m.v) +
             ", \"bezier\": " + points_json(m.bezier);
        if (!m.offset.empty()) s += ", \"offset\": " + points_json(m.offset);
        s += "}";
    }
    return s + "]";
}

static std::vector<int> read_ids(const JsonValue& v) {
    std::vector<int> ids;
    for (size_t i = 0; i < v.array_size(); ++i) ids.push_back(int(v.at(i).integer()));
    return ids;
}

static std::string ids_json(const std::vector<int>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
    return s + "]";
}

namespace {

// Why a quad of `v` cannot carry strokes (empty when it can): a vertex used
// twice, edges that cross (a bow-tie), no area, or turned over.
std::string quad_problem(const std::vector<Vec2>& v, const Quad& q, double cell) {
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = i + 1; j < 4; ++j)
            if (q[i] == q[j]) return "uses vertex " + std::to_string(q[i]) + " twice";
    if (quad_is_bowtie(v, q)) return "is a bow-tie (its edges cross)";
    const double area = 0.5 * quad_twice_area(v, q);
    if (std::fabs(area) <= 1e-6 * cell * cell) return "has no area";
    if (area < 0) return "is turned over (expected top-left, top-right, bottom-right, bottom-left, y down)";
    return "";
}

// A unit's quads, each refused where it cannot carry strokes on the first
// key (the grid strokes are embedded in).
std::vector<Quad> read_quads(const JsonValue& quads, const Lattice& l) {
    std::vector<Quad> out;
    for (size_t i = 0; i < quads.array_size(); ++i) {
        const JsonValue q = quads.at(i);
        if (q.array_size() != 4) q.fail("expected 4 vertex indices (top-left, top-right, bottom-right, bottom-left)");
        Quad quad;
        for (size_t k = 0; k < 4; ++k) quad[k] = int(q.at(k).integer_in(0, long(l.first.size()) - 1));
        const std::string problem = quad_problem(l.first, quad, l.cell);
        if (!problem.empty()) q.fail("on the first key " + problem);
        out.push_back(quad);
    }
    if (out.empty()) quads.fail("a unit needs at least one quad");
    return out;
}

// "folds": quads declared folded on the second key, each one folded there.
std::vector<int> read_folds(const JsonValue& v, const Lattice& l) {
    std::vector<int> folds;
    for (size_t i = 0; i < v.array_size(); ++i) {
        const int q = int(v.at(i).integer_in(0, long(l.quads.size()) - 1));
        if (!quad_is_folded(l.second, l.quads[size_t(q)], l.cell))
            v.at(i).fail("quad " + std::to_string(q) + " is not folded on the second key (list only quads that are)");
        folds.push_back(q);
    }
    return folds;
}

// The second key is the first's deformation: a quad folded there tangles
// every stroke that lands in it. A fold the unit declares is read (and
// noted in `declared`, for a warning); any other is refused at its quad.
void check_second_key_folds(const JsonValue& quads, const Lattice& l, const std::vector<int>& folds,
                            std::vector<std::string>& declared) {
    for (size_t i = 0; i < l.quads.size(); ++i) {
        const std::string problem = quad_problem(l.second, l.quads[i], l.cell);
        if (problem.empty()) continue;
        const JsonValue q = quads.at(i);
        if (std::find(folds.begin(), folds.end(), int(i)) == folds.end())
            q.fail("on the second key " + problem +
                   "; strokes that land there would tangle (unfold it, or list it in the unit's \"folds\")");
        declared.push_back(q.loc().str() + ": quad " + std::to_string(i) + " on the second key " + problem +
                           "; strokes that land there tangle");
    }
}

}  // namespace

LatticeFile parse_lattice_json(const std::string& text, const std::string& filename) {
    const nlohmann::json j = parse_json(text, filename);
    JsonObject root(JsonValue(j, filename));
    root.expect_format("inbetween-lattice", 1);
    LatticeFile file;
    std::vector<LatticeUnitFile>& out = file.units;
    if (root.has("still_first_strokes")) file.still_strokes[0] = read_ids(root.get("still_first_strokes"));
    if (root.has("still_second_strokes")) file.still_strokes[1] = read_ids(root.get("still_second_strokes"));
    const JsonValue units = root.get("units");
    // An empty list would register nothing: the run would go ahead unregistered, silently.
    if (units.array_size() == 0) units.fail("has no units (a lattice file needs at least one lattice)");
    for (size_t u = 0; u < units.array_size(); ++u) {
        JsonObject o(units.at(u));
        LatticeUnitFile f;
        Lattice& l = f.unit.lattice;
        l.cell = o.has("cell") ? o.get("cell").number_in(1e-3, 1e6) : 32.0;
        if (o.has("first_strokes")) f.first_strokes = read_ids(o.get("first_strokes"));
        if (o.has("second_strokes")) f.second_strokes = read_ids(o.get("second_strokes"));
        const JsonValue first = o.get("first"), second = o.get("second");
        l.first = read_points(first);
        l.second = read_points(second);
        if (l.second.size() != l.first.size())
            second.fail("has " + std::to_string(l.second.size()) + " vertices, \"first\" has " +
                        std::to_string(l.first.size()) + " (same topology on both keys)");
        const JsonValue quads = o.get("quads");
        l.quads = read_quads(quads, l);
        if (o.has("folds")) f.folds = read_folds(o.get("folds"), l);
        check_second_key_folds(quads, l, f.folds, file.second_key_folds);
        if (o.has("paths")) f.unit.paths = read_paths(o.get("paths"), l.quads.size());
        if (o.has("spacing")) f.unit.spacing = parse_spacing(o.get("spacing"));
        o.finish();
        out.push_back(std::move(f));
    }
    root.finish();
    return file;
}

LatticeFile read_lattice_file(const std::string& path) { return parse_lattice_json(read_text_file(path), path); }

std::string write_lattice_json(const LatticeFile& file) {
    const std::vector<LatticeUnitFile>& units = file.units;
    std::string o = "{\n  \"format\": \"inbetween-lattice\",\n  \"version\": 1,\n";
    if (!file.still_strokes[0].empty()) o += "  \"still_first_strokes\": " + ids_json(file.still_strokes[0]) + ",\n";
    if (!file.still_strokes[1].empty()) o += "  \"still_second_strokes\": " + ids_json(file.still_strokes[1]) + ",\n";
    o += "  \"units\": [";
    for (size_t u = 0; u < units.size(); ++u) {
        const LatticeUnitFile& f = units[u];
        const Lattice& l = f.unit.lattice;
        o += u ? ",\n    {" : "\n    {";
        o += "\"cell\": " + format_shortest(l.cell);
        if (!f.first_strokes.empty()) o += ", \"first_strokes\": " + ids_json(f.first_strokes);
        if (!f.second_strokes.empty()) o += ", \"second_strokes\": " + ids_json(f.second_strokes);
        o += ", \"spacing\": " + spacing_json(f.unit.spacing);
        o += ",\n     \"quads\": [";
        for (size_t i = 0; i < l.quads.size(); ++i) {
            const Quad& q = l.quads[i];
            o += (i ? ", [" : "[") + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
                 ", " + std::to_string(q[3]) + "]";
        }
        o += "],\n     \"first\": " + points_json(l.first) + ",\n     \"second\": " + points_json(l.second);
        if (!f.folds.empty()) o += ",\n     \"folds\": " + ids_json(f.folds);
        if (!f.unit.paths.empty()) o += ",\n     \"paths\": " + paths_json(f.unit.paths);
        o += "}";
    }
    o += units.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return o;
}

}  // namespace ib

// roughgen: a small deterministic generator of rough key drawings for the
// samples: sketchy strokes jittered and overlapping along a base curve, with
// varying pressure. Same arguments, same file.
//
//   roughgen OUT.json --canvas 800x600 --layer "shape=blob,cx=400,cy=300,r=150,len=90,seed=3" [--layer ...]
//
// Layer spec keys (all optional):
//   name           layer name
//   shape          circle | blob | wave | line | spiral (default blob)
//   shape_seed     seed of the blob's harmonics (default 1)
//   cx, cy, r      centre and size in px
//   rot            rotation of the shape, degrees;  sx, sy: scale factors
//   bend           wave/line: amplitude of the bend, px
//   len            mean stroke length, px (default 80);  len_jitter in [0,1] (default 0.4)
//   coverage       total stroke length / curve length (default 2.5)
//   offset         std of each stroke's normal offset from the curve, px (default 3)
//   wobble         amplitude of a stroke's low-frequency wobble, px (default 1.5)
//   tilt           std of a stroke's angle away from the curve, degrees (default 3)
//   thickness      base width px (default 2);  thickness_grad: d(width)/d(y/r) (default 0)
//   thickness_gradx  d(width)/d(x/r) (default 0)
//   seed           seed of the strokes (default 1)
//   count          number of strokes (default: coverage * curve length / len)
// Layers with the same name are merged into one layer (several shapes).
//
// With --curve FILE, also writes the base curves themselves (one stroke per
// --layer spec, in its layer): the true curves that the rough strokes
// sketch, for measuring how far a frame's ink lies from them.
//
// With --lattice FILE --move "rot=A,scale=S,dx=X,dy=Y,px=PX,py=PY", also
// writes a lattice (docs/formats.md) covering the drawing, whose second
// configuration is the first rotated by A degrees and scaled by S about
// (PX, PY), then moved by (X, Y): the registration onto a key drawn with the
// shape so transformed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/rng.h"
#include "io/atomic_file.h"
#include "io/drawing_json.h"
#include "io/warp_json.h"
#include "warp/lattice.h"

namespace {

using ib::Vec2;

struct Spec {
    std::map<std::string, std::string> kv;
    double num(const std::string& k, double fallback) const {
        auto it = kv.find(k);
        if (it == kv.end()) return fallback;
        size_t used = 0;
        const double v = std::stod(it->second, &used);
        if (used != it->second.size()) throw std::invalid_argument(k + "=" + it->second);
        return v;
    }
    std::string str(const std::string& k, const std::string& fallback) const {
        auto it = kv.find(k);
        return it == kv.end() ? fallback : it->second;
    }
};

Spec parse_spec(const std::string& s) {
    Spec spec;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const size_t eq = item.find('=');
        if (eq == std::string::npos) throw std::invalid_argument("expected key=value, got \"" + item + "\"");
        spec.kv[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return spec;
}

// The base curve, densely sampled (about 1 px apart).
std::vector<Vec2> base_curve(const Spec& spec, bool& closed) {
    const std::string shape = spec.str("shape", "blob");
    const double cx = spec.num("cx", 400), cy = spec.num("cy", 300), r = spec.num("r", 150);
    const double rot = spec.num("rot", 0) * M_PI / 180, sx = spec.num("sx", 1), sy = spec.num("sy", 1);
    const double bend = spec.num("bend", 0.15 * r);
    ib::Rng shape_rng(ib::hash_key({uint64_t(spec.num("shape_seed", 1)), 0x73686170u}));
    double amp[4], phase[4];
    for (int k = 0; k < 4; ++k) {
        amp[k] = shape_rng.uniform(0.02, 0.12) / (1 + 0.5 * k);
        phase[k] = shape_rng.uniform(0, 2 * M_PI);
    }
    std::vector<Vec2> local;
    const int n = int(std::ceil(2 * M_PI * r * std::max(sx, sy))) + 8;
    closed = shape == "circle" || shape == "blob";
    for (int i = 0; i <= n; ++i) {
        const double u = double(i) / n;
        Vec2 p;
        if (shape == "circle") {
            p = r * Vec2(std::cos(2 * M_PI * u), std::sin(2 * M_PI * u));
        } else if (shape == "blob") {
            double rr = 1;
            for (int k = 0; k < 4; ++k) rr += amp[k] * std::cos((k + 2) * 2 * M_PI * u + phase[k]);
            p = r * rr * Vec2(std::cos(2 * M_PI * u), std::sin(2 * M_PI * u));
        } else if (shape == "wave") {
            p = Vec2((2 * u - 1) * r, bend * std::sin(2 * M_PI * 1.5 * u));
        } else if (shape == "line") {
            p = Vec2((2 * u - 1) * r, bend * (1 - (2 * u - 1) * (2 * u - 1)));
        } else if (shape == "spiral") {
            const double a = 4 * M_PI * u;
            p = r * (0.25 + 0.75 * u) * Vec2(std::cos(a), std::sin(a));
        } else {
            throw std::invalid_argument("unknown shape \"" + shape + "\"");
        }
        p = Vec2(p.x * sx, p.y * sy);
        local.push_back(Vec2(cx + std::cos(rot) * p.x - std::sin(rot) * p.y, cy + std::sin(rot) * p.x + std::cos(rot) * p.y));
    }
    return local;
}

ib::Layer make_layer(const Spec& spec) {
    bool closed = false;
    const std::vector<Vec2> curve = base_curve(spec, closed);
    std::vector<double> s(curve.size(), 0.0);
    for (size_t i = 1; i < curve.size(); ++i) s[i] = s[i - 1] + std::hypot(curve[i].x - curve[i - 1].x, curve[i].y - curve[i - 1].y);
    const double total = s.back();
    auto at = [&](double arc, Vec2& tangent) {
        if (closed) arc = std::fmod(std::fmod(arc, total) + total, total);
        else arc = std::clamp(arc, 0.0, total);
        size_t i = size_t(std::upper_bound(s.begin(), s.end(), arc) - s.begin());
        i = std::clamp<size_t>(i, 1, curve.size() - 1);
        const double a = (arc - s[i - 1]) / std::max(1e-12, s[i] - s[i - 1]);
        const Vec2 d = curve[i] - curve[i - 1];
        tangent = d / std::max(1e-12, std::hypot(d.x, d.y));
        return curve[i - 1] + a * d;
    };
    const double len = spec.num("len", 80), len_jitter = spec.num("len_jitter", 0.4);
    const double coverage = spec.num("coverage", 2.5), offset = spec.num("offset", 3), wobble = spec.num("wobble", 1.5);
    const double tilt = spec.num("tilt", 3) * M_PI / 180;
    const double thickness = spec.num("thickness", 2), grad = spec.num("thickness_grad", 0);
    const double gradx = spec.num("thickness_gradx", 0);
    const double cx = spec.num("cx", 400), cy = spec.num("cy", 300), r = spec.num("r", 150);
    ib::Rng rng(ib::hash_key({uint64_t(spec.num("seed", 1)), 0x7374726bu}));

    ib::Layer layer;
    layer.name = spec.str("name", "");
    // Stroke starts are stratified along the curve (jittered), so coverage is
    // even without being regular.
    const int count = spec.kv.count("count") ? int(spec.num("count", 1))
                                             : std::max(1, int(std::ceil(coverage * total / len)));
    for (int k = 0; k < count; ++k) {
        const double L = std::max(8.0, len * (1 + len_jitter * rng.uniform(-1, 1)));
        const double slot = (k + rng.uniform()) / count;
        const double start = closed ? slot * total : -0.1 * L + slot * (total - 0.8 * L);
        const double off = offset * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5) * 2;
        const double ang = tilt * (rng.uniform() + rng.uniform() - 1) * 1.7;
        const double wob_phase = rng.uniform(0, 2 * M_PI), wob_freq = rng.uniform(0.5, 1.5);
        const double peak = rng.uniform(0.6, 1.0);
        ib::Stroke st;
        st.id = int(layer.strokes.size());
        const int n = std::max(3, int(std::ceil(L / 4.0)) + 1);  // about 4 px apart, like Frite's strokes
        Vec2 t0;
        const Vec2 mid = at(start + L / 2, t0);
        for (int i = 0; i < n; ++i) {
            const double u = double(i) / (n - 1);
            Vec2 t;
            Vec2 p = at(start + u * L, t);
            const Vec2 normal(-t.y, t.x);
            p += normal * (off + wobble * std::sin(2 * M_PI * wob_freq * u + wob_phase));
            // Tilt about the stroke's middle.
            const Vec2 d = p - mid;
            p = mid + Vec2(std::cos(ang) * d.x - std::sin(ang) * d.y, std::sin(ang) * d.x + std::cos(ang) * d.y);
            st.points.push_back(p);
            // Pressure: rises and falls along the stroke.
            st.pressure.push_back(std::clamp(peak * (0.25 + 0.75 * std::pow(std::sin(M_PI * u), 0.6)), 0.05, 1.0));
        }
        st.thickness = std::max(0.2, thickness + grad * (mid.y - cy) / r + gradx * (mid.x - cx) / r);
        layer.strokes.push_back(std::move(st));
    }
    return layer;
}

// The base curve of each layer spec, as one stroke in a layer of the spec's name.
ib::Drawing base_curves(const ib::Drawing& canvas, const std::vector<std::string>& layers) {
    ib::Drawing d;
    d.width = canvas.width;
    d.height = canvas.height;
    for (const std::string& l : layers) {
        const Spec spec = parse_spec(l);
        const std::string name = spec.str("name", "");
        auto same = std::find_if(d.layers.begin(), d.layers.end(), [&](const ib::Layer& x) { return x.name == name; });
        if (same == d.layers.end()) {
            d.layers.push_back({name, {}});
            same = d.layers.end() - 1;
        }
        bool closed = false;
        ib::Stroke st;
        st.id = int(same->strokes.size());
        st.points = base_curve(spec, closed);
        st.thickness = 1;
        same->strokes.push_back(std::move(st));
    }
    return d;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"roughgen: deterministic rough key drawings for the samples", "roughgen"};
    std::string out, canvas = "800x600";
    std::vector<std::string> layers;
    app.add_option("output", out, "Output drawing (.json)")->required();
    app.add_option("--canvas", canvas, "Canvas WxH in px");
    app.add_option("--layer", layers, "Layer spec key=value,... (see the source header)")->required();
    std::string lattice_out, move = "rot=0";
    double cell = 32;
    app.add_option("--lattice", lattice_out, "Also write a lattice covering the drawing");
    app.add_option("--move", move, "Motion of the lattice's second configuration");
    app.add_option("--cell", cell, "Lattice cell size, px");
    std::string curve_out;
    app.add_option("--curve", curve_out, "Also write the base curves (the truth the strokes sketch)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        ib::Drawing d;
        if (std::sscanf(canvas.c_str(), "%lfx%lf", &d.width, &d.height) != 2 || d.width <= 0 || d.height <= 0)
            throw std::invalid_argument("--canvas: expected WxH");
        for (const std::string& l : layers) {
            ib::Layer layer = make_layer(parse_spec(l));
            auto same = std::find_if(d.layers.begin(), d.layers.end(), [&](const ib::Layer& x) { return x.name == layer.name; });
            if (same == d.layers.end()) {
                d.layers.push_back(std::move(layer));
                continue;
            }
            for (ib::Stroke& st : layer.strokes) {
                st.id = int(same->strokes.size());
                same->strokes.push_back(std::move(st));
            }
        }
        ib::write_file_atomic(out, ib::drawing_to_json(d));
        if (!curve_out.empty()) ib::write_file_atomic(curve_out, ib::drawing_to_json(base_curves(d, layers)));
        if (!lattice_out.empty()) {
            const Spec m = parse_spec(move);
            const Spec first = parse_spec(layers.front());
            const double a = m.num("rot", 0) * M_PI / 180, sc = m.num("scale", 1);
            const Vec2 pivot(m.num("px", first.num("cx", 400)), m.num("py", first.num("cy", 300)));
            const Vec2 shift(m.num("dx", 0), m.num("dy", 0));
            std::vector<Vec2> pts;
            for (const ib::Layer& l : d.layers)
                for (const ib::Stroke& st : l.strokes) pts.insert(pts.end(), st.points.begin(), st.points.end());
            ib::LatticeFile file;
            ib::LatticeUnitFile unit;
            unit.unit.lattice = ib::covering_lattice(pts, cell, 1);
            for (Vec2& v : unit.unit.lattice.second) {
                const Vec2 q = (v - pivot) * sc;
                v = pivot + Vec2(std::cos(a) * q.x - std::sin(a) * q.y, std::sin(a) * q.x + std::cos(a) * q.y) + shift;
            }
            file.units.push_back(unit);
            ib::write_file_atomic(lattice_out, ib::write_lattice_json(file));
        }
    } catch (const std::exception& e) {
        std::cerr << "roughgen: " << e.what() << "\n";
        return 2;
    }
    return 0;
}

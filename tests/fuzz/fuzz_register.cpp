// libFuzzer target: what `inbetween register` reads and fits (app/limits,
// app/auto_register, warp/registration). The input is two key drawings,
// sections split by a line "===", each .scap when it starts with '#', else
// JSON. Within limits small enough for a fuzzer (as a user's --limit would
// set them), the fit must end, and its lattice and residuals must be finite,
// within the quad limit and read back from the lattice file as written.
#include "app/auto_register.h"
#include "app/limits.h"
#include "app/scene.h"
#include "fuzz_check.h"
#include "fuzz_sections.h"
#include "io/drawing_json.h"
#include "io/scap.h"
#include "io/warp_json.h"

namespace {

ib::Drawing parse_key(const std::string& text, ib::Warnings& warnings) {
    if (!text.empty() && text[0] == '#') return ib::parse_drawing_scap(text, "key.scap", warnings);
    return ib::parse_drawing_json(text, "key.json");
}

bool finite(const ib::RegistrationFit& f) {
    return std::isfinite(f.mean) && std::isfinite(f.p95) && std::isfinite(f.forward) && std::isfinite(f.backward);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::vector<std::string> keys = fuzz::sections(std::string(reinterpret_cast<const char*>(data), size), 2);
    if (keys.size() != 2) return 0;
    ResourceLimits limits;
    limits.points_per_stroke = 2000;
    limits.strokes_per_key = 200;
    limits.lattice_quads = 400;
    LayerTrack track;
    track.keys.resize(2);
    track.intervals.resize(1);
    Warnings warnings;
    Registration r;
    try {
        for (size_t k = 0; k < 2; ++k) {
            const Drawing d = parse_key(keys[k], warnings);
            if (d.layers.size() != 1) return 0;  // `register` asks for --layer
            track.keys[k].strokes = d.layers[0].strokes;
            check_key_limits(track.keys[k].strokes, "key", "", 4.0, 0, limits);
        }
        r = register_layer_interval(track, 0, 32, limits.lattice_quads);
    } catch (const Error&) {
        return 0;
    }
    fuzz::require(r.lattice.quads.size() <= size_t(limits.lattice_quads), "lattice over the quad limit");
    fuzz::require(r.lattice.first.size() == r.lattice.second.size(), "configurations differ in size");
    for (size_t v = 0; v < r.lattice.first.size(); ++v)
        fuzz::require(std::isfinite(r.lattice.first[v].x) && std::isfinite(r.lattice.first[v].y) &&
                          std::isfinite(r.lattice.second[v].x) && std::isfinite(r.lattice.second[v].y),
                      "non-finite lattice vertex");
    fuzz::require(finite(r.fit) && finite(r.identity_fit) && finite(r.stiff_fit), "non-finite residual");
    if (r.lattice.quads.empty()) return 0;
    LatticeFile file;
    file.units.push_back({LatticeUnit{r.lattice, Spacing::linear(), {}}, {}, {}, {}});
    const std::string text = write_lattice_json(file);
    try {
        const LatticeFile back = parse_lattice_json(text, "lattice.json");
        fuzz::require(back.units.size() == 1 && back.units[0].unit.lattice.quads.size() == r.lattice.quads.size(),
                      "lattice file does not read back");
    } catch (const Error& e) {
        // The reader refuses a fold on either key; a fit folds none (its
        // last stage, warp/registration.cpp), so any refusal is a finding.
        fuzz::fail(std::string("the written lattice is refused: ") + e.what());
    }
    return 0;
}

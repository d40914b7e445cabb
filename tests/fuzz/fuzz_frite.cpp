// libFuzzer target: Frite documents (io/frite_reader).
#include "fuzz_check.h"
#include "io/frite_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Warnings warnings;
    FriteDocument doc;
    try {
        doc = parse_frite(text, "fuzz.xml", warnings);
    } catch (const Error&) {
        return 0;
    }
    fuzz::require(std::isfinite(doc.width) && std::isfinite(doc.height), "non-finite canvas");
    size_t points = 0;
    for (const FriteLayer& layer : doc.layers)
        for (const FriteKey& key : layer.keys) {
            for (const FriteGroup& g : key.post)
                for (const MotionPath& m : g.unit.paths)
                    fuzz::require(check_motion_path(m, g.unit.lattice.quads.size()).empty(), "an unusable motion path");
            Drawing d;
            d.width = doc.width;
            d.height = doc.height;
            d.layers.push_back({layer.name, key.strokes});
            // A point is at least two numbers and a separator in the text.
            fuzz::check_drawing(d, size, 0.5);
            points += fuzz::point_count(d);
        }
    fuzz::require(double(points) <= 0.5 * double(size + 1), "points out of proportion");
    return 0;
}

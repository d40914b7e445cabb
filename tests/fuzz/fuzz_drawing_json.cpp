// libFuzzer target: the JSON key-drawing reader (io/drawing_json) and its
// outline skim (io/drawing_outline).
#include "fuzz_check.h"
#include "io/drawing_json.h"
#include "io/drawing_outline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Drawing d;
    try {
        d = parse_drawing_json(text, "fuzz.json");
    } catch (const Error&) {
        return 0;
    }
    // "[0,0]" is 5 bytes: a point costs at least 4.
    fuzz::check_drawing(d, size, 0.25);
    // A farm job's outline of the same text (io/drawing_outline): the same canvas and layers.
    const std::optional<Drawing> outline = json_drawing_outline(text);
    fuzz::require(outline.has_value(), "a drawing the reader reads does not skim");
    fuzz::require(outline->width == d.width && outline->height == d.height, "outline canvas");
    fuzz::require(outline->layers.size() == d.layers.size(), "outline layer count");
    for (size_t l = 0; l < d.layers.size(); ++l)
        fuzz::require(outline->layers[l].name == d.layers[l].name && outline->layers[l].strokes.empty(), "outline layer");
    const std::string written = drawing_to_json(d);
    const Drawing back = parse_drawing_json(written, "written.json");
    fuzz::require_same_geometry(d, back, 1e-3);
    fuzz::require(drawing_to_json(back) == written, "write(read(write(d))) != write(d)");
    return 0;
}

// libFuzzer target: the JSON key-drawing reader (io/drawing_json).
#include "fuzz_check.h"
#include "io/drawing_json.h"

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
    const std::string written = drawing_to_json(d);
    const Drawing back = parse_drawing_json(written, "written.json");
    fuzz::require_same_geometry(d, back, 1e-3);
    fuzz::require(drawing_to_json(back) == written, "write(read(write(d))) != write(d)");
    return 0;
}

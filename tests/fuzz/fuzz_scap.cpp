// libFuzzer target: the .scap sketch reader (io/scap).
#include "fuzz_check.h"
#include "io/scap.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Drawing d;
    Warnings warnings;
    try {
        d = parse_drawing_scap(text, "fuzz.scap", warnings);
    } catch (const Error&) {
        return 0;
    }
    // "0 0 0\n" is 6 bytes: a point costs at least 6.
    fuzz::check_drawing(d, size, 1.0 / 6);
    const std::string written = drawing_to_scap(d);
    const Drawing back = parse_drawing_scap(written, "fuzz.scap", warnings);
    fuzz::require_same_geometry(d, back, 1e-3);
    fuzz::require(drawing_to_scap(back) == written, "write(read(write(d))) != write(d)");
    return 0;
}

// libFuzzer target: the SVG document reader (io/svg_reader); what it reads
// is written as a frame SVG (io/svg_writer) and read back.
#include "fuzz_check.h"
#include "io/svg_reader.h"
#include "io/svg_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Warnings warnings;
    Drawing d;
    try {
        d = parse_drawing_svg(text, "fuzz.svg", SvgReadOptions{}, warnings);
    } catch (const Error&) {
        return 0;
    }
    // Curves flatten to at most 1024 points per command (arcs: 4 cubics), and a
    // command costs at least two bytes; <use> is not followed.
    fuzz::check_drawing(d, size, 2100.0);
    const std::string written = drawing_to_svg(d, FrameInfo{});
    if (fuzz::shortest_stroke(d) < 1.0) return 0;
    Warnings w2;
    const Drawing back = parse_drawing_svg(written, "written.svg", SvgReadOptions{}, w2);
    fuzz::require_same_geometry(d, back, 1e-2);
    fuzz::require(drawing_to_svg(back, FrameInfo{}) == written, "write(read(write(d))) != write(d)");
    return 0;
}

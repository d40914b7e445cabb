// libFuzzer target: SVG path data (io/svg_path), parsing and flattening.
#include "fuzz_check.h"
#include "io/svg_path.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const Parsed<std::vector<PathCommand>> r = parse_svg_path(text);
    fuzz::require(r.ok() || r.error().offset <= size, "error offset past the data");
    fuzz::require(r.ok() || !r.error().message.empty(), "an error without a message");
    // A command costs at least one byte and becomes at most four cubics (arcs).
    const std::vector<PathCommand>& commands = r.value();
    fuzz::require(commands.size() <= 4 * (size + 1), "commands out of proportion");
    size_t points = 0;
    for (const std::vector<Vec2>& line : flatten_path(commands, 0.1)) {
        points += line.size();
        for (const Vec2& p : line)
            fuzz::require(std::isfinite(p.x) && std::isfinite(p.y), "non-finite flattened point");
    }
    // A cubic flattens to at most 1024 segments.
    fuzz::require(points <= 1025 * (commands.size() + 1), "flattened points out of proportion");
    return 0;
}

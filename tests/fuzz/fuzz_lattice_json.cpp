// libFuzzer target: lattice files (io/warp_json), written and read back.
#include "fuzz_check.h"
#include "io/warp_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    const std::string text(reinterpret_cast<const char*>(data), size);
    LatticeFile file;
    try {
        file = parse_lattice_json(text, "fuzz.json");
    } catch (const Error&) {
        return 0;
    }
    const std::string written = write_lattice_json(file);
    LatticeFile back;
    try {
        back = parse_lattice_json(written, "written.json");
    } catch (const Error& e) {
        fuzz::fail(std::string("a written lattice does not read back: ") + e.what());
    }
    fuzz::require(back.units.size() == file.units.size(), "round trip: unit count");
    for (size_t u = 0; u < file.units.size(); ++u)
        fuzz::require(back.units[u].unit.paths.size() == file.units[u].unit.paths.size(), "round trip: path count");
    fuzz::require(write_lattice_json(back) == written, "write(read(write(l))) != write(l)");
    return 0;
}

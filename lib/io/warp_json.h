// JSON for registration: lattice files ("inbetween-lattice") and timing
// (spacing) values (docs/formats.md, docs/schemas/lattice.schema.json).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/json_value.h"
#include "warp/lattice_warp.h"
#include "warp/spacing.h"

namespace ib {

// One lattice unit as stored: the lattice, its own spacing, and the ids of
// the key strokes it carries on each key (empty: strokes are assigned to the
// unit whose lattice holds most of their points).
struct LatticeUnitFile {
    LatticeUnit unit;
    std::vector<int> first_strokes, second_strokes;
};

// A lattice file: its units, and key strokes (by id, per key) that follow
// no unit and stay where they are.
struct LatticeFile {
    std::vector<LatticeUnitFile> units;
    std::vector<int> still_strokes[2];
    // Read only: quads turned over on the second key, where strokes that
    // land there tangle ("FILE:/units/0/quads/12: ..."); a first-key fold is
    // an error instead (strokes are embedded there).
    std::vector<std::string> second_key_folds;
};

LatticeFile parse_lattice_json(const std::string& text, const std::string& filename);
LatticeFile read_lattice_file(const std::string& path);
std::string write_lattice_json(const LatticeFile& file);

// "linear" | "ease-in" | "ease-out" | "ease-in-out" | {"knots": [[s, t]...], "slopes": [...]}.
Spacing parse_spacing(const JsonValue& v);
std::string spacing_json(const Spacing& s);

}  // namespace ib

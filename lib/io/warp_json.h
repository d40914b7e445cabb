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
    // The quads the file declares folded on the second key ("folds"): an
    // author's lattice may turn quads over (Frite documents do; convert
    // lists them). The reader refuses any other fold, on either key.
    std::vector<int> folds;
};

// A lattice file: its units, and key strokes (by id, per key) that follow
// no unit and stay where they are.
struct LatticeFile {
    std::vector<LatticeUnitFile> units;
    std::vector<int> still_strokes[2];
    // Read only: the declared folds, located ("FILE:/units/0/quads/12: ..."),
    // for the run's lattice-fold warning: strokes that land there tangle.
    std::vector<std::string> second_key_folds;
};

LatticeFile parse_lattice_json(const std::string& text, const std::string& filename);
LatticeFile read_lattice_file(const std::string& path);
std::string write_lattice_json(const LatticeFile& file);

// "linear" | "ease-in" | "ease-out" | "ease-in-out" | {"knots": [[s, t]...], "slopes": [...]}.
Spacing parse_spacing(const JsonValue& v);
std::string spacing_json(const Spacing& s);

}  // namespace ib

// Frite documents (Even, Bénard, Barla 2023): layers of vector keyframes,
// strokes, groups with ARAP lattices registered onto the next key, spacing
// curves and group correspondences (docs/formats.md, "Frite documents").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "geom/stroke.h"
#include "warp/lattice_warp.h"

namespace ib {

struct FriteGroup {
    int id = -1;
    std::vector<int> stroke_ids;  // strokes it holds (each stroke in one group of a list, see below)
    std::map<int, int> points_held;  // stroke id -> number of its points in this group
    bool has_lattice = false;
    LatticeUnit unit;             // lattice: REF_POS (this key) -> TARGET_POS (next key); group spacing; motion paths
    std::map<long, int> quad_index;  // Frite quad key -> index in unit.lattice.quads
};

struct FriteKey {
    long frame = 0;
    int line = 0;                            // of the <vectorkeyframe>, for messages
    std::vector<Stroke> strokes;             // canvas coordinates (origin top-left, y down)
    std::vector<FriteGroup> post, pre;       // groups moving forward from / arriving at this key
    std::map<int, int> correspondence;       // post group id -> pre group id of the next key
    Spacing spacing;                         // the keyframe's timing curve
};

struct FriteLayer {
    std::string name;
    std::vector<FriteKey> keys;
};

struct FriteDocument {
    double width = 0, height = 0;
    std::vector<FriteLayer> layers;
};

// True when the text looks like a Frite document (<!DOCTYPE FriteDocument> or a <document> root).
bool looks_like_frite(const std::string& text);

FriteDocument parse_frite(const std::string& text, const std::string& filename, Warnings& warnings);
FriteDocument read_frite(const std::string& path, Warnings& warnings);

}  // namespace ib

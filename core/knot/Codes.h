#pragma once

// Codes of a knot diagram in the knot tables' conventions (KnotInfo, the Knot Atlas).

#include "knot/Diagram.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ou::knot {

/// Planar diagram code: one X[a, b, c, d] per crossing. Edges are numbered from 1 along each component in
/// turn (edge 1 leaves the first crossing of component 0, the numbers of a component are consecutive), and
/// each crossing lists its four edges counterclockwise starting from the incoming under-strand. Crossings are
/// listed by their incoming under-edge (1, 2, ...), as Regina and the Knot Atlas list them. Components
/// without crossings do not appear.
using PdCode = std::vector<std::array<int, 4>>;

PdCode pdCode(const Diagram& diagram);

/// "PD[X[1, 5, 2, 4], X[3, 1, 4, 6], X[5, 3, 6, 2]]" (the Knot Atlas form; "PD[]" when there are no
/// crossings).
std::string pdText(const PdCode& code);

/// Gauss code: for each component, the crossings (numbered from 1 as in the diagram) in the order met, +k
/// passing over crossing k and −k passing under it.
std::vector<std::vector<int>> gaussCode(const Diagram& diagram);

/// One line per component, e.g. "-1 3 -2 1 -3 2", then "signs: +1 +1 +1" (the signs of crossings 1..n,
/// which the classical Gauss code leaves out).
std::string gaussText(const Diagram& diagram);

/// Dowker–Thistlethwaite code of a knot (one component with at least one crossing) as Regina computes it
/// (numerical, e.g. "4 6 2"); nullopt for links and crossingless diagrams.
std::optional<std::string> dtCode(const Diagram& diagram);

} // namespace ou::knot

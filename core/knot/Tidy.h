#pragma once

// Tidy Knot as an operation on a scene (Edit ▸ Tidy Knot, overunder-cli tidy, Python's Scene.tidy): a closed
// rope replaced by its knot's simplified diagram, laid out as `new` lays one out (knot::tidyKnot), centred
// where the rope was, checked whole, and renamed after the knot it now shows.

#include "knot/KnotLayout.h"
#include "model/Scene.h"

#include <optional>
#include <string>

namespace ou::knot {

struct TidyResult {
    /// The scene with the rope tidied; none when it could not be (see error).
    std::optional<Scene> scene;
    std::string error;
    /// The rope tidied, the knot it shows ("5_1", "unknot"), and the crossings of its diagram.
    std::string objectId;
    std::string knot;
    int crossings = -1;
    KnotLayoutResult::Minimal minimal = KnotLayoutResult::Minimal::NotKnown;
};

/// Tidy the closed rope `objectId` (or the scene's only closed rope when none is named). The rope keeps its
/// id, colour and flags; its name becomes the knot's table name when it was a table name or its id (a rope
/// named "8_17" tidied into a 5_1 is "5_1" after), and stays a name the user gave it otherwise. Refused
/// (error) when there is no such closed rope, it makes several knots, or the tidy rope would not be
/// physically whole where the rope lay.
TidyResult tidyRope(const Scene& scene, const std::optional<std::string>& objectId = {},
                    const KnotLayoutOptions& options = {});

} // namespace ou::knot

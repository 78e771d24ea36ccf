#pragma once

// Placing a post, rod or ring in a scene: overunder-cli add, the Python module's add_post, add_rod and
// add_ring, and the app's Insert ▸ Post, Rail and Ring. The fixture is checked as the loader checks it, and
// refused where it would pass through a rope or a cloth already there.

#include "model/Scene.h"

#include <optional>
#include <string>

namespace ou {

struct PlacedFixture {
    /// The new object's id; empty when it was not placed.
    std::string id;
    /// Why not: the fixture is not one the format takes (a size not positive, a ring's tube not inside its
    /// radius, a coordinate out of range, an id taken), or it would pass through what is there.
    std::string error;
    /// The error is that it would pass through what is there (the fixture itself was valid).
    bool passesThrough = false;
};

/// Append `fixture` to the scene as a new object (id `id`, or "post-1", "rod-1", ... when none; name `name`,
/// or the id), unless it is refused; the scene is unchanged then.
PlacedFixture placeFixture(Scene& scene, const Fixture& fixture, const std::optional<std::string>& id = {},
                           const std::optional<std::string>& name = {});

} // namespace ou

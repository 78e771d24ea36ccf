#pragma once

// Picking: which fraction of which object lies under a ray (the app's view casts the one under the cursor).
// Plain geometry against the shapes as drawn: a rope is the union of capsules between consecutive sphere
// centres, a cloth its mid-surface.

#include "model/Scene.h"

#include <optional>
#include <vector>

namespace ou {

/// A ray in world coordinates; `direction` has unit length.
struct Ray {
    Vec3 origin;
    Vec3 direction;
    Vec3 at(double t) const { return origin + t * direction; }
};

struct PickHit {
    /// Object index in the scene.
    int object = -1;
    /// Sphere index (rope) or face index (cloth); 0 for a fixture.
    int fraction = -1;
    /// Distance along the ray.
    double t = 0.0;
    /// Where along the rope, in spheres (fractional); -1 for a cloth.
    double param = -1.0;
    Vec3 point = Vec3::Zero();
};

/// Every visible object the ray passes through, the nearest first; one hit per object (the nearest).
std::vector<PickHit> pickAll(const Scene& scene, const Ray& ray);

/// The nearest visible object under the ray.
std::optional<PickHit> pick(const Scene& scene, const Ray& ray);

/// Whether the face has an edge on the cloth's boundary (an edge of no other face). The Drag tool pulls a
/// cloth by such a face and moves it whole from any other.
bool isBoundaryFace(const Cloth& cloth, int face);

} // namespace ou

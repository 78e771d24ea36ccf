#pragma once

// Picking: which fraction of which object lies under a screen ray. Plain CPU geometry against the shapes
// as drawn (a rope is the union of capsules between consecutive sphere centres, a cloth its mid-surface).

#include "Camera.h"
#include "model/Scene.h"

#include <optional>
#include <vector>

namespace ou::ui {

struct PickHit {
    /// Object index in the scene.
    int object = -1;
    /// Sphere index (rope) or face index (cloth).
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

} // namespace ou::ui

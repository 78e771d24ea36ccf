#pragma once

// Tying steps (issue 9): a knot-tying sequence made of snapshots of the scene, replayed as an animation and
// exported as a step sheet. The steps live in Scene::steps; this module captures, interpolates and compares
// them.

#include "model/Scene.h"

#include <string>
#include <vector>

namespace ou::steps {

/// A step holding the current state of every object of the scene.
TyingStep capture(const Scene& scene, std::string caption);

/// The objects between two steps at t in [0, 1] (0 gives `from`, 1 gives `to`), for replay. Objects are
/// matched by id; rope and cloth points move along straight lines with an ease-in-out, ropes whose sphere
/// counts differ are matched by arc length; an object present in only one step appears or disappears
/// half-way.
std::vector<SceneObject> interpolate(const TyingStep& from, const TyingStep& to, double t);

/// Where a strand goes between one step and the next, for the arrows of a step sheet.
struct MotionArrow {
    std::string objectId;
    /// The path of the point that moves most, in the ground plane: from its place in `from` to its place in
    /// `to`.
    Vec2 start;
    Vec2 end;
    /// The largest horizontal distance any point of the object moved.
    double distance = 0.0;
};

/// One arrow per object that moves by more than `minDistance` (in scene units) between the two steps.
std::vector<MotionArrow> motionArrows(const TyingStep& from, const TyingStep& to, double minDistance);

} // namespace ou::steps

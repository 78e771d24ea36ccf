#pragma once

// Tying steps: a knot-tying sequence made of snapshots of the scene, replayed as an animation and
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
    /// The point followed, in the ground plane: its place in `from` and its place in `to`.
    Vec2 start;
    Vec2 end;
    /// The way it goes, from `start` to `end`. For the working end of a rope, along the rope as it lies in
    /// `to` from where the end was (a rope led by its end lies along the end's path); otherwise the straight
    /// line.
    std::vector<Vec2> path;
    /// How far the point moved (straight distance from `start` to `end`).
    double distance = 0.0;
};

/// One arrow per object whose strand goes somewhere new between the two steps: more than `minDistance` (in
/// scene units) away from where the object was. For an open rope, the end that goes farthest from the rope
/// as it lay (the working end), or when neither end does, the point that does; for a closed rope, the point
/// that does; for a cloth, the vertex that moves most.
std::vector<MotionArrow> motionArrows(const TyingStep& from, const TyingStep& to, double minDistance);

} // namespace ou::steps

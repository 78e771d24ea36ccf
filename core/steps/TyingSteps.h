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
/// matched by id, with an ease-in-out. A rope that slid along its own line between the steps (its end led
/// on, as the Lead tool lays rope) moves along that line as it was led, so that it passes through nothing it
/// did not pass through when led; other rope and cloth points move along straight lines, ropes whose sphere
/// counts differ matched by arc length; an object present in only one step appears or disappears half-way.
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

/// The working part of an open rope over a tying sequence: the end that moves between the steps (as a step
/// sheet shades it apart from the standing part) and how much of the rope goes with it.
struct WorkingPart {
    std::string objectId;
    /// Which end works: the last sphere's (true) or the first's.
    bool atLastPoint = false;
    /// The working part's share of the rope's length, from that end (0.25 to 0.7).
    double fraction = 0.0;
};

/// One per open rope of the steps whose points go somewhere new between steps: the end whose points went
/// farthest in all (each step's distance from the rope as it lay before, so that a rope sliding along
/// itself does not count, summed over the sequence), and the stretch from that end whose points went at
/// least a fifth as far as the end. Ropes that do not move, closed ropes and cloth have none.
std::vector<WorkingPart> workingParts(const std::vector<TyingStep>& steps);

} // namespace ou::steps

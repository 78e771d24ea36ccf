#pragma once

// Laying a new rope along a sketched stroke (the Draw rope tool). Plain geometry on the scene, no widgets,
// so that it can move to core/ and serve overunder-cli too.

#include "model/Scene.h"

#include <string>
#include <vector>

namespace ou::ui {

struct LayRopeOptions {
    /// Sphere radius of the new rope, in scene units; the spheres are spaced one radius apart (the
    /// format's rule).
    double radius = 0.5;
    /// Pass under the ropes and cloths the stroke crosses (lifting them) instead of over.
    bool under = false;
    /// Close the rope into a loop when the stroke ends within this many radii of its start.
    double closeDistanceInRadii = 3.0;
};

struct LayRopeResult {
    /// The scene with the new rope appended (and, when passing under, the crossed objects lifted).
    Scene scene;
    /// Id of the new rope; empty when the stroke was too short to make one (the scene is then unchanged).
    std::string ropeId;
    bool closed = false;
};

/// The rope the stroke lays, resampled evenly, with heights that pass over what it crosses (or at rest
/// height z = radius when passing under). `stroke` holds ground points (z ignored).
Rope sketchRope(const Scene& scene, const std::vector<Vec3>& stroke, const LayRopeOptions& options);

/// Height of the centre of a sphere of radius `r` resting on a sphere of radius `R` centred at height `z`
/// with a horizontal offset `d`; -infinity when they do not touch.
double restingHeight(double z, double R, double r, double d);

/// Smooth a height profile without lowering it (what was raised stays raised, the ramps get gentler).
/// Only points with `mask[i]` true change; an empty mask means all.
void smoothUpwards(std::vector<Vec3>& points, bool closed, int passes, const std::vector<bool>& mask = {});

/// Lay the rope: append it to a copy of the scene; when passing under, raise the crossed objects above it.
LayRopeResult layRope(const Scene& scene, const std::vector<Vec3>& stroke, const LayRopeOptions& options);

} // namespace ou::ui

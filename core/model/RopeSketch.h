#pragma once

// Laying a new rope along a sketched stroke: the app's Draw rope tool and overunder-cli draw. Plain geometry
// on the scene.

#include "model/Scene.h"

#include <string>
#include <vector>

namespace ou {

struct LayRopeOptions {
    /// Sphere radius of the new rope, in scene units; the spheres are spaced half a radius apart (no
    /// segment longer than the radius, the format's rule, even where it climbs).
    double radius = 0.5;
    /// Pass under the ropes and cloths the stroke crosses (lifting them) instead of over.
    bool under = false;
    /// Close the rope into a loop when the stroke ends within this many radii of its start.
    double closeDistanceInRadii = 3.0;
    /// Close the rope into a loop wherever the stroke ends.
    bool closed = false;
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

/// Height of a cloth's top surface above the ground point `p`, or -infinity where `p` lies outside it.
double clothTopAt(const Cloth& cloth, const Vec2& p);

/// Smooth a height profile without lowering it (what was raised stays raised, the ramps get gentler).
/// Only points with `mask[i]` true change; an empty mask means all.
void smoothUpwards(std::vector<Vec3>& points, bool closed, int passes, const std::vector<bool>& mask = {});

/// Lay the rope: append it to a copy of the scene; when passing under, raise the crossed objects above it.
LayRopeResult layRope(const Scene& scene, const std::vector<Vec3>& stroke, const LayRopeOptions& options);

} // namespace ou

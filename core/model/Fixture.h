#pragma once

// The geometry of fixed objects (posts, rods, rings): how far a point lies from one, and the chain of spheres
// that stands for one where the layer operations and the knot diagram need fractions.

#include "model/Scene.h"

#include <optional>
#include <vector>

namespace ou {

/// The point of a fixture's surface nearest to a point, as the distance from the surface (negative inside)
/// and the outward unit normal there.
struct FixtureDistance {
    double distance = 0.0;
    Vec3 normal = Vec3::UnitZ();
};

/// How far `p` lies from the fixture's surface: a post is a solid cylinder from the ground to its top, a rod
/// a cylinder with rounded ends (every point within `radius` of the segment between its ends), a ring a
/// torus. A fixture without its placing points is infinitely far.
FixtureDistance fixtureDistance(const Fixture& fixture, const Vec3& p);

/// The height at which a sphere of contact radius `reach` centred over `xy` rests on top of the fixture (its
/// centre `reach` from the surface, above all of it), or nothing where the vertical line through `xy` passes
/// farther than `reach` from it.
std::optional<double> restHeightOver(const Fixture& fixture, const Vec2& xy, double reach);

/// The fixture's axis as a polyline of points (a ring's circle closed, its last point not repeating the
/// first), at most `spacing` apart: a rod's segment, a ring's circle, a post's axis from the ground to its
/// top.
std::vector<Vec3> fixtureAxis(const Fixture& fixture, double spacing);

/// The fixture as a chain of spheres of its tube radius, as far apart as a rope's of that radius (radius /
/// 2, so that the chain's outline and surface are within 3% of the radius of the fixture's): a rod's along
/// its segment, a ring's round its circle (closed). A post stands in for no rope: it is empty.
Rope fixtureAsRope(const Fixture& fixture);

/// The two unit vectors that span a ring's plane, with its normal a right-handed frame.
std::pair<Vec3, Vec3> ringPlane(const Vec3& normal);

} // namespace ou

#pragma once

// Triangle meshes for drawing: ropes as smooth tubes through their sphere centres, cloths as two-sided
// slabs of their thickness. Plain CPU geometry (no OpenGL) so that it can be tested and measured alone.

#include "model/Scene.h"

#include <cstdint>
#include <vector>

namespace ou::ui {

struct MeshVertex {
    float position[3];
    float normal[3];
    /// Where the vertex lies along its object, in fractions: the sphere index (fractional between spheres)
    /// for a rope, -1 for a cloth. The hover highlight uses it.
    float param;
};

struct TriangleMesh {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;
};

struct TubeOptions {
    /// Largest distance between centreline samples, in radii: segments between spheres farther apart are
    /// subdivided along a Catmull-Rom spline through the centres (ropes from files are spaced at most one
    /// radius apart, so they need one sample per sphere or two).
    double maxSampleSpacing = 0.6;
    /// Vertices around the tube.
    int sides = 12;
    /// Rings in each hemispherical end cap of an open rope.
    int capRings = 4;
};

/// A smooth curve through the points (uniform Catmull-Rom), `subdivisions` samples per segment. The k-th
/// input point is sample k × subdivisions. An open curve ends at the last point.
std::vector<Vec3> smoothCurve(const std::vector<Vec3>& points, bool closed, int subdivisions);

/// A tube of the rope's radius swept along the smooth curve through its sphere centres, with per-vertex
/// normals; open ropes get round end caps. Frames are parallel transported, and the twist of a closed rope
/// is spread along it so that the seam does not show.
TriangleMesh buildRopeMesh(const Rope& rope, const TubeOptions& options = {});

/// The cloth as a slab: the mid-surface offset by ± thickness / 2 along the vertex normals, joined by a rim
/// along the boundary edges.
TriangleMesh buildClothMesh(const Cloth& cloth);

/// A fixed object: a post as a cylinder from the ground with a flat top, a rod as a tube with round ends, a
/// ring as a torus.
TriangleMesh buildFixtureMesh(const Fixture& fixture, const TubeOptions& options = {});

TriangleMesh buildObjectMesh(const SceneObject& object, const TubeOptions& options = {});

/// The outlines a person reads a cloth's layers by, as line segments (pairs of indices): its border edges and
/// its folds (edges between a face turned up and one turned down, where the sheet turns over in the top
/// view), each just above the slab's upper side (lifted along z by a little more than half the thickness),
/// so that a layer's outline shows over itself and hides under the layers above it.
TriangleMesh buildClothOutline(const Cloth& cloth);

} // namespace ou::ui

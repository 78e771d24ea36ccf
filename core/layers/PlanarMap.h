#pragma once

// The planar map of projected curves (section 4.1.1): an arrangement of line segments in the ground plane.
// This header has plain types only; CGAL stays inside PlanarMapCgal.cpp.

#include <Eigen/Core>
#include <vector>

namespace ou::layers {

using Point2 = Eigen::Vector2d;

/// A segment to insert into the planar map, in ground-plane (x, y) scene units.
struct MapSegment {
    Point2 a;
    Point2 b;
};

/// The faces, edges and vertices of an arrangement of segments, computed with exact predicates and
/// constructions; coordinates are rounded to double only on output.
struct PlanarMap {
    struct Face {
        /// The unbounded face has no outer ring.
        bool unbounded = false;
        /// Boundary rings: for a bounded face the outer ring first (counterclockwise), then one ring per
        /// hole. Rings of the unbounded face are all holes. A ring may run along a dangling edge twice.
        std::vector<std::vector<Point2>> rings;
        /// Area, in square scene units (0 for the unbounded face).
        double area = 0.0;
    };
    struct Edge {
        Point2 a;
        Point2 b;
        /// The faces on either side (the same face for a dangling edge).
        int faceLeft = -1;
        int faceRight = -1;
    };
    std::vector<Face> faces;
    std::vector<Edge> edges;
    int vertexCount = 0;
    /// Connected components of the edge graph (for Euler's formula V - E + F = 1 + C).
    int components = 0;
};

/// Build the arrangement of the segments. Overlapping, collinear and touching segments and vertices on
/// edges are all handled exactly; zero-length segments are skipped. Never throws on degenerate input.
PlanarMap buildPlanarMap(const std::vector<MapSegment>& segments);

} // namespace ou::layers

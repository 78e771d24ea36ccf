#pragma once

// An orthogonal grid drawing of a connected 4-valent plane graph (a knot diagram's crossings and arcs), as in
// the graph-drawing books (Di Battista, Eades, Tamassia and Tollis, "Graph Drawing", 1999, ch. 5):
//
// - Shape (Tamassia 1987): every corner at a 4-valent vertex is a right angle, so what is left to choose is
//   where the edges bend. A face of a corners needs 4 − a more left turns than right ones along its edges
//   walked with the face on the left (the outer face −4 − a); a bend is a left turn for one of the faces
//   beside it and a right turn for the other, a unit of flow between them. The fewest bends are a minimum
//   cost flow from the faces with corners to spare to those that need them.
// - Compaction: every face is cut into rectangles (from a reflex corner followed by two convex ones, a new
//   edge straight on to the side after them; the outer face is first joined to a box round the drawing),
//   and the coordinates are the longest paths of unit segments through the vertical and horizontal sides.
//   The cuts hold apart what could come closer (a row of loops, each held out by the last), so the drawing
//   is then pushed together along each axis in turn, keeping only the order of lines that face each other.
//
// A twist (a chain of bigons) comes out as a row of loops a unit apart, and no face is squeezed: the knot
// table's drawings of n crossings span at most n units.

#include "model/Scene.h"

#include <array>
#include <optional>
#include <vector>

namespace ou::knot {

/// A plane graph as its rotation system. Dart 2e runs along edge e from its tail to its head, dart 2e + 1
/// back; a face lies left of its darts (from a dart, the face goes on along the dart next clockwise at the
/// vertex it reaches).
struct PlaneRotation {
    int vertices = 0;
    std::vector<std::array<int, 2>> edges; ///< tail and head of each edge
    /// Per vertex, the darts that leave it, counterclockwise.
    std::vector<std::vector<int>> rotation;
};

struct OrthogonalDrawing {
    /// Grid positions of the vertices (whole numbers, from 0).
    std::vector<Vec2> vertex;
    /// Per edge, the points where it bends, from its tail to its head.
    std::vector<std::vector<Vec2>> bends;
    /// The grid's extent, in units.
    double width = 0, height = 0;
};

/// The graph drawn round each of `outerFaces` (indices into planeFaces' list) and the drawing that spans
/// the smallest square kept; nothing when the graph is not connected and 4-valent or no face gives a
/// drawing.
std::optional<OrthogonalDrawing> drawOrthogonally(const PlaneRotation& graph,
                                                  const std::vector<int>& outerFaces);

/// The graph drawn round whichever of its six faces of most darts spans least (a face of few arcs outside
/// needs many bends round it).
std::optional<OrthogonalDrawing> drawOrthogonally(const PlaneRotation& graph);

/// The faces of the rotation system, each as its darts in order.
std::vector<std::vector<int>> planeFaces(const PlaneRotation& graph);

/// The `count` faces of most darts (indices into planeFaces' list), most first; of as many, the first found.
std::vector<int> largestFaces(const PlaneRotation& graph, std::size_t count);

} // namespace ou::knot

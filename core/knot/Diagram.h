#pragma once

// The knot diagram of a scene: rope centrelines projected to the ground plane, with every crossing, its over
// and under strands and its sign.
//
// Conventions (DESIGN.md "Knots"): the view looks down −z, so the diagram lives in world (x, y) and the
// strand with the larger z at a crossing is the over-strand. A crossing is positive (+1) when the
// over-strand, turned counterclockwise by less than a half turn, points along the under-strand (the
// right-handed trefoil has three positive crossings).

#include "model/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace ou::knot {

/// How open ropes are closed "outside the picture".
enum class Closure {
    /// Each end leaves along its own tangent to a circle around the whole picture, and the ends are joined in
    /// pairs to their neighbours around that circle; of the two ways to pair neighbours, the one with fewer
    /// components wins (one open rope: its own two ends; a bend of two ropes such as the square knot: one
    /// knot). The closing arcs run above everything, each rising monotonically, so the result does not depend
    /// on how they are drawn.
    JoinNeighbours,
    /// Every open rope is closed by itself (a link with one component per rope).
    EachRope,
};

struct DiagramOptions {
    /// Inactive ropes are ignored by the layer operations; by default they are left out here too.
    bool includeInactive = false;
    /// Hidden ropes are part of the knot unless this is false.
    bool includeHidden = true;
    Closure closure = Closure::JoinNeighbours;
};

/// Where a point of a component comes from: a rope sphere, or the closing arc outside the picture.
struct PointSource {
    /// Index of the rope in `Scene::objects`, or −1 for a point of a closing arc.
    int object = -1;
    /// Sphere index within that rope, or −1.
    int sphere = -1;
};

/// One component of the diagram: a closed polygon in 3D, oriented along its first rope.
struct DiagramComponent {
    /// Points in order; the last joins back to the first. Consecutive points never project to the same (x,
    /// y).
    std::vector<Vec3> points;
    /// One per point.
    std::vector<PointSource> sources;
    /// Ids of the ropes this component runs through, in order.
    std::vector<std::string> objectIds;
    /// Colour of the first rope ("#rrggbb").
    std::string color;

    std::size_t segmentCount() const { return points.size(); }
    /// Segment i runs from points[i] to points[i + 1] (mod size); true when it belongs to a closing arc.
    bool isClosingSegment(std::size_t i) const;
};

/// A point on a component: segment index and parameter in [0, 1) along it.
struct StrandPoint {
    int component = -1;
    int segment = -1;
    double t = 0.0;
    auto operator<=>(const StrandPoint&) const = default;
};

struct Crossing {
    /// Where the strands cross, in the plane (world x, y).
    Vec2 point = Vec2::Zero();
    StrandPoint over;
    StrandPoint under;
    /// Heights of the two strands at the crossing (world z); overZ >= underZ.
    double overZ = 0.0;
    double underZ = 0.0;
    /// +1 or −1 (see the convention at the top of this file).
    int sign = 0;
    /// The heights were equal within 1e-12 of the scene size: the tie was broken by strand order.
    bool tie = false;
    /// True when either strand is a closing arc outside the picture.
    bool onClosure = false;
};

/// One pass of a component through a crossing.
struct Passage {
    int crossing = -1;
    bool over = false;
    StrandPoint at;
};

/// The diagram. Crossings are numbered (from 0) in the order they are first met walking the components in
/// order, each from its first point; codes print them from 1.
class Diagram {
public:
    std::vector<DiagramComponent> components;
    std::vector<Crossing> crossings;
    /// For each component, its passages in order along it.
    std::vector<std::vector<Passage>> passages;
    /// Things the user should know (ropes left out, ties at crossings).
    std::vector<std::string> warnings;

    std::size_t crossingCount() const { return crossings.size(); }
    /// Sum of the crossing signs.
    int writhe() const;
    /// Half the sum of the signs of the crossings between components a and b (a != b).
    int linkingNumber(int a, int b) const;
};

/// Whether the diagram takes the object (a rope or a fixture; cloth never): inactive ones are left out unless
/// `includeInactive`, hidden ones when not `includeHidden`.
bool inDiagram(const SceneObject& object, const DiagramOptions& options);

/// Project the ropes of the scene and find the diagram.
Diagram buildDiagram(const Scene& scene, const DiagramOptions& options = {});

/// Where the crossing of ropes nearest `at` in `before` (within `reach` of it) lies in `after`, the same
/// scene after an operation moved its ropes (a swap's settle shifts a crossing by a fifth of a radius or so):
/// the crossing of the same two strands, nearest along both to where they crossed. None when no crossing lies
/// within reach of `at` in `before`, or the two strands no longer cross.
std::optional<Vec2> followCrossing(const Scene& before, const Vec2& at, const Scene& after, double reach);

/// The diagram of closed plane curves given directly (each a polygon with a z per point); for tests and
/// tools that do not start from a scene.
Diagram buildDiagram(const std::vector<std::vector<Vec3>>& closedCurves);

} // namespace ou::knot

#pragma once

// Inside core/layers only: what ApparentLayers builds from, shared by ApparentLayers.cpp (the planar map, the
// regions and the queries), LayerCoverage.cpp (what covers a point and in which order: the layers) and
// ListGraph.cpp (which layers continue between neighbouring regions).

#include "geometry/BroadPhase.h"
#include "layers/ApparentLayers.h"
#include "model/Fixture.h"
#include "model/Polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <vector>

namespace ou::layers::detail {

inline double cross(const Point2& a, const Point2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// Barycentric coordinates of p in triangle abc; nullopt for a degenerate triangle.
inline bool barycentric(const Point2& p, const Point2& a, const Point2& b, const Point2& c, double eps,
                        Eigen::Vector3d& w) {
    const double area = cross(b - a, c - a);
    if (std::abs(area) <= 0.0) {
        return false;
    }
    w[0] = cross(b - p, c - p) / area;
    w[1] = cross(c - p, a - p) / area;
    w[2] = 1.0 - w[0] - w[1];
    return w.minCoeff() >= -eps;
}

inline bool segmentsCrossProperly(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    const double d1 = cross(b - a, c - a);
    const double d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c);
    const double d4 = cross(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && d1 != 0 && d2 != 0 && ((d3 > 0) != (d4 > 0)) && d3 != 0 && d4 != 0;
}

/// A uniform grid of boxes for the region at a point (few, large boxes). Its cells are sized from the box's
/// area, so it suits regions but not a rope's segments: along a curve a cell would hold a share of them that
/// grows with their number.
class Grid {
public:
    void reset(const Point2& lo, const Point2& hi, std::size_t items) {
        lo_ = lo;
        const Point2 size = (hi - lo).cwiseMax(Point2::Constant(1e-12));
        const double cells = std::clamp(double(items), 1.0, 65536.0);
        const double cell = std::sqrt(size.x() * size.y() / cells);
        nx_ = std::clamp(int(size.x() / std::max(cell, 1e-300)) + 1, 1, 1024);
        ny_ = std::clamp(int(size.y() / std::max(cell, 1e-300)) + 1, 1, 1024);
        inv_ = Point2(nx_ / size.x(), ny_ / size.y());
        cells_.assign(std::size_t(nx_) * std::size_t(ny_), {});
    }
    void insert(const Point2& lo, const Point2& hi, int id) {
        const auto [x0, y0] = cellOf(lo);
        const auto [x1, y1] = cellOf(hi);
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                cells_[std::size_t(y) * nx_ + x].push_back(id);
            }
        }
    }
    const std::vector<int>& at(const Point2& p) const {
        static const std::vector<int> none;
        if (cells_.empty()) {
            return none;
        }
        const auto [x, y] = cellOf(p);
        return cells_[std::size_t(y) * nx_ + x];
    }

private:
    std::pair<int, int> cellOf(const Point2& p) const {
        const int x = std::clamp(int(std::floor((p.x() - lo_.x()) * inv_.x())), 0, nx_ - 1);
        const int y = std::clamp(int(std::floor((p.y() - lo_.y()) * inv_.y())), 0, ny_ - 1);
        return {x, y};
    }
    Point2 lo_ = Point2::Zero();
    Point2 inv_ = Point2::Ones();
    int nx_ = 0;
    int ny_ = 0;
    std::vector<std::vector<int>> cells_;
};

/// Who put a segment into the map.
struct SegmentOwner {
    int object = -1;
    /// Rope: the segment index (sphere i to i + 1; a cap counts as its end segment). Cloth: the face.
    int index = -1;
    /// Cloth fold: the face on the other side of the fold; otherwise -1.
    int other = -1;
};

struct RopeData {
    int object = -1;
    bool closed = false;
    double radius = 0.0;
    std::vector<Point2> centre;
    std::vector<double> z;
    int segments = 0;
    /// Runs of covering segments at most this far apart are one layer.
    int gapSegments = 1;
    /// Quad of segment k: leftOut[k], leftIn[k+1], rightIn[k+1], rightOut[k] (In and Out differ on the outer
    /// side of a sharp bend, joined by an arc).
    std::vector<Point2> leftIn, leftOut, rightIn, rightOut;
    /// The round outer corners of sharp bends: (segment, polygon of the centre and the arc).
    std::vector<std::pair<int, std::vector<Point2>>> wedges;
    std::vector<Point2> capStart, capEnd;
};

struct ClothData {
    int object = -1;
    std::vector<Point2> xy;
    std::vector<double> z;
    std::vector<Face> faces;
    /// Neighbour across edge (v[i], v[i+1]) within the same sheet, or -1.
    std::vector<std::array<int, 3>> neighbour;
    std::vector<int> sheet;
    /// The other face of a fold at edge i, or -1.
    std::vector<std::array<int, 3>> foldPartner;
};

/// A piece of a rope's outline or a cloth face that may cover a point: an entry of the coverage grid.
struct Candidate {
    enum class Kind {
        RopeQuad,     ///< the quad of rope segment `index`
        RopeWedge,    ///< the round outer corner of a sharp bend, `RopeData::wedges[index]`
        RopeStartCap, ///< the half disc at the rope's first sphere
        RopeEndCap,   ///< the half disc at the rope's last sphere
        ClothFace,    ///< cloth face `index`
    };
    Kind kind = Kind::ClothFace;
    /// The rope (index into the ropes collected) or the cloth (into the cloths).
    int source = -1;
    /// The segment, wedge or face; unused for a cap.
    int index = -1;

    static Candidate quad(int rope, int segment) { return {Kind::RopeQuad, rope, segment}; }
    static Candidate wedge(int rope, int number) { return {Kind::RopeWedge, rope, number}; }
    static Candidate startCap(int rope) { return {Kind::RopeStartCap, rope, -1}; }
    static Candidate endCap(int rope) { return {Kind::RopeEndCap, rope, -1}; }
    static Candidate face(int cloth, int index) { return {Kind::ClothFace, cloth, index}; }
    bool isRope() const { return kind != Kind::ClothFace; }
};

/// What covers one point: the rope segments and cloth faces there, unsorted and possibly repeated.
struct Coverage {
    /// Rope (index into the ropes collected) to the segments whose outline covers the point.
    std::map<int, std::vector<int>> ropeSegments;
    /// Cloth (index into the cloths collected) to the faces that cover the point.
    std::map<int, std::vector<int>> clothFaces;
};

/// The ground-plane box from lo to hi, for the bounding-volume trees.
inline geometry::Box boxOf(const Point2& lo, const Point2& hi) {
    return {Vec3(lo.x(), lo.y(), 0.0), Vec3(hi.x(), hi.y(), 0.0)};
}

enum class PathMeets { No, Crosses, Touches };

/// How the path from p to q meets the edge from a to b: crossing it properly, touching it (an end on the
/// other or along the same line), or not at all.
inline PathMeets pathMeetsEdge(const Point2& p, const Point2& q, const Point2& a, const Point2& b) {
    const double d1 = cross(q - p, a - p);
    const double d2 = cross(q - p, b - p);
    const double d3 = cross(b - a, p - a);
    const double d4 = cross(b - a, q - a);
    const bool straddlesEdge = d1 == 0 || d2 == 0 || (d1 > 0) != (d2 > 0);
    const bool straddlesPath = d3 == 0 || d4 == 0 || (d3 > 0) != (d4 > 0);
    if (!straddlesEdge || !straddlesPath) {
        return PathMeets::No;
    }
    return d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0 ? PathMeets::Crosses : PathMeets::Touches;
}

/// A region's rings with their edges in a bounding-volume tree, for the tests that grow its layers. Each test
/// looks at the boundary near it only: `insideRings` and a loop over every ring edge cost the whole boundary,
/// and a rope's layer grows over every segment of its region, so a long rope cost its length squared.
class RegionShape {
public:
    explicit RegionShape(const std::vector<std::vector<Point2>>& rings) : rings_(rings) {}

    /// Whether p lies inside the rings, as `insideRings` says. Walks from the point tested last: p is inside
    /// when that point was and an even number of edges cross the path between them (the tests come in order
    /// along a rope or across a cloth, a short step apart); where the path touches an edge, casts the ray.
    bool inside(const Point2& p) {
        index();
        if (last_) {
            const Point2 from = last_->first;
            bool crossesOdd = false, touches = false;
            edgesNear(from.cwiseMin(p), from.cwiseMax(p), [&](const MapSegment& e) {
                const PathMeets meets = pathMeetsEdge(from, p, e.a, e.b);
                crossesOdd = crossesOdd != (meets == PathMeets::Crosses);
                touches = touches || meets == PathMeets::Touches;
            });
            if (!touches) {
                last_->first = p;
                last_->second = last_->second != crossesOdd;
                return last_->second;
            }
        }
        last_ = std::pair(p, insideRings(rings_, p));
        return last_->second;
    }

    /// Whether a small polygon (a triangle, a quad) and the region share interior points.
    bool meetsPolygon(const std::vector<Point2>& poly) {
        Point2 centroid = Point2::Zero();
        Point2 lo = poly.front(), hi = poly.front();
        for (const Point2& p : poly) {
            centroid += p;
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        centroid /= double(poly.size());
        if (inside(centroid)) {
            return true;
        }
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Point2& a = poly[i];
            const Point2& b = poly[(i + 1) % poly.size()];
            for (const double f : {0.02, 0.5, 0.98}) {
                if (inside(a + f * (centroid - a)) ||
                    inside(0.5 * (a + b) + f * (centroid - 0.5 * (a + b)))) {
                    return true;
                }
            }
        }
        bool crosses = false;
        edgesNear(lo, hi, [&](const MapSegment& e) {
            for (std::size_t j = 0; j < poly.size() && !crosses; ++j) {
                crosses = segmentsCrossProperly(e.a, e.b, poly[j], poly[(j + 1) % poly.size()]);
            }
        });
        return crosses;
    }

    /// Whether the disc of centre c and the radius meets the region.
    bool meetsDisc(const Point2& c, double radius) {
        if (inside(c)) {
            return true;
        }
        bool near = false;
        edgesNear(c - Point2::Constant(radius), c + Point2::Constant(radius),
                  [&](const MapSegment& e) { near = near || distanceToSegment(c, e.a, e.b) < radius; });
        return near;
    }

private:
    /// The tree over the ring edges, built at the first test (most regions of a large map test nothing).
    void index() {
        if (indexed_) {
            return;
        }
        indexed_ = true;
        std::vector<geometry::Box> boxes;
        for (const std::vector<Point2>& ring : rings_) {
            for (std::size_t i = 0; i < ring.size(); ++i) {
                const Point2& a = ring[i];
                const Point2& b = ring[(i + 1) % ring.size()];
                edges_.push_back({a, b});
                boxes.push_back(boxOf(a.cwiseMin(b), a.cwiseMax(b)));
            }
        }
        tree_.build(boxes);
    }

    /// Calls `f(edge)` for every ring edge whose box meets the box from lo to hi.
    template <class F>
    void edgesNear(const Point2& lo, const Point2& hi, F&& f) {
        index();
        tree_.query(boxOf(lo, hi), [&](int e) { f(edges_[std::size_t(e)]); });
    }

    const std::vector<std::vector<Point2>>& rings_;
    std::vector<MapSegment> edges_;
    geometry::BoxTree tree_;
    bool indexed_ = false;
    /// The point tested last and whether it is inside.
    std::optional<std::pair<Point2, bool>> last_;
};

/// v turned a quarter turn counterclockwise.
inline Point2 perp(const Point2& v) {
    return {-v.y(), v.x()};
}

} // namespace ou::layers::detail

namespace ou::layers {

using namespace detail; // the build-time types of the Impl below

struct ApparentLayers::Impl {
    LayerOptions options;
    PlanarMap map;
    std::vector<Region> regions;
    std::vector<int> regionOfFace;
    std::vector<std::pair<int, int>> listGraph;
    LayerTiming timing;
    Grid regionGrid;
    int layers = 0;

    // Build-time data.
    std::vector<RopeData> ropes;
    std::vector<ClothData> cloths;
    std::vector<int> ropeOfObject, clothOfObject;
    std::vector<MapSegment> segments;
    std::vector<SegmentOwner> owners;
    std::vector<Candidate> candidates;
    /// The input segments and the candidates in bounding-volume trees: a query costs the depth of the tree
    /// and the boxes that hold the point, whatever the size and the shape of the scene.
    geometry::BoxTree segmentTree, candidateTree;
    double tolerance = 1e-9;

    /// Section 4.1.1: the planar map, the regions and their layers, the list graph, the query indexes.
    void build(const Scene& scene);
    /// Forget the last build: no map, no regions, no build-time data.
    void clear();
    /// Collect the outline segments and coverage data of every active object.
    void collectObjects(const Scene& scene);
    void collectRope(int object, const Rope& rope);
    /// An input segment of the outline of `object`, owned by its fraction `segment`.
    void addOutline(int object, int segment, const Point2& a, const Point2& b);
    /// The rope's outline at distance r on both sides of its centre line (segment directions `dir`).
    void offsetRopeSides(RopeData& d, const std::vector<Point2>& dir);
    /// The outline round the outer side of a sharp bend at point i (turning by `turn` from `in` to `out`):
    /// an arc, and a wedge for the coverage.
    void roundSharpBend(RopeData& d, int i, const Point2& in, const Point2& out, double turn, int segment);
    /// The half discs at the two ends of an open rope.
    void capRopeEnds(RopeData& d);
    void collectCloth(int object, const Cloth& cloth);
    /// The tree over the input segments, for finding the segments a map edge lies on.
    void indexSegments();
    /// The coverage candidates (rope quads, wedges and caps, cloth faces) and the tree over their boxes.
    void indexCandidates();
    /// Add one rope's candidates and their boxes.
    void addRopeCandidates(int rope, std::vector<std::pair<Point2, Point2>>& boxes);
    /// Add one cloth's faces as candidates and their boxes.
    void addClothCandidates(int cloth, std::vector<std::pair<Point2, Point2>>& boxes);
    /// The regions: the bounded faces of the map larger than minArea that some layer covers.
    void findRegions(double minArea);
    /// Join regions (of two layers or more) that a layer continues between.
    void buildListGraph();
    /// The point index over the regions' boxes.
    void indexRegions(const Point2& lo, const Point2& hi);
    /// Drop the build-time data that queries do not need.
    void dropBuildData();
    /// The layers at p, top first; with a region, each holds all its fractions that meet the region.
    std::vector<Layer> layersAt(const Point2& p, RegionShape* region) const;
    /// The rope segments and cloth faces whose outlines cover p.
    Coverage coverageAt(const Point2& p) const;
    /// Append a cloth's laps at p; with a region, each grown to its connected part in the region.
    void appendClothLayers(const ClothData& cloth, std::vector<int> faces, const Point2& p,
                           RegionShape* region, std::vector<Layer>& result) const;
    /// Replace each lap's faces by the connected part of the cloth within the region that holds them.
    void growLapsInRegion(const ClothData& cloth, RegionShape& region, std::span<Layer> laps) const;
    bool faceMeetsRegion(const ClothData& cloth, int face, RegionShape& region) const;
    /// Every region's edges, and how each of its layers crosses each edge (continues, folds or ends).
    void classifyEdges();
    /// The input segments that the point m of a map edge lies on, sorted.
    std::vector<int> segmentsThrough(const Point2& m) const;
    LayerBoundary classifyLocally(const std::vector<Layer>& here, const std::vector<Layer>& there,
                                  std::size_t k, const std::vector<int>& on) const;
    /// How layer li of a region crosses a map edge to the region `there`, from the input segments `on` that
    /// the edge lies on and the fractions it shares with the neighbour's layers (where the laps just beside
    /// the edge do not decide it).
    LayerBoundary classifyByOwners(const Region& region, std::size_t li, int there,
                                   const std::vector<int>& on, const PlanarMap::Edge& edge) const;
    /// The layer of `theirs` (a neighbour's) that shares the most fractions with `layer`; -1: none.
    int mostSharedLayer(const Layer& layer, const std::vector<Layer>& theirs) const;
    /// Cloth: the first layer of `theirs` with a vertex on the edge in common with `layer`; -1: none.
    int layerMeetingOnEdge(const Layer& layer, const std::vector<Layer>& theirs,
                           const PlanarMap::Edge& edge) const;
};

} // namespace ou::layers

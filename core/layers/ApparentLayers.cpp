// Section 4.1.1: constructing the planar map, the regions, their layers and the list graph.

#include "layers/ApparentLayers.h"

#include "model/Fixture.h"
#include "model/Polyline.h"
#include "model/UnionFind.h"
#include "physics/BroadPhase.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <span>

namespace ou::layers {
namespace {

double cross(const Point2& a, const Point2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// Barycentric coordinates of p in triangle abc; nullopt for a degenerate triangle.
bool barycentric(const Point2& p, const Point2& a, const Point2& b, const Point2& c, double eps,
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

bool segmentsCrossProperly(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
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
physics::Box boxOf(const Point2& lo, const Point2& hi) {
    return {Vec3(lo.x(), lo.y(), 0.0), Vec3(hi.x(), hi.y(), 0.0)};
}

enum class PathMeets { No, Crosses, Touches };

/// How the path from p to q meets the edge from a to b: crossing it properly, touching it (an end on the
/// other or along the same line), or not at all.
PathMeets pathMeetsEdge(const Point2& p, const Point2& q, const Point2& a, const Point2& b) {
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
        std::vector<physics::Box> boxes;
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
    physics::BoxTree tree_;
    bool indexed_ = false;
    /// The point tested last and whether it is inside.
    std::optional<std::pair<Point2, bool>> last_;
};

} // namespace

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
    physics::BoxTree segmentTree, candidateTree;
    double tolerance = 1e-9;

    /// Section 4.1.1: the planar map, the regions and their layers, the list graph, the query indexes.
    void build(const Scene& scene);
    /// Forget the last build: no map, no regions, no build-time data.
    void clear();
    /// Collect the outline segments and coverage data of every active object.
    void collectObjects(const Scene& scene);
    void collectRope(int object, const Rope& rope);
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
    void classifyEdges();
    LayerBoundary classifyLocally(const std::vector<Layer>& here, const std::vector<Layer>& there,
                                  std::size_t k, const std::vector<int>& on) const;
};

namespace {

Point2 perp(const Point2& v) {
    return {-v.y(), v.x()};
}

Point2 sampleOf(const std::vector<std::vector<Point2>>& rings) {
    std::vector<double> ys;
    for (const auto& ring : rings) {
        for (const Point2& p : ring) {
            ys.push_back(p.y());
        }
    }
    std::sort(ys.begin(), ys.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    Point2 best = rings.empty() || rings[0].empty() ? Point2::Zero() : rings[0][0];
    double bestScore = -1.0;
    std::vector<double> xs;
    const std::size_t gaps = ys.size() > 1 ? ys.size() - 1 : 0;
    const std::size_t stride = std::max<std::size_t>(1, gaps / 24);
    for (std::size_t g = 0; g < gaps; g += stride) {
        const double y = 0.5 * (ys[g] + ys[g + 1]);
        const double gap = 0.5 * (ys[g + 1] - ys[g]);
        xs.clear();
        for (const auto& ring : rings) {
            const std::size_t n = ring.size();
            for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
                const Point2& a = ring[i];
                const Point2& b = ring[j];
                if ((a.y() > y) != (b.y() > y)) {
                    xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
                }
            }
        }
        std::sort(xs.begin(), xs.end());
        for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
            const double width = xs[i + 1] - xs[i];
            const double score = std::min(width, 2.0 * gap);
            if (score > bestScore) {
                bestScore = score;
                best = Point2(0.5 * (xs[i] + xs[i + 1]), y);
            }
        }
    }
    return best;
}

} // namespace

void ApparentLayers::Impl::collectRope(int object, const Rope& rope) {
    RopeData d;
    d.object = object;
    d.closed = rope.closed && rope.points.size() >= 3;
    d.radius = rope.radius;
    for (const Vec3& p : rope.points) {
        d.centre.emplace_back(p.x(), p.y());
        d.z.push_back(p.z());
    }
    const int n = int(d.centre.size());
    if (n < 2) {
        return;
    }
    d.segments = d.closed ? n : n - 1;
    double total = 0.0;
    for (int k = 0; k < d.segments; ++k) {
        total += (d.centre[(k + 1) % n] - d.centre[k]).norm();
    }
    const double spacing = std::max(total / d.segments, 1e-12);
    // Clamped as a double: a rope of points all in one place (written through the Python view) has a spacing
    // far below its radius, and the count would not fit an int.
    d.gapSegments =
        int(std::clamp(std::ceil(2.5 * d.radius / spacing), 1.0, double(std::max(1, d.segments / 4))));
    // Unit directions of the segments; a segment seen end-on borrows its neighbour's direction.
    std::vector<Point2> dir(std::size_t(d.segments), Point2::Zero());
    for (int k = 0; k < d.segments; ++k) {
        const Point2 v = d.centre[(k + 1) % n] - d.centre[k];
        if (v.norm() > 1e-12 * d.radius) {
            dir[k] = v.normalized();
        }
    }
    for (int pass = 0; pass < 2; ++pass) {
        for (int k = 0; k < d.segments; ++k) {
            if (dir[k].isZero()) {
                const int prev = (k + d.segments - 1) % d.segments;
                if (k > 0 || d.closed) {
                    dir[k] = dir[prev];
                }
            }
        }
        for (int k = d.segments - 1; k >= 0; --k) {
            if (dir[k].isZero() && (k + 1 < d.segments || d.closed)) {
                dir[k] = dir[(k + 1) % d.segments];
            }
        }
    }
    for (Point2& v : dir) {
        if (v.isZero()) {
            v = Point2(1.0, 0.0);
        }
    }
    // Offsets at distance r on both sides. At a gentle bend both sides use the bisecting normal; at a sharp
    // one (more than 60 degrees) the outer side turns round an arc, as the tube does, and the inner side
    // keeps one point, so that a hairpin's tip is still enclosed.
    d.leftIn.resize(n);
    d.leftOut.resize(n);
    d.rightIn.resize(n);
    d.rightOut.resize(n);
    const auto add = [&](const Point2& a, const Point2& b, int segment) {
        segments.push_back({a, b});
        owners.push_back({object, segment, -1});
    };
    for (int i = 0; i < n; ++i) {
        const bool hasPrev = i > 0 || d.closed;
        const bool hasNext = i < d.segments;
        const Point2 in = hasPrev ? dir[(i + d.segments - 1) % d.segments] : dir[i];
        const Point2 out = hasNext ? dir[i % d.segments] : in;
        const double turn = std::atan2(cross(in, out), in.dot(out));
        const Point2& c = d.centre[i];
        if (std::abs(turn) <= M_PI / 3) {
            const Point2 normal = perp((in + out).normalized());
            d.leftIn[i] = d.leftOut[i] = c + d.radius * normal;
            d.rightIn[i] = d.rightOut[i] = c - d.radius * normal;
            continue;
        }
        const Point2 bisector = in + out;
        const Point2 inner =
            bisector.norm() > 1e-6
                ? Point2(c + d.radius * perp(bisector.normalized()) * (turn > 0 ? 1.0 : -1.0))
                : c;
        // The outer normal turns with the tangent.
        const Point2 outerStart = turn > 0 ? Point2(-perp(in)) : perp(in);
        const int steps = std::max(2, int(std::ceil(std::abs(turn) / (M_PI / 8))));
        std::vector<Point2> arc;
        for (int sIdx = 0; sIdx <= steps; ++sIdx) {
            const double a = turn * sIdx / steps;
            const Point2 v(std::cos(a) * outerStart.x() - std::sin(a) * outerStart.y(),
                           std::sin(a) * outerStart.x() + std::cos(a) * outerStart.y());
            arc.push_back(c + d.radius * v);
        }
        const int segment = hasNext ? i : i - 1;
        for (std::size_t a = 0; a + 1 < arc.size(); ++a) {
            add(arc[a], arc[a + 1], segment);
        }
        std::vector<Point2> wedge = {c};
        wedge.insert(wedge.end(), arc.begin(), arc.end());
        d.wedges.push_back({segment, std::move(wedge)});
        if (turn > 0) { // left turn: the right side is outside
            d.rightIn[i] = arc.front();
            d.rightOut[i] = arc.back();
            d.leftIn[i] = d.leftOut[i] = inner;
        } else {
            d.leftIn[i] = arc.front();
            d.leftOut[i] = arc.back();
            d.rightIn[i] = d.rightOut[i] = inner;
        }
    }
    for (int k = 0; k < d.segments; ++k) {
        const int j = (k + 1) % n;
        add(d.leftOut[k], d.leftIn[j], k);
        add(d.rightOut[k], d.rightIn[j], k);
    }
    if (!d.closed) {
        const int m = std::max(2, options.capSegments);
        const auto cap = [&](int i, double from, std::vector<Point2>& out) {
            for (int s = 0; s <= m; ++s) {
                const double a = from + M_PI * s / m;
                out.push_back(d.centre[i] + d.radius * Point2(std::cos(a), std::sin(a)));
            }
        };
        const Point2 n0 = (d.leftOut[0] - d.centre[0]) / d.radius;
        cap(0, std::atan2(n0.y(), n0.x()), d.capStart);
        d.capStart.front() = d.leftOut[0];
        d.capStart.back() = d.rightOut[0];
        const Point2 n1 = (d.leftIn[n - 1] - d.centre[n - 1]) / d.radius;
        cap(n - 1, std::atan2(n1.y(), n1.x()) + M_PI, d.capEnd);
        d.capEnd.front() = d.rightIn[n - 1];
        d.capEnd.back() = d.leftIn[n - 1];
        for (int s = 0; s < m; ++s) {
            add(d.capStart[s], d.capStart[s + 1], 0);
            add(d.capEnd[s], d.capEnd[s + 1], d.segments - 1);
        }
    }
    ropeOfObject[object] = int(ropes.size());
    ropes.push_back(std::move(d));
}

void ApparentLayers::Impl::collectCloth(int object, const Cloth& cloth) {
    ClothData d;
    d.object = object;
    for (const Vec3& p : cloth.vertices) {
        d.xy.emplace_back(p.x(), p.y());
        d.z.push_back(p.z());
    }
    const int nv = int(d.xy.size());
    for (const Face& f : cloth.faces) {
        if (f[0] >= 0 && f[1] >= 0 && f[2] >= 0 && f[0] < nv && f[1] < nv && f[2] < nv && f[0] != f[1] &&
            f[1] != f[2] && f[0] != f[2]) {
            d.faces.push_back(f);
        } else {
            d.faces.push_back({0, 0, 0}); // keeps face indices; covers nothing
        }
    }
    const int nf = int(d.faces.size());
    std::vector<int> up(nf);
    for (int f = 0; f < nf; ++f) {
        const Face& t = d.faces[f];
        up[f] = cross(d.xy[t[1]] - d.xy[t[0]], d.xy[t[2]] - d.xy[t[0]]) >= 0.0 ? 1 : 0;
    }
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges; // (face, side)
    for (int f = 0; f < nf; ++f) {
        const Face& t = d.faces[f];
        if (t[0] == t[1]) {
            continue;
        }
        for (int i = 0; i < 3; ++i) {
            const int a = t[i], b = t[(i + 1) % 3];
            edges[{std::min(a, b), std::max(a, b)}].push_back({f, i});
        }
    }
    d.neighbour.assign(nf, {-1, -1, -1});
    d.foldPartner.assign(nf, {-1, -1, -1});
    UnionFind sheets{std::size_t(nf)};
    for (const auto& [key, users] : edges) {
        const Point2& a = d.xy[key.first];
        const Point2& b = d.xy[key.second];
        if (users.size() == 2 && up[users[0].first] == up[users[1].first]) {
            d.neighbour[users[0].first][users[0].second] = users[1].first;
            d.neighbour[users[1].first][users[1].second] = users[0].first;
            sheets.unite(users[0].first, users[1].first);
            continue;
        }
        // A boundary edge, a fold (silhouette edge) or a non-manifold edge: all go into the map.
        segments.push_back({a, b});
        const bool fold = users.size() == 2;
        for (const auto& [f, side] : users) {
            const int other = fold ? (users[0].first == f ? users[1].first : users[0].first) : -1;
            owners.push_back({object, f, other});
            if (fold) {
                d.foldPartner[f][side] = other;
            }
        }
        // Owners beyond the first share the segment: add duplicates so owner index = segment index.
        for (std::size_t u = 1; u < users.size(); ++u) {
            segments.push_back({a, b});
        }
    }
    std::map<int, int> sheetIds;
    d.sheet.resize(nf);
    for (int f = 0; f < nf; ++f) {
        const auto [it, added] = sheetIds.try_emplace(sheets.find(f), int(sheetIds.size()));
        d.sheet[f] = it->second;
    }
    clothOfObject[object] = int(cloths.size());
    cloths.push_back(std::move(d));
}

bool ApparentLayers::Impl::faceMeetsRegion(const ClothData& cloth, int face, RegionShape& region) const {
    const Face& t = cloth.faces[face];
    return region.meetsPolygon({cloth.xy[t[0]], cloth.xy[t[1]], cloth.xy[t[2]]});
}

namespace {

/// The segment a rope candidate stands for if it covers s (a cap: its end segment; a wedge: its bend's).
std::optional<int> segmentCovering(const RopeData& r, const Candidate& c, const Point2& s) {
    switch (c.kind) {
    case Candidate::Kind::RopeQuad: {
        const int j = (c.index + 1) % int(r.centre.size());
        const std::vector<Point2> quad = {r.leftOut[c.index], r.leftIn[j], r.rightIn[j], r.rightOut[c.index]};
        return insidePolygon(quad, s) ? std::optional<int>(c.index) : std::nullopt;
    }
    case Candidate::Kind::RopeWedge: {
        const auto& [segment, polygon] = r.wedges[std::size_t(c.index)];
        return insidePolygon(polygon, s) ? std::optional<int>(segment) : std::nullopt;
    }
    case Candidate::Kind::RopeStartCap:
        return insidePolygon(r.capStart, s) ? std::optional<int>(0) : std::nullopt;
    case Candidate::Kind::RopeEndCap:
        return insidePolygon(r.capEnd, s) ? std::optional<int>(r.segments - 1) : std::nullopt;
    case Candidate::Kind::ClothFace:
        break;
    }
    return std::nullopt;
}

/// Whether a cloth face (not a placeholder for a bad one) covers s.
bool faceCovers(const ClothData& cl, int face, const Point2& s) {
    const Face& t = cl.faces[face];
    Eigen::Vector3d w;
    return t[0] != t[1] && barycentric(s, cl.xy[t[0]], cl.xy[t[1]], cl.xy[t[2]], 1e-9, w);
}

/// Sorted distinct segments grouped into runs of consecutive ones.
std::vector<std::vector<int>> consecutiveRuns(const std::vector<int>& segs) {
    std::vector<std::vector<int>> runs;
    for (int k : segs) {
        if (!runs.empty() && runs.back().back() + 1 == k) {
            runs.back().push_back(k);
        } else {
            runs.push_back({k});
        }
    }
    return runs;
}

/// Join runs of one rope less than its gap apart along it (across the start too, for a closed rope).
void joinRunsWithinGap(const RopeData& r, std::vector<std::vector<int>>& runs) {
    // Parts of one rope less than about a diameter apart along it cannot lie one over the other: they are
    // one layer (the inside of a tight bend, where the tube overlaps itself).
    const int gap = r.gapSegments;
    for (std::size_t i = 1; i < runs.size();) {
        if (runs[i].front() - runs[i - 1].back() <= gap) {
            for (int k = runs[i - 1].back() + 1; k <= runs[i].back(); ++k) {
                runs[i - 1].push_back(k);
            }
            runs.erase(runs.begin() + std::ptrdiff_t(i));
        } else {
            ++i;
        }
    }
    if (r.closed && runs.size() > 1 && runs.front().front() + r.segments - runs.back().back() <= gap) {
        std::vector<int> joined = runs.back();
        for (int k = runs.back().back() + 1; k < r.segments; ++k) {
            joined.push_back(k);
        }
        for (int k = 0; k < runs.front().front(); ++k) {
            joined.push_back(k);
        }
        joined.insert(joined.end(), runs.front().begin(), runs.front().end());
        runs.front() = std::move(joined);
        runs.pop_back();
    }
}

/// Whether the tube of segment k (its quad) meets the region.
bool quadMeetsRegion(const RopeData& r, int k, RegionShape& region) {
    const int j = (k + 1) % int(r.centre.size());
    return region.meetsPolygon({r.leftOut[k], r.leftIn[j], r.rightIn[j], r.rightOut[k]});
}

/// Extend a run along the rope, both ways, over every segment whose tube meets the region.
void extendRunInRegion(const RopeData& r, std::vector<int>& run, RegionShape& region) {
    // Backwards into a vector of its own, put in front once: one at a time would move the run each time.
    std::vector<int> before;
    for (int k = run.front() - 1; int(before.size() + run.size()) < r.segments; --k) {
        if (!r.closed && k < 0) {
            break;
        }
        const int w = (k + r.segments) % r.segments;
        if (!quadMeetsRegion(r, w, region)) {
            break;
        }
        before.push_back(w);
    }
    run.insert(run.begin(), before.rbegin(), before.rend());
    for (int k = run.back() + 1; int(run.size()) < r.segments; ++k) {
        if (!r.closed && k >= r.segments) {
            break;
        }
        const int w = k % r.segments;
        if (!quadMeetsRegion(r, w, region)) {
            break;
        }
        run.push_back(w);
    }
}

/// Whether the disc of sphere i meets the region.
bool sphereMeetsRegion(const RopeData& r, int i, RegionShape& region) {
    return region.meetsDisc(r.centre[i], r.radius);
}

/// The spheres of a run, ascending, and up to four beyond each end whose discs still meet the region.
std::vector<int> spheresOfRun(const RopeData& r, const std::vector<int>& run, RegionShape* region) {
    const int n = int(r.centre.size());
    std::set<int> spheres;
    for (int k : run) {
        spheres.insert(k);
        spheres.insert((k + 1) % n);
    }
    for (int dirn : {-1, 1}) {
        int i = dirn < 0 ? run.front() : (run.back() + 1) % n;
        for (int step = 0; step < 4; ++step) {
            const int next = i + dirn;
            if (!r.closed && (next < 0 || next >= n)) {
                break;
            }
            const int wrapped = (next + n) % n;
            if (spheres.contains(wrapped) || !region || !sphereMeetsRegion(r, wrapped, *region)) {
                break;
            }
            spheres.insert(wrapped);
            i = wrapped;
        }
    }
    return {spheres.begin(), spheres.end()};
}

/// The layer of one run of a rope at s, grown along the rope within the region when there is one.
Layer ropeLayer(const RopeData& r, std::vector<int> run, const Point2& s, RegionShape* region) {
    // The run covers the sample; extend it along the rope to every segment whose tube meets the region, so
    // that neighbouring regions share the segments that cross their common edge.
    if (region) {
        extendRunInRegion(r, run, *region);
    }
    Layer layer;
    layer.object = r.object;
    layer.segments = run;
    std::sort(layer.segments.begin(), layer.segments.end());
    layer.fractions = spheresOfRun(r, run, region);
    // Depth: the centre line's height at the point of the run nearest the sample.
    const int n = int(r.centre.size());
    double best = std::numeric_limits<double>::infinity();
    for (int k : run) {
        double t = 0.0;
        const int j = (k + 1) % n;
        const double dist = distanceToSegment(s, r.centre[k], r.centre[j], &t);
        if (dist < best) {
            best = dist;
            layer.depth = (1 - t) * r.z[k] + t * r.z[j];
        }
    }
    return layer;
}

/// Append the layers of a rope at s: one per run of its covering segments.
void appendRopeLayers(const RopeData& r, std::vector<int> segs, const Point2& s, RegionShape* region,
                      std::vector<Layer>& result) {
    std::sort(segs.begin(), segs.end());
    segs.erase(std::unique(segs.begin(), segs.end()), segs.end());
    std::vector<std::vector<int>> runs = consecutiveRuns(segs);
    joinRunsWithinGap(r, runs);
    for (const std::vector<int>& run : runs) {
        result.push_back(ropeLayer(r, run, s, region));
    }
}

/// A cloth's faces at a point grouped into laps: faces sharing a vertex and a sheet are one lap.
std::map<int, std::vector<int>> lapsOfFaces(const ClothData& cl, std::vector<int> faces) {
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    UnionFind laps(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) {
        for (std::size_t j = i + 1; j < faces.size(); ++j) {
            const Face& a = cl.faces[faces[i]];
            const Face& b = cl.faces[faces[j]];
            if (cl.sheet[faces[i]] != cl.sheet[faces[j]]) {
                continue;
            }
            bool shared = false;
            for (int u : a) {
                shared = shared || u == b[0] || u == b[1] || u == b[2];
            }
            if (shared) {
                laps.unite(int(i), int(j));
            }
        }
    }
    std::map<int, std::vector<int>> byLap;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        byLap[laps.find(int(i))].push_back(faces[i]);
    }
    return byLap;
}

/// A lap of a cloth at s: its faces there, its sheet, and the mid-surface's height at s over its first face.
Layer clothLap(const ClothData& cl, const std::vector<int>& seed, const Point2& s) {
    Layer layer;
    layer.object = cl.object;
    layer.sheet = cl.sheet[seed.front()];
    const Face& t = cl.faces[seed.front()];
    Eigen::Vector3d w(1.0 / 3, 1.0 / 3, 1.0 / 3);
    barycentric(s, cl.xy[t[0]], cl.xy[t[1]], cl.xy[t[2]], 1.0, w);
    layer.depth = w[0] * cl.z[t[0]] + w[1] * cl.z[t[1]] + w[2] * cl.z[t[2]];
    layer.fractions = seed;
    return layer;
}

/// Whether a mesh edge from u to v passes through the inside of the region (tested at a few points).
bool edgeInsideRegion(const Point2& u, const Point2& v, RegionShape& region) {
    bool inside = false;
    for (const double t : {0.5, 0.25, 0.75, 0.05, 0.95}) {
        inside = inside || region.inside(u + t * (v - u));
    }
    return inside;
}

/// Sort layers top first (by depth, then by object).
void sortTopFirst(std::vector<Layer>& layers) {
    std::stable_sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) {
        if (a.depth != b.depth) {
            return a.depth > b.depth;
        }
        return a.object < b.object;
    });
}

} // namespace

Coverage ApparentLayers::Impl::coverageAt(const Point2& s) const {
    Coverage coverage;
    candidateTree.query(boxOf(s, s), [&](int id) {
        const Candidate& c = candidates[id];
        if (c.isRope()) {
            if (const std::optional<int> segment = segmentCovering(ropes[c.source], c, s)) {
                coverage.ropeSegments[c.source].push_back(*segment);
            }
        } else if (faceCovers(cloths[c.source], c.index, s)) {
            coverage.clothFaces[c.source].push_back(c.index);
        }
    });
    return coverage;
}

void ApparentLayers::Impl::growLapsInRegion(const ClothData& cl, RegionShape& region,
                                            std::span<Layer> laps) const {
    // Grow all laps of the object at once, breadth first, across mesh edges inside the region, so that laps
    // of one sheet that join somewhere (a spiral) still split the region's faces between them.
    std::map<int, std::size_t> owner;
    std::vector<std::pair<int, std::size_t>> frontier;
    for (std::size_t l = 0; l < laps.size(); ++l) {
        for (int f : laps[l].fractions) {
            owner.emplace(f, l);
            frontier.push_back({f, l});
        }
    }
    for (std::size_t q = 0; q < frontier.size(); ++q) {
        const auto [f, l] = frontier[q];
        for (int side = 0; side < 3; ++side) {
            const int nb = cl.neighbour[f][side];
            if (nb < 0 || owner.contains(nb)) {
                continue;
            }
            const Point2& u = cl.xy[cl.faces[f][side]];
            const Point2& v = cl.xy[cl.faces[f][(side + 1) % 3]];
            if (!edgeInsideRegion(u, v, region) || !faceMeetsRegion(cl, nb, region)) {
                continue;
            }
            owner.emplace(nb, l);
            frontier.push_back({nb, l});
        }
    }
    for (Layer& lap : laps) {
        lap.fractions.clear();
    }
    for (const auto& [f, l] : owner) {
        laps[l].fractions.push_back(f);
    }
}

void ApparentLayers::Impl::appendClothLayers(const ClothData& cl, std::vector<int> faces, const Point2& s,
                                             RegionShape* region, std::vector<Layer>& result) const {
    const std::size_t first = result.size();
    for (const auto& [group, seed] : lapsOfFaces(cl, std::move(faces))) {
        result.push_back(clothLap(cl, seed, s));
    }
    if (region) {
        growLapsInRegion(cl, *region, std::span<Layer>(result).subspan(first));
    }
}

std::vector<Layer> ApparentLayers::Impl::layersAt(const Point2& s, RegionShape* region) const {
    Coverage coverage = coverageAt(s);
    std::vector<Layer> result;
    for (auto& [rope, segs] : coverage.ropeSegments) {
        appendRopeLayers(ropes[rope], std::move(segs), s, region, result);
    }
    for (auto& [cloth, faces] : coverage.clothFaces) {
        appendClothLayers(cloths[cloth], std::move(faces), s, region, result);
    }
    sortTopFirst(result);
    return result;
}

namespace {

int sharedCount(const std::vector<int>& a, const std::vector<int>& b) {
    int count = 0;
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i] < b[j]) {
            ++i;
        } else if (b[j] < a[i]) {
            ++j;
        } else {
            ++count;
            ++i;
            ++j;
        }
    }
    return count;
}

} // namespace

LayerBoundary ApparentLayers::Impl::classifyLocally(const std::vector<Layer>& here,
                                                    const std::vector<Layer>& there, std::size_t k,
                                                    const std::vector<int>& on) const {
    const Layer& lap = here[k];
    const int rope = ropeOfObject[lap.object];
    if (rope >= 0) {
        const int segs = ropes[rope].segments;
        const bool closed = ropes[rope].closed;
        for (std::size_t j = 0; j < there.size(); ++j) {
            if (there[j].object != lap.object) {
                continue;
            }
            for (int a : lap.segments) {
                for (int b : there[j].segments) {
                    const int d = std::abs(a - b);
                    if (d <= 1 || (closed && d == segs - 1)) {
                        return {LayerCrossing::Continues, int(j)};
                    }
                }
            }
        }
        return {};
    }
    const ClothData& cl = cloths[clothOfObject[lap.object]];
    const auto touches = [&](const std::vector<int>& a, const std::vector<int>& b) {
        for (int f : a) {
            for (int g : b) {
                if (f == g) {
                    return true;
                }
                for (int u : cl.faces[f]) {
                    for (int v : cl.faces[g]) {
                        if (u == v) {
                            return true;
                        }
                    }
                }
            }
        }
        return false;
    };
    for (std::size_t j = 0; j < there.size(); ++j) {
        if (there[j].object == lap.object && there[j].sheet == lap.sheet &&
            touches(lap.fractions, there[j].fractions)) {
            return {LayerCrossing::Continues, int(j)};
        }
    }
    for (int id : on) {
        const SegmentOwner& o = owners[id];
        if (o.object != lap.object || o.other < 0 ||
            std::find(lap.fractions.begin(), lap.fractions.end(), o.index) == lap.fractions.end()) {
            continue;
        }
        for (std::size_t i = 0; i < here.size(); ++i) {
            if (i != k && here[i].object == lap.object &&
                std::find(here[i].fractions.begin(), here[i].fractions.end(), o.other) !=
                    here[i].fractions.end()) {
                return {LayerCrossing::Folds, int(i)};
            }
        }
    }
    return {};
}

void ApparentLayers::Impl::classifyEdges() {
    for (std::size_t e = 0; e < map.edges.size(); ++e) {
        const PlanarMap::Edge& edge = map.edges[e];
        if (edge.faceLeft == edge.faceRight) {
            continue;
        }
        const Point2 m = 0.5 * (edge.a + edge.b);
        // The input segments this edge lies on.
        std::vector<int> on;
        segmentTree.query(boxOf(m, m), [&](int id) {
            if (distanceToSegment(m, segments[id].a, segments[id].b) <= tolerance) {
                on.push_back(id);
            }
        });
        std::sort(on.begin(), on.end());
        on.erase(std::unique(on.begin(), on.end()), on.end());
        const double length = (edge.b - edge.a).norm();
        const bool usable = length > 10 * tolerance;
        std::vector<Layer> lapsLeft, lapsRight;
        if (usable) {
            const Point2 normal = perp((edge.b - edge.a) / length);
            const double eps = std::min(100 * tolerance, 0.1 * length);
            lapsLeft = layersAt(m + eps * normal, nullptr);
            lapsRight = layersAt(m - eps * normal, nullptr);
        }
        for (int side = 0; side < 2; ++side) {
            const int here = regionOfFace[side == 0 ? edge.faceLeft : edge.faceRight];
            const int there = regionOfFace[side == 0 ? edge.faceRight : edge.faceLeft];
            if (here < 0) {
                continue;
            }
            Region& region = regions[here];
            RegionEdge re;
            re.mapEdge = int(e);
            re.neighbour = there;
            re.a = edge.a;
            re.b = edge.b;
            // Decide locally, just beside the edge on either side: the laps there, ranked by depth, are the
            // layers of the two regions (layers keep their depth order throughout a region).
            const std::vector<Layer>& lapsHere = side == 0 ? lapsLeft : lapsRight;
            const std::vector<Layer>& lapsThere = side == 0 ? lapsRight : lapsLeft;
            const bool local =
                usable && lapsHere.size() == region.layers.size() &&
                (there < 0 ? lapsThere.empty() : lapsThere.size() == regions[there].layers.size());
            if (local) {
                for (std::size_t li = 0; li < lapsHere.size(); ++li) {
                    re.layers.push_back(classifyLocally(lapsHere, lapsThere, li, on));
                }
                region.edges.push_back(std::move(re));
                continue;
            }
            for (std::size_t li = 0; li < region.layers.size(); ++li) {
                const Layer& layer = region.layers[li];
                LayerBoundary boundary;
                bool ends = false;
                int foldsInto = -1;
                const bool isRope = ropeOfObject[layer.object] >= 0;
                for (int id : on) {
                    const SegmentOwner& o = owners[id];
                    if (o.object != layer.object) {
                        continue;
                    }
                    if (isRope) {
                        ends =
                            ends || std::binary_search(layer.segments.begin(), layer.segments.end(), o.index);
                    } else if (std::binary_search(layer.fractions.begin(), layer.fractions.end(), o.index)) {
                        if (o.other < 0) {
                            ends = true;
                        } else {
                            for (std::size_t lj = 0; lj < region.layers.size(); ++lj) {
                                const Layer& other = region.layers[lj];
                                if (lj != li && other.object == layer.object &&
                                    std::binary_search(other.fractions.begin(), other.fractions.end(),
                                                       o.other)) {
                                    foldsInto = int(lj);
                                }
                            }
                            if (foldsInto < 0) {
                                ends = true;
                            }
                        }
                    }
                }
                if (foldsInto >= 0) {
                    boundary = {LayerCrossing::Folds, foldsInto};
                } else if (!ends && there >= 0) {
                    int best = -1, bestShared = 0;
                    const auto& theirs = regions[there].layers;
                    for (std::size_t lk = 0; lk < theirs.size(); ++lk) {
                        const Layer& other = theirs[lk];
                        if (other.object != layer.object || other.sheet != layer.sheet) {
                            continue;
                        }
                        // A rope's runs on the two sides share the segments that straddle the edge, or
                        // at least a sphere where the edge passes through a sphere's centre.
                        const int shared = isRope ? 2 * sharedCount(layer.segments, other.segments) +
                                                        sharedCount(layer.fractions, other.fractions)
                                                  : sharedCount(layer.fractions, other.fractions);
                        if (shared > bestShared) {
                            bestShared = shared;
                            best = int(lk);
                        }
                    }
                    if (best < 0 && !isRope) {
                        // A mesh edge along the boundary: the parts share vertices there, not faces.
                        const ClothData& cl = cloths[clothOfObject[layer.object]];
                        std::set<int> vertices;
                        for (int f : layer.fractions) {
                            for (int v : cl.faces[f]) {
                                if ((cl.xy[v] - m).norm() < 1e-6 * (edge.b - edge.a).norm() + tolerance ||
                                    distanceToSegment(cl.xy[v], edge.a, edge.b) <= tolerance) {
                                    vertices.insert(v);
                                }
                            }
                        }
                        for (std::size_t lk = 0; lk < theirs.size() && best < 0; ++lk) {
                            const Layer& other = theirs[lk];
                            if (other.object != layer.object || other.sheet != layer.sheet) {
                                continue;
                            }
                            for (int f : other.fractions) {
                                for (int v : cl.faces[f]) {
                                    if (vertices.contains(v)) {
                                        best = int(lk);
                                    }
                                }
                            }
                        }
                    }
                    if (best >= 0) {
                        boundary = {LayerCrossing::Continues, best};
                    }
                }
                re.layers.push_back(boundary);
            }
            region.edges.push_back(std::move(re));
        }
    }
}

namespace {

/// The box of all input segments (a point at the origin when there are none).
std::pair<Point2, Point2> segmentBounds(const std::vector<MapSegment>& segments) {
    Point2 lo = Point2::Constant(std::numeric_limits<double>::infinity());
    Point2 hi = -lo;
    for (const MapSegment& s : segments) {
        lo = lo.cwiseMin(s.a).cwiseMin(s.b);
        hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    }
    if (segments.empty()) {
        lo = hi = Point2::Zero();
    }
    return {lo, hi};
}

} // namespace

void ApparentLayers::Impl::clear() {
    map = {};
    regions.clear();
    regionOfFace.clear();
    listGraph.clear();
    ropes.clear();
    cloths.clear();
    segments.clear();
    owners.clear();
    candidates.clear();
    layers = 0;
}

void ApparentLayers::Impl::collectObjects(const Scene& scene) {
    ropeOfObject.assign(scene.objects.size(), -1);
    clothOfObject.assign(scene.objects.size(), -1);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        if (!object.active) {
            continue;
        }
        if (object.isRope()) {
            collectRope(int(o), object.rope());
        } else if (object.isCloth()) {
            collectCloth(int(o), object.cloth());
        } else {
            // A rod or ring as the chain of spheres that stands for it (its layers' fractions are those
            // spheres); a post stands for none, as nothing lies over or under it but over its top.
            collectRope(int(o), fixtureAsRope(object.fixture()));
        }
    }
}

void ApparentLayers::Impl::indexSegments() {
    const Point2 pad = Point2::Constant(2 * tolerance);
    std::vector<physics::Box> boxes;
    boxes.reserve(segments.size());
    for (const MapSegment& s : segments) {
        boxes.push_back(boxOf(s.a.cwiseMin(s.b) - pad, s.a.cwiseMax(s.b) + pad));
    }
    segmentTree.build(boxes);
}

void ApparentLayers::Impl::addRopeCandidates(int rope, std::vector<std::pair<Point2, Point2>>& boxes) {
    const RopeData& d = ropes[rope];
    const int n = int(d.centre.size());
    for (int k = 0; k < d.segments; ++k) {
        const int j = (k + 1) % n;
        candidates.push_back(Candidate::quad(rope, k));
        boxes.push_back({d.leftOut[k].cwiseMin(d.leftIn[j]).cwiseMin(d.rightOut[k]).cwiseMin(d.rightIn[j]),
                         d.leftOut[k].cwiseMax(d.leftIn[j]).cwiseMax(d.rightOut[k]).cwiseMax(d.rightIn[j])});
    }
    for (std::size_t w = 0; w < d.wedges.size(); ++w) {
        Point2 wlo = Point2::Constant(INFINITY), whi = -wlo;
        for (const Point2& q : d.wedges[w].second) {
            wlo = wlo.cwiseMin(q);
            whi = whi.cwiseMax(q);
        }
        candidates.push_back(Candidate::wedge(rope, int(w)));
        boxes.push_back({wlo, whi});
    }
    if (!d.closed && n >= 2) {
        const Point2 rr = Point2::Constant(d.radius);
        candidates.push_back(Candidate::startCap(rope));
        boxes.push_back({d.centre[0] - rr, d.centre[0] + rr});
        candidates.push_back(Candidate::endCap(rope));
        boxes.push_back({d.centre[n - 1] - rr, d.centre[n - 1] + rr});
    }
}

void ApparentLayers::Impl::addClothCandidates(int cloth, std::vector<std::pair<Point2, Point2>>& boxes) {
    const ClothData& d = cloths[cloth];
    for (std::size_t f = 0; f < d.faces.size(); ++f) {
        const Face& t = d.faces[f];
        candidates.push_back(Candidate::face(cloth, int(f)));
        boxes.push_back({d.xy[t[0]].cwiseMin(d.xy[t[1]]).cwiseMin(d.xy[t[2]]),
                         d.xy[t[0]].cwiseMax(d.xy[t[1]]).cwiseMax(d.xy[t[2]])});
    }
}

void ApparentLayers::Impl::indexCandidates() {
    std::vector<std::pair<Point2, Point2>> boxes;
    for (std::size_t r = 0; r < ropes.size(); ++r) {
        addRopeCandidates(int(r), boxes);
    }
    for (std::size_t c = 0; c < cloths.size(); ++c) {
        addClothCandidates(int(c), boxes);
    }
    const Point2 pad = Point2::Constant(2 * tolerance);
    std::vector<physics::Box> padded;
    padded.reserve(boxes.size());
    for (const auto& [lo, hi] : boxes) {
        padded.push_back(boxOf(lo - pad, hi + pad));
    }
    candidateTree.build(padded);
}

void ApparentLayers::Impl::findRegions(double minArea) {
    regionOfFace.assign(map.faces.size(), -1);
    for (std::size_t f = 0; f < map.faces.size(); ++f) {
        const PlanarMap::Face& face = map.faces[f];
        if (face.unbounded || face.area <= minArea) {
            continue;
        }
        Region region;
        region.mapFace = int(f);
        region.area = face.area;
        region.rings = face.rings;
        region.sample = sampleOf(region.rings);
        RegionShape shape(region.rings);
        region.layers = layersAt(region.sample, &shape);
        if (region.layers.empty()) {
            continue;
        }
        region.id = int(regions.size());
        regionOfFace[f] = region.id;
        layers += int(region.layers.size());
        regions.push_back(std::move(region));
    }
}

void ApparentLayers::Impl::buildListGraph() {
    std::set<std::pair<int, int>> graph;
    for (const Region& region : regions) {
        if (region.layers.size() < 2) {
            continue;
        }
        for (const RegionEdge& e : region.edges) {
            if (e.neighbour < 0 || regions[e.neighbour].layers.size() < 2) {
                continue;
            }
            for (const LayerBoundary& b : e.layers) {
                if (b.kind == LayerCrossing::Continues) {
                    graph.insert({std::min(region.id, e.neighbour), std::max(region.id, e.neighbour)});
                    break;
                }
            }
        }
    }
    listGraph.assign(graph.begin(), graph.end());
}

void ApparentLayers::Impl::indexRegions(const Point2& lo, const Point2& hi) {
    regionGrid.reset(lo, hi, regions.size() * 4);
    for (const Region& region : regions) {
        Point2 rlo = Point2::Constant(std::numeric_limits<double>::infinity()), rhi = -rlo;
        for (const Point2& p : region.rings.front()) {
            rlo = rlo.cwiseMin(p);
            rhi = rhi.cwiseMax(p);
        }
        regionGrid.insert(rlo, rhi, region.id);
    }
}

void ApparentLayers::Impl::dropBuildData() {
    ropes.clear();
    cloths.clear();
    candidates.clear();
    candidateTree = {};
    segmentTree = {};
    segments.clear();
    owners.clear();
}

void ApparentLayers::Impl::build(const Scene& scene) {
    const auto start = std::chrono::steady_clock::now();
    clear();
    collectObjects(scene);
    map = buildPlanarMap(segments);
    const auto mapped = std::chrono::steady_clock::now();
    const auto [lo, hi] = segmentBounds(segments);
    tolerance = 1e-9 * std::max(1.0, (hi - lo).norm());
    indexSegments();
    indexCandidates();
    findRegions(options.minRelativeArea * (hi - lo).squaredNorm());
    classifyEdges();
    buildListGraph();
    indexRegions(lo, hi);
    dropBuildData();
    const auto end = std::chrono::steady_clock::now();
    timing.planarMapMs = std::chrono::duration<double, std::milli>(mapped - start).count();
    timing.listGraphMs = std::chrono::duration<double, std::milli>(end - mapped).count();
}

ApparentLayers::ApparentLayers(const Scene& scene, const LayerOptions& options)
    : impl_(std::make_unique<Impl>()) {
    impl_->options = options;
    impl_->build(scene);
}

ApparentLayers::~ApparentLayers() = default;
ApparentLayers::ApparentLayers(ApparentLayers&&) noexcept = default;
ApparentLayers& ApparentLayers::operator=(ApparentLayers&&) noexcept = default;

void ApparentLayers::rebuild(const Scene& scene) {
    impl_->build(scene);
}

const std::vector<Region>& ApparentLayers::regions() const {
    return impl_->regions;
}
const PlanarMap& ApparentLayers::planarMap() const {
    return impl_->map;
}
const std::vector<std::pair<int, int>>& ApparentLayers::listGraph() const {
    return impl_->listGraph;
}
int ApparentLayers::layerCount() const {
    return impl_->layers;
}
LayerTiming ApparentLayers::timing() const {
    return impl_->timing;
}

int ApparentLayers::regionAt(double x, double y) const {
    const Point2 p(x, y);
    for (int id : impl_->regionGrid.at(p)) {
        if (insideRings(impl_->regions[id].rings, p)) {
            return id;
        }
    }
    return -1;
}

std::vector<int> ApparentLayers::listGraphComponent(int region) const {
    const auto& regions = impl_->regions;
    if (region < 0 || region >= int(regions.size()) || regions[region].layers.size() < 2) {
        return {};
    }
    std::vector<std::vector<int>> adjacent(regions.size());
    for (const auto& [a, b] : impl_->listGraph) {
        adjacent[a].push_back(b);
        adjacent[b].push_back(a);
    }
    std::vector<char> seen(regions.size(), 0);
    std::vector<int> stack{region}, component;
    seen[region] = 1;
    while (!stack.empty()) {
        const int r = stack.back();
        stack.pop_back();
        component.push_back(r);
        for (int n : adjacent[r]) {
            if (!seen[n]) {
                seen[n] = 1;
                stack.push_back(n);
            }
        }
    }
    std::sort(component.begin(), component.end());
    return component;
}

ApparentLayers computeApparentLayers(const Scene& scene, const LayerOptions& options) {
    return ApparentLayers(scene, options);
}

} // namespace ou::layers

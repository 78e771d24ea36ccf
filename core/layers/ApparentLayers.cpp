// Section 4.1.1: constructing the planar map, the regions, their layers and the list graph.

#include "layers/ApparentLayers.h"

#include "layers/LayersImpl.h"
#include "model/UnionFind.h"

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

/// The unit direction of each segment of a rope; a segment seen end-on borrows its neighbour's direction.
std::vector<Point2> segmentDirections(const RopeData& d) {
    const int n = int(d.centre.size());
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
    return dir;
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
    offsetRopeSides(d, segmentDirections(d));
    for (int k = 0; k < d.segments; ++k) {
        const int j = (k + 1) % n;
        addOutline(object, k, d.leftOut[k], d.leftIn[j]);
        addOutline(object, k, d.rightOut[k], d.rightIn[j]);
    }
    if (!d.closed) {
        capRopeEnds(d);
    }
    ropeOfObject[object] = int(ropes.size());
    ropes.push_back(std::move(d));
}

void ApparentLayers::Impl::addOutline(int object, int segment, const Point2& a, const Point2& b) {
    segments.push_back({a, b});
    owners.push_back({object, segment, -1});
}

void ApparentLayers::Impl::offsetRopeSides(RopeData& d, const std::vector<Point2>& dir) {
    // At a gentle bend both sides use the bisecting normal; at a sharp one (more than 60 degrees) the outer
    // side turns round an arc, as the tube does, and the inner side keeps one point, so that a hairpin's tip
    // is still enclosed.
    const int n = int(d.centre.size());
    d.leftIn.resize(n);
    d.leftOut.resize(n);
    d.rightIn.resize(n);
    d.rightOut.resize(n);
    for (int i = 0; i < n; ++i) {
        const bool hasPrev = i > 0 || d.closed;
        const bool hasNext = i < d.segments;
        const Point2 in = hasPrev ? dir[(i + d.segments - 1) % d.segments] : dir[i];
        const Point2 out = hasNext ? dir[i % d.segments] : in;
        const double turn = std::atan2(cross(in, out), in.dot(out));
        if (std::abs(turn) <= M_PI / 3) {
            const Point2& c = d.centre[i];
            const Point2 normal = perp((in + out).normalized());
            d.leftIn[i] = d.leftOut[i] = c + d.radius * normal;
            d.rightIn[i] = d.rightOut[i] = c - d.radius * normal;
            continue;
        }
        roundSharpBend(d, i, in, out, turn, hasNext ? i : i - 1);
    }
}

void ApparentLayers::Impl::roundSharpBend(RopeData& d, int i, const Point2& in, const Point2& out,
                                          double turn, int segment) {
    const Point2& c = d.centre[i];
    const Point2 bisector = in + out;
    const Point2 inner = bisector.norm() > 1e-6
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
    for (std::size_t a = 0; a + 1 < arc.size(); ++a) {
        addOutline(d.object, segment, arc[a], arc[a + 1]);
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

void ApparentLayers::Impl::capRopeEnds(RopeData& d) {
    const int n = int(d.centre.size());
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
        addOutline(d.object, 0, d.capStart[s], d.capStart[s + 1]);
        addOutline(d.object, d.segments - 1, d.capEnd[s], d.capEnd[s + 1]);
    }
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
    std::vector<geometry::Box> boxes;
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
    std::vector<geometry::Box> padded;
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

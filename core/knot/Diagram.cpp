#include "knot/Diagram.h"

#include "model/Fixture.h"
#include "model/Polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

namespace ou::knot {

bool DiagramComponent::isClosingSegment(std::size_t i) const {
    const std::size_t n = points.size();
    return sources[i % n].object < 0 || sources[(i + 1) % n].object < 0;
}

int Diagram::writhe() const {
    int sum = 0;
    for (const Crossing& c : crossings) {
        sum += c.sign;
    }
    return sum;
}

int Diagram::linkingNumber(int a, int b) const {
    int sum = 0;
    for (const Crossing& c : crossings) {
        if ((c.over.component == a && c.under.component == b) ||
            (c.over.component == b && c.under.component == a)) {
            sum += c.sign;
        }
    }
    return sum / 2;
}

namespace {

Vec2 xy(const Vec3& p) {
    return {p.x(), p.y()};
}

/// Twice the signed area of (a, b, c). Always called with the same argument order for the same segment, so
/// that a vertex shared by two segments gets the same value in both tests.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// The side of a point with respect to a line; a point exactly on the line counts as being on the left. This
/// is a consistent perturbation: a strand through a vertex of another crosses it once or twice, never zero
/// or one-and-a-half times.
bool leftOf(double o) {
    return o >= 0.0;
}

/// Drop points that project onto the previous one (and the last onto the first of a closed chain).
void dropProjectedDuplicates(std::vector<Vec3>& points, std::vector<PointSource>& sources, double eps,
                             bool closed) {
    std::vector<Vec3> p;
    std::vector<PointSource> s;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!p.empty() && (xy(points[i]) - xy(p.back())).norm() <= eps) {
            continue;
        }
        p.push_back(points[i]);
        s.push_back(sources[i]);
    }
    while (closed && p.size() > 1 && (xy(p.back()) - xy(p.front())).norm() <= eps) {
        p.pop_back();
        s.pop_back();
    }
    points = std::move(p);
    sources = std::move(s);
}

struct OpenRope {
    int object = -1;
    std::vector<Vec3> points;
    std::vector<PointSource> sources;
    /// Outward unit tangent at each end (0: start, 1: end) and where its ray meets the closing circle.
    Vec2 tangent[2];
    double angle[2] = {0.0, 0.0};
};

/// Outward tangent at one end, averaged over about two sphere diameters to be robust to jitter.
Vec2 endTangent(const std::vector<Vec3>& pts, bool atStart, double radius) {
    const std::size_t n = pts.size();
    const Vec2 end = xy(atStart ? pts.front() : pts.back());
    Vec2 inner = end;
    for (std::size_t k = 1; k < n; ++k) {
        inner = xy(atStart ? pts[k] : pts[n - 1 - k]);
        if ((inner - end).norm() >= 4.0 * radius) {
            break;
        }
    }
    Vec2 d = end - inner;
    if (d.norm() == 0.0) {
        d = Vec2(1.0, 0.0);
    }
    return d.normalized();
}

/// Distance along the ray from p (inside the circle) in direction d to the circle.
double rayToCircle(const Vec2& p, const Vec2& d, const Vec2& centre, double radius) {
    const Vec2 w = p - centre;
    const double b = w.dot(d);
    const double c = w.squaredNorm() - radius * radius;
    return -b + std::sqrt(std::max(0.0, b * b - c));
}

struct EndRef {
    int rope = 0;
    int side = 0;
    auto operator<=>(const EndRef&) const = default;
};

struct ClosingArc {
    EndRef from, to;
    /// Plane points from just outside `from` to just outside `to`.
    std::vector<Vec2> points;
};

/// Count components when rope ends are joined by `partner`.
int countComponents(int ropes, const std::map<EndRef, EndRef>& partner) {
    std::vector<bool> seen(ropes, false);
    int count = 0;
    for (int r = 0; r < ropes; ++r) {
        if (seen[r]) {
            continue;
        }
        ++count;
        EndRef at{r, 1};
        seen[r] = true;
        for (;;) {
            const EndRef next = partner.at(at);
            if (next == EndRef{r, 0}) {
                break;
            }
            seen[next.rope] = true;
            at = {next.rope, 1 - next.side};
        }
    }
    return count;
}

/// A segment of a component of the diagram: its index along the component, its ends in the plane and their
/// heights.
struct ProjectedSegment {
    int component;
    int index;
    Vec2 a, b;
    double za, zb;
};

/// Every segment of every component (a closed chain's last segment joins its last point to its first), and
/// the box of their points in `box`.
std::vector<ProjectedSegment> projectedSegments(const std::vector<DiagramComponent>& components,
                                                Bounds& box) {
    std::vector<ProjectedSegment> segments;
    for (std::size_t ci = 0; ci < components.size(); ++ci) {
        const auto& pts = components[ci].points;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const Vec3& a = pts[i];
            const Vec3& b = pts[(i + 1) % pts.size()];
            segments.push_back({int(ci), int(i), xy(a), xy(b), a.z(), b.z()});
            box.add(a);
        }
    }
    return segments;
}

/// The broad phase of the crossing test: a uniform grid over the segments' box with about one segment per
/// cell; each cell lists the segments whose boxes meet it.
struct SegmentGrid {
    double x0 = 0.0, y0 = 0.0;
    double cell = 1.0;
    int gx = 1, gy = 1;
    std::vector<std::vector<int>> cells;

    std::pair<int, int> cellOf(double x, double y) const {
        const int cx = std::clamp(int((x - x0) / cell), 0, gx - 1);
        const int cy = std::clamp(int((y - y0) / cell), 0, gy - 1);
        return std::pair{cx, cy};
    }
    const std::vector<int>& at(int x, int y) const { return cells[std::size_t(y) * gx + x]; }
};

SegmentGrid segmentGrid(const std::vector<ProjectedSegment>& segments, const Bounds& box, double width,
                        double height, double scale) {
    double total = 0.0;
    for (const ProjectedSegment& s : segments) {
        total += (s.b - s.a).norm();
    }
    SegmentGrid grid;
    grid.x0 = box.min.x();
    grid.y0 = box.min.y();
    grid.cell = std::max(2.0 * total / double(segments.size()), scale / 2048.0);
    grid.cell = std::max(grid.cell, std::sqrt(width * height / (4.0 * double(segments.size()))));
    grid.gx = int(width / grid.cell) + 1;
    grid.gy = int(height / grid.cell) + 1;
    grid.cells.resize(std::size_t(grid.gx) * std::size_t(grid.gy));
    for (std::size_t k = 0; k < segments.size(); ++k) {
        const ProjectedSegment& s = segments[k];
        const auto [x0, y0] = grid.cellOf(std::min(s.a.x(), s.b.x()), std::min(s.a.y(), s.b.y()));
        const auto [x1, y1] = grid.cellOf(std::max(s.a.x(), s.b.x()), std::max(s.a.y(), s.b.y()));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                grid.cells[std::size_t(y) * grid.gx + x].push_back(int(k));
            }
        }
    }
    return grid;
}

/// The crossing of two segments, if their projections cross: which is over (heights within `tieEps` are a
/// tie, broken by strand order) and its sign. Not onClosure, which needs the components.
std::optional<Crossing> crossingOf(const ProjectedSegment& p, const ProjectedSegment& q, double tieEps) {
    const double pq0 = orient(p.a, p.b, q.a), pq1 = orient(p.a, p.b, q.b);
    const double qp0 = orient(q.a, q.b, p.a), qp1 = orient(q.a, q.b, p.b);
    if (leftOf(pq0) == leftOf(pq1) || leftOf(qp0) == leftOf(qp1)) {
        return std::nullopt;
    }
    const double t = std::clamp(qp0 / (qp0 - qp1), 0.0, 1.0);
    const double u = std::clamp(pq0 / (pq0 - pq1), 0.0, 1.0);
    const double zp = p.za + t * (p.zb - p.za);
    const double zq = q.za + u * (q.zb - q.za);
    Crossing c;
    c.point = p.a + t * (p.b - p.a);
    const StrandPoint sp{p.component, p.index, t}, sq{q.component, q.index, u};
    bool pOver = zp > zq;
    if (std::abs(zp - zq) <= tieEps) {
        c.tie = true;
        pOver = std::pair(p.component, p.index) < std::pair(q.component, q.index);
    }
    c.over = pOver ? sp : sq;
    c.under = pOver ? sq : sp;
    c.overZ = pOver ? zp : zq;
    c.underZ = pOver ? zq : zp;
    const Vec2 dOver = pOver ? Vec2(p.b - p.a) : Vec2(q.b - q.a);
    const Vec2 dUnder = pOver ? Vec2(q.b - q.a) : Vec2(p.b - p.a);
    c.sign = cross2(dOver, dUnder) > 0.0 ? 1 : -1;
    return c;
}

class DiagramBuilder {
public:
    Diagram diagram;

    void addClosedChain(std::vector<Vec3> points, std::vector<PointSource> sources, std::string id,
                        std::string color) {
        DiagramComponent c;
        c.points = std::move(points);
        c.sources = std::move(sources);
        c.objectIds.push_back(std::move(id));
        c.color = std::move(color);
        diagram.components.push_back(std::move(c));
    }

    /// The crossings of the components' projections, over and under by height.
    void findCrossings();
    /// Warn of the crossings whose strands were at one height.
    void warnOfTies();
    void orderPassages();
};

void DiagramBuilder::findCrossings() {
    Bounds box;
    const std::vector<ProjectedSegment> segments = projectedSegments(diagram.components, box);
    if (segments.size() < 2) {
        return;
    }
    const double width = std::max(box.max.x() - box.min.x(), 1e-12);
    const double height = std::max(box.max.y() - box.min.y(), 1e-12);
    const double scale = std::max(width, height);
    const double tieEps = 1e-12 * std::max(scale, box.max.z() - box.min.z());
    const SegmentGrid grid = segmentGrid(segments, box, width, height, scale);

    const auto adjacent = [&](const ProjectedSegment& p, const ProjectedSegment& q) {
        if (p.component != q.component) {
            return false;
        }
        const int n = int(diagram.components[p.component].points.size());
        const int d = std::abs(p.index - q.index);
        return d <= 1 || d == n - 1;
    };

    for (int y = 0; y < grid.gy; ++y) {
        for (int x = 0; x < grid.gx; ++x) {
            const auto& list = grid.at(x, y);
            for (std::size_t i = 0; i < list.size(); ++i) {
                for (std::size_t j = i + 1; j < list.size(); ++j) {
                    const ProjectedSegment& p = segments[list[i]];
                    const ProjectedSegment& q = segments[list[j]];
                    // Test each pair once: in the cell holding the low corner of the overlap of the boxes.
                    const auto [ox, oy] =
                        grid.cellOf(std::max(std::min(p.a.x(), p.b.x()), std::min(q.a.x(), q.b.x())),
                                    std::max(std::min(p.a.y(), p.b.y()), std::min(q.a.y(), q.b.y())));
                    if (ox != x || oy != y || adjacent(p, q)) {
                        continue;
                    }
                    std::optional<Crossing> c = crossingOf(p, q, tieEps);
                    if (!c) {
                        continue;
                    }
                    const auto& cp = diagram.components[p.component];
                    const auto& cq = diagram.components[q.component];
                    c->onClosure = cp.isClosingSegment(p.index) || cq.isClosingSegment(q.index);
                    diagram.crossings.push_back(*c);
                }
            }
        }
    }
    warnOfTies();
}

void DiagramBuilder::warnOfTies() {
    int ties = 0;
    for (const Crossing& c : diagram.crossings) {
        ties += c.tie ? 1 : 0;
    }
    if (ties > 0) {
        diagram.warnings.push_back(std::to_string(ties) +
                                   " crossing(s) where both strands are at the same height: the strand "
                                   "that comes first in the scene is taken to be on top");
    }
}

void DiagramBuilder::orderPassages() {
    auto& d = diagram;
    d.passages.assign(d.components.size(), {});
    for (std::size_t k = 0; k < d.crossings.size(); ++k) {
        const Crossing& c = d.crossings[k];
        d.passages[c.over.component].push_back({int(k), true, c.over});
        d.passages[c.under.component].push_back({int(k), false, c.under});
    }
    for (auto& list : d.passages) {
        std::sort(list.begin(), list.end(), [](const Passage& a, const Passage& b) {
            return std::tie(a.at.segment, a.at.t, a.crossing, a.over) <
                   std::tie(b.at.segment, b.at.t, b.crossing, b.over);
        });
    }
    // Renumber the crossings in the order they are first met.
    std::vector<int> newIndex(d.crossings.size(), -1);
    int next = 0;
    for (const auto& list : d.passages) {
        for (const Passage& p : list) {
            if (newIndex[p.crossing] < 0) {
                newIndex[p.crossing] = next++;
            }
        }
    }
    std::vector<Crossing> ordered(d.crossings.size());
    for (std::size_t k = 0; k < d.crossings.size(); ++k) {
        ordered[newIndex[k]] = d.crossings[k];
    }
    d.crossings = std::move(ordered);
    for (auto& list : d.passages) {
        for (Passage& p : list) {
            p.crossing = newIndex[p.crossing];
        }
    }
}

/// Whether an object stays out of the diagram: a cloth, or inactive or hidden and not asked for.
bool leftOut(const SceneObject& o, const DiagramOptions& options) {
    return !inDiagram(o, options);
}

/// The box of the ropes in the diagram and their largest radius.
struct RopeBox {
    Bounds box;
    double maxRadius = 0.0;
};

/// The box and the largest radius of the ropes the diagram takes.
RopeBox ropeBox(const Scene& scene, const DiagramOptions& options) {
    RopeBox out;
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
        const SceneObject& o = scene.objects[oi];
        if (leftOut(o, options)) {
            continue;
        }
        if (o.isFixed()) {
            out.box.add(objectBounds(o)); // its closure goes round it too
            continue;
        }
        const Rope& rope = o.rope();
        for (const Vec3& p : rope.points) {
            out.box.add(p);
        }
        out.maxRadius = std::max(out.maxRadius, rope.radius);
    }
    return out;
}

/// Add each closed rope to the diagram as a chain; return the open ropes, with their end tangents.
std::vector<OpenRope> addRopes(const Scene& scene, const DiagramOptions& options, double eps,
                               DiagramBuilder& builder) {
    std::vector<OpenRope> open;
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
        const SceneObject& o = scene.objects[oi];
        if (leftOut(o, options) || o.isFixed()) {
            continue;
        }
        const Rope& rope = o.rope();
        std::vector<Vec3> pts = rope.points;
        std::vector<PointSource> src;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            src.push_back({int(oi), int(i)});
        }
        dropProjectedDuplicates(pts, src, eps, rope.closed);
        if (pts.size() < 2) {
            builder.diagram.warnings.push_back("rope '" + o.id +
                                               "' has fewer than two distinct points seen " +
                                               "from above: left out of the knot diagram");
            continue;
        }
        if (rope.closed && pts.size() >= 3) {
            builder.addClosedChain(std::move(pts), std::move(src), o.id, o.color);
        } else {
            OpenRope r;
            r.object = int(oi);
            r.tangent[0] = endTangent(pts, true, rope.radius);
            r.tangent[1] = endTangent(pts, false, rope.radius);
            r.points = std::move(pts);
            r.sources = std::move(src);
            open.push_back(std::move(r));
        }
    }
    return open;
}

/// Where open ropes are closed: a circle well outside the picture, and heights above everything.
struct ClosingCircle {
    Vec2 centre;
    double radius = 0.0;
    /// The picture's size in the plane: the rise of each closing arc and the spacing of their heights.
    double extent = 0.0;
    /// How far beyond a rope's end its closing arc begins.
    double step = 0.0;
    /// Where the lowest closing arc begins, above everything.
    double zTop = 0.0;
};

/// The closing circle for the ropes' box.
ClosingCircle closingCircle(const RopeBox& ropes) {
    ClosingCircle c;
    c.centre = 0.5 * (xy(ropes.box.min) + xy(ropes.box.max));
    c.extent = std::max((xy(ropes.box.max) - xy(ropes.box.min)).norm(), 1e-9);
    c.radius = 0.75 * c.extent + 4.0 * ropes.maxRadius + 1e-9;
    c.step = c.extent * 1e-3;
    c.zTop = ropes.box.max.z() + 10.0 * c.extent;
    return c;
}

/// The end of an open rope in the plane.
Vec2 endPoint(const OpenRope& r, int side) {
    return xy(side == 0 ? r.points.front() : r.points.back());
}

/// For each end of each open rope: the angle at which its outward ray meets the closing circle.
void aimEndsAtCircle(std::vector<OpenRope>& open, const ClosingCircle& circle) {
    for (OpenRope& r : open) {
        for (int side = 0; side < 2; ++side) {
            const Vec2 p = endPoint(r, side);
            const double s = rayToCircle(p, r.tangent[side], circle.centre, circle.radius);
            const Vec2 hit = p + s * r.tangent[side] - circle.centre;
            r.angle[side] = std::atan2(hit.y(), hit.x());
        }
    }
}

/// Each end's partner in a set of pairs.
std::map<EndRef, EndRef> partnersOf(const std::vector<std::pair<EndRef, EndRef>>& pairs) {
    std::map<EndRef, EndRef> partner;
    for (const auto& [x, y] : pairs) {
        partner[x] = y;
        partner[y] = x;
    }
    return partner;
}

/// Which ends the closing arcs join, in pairs ordered round the circle.
std::vector<std::pair<EndRef, EndRef>> pairEnds(const std::vector<OpenRope>& open, Closure closure) {
    std::vector<EndRef> ends;
    for (int k = 0; k < int(open.size()); ++k) {
        ends.push_back({k, 0});
        ends.push_back({k, 1});
    }
    std::sort(ends.begin(), ends.end(), [&](const EndRef& a, const EndRef& b) {
        return std::pair(open[a.rope].angle[a.side], a) < std::pair(open[b.rope].angle[b.side], b);
    });
    // Candidate pairings: neighbours (0,1)(2,3)... or (1,2)(3,4)...(last,0); or each rope by itself.
    std::vector<std::pair<EndRef, EndRef>> pairs;
    if (closure == Closure::EachRope) {
        for (int k = 0; k < int(open.size()); ++k) {
            pairs.push_back({{k, 1}, {k, 0}});
        }
        return pairs;
    }
    const int n = int(ends.size());
    std::vector<std::pair<EndRef, EndRef>> a, b;
    for (int i = 0; i < n; i += 2) {
        a.push_back({ends[i], ends[i + 1]});
        b.push_back({ends[i + 1], ends[(i + 2) % n]});
    }
    const int ca = countComponents(int(open.size()), partnersOf(a));
    const int cb = countComponents(int(open.size()), partnersOf(b));
    pairs = cb < ca ? b : a;
    return pairs;
}

/// The closing arc from end e to end f: along e's tangent to the circle of radius rk, round it, to f.
ClosingArc closingArc(const std::vector<OpenRope>& open, EndRef e, EndRef f, double rk,
                      const ClosingCircle& circle, Closure closure) {
    const Vec2& centre = circle.centre;
    const OpenRope& re = open[e.rope];
    const OpenRope& rf = open[f.rope];
    const Vec2 pe = endPoint(re, e.side);
    const Vec2 pf = endPoint(rf, f.side);
    const Vec2 de = re.tangent[e.side], df = rf.tangent[f.side];
    const Vec2 he = pe + rayToCircle(pe, de, centre, rk) * de;
    const Vec2 hf = pf + rayToCircle(pf, df, centre, rk) * df;
    double a0 = std::atan2((he - centre).y(), (he - centre).x());
    double a1 = std::atan2((hf - centre).y(), (hf - centre).x());
    // Neighbour pairs go counterclockwise from the first end to the second; a rope closed by itself takes the
    // shorter way.
    double sweep = a1 - a0;
    if (closure == Closure::EachRope) {
        while (sweep > std::numbers::pi) {
            sweep -= 2.0 * std::numbers::pi;
        }
        while (sweep < -std::numbers::pi) {
            sweep += 2.0 * std::numbers::pi;
        }
    } else {
        while (sweep < 0.0) {
            sweep += 2.0 * std::numbers::pi;
        }
    }
    ClosingArc arc{e, f, {}};
    arc.points.push_back(pe + circle.step * de);
    arc.points.push_back(he);
    const int samples = std::max(2, int(std::ceil(std::abs(sweep) / (std::numbers::pi / 36.0))));
    for (int i = 1; i < samples; ++i) {
        const double a = a0 + sweep * double(i) / double(samples);
        arc.points.push_back(centre + rk * Vec2(std::cos(a), std::sin(a)));
    }
    arc.points.push_back(hf);
    arc.points.push_back(pf + circle.step * df);
    return arc;
}

using ClosingArcs = std::map<std::pair<EndRef, EndRef>, ClosingArc>;

/// The closing arc of each pair, each on its own circle so that arcs of different pairs never overlap.
ClosingArcs closingArcs(const std::vector<OpenRope>& open,
                        const std::vector<std::pair<EndRef, EndRef>>& pairs, const ClosingCircle& circle,
                        Closure closure) {
    ClosingArcs arcs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const auto [e, f] = pairs[k];
        const double rk = circle.radius * (1.0 + 0.05 * double(k));
        arcs[{e, f}] = closingArc(open, e, f, rk, circle, closure);
    }
    return arcs;
}

/// The plane points of the closing arc that leaves at end `out` and arrives at end `in`, in that order.
std::vector<Vec2> arcPoints(const ClosingArcs& arcs, EndRef out, EndRef in) {
    std::vector<Vec2> pts;
    if (arcs.count({out, in})) {
        pts = arcs.at({out, in}).points;
    } else {
        pts = arcs.at({in, out}).points;
        std::reverse(pts.begin(), pts.end());
    }
    return pts;
}

/// Join the open ropes by their closing arcs into components and add those to the diagram.
void addClosedOpenRopes(const Scene& scene, const std::vector<OpenRope>& open,
                        const std::map<EndRef, EndRef>& partner, const ClosingArcs& arcs,
                        const ClosingCircle& circle, double eps, DiagramBuilder& builder) {
    // Walk the components: start at the lowest unused rope, at its start, along its own direction.
    std::vector<bool> used(open.size(), false);
    int arcLevel = 0;
    for (int r0 = 0; r0 < int(open.size()); ++r0) {
        if (used[r0]) {
            continue;
        }
        DiagramComponent c;
        c.color = scene.objects[open[r0].object].color;
        EndRef at{r0, 0};
        do {
            const OpenRope& r = open[at.rope];
            used[at.rope] = true;
            c.objectIds.push_back(scene.objects[r.object].id);
            const std::size_t n = r.points.size();
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t k = at.side == 0 ? i : n - 1 - i;
                c.points.push_back(r.points[k]);
                c.sources.push_back(r.sources[k]);
            }
            const EndRef out{at.rope, 1 - at.side};
            const EndRef in = partner.at(out);
            const std::vector<Vec2> pts = arcPoints(arcs, out, in);
            // The closing arc rises monotonically, above everything and above earlier arcs.
            const double z0 = circle.zTop + 3.0 * circle.extent * double(arcLevel++);
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const double z = z0 + circle.extent * double(i) / double(pts.size() - 1);
                c.points.push_back(Vec3(pts[i].x(), pts[i].y(), z));
                c.sources.push_back({});
            }
            at = in;
        } while (!(at == EndRef{r0, 0}));
        dropProjectedDuplicates(c.points, c.sources, eps, true);
        builder.diagram.components.push_back(std::move(c));
    }
}

/// Close the open ropes outside the picture, by arcs above everything, and add the closed components.
void closeOpenRopes(const Scene& scene, const DiagramOptions& options, const RopeBox& ropes, double eps,
                    std::vector<OpenRope>& open, DiagramBuilder& builder) {
    const ClosingCircle circle = closingCircle(ropes);
    aimEndsAtCircle(open, circle);
    const std::vector<std::pair<EndRef, EndRef>> pairs = pairEnds(open, options.closure);
    const ClosingArcs arcs = closingArcs(open, pairs, circle, options.closure);
    addClosedOpenRopes(scene, open, partnersOf(pairs), arcs, circle, eps, builder);
}

/// A fixture's component as it is laid down: its own points (numbered along the fixture) and the closing
/// ones, far outside the picture (at `far` from the closing circle's centre).
struct FixtureChain {
    int object = -1;
    Vec2 centre;
    double far = 0.0;
    std::vector<Vec3> pts;
    std::vector<PointSource> src;

    void own(const Vec3& p) {
        src.push_back({object, int(pts.size())});
        pts.push_back(p);
    }
    void closing(const Vec3& p) {
        pts.push_back(p);
        src.push_back({-1, -1});
    }
    double angle(const Vec2& p) const { return std::atan2(p.y() - centre.y(), p.x() - centre.x()); }
    /// Round the outside at height z, from angle a to angle b counterclockwise.
    void roundOutside(double a, double b, double z) {
        while (b <= a) {
            b += 2.0 * std::numbers::pi;
        }
        const int n = std::max(4, int(std::ceil(48.0 * (b - a) / (2.0 * std::numbers::pi))));
        for (int i = 1; i < n; ++i) {
            const double t = a + (b - a) * i / n;
            closing(Vec3(centre.x() + far * std::cos(t), centre.y() + far * std::sin(t), z));
        }
    }
};

/// A ring as its tube's centre circle. A ring seen edge on projects to a segment: tilted within its tube
/// (the core circle moves less than half the tube, through nothing), it projects to a thin ellipse.
void addRing(Fixture f, FixtureChain& chain) {
    const double least = std::min(0.5, 0.5 * f.tube / f.radius);
    Vec3 n = f.normal.normalized();
    if (std::abs(n.z()) < least) {
        const Vec2 h = n.head<2>().normalized();
        n = Vec3(h.x() * std::sqrt(1.0 - least * least), h.y() * std::sqrt(1.0 - least * least),
                 n.z() < 0 ? -least : least);
    }
    f.normal = n;
    for (const Vec3& p : fixtureAxis(f, 0.5 * f.tube)) {
        chain.own(p);
    }
}

/// A rod as its axis, continued level beyond both ends past everything and closed at height `below`.
void addRod(const Fixture& f, double step, double below, FixtureChain& chain) {
    const Vec3 &from = f.points[0], &to = f.points[1];
    const Vec2 u = (to - from).head<2>().normalized();
    for (const Vec3& p : fixtureAxis(f, f.radius)) {
        chain.own(p);
    }
    const Vec2 endB = to.head<2>() + chain.far * u, endA = from.head<2>() - chain.far * u;
    chain.closing(Vec3(endB.x(), endB.y(), to.z()));
    const Vec2 outB = endB + step * u, outA = endA - step * u;
    chain.closing(Vec3(outB.x(), outB.y(), below));
    chain.roundOutside(chain.angle(outB), chain.angle(outA), below);
    chain.closing(Vec3(outA.x(), outA.y(), below));
    chain.closing(Vec3(endA.x(), endA.y(), from.z()));
}

/// A post, or a rod standing upright: its axis continued down through the ground, and from its top a
/// closing arc level with the top out to beyond everything, down below everything (to `below`) and back in
/// under the post's foot. The arc is drawn slanted across the post's inside so that the axis does not
/// project to a point. The ropes' own closing arcs run above the top and pass over it: a rope's closure does
/// not count as a turn round the post, only what lies round it below its top does.
void addPost(const Fixture& f, double step, double below, FixtureChain& chain) {
    const Vec2& centre = chain.centre;
    const Vec2 c = f.points[0].head<2>();
    const Vec2 d(1.0, 0.0);
    const double inside = 0.5 * f.tubeRadius();
    const double top = f.kind == FixtureKind::Post ? f.height : std::max(f.points[0].z(), f.points[1].z());
    chain.own(Vec3(c.x() - inside, c.y(), below));
    chain.own(Vec3(c.x() + inside, c.y(), top));
    const Vec2 toward = c + (chain.far - (c - centre).dot(d)) * d;
    chain.closing(Vec3(toward.x(), toward.y(), top));
    const Vec2 back = c - (chain.far + (c - centre).dot(d)) * d;
    chain.roundOutside(chain.angle(toward), chain.angle(back), top);
    chain.closing(Vec3(back.x(), back.y(), top));
    const Vec2 down = back - step * d;
    chain.closing(Vec3(down.x(), down.y(), below));
}

/// A fixture as a component, closed far outside the picture so that a hitch is a link: a ring, a rod or a
/// post (addRing, addRod, addPost).
void addFixtures(const Scene& scene, const DiagramOptions& options, const RopeBox& box, double eps,
                 DiagramBuilder& builder) {
    const ClosingCircle circle = closingCircle(box);
    const double far = 4.0 * circle.radius + circle.extent;
    const double below = -1000.0 * circle.extent;
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
        const SceneObject& o = scene.objects[oi];
        if (!o.isFixed() || leftOut(o, options)) {
            continue;
        }
        const Fixture f = o.fixture();
        FixtureChain chain;
        chain.object = int(oi);
        chain.centre = circle.centre;
        chain.far = far;
        if (f.kind == FixtureKind::Ring) {
            addRing(f, chain);
        } else if (f.kind == FixtureKind::Rod &&
                   (f.points[1] - f.points[0]).head<2>().norm() > 1e-9 * circle.extent) {
            addRod(f, circle.step, below, chain);
        } else {
            addPost(f, circle.step, below, chain);
        }
        dropProjectedDuplicates(chain.pts, chain.src, eps, true);
        if (chain.pts.size() >= 3) {
            builder.addClosedChain(std::move(chain.pts), std::move(chain.src), o.id, o.color);
        }
    }
}

} // namespace

bool inDiagram(const SceneObject& o, const DiagramOptions& options) {
    return !o.isCloth() && (o.active || options.includeInactive) && (o.visible || options.includeHidden);
}

Diagram buildDiagram(const Scene& scene, const DiagramOptions& options) {
    DiagramBuilder builder;
    const RopeBox ropes = ropeBox(scene, options);
    const double eps =
        ropes.box.empty() ? 0.0 : 1e-12 * std::max(1.0, (ropes.box.max - ropes.box.min).norm());
    std::vector<OpenRope> open = addRopes(scene, options, eps, builder);
    if (!open.empty()) {
        closeOpenRopes(scene, options, ropes, eps, open, builder);
    }
    addFixtures(scene, options, ropes, eps, builder);
    builder.findCrossings();
    builder.orderPassages();
    return std::move(builder.diagram);
}

Diagram buildDiagram(const std::vector<std::vector<Vec3>>& closedCurves) {
    DiagramBuilder builder;
    for (std::size_t k = 0; k < closedCurves.size(); ++k) {
        std::vector<Vec3> pts = closedCurves[k];
        std::vector<PointSource> src;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            src.push_back({int(k), int(i)});
        }
        dropProjectedDuplicates(pts, src, 0.0, true);
        if (pts.size() >= 3) {
            builder.addClosedChain(std::move(pts), std::move(src), "curve-" + std::to_string(k + 1),
                                   Scene::paletteColor(k));
        }
    }
    builder.findCrossings();
    builder.orderPassages();
    return std::move(builder.diagram);
}

std::optional<Vec2> followCrossing(const Scene& before, const Vec2& at, const Scene& after, double reach) {
    const Diagram was = buildDiagram(before);
    const Crossing* clicked = nullptr;
    for (const Crossing& c : was.crossings) {
        const double d = (c.point - at).norm();
        if (d <= reach && (!clicked || d < (clicked->point - at).norm())) {
            clicked = &c;
        }
    }
    if (!clicked) {
        return std::nullopt;
    }
    // Along each strand, how far (in segments) a crossing of `now` lies from the clicked one; the two
    // strands may have changed places over and under.
    const auto along = [](const StrandPoint& a, const StrandPoint& b) {
        return a.component != b.component ? std::numeric_limits<double>::infinity()
                                          : std::abs((a.segment + a.t) - (b.segment + b.t));
    };
    const Diagram now = buildDiagram(after);
    std::optional<Vec2> found;
    double best = std::numeric_limits<double>::infinity();
    for (const Crossing& c : now.crossings) {
        const double kept = along(c.over, clicked->over) + along(c.under, clicked->under);
        const double swapped = along(c.over, clicked->under) + along(c.under, clicked->over);
        const double d = std::min(kept, swapped);
        if (d < best) {
            best = d;
            found = c.point;
        }
    }
    constexpr double lost = 20.0; // segments: farther along, the strands cross elsewhere now
    return best <= lost ? found : std::nullopt;
}

} // namespace ou::knot

#include "knot/OrthogonalDrawing.h"

#include "model/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

namespace ou::knot {

namespace {

int tailOf(const PlaneRotation& g, int d) {
    return g.edges[std::size_t(d / 2)][d % 2 == 0 ? 0 : 1];
}
int headOf(const PlaneRotation& g, int d) {
    return g.edges[std::size_t(d / 2)][d % 2 == 0 ? 1 : 0];
}

/// Where each dart stands in the rotation of the vertex it leaves, or nothing when the rotation system does
/// not list every dart once at its own vertex.
std::optional<std::vector<int>> slotsOf(const PlaneRotation& g) {
    std::vector<int> slot(2 * g.edges.size(), -1);
    if (int(g.rotation.size()) != g.vertices) {
        return std::nullopt;
    }
    for (int v = 0; v < g.vertices; ++v) {
        const auto& r = g.rotation[std::size_t(v)];
        for (std::size_t s = 0; s < r.size(); ++s) {
            const int d = r[s];
            if (d < 0 || d >= int(slot.size()) || slot[std::size_t(d)] != -1 || tailOf(g, d) != v) {
                return std::nullopt;
            }
            slot[std::size_t(d)] = int(s);
        }
    }
    if (std::count(slot.begin(), slot.end(), -1) > 0) {
        return std::nullopt;
    }
    return slot;
}

// ---------------------------------------------------------------------------------------------------------
// Shape: where the edges bend.

/// A minimum cost flow by successive shortest paths (Bellman–Ford on the residual network: the networks
/// here have a node per face).
class MinCostFlow {
public:
    explicit MinCostFlow(int nodes) : adjacent_(std::size_t(nodes)) {}

    /// An arc of capacity `capacity` and cost `cost` per unit; returns its index.
    int add(int from, int to, int capacity, int cost) {
        const int e = int(arcs_.size());
        arcs_.push_back({to, capacity, cost});
        arcs_.push_back({from, 0, -cost});
        adjacent_[std::size_t(from)].push_back(e);
        adjacent_[std::size_t(to)].push_back(e + 1);
        return e;
    }

    /// Sends as much as it can from `source` to `sink`, cheapest first; returns the amount.
    int run(int source, int sink) {
        const int n = int(adjacent_.size());
        int sent = 0;
        for (;;) {
            std::vector<long> distance(std::size_t(n), std::numeric_limits<long>::max());
            std::vector<int> via(std::size_t(n), -1);
            std::vector<bool> queued(std::size_t(n), false);
            std::deque<int> queue = {source};
            distance[std::size_t(source)] = 0;
            while (!queue.empty()) {
                const int u = queue.front();
                queue.pop_front();
                queued[std::size_t(u)] = false;
                for (const int e : adjacent_[std::size_t(u)]) {
                    const Arc& a = arcs_[std::size_t(e)];
                    if (a.capacity > 0 && distance[std::size_t(u)] + a.cost < distance[std::size_t(a.to)]) {
                        distance[std::size_t(a.to)] = distance[std::size_t(u)] + a.cost;
                        via[std::size_t(a.to)] = e;
                        if (!queued[std::size_t(a.to)]) {
                            queued[std::size_t(a.to)] = true;
                            queue.push_back(a.to);
                        }
                    }
                }
            }
            if (via[std::size_t(sink)] == -1) {
                return sent;
            }
            int amount = std::numeric_limits<int>::max();
            for (int v = sink; v != source; v = arcs_[std::size_t(via[std::size_t(v)] ^ 1)].to) {
                amount = std::min(amount, arcs_[std::size_t(via[std::size_t(v)])].capacity);
            }
            for (int v = sink; v != source; v = arcs_[std::size_t(via[std::size_t(v)] ^ 1)].to) {
                arcs_[std::size_t(via[std::size_t(v)])].capacity -= amount;
                arcs_[std::size_t(via[std::size_t(v)] ^ 1)].capacity += amount;
            }
            sent += amount;
        }
    }

    /// The flow through arc `e` (what its reverse can send back).
    int flow(int e) const { return arcs_[std::size_t(e ^ 1)].capacity; }

private:
    struct Arc {
        int to, capacity, cost;
    };
    std::vector<Arc> arcs_;
    std::vector<std::vector<int>> adjacent_;
};

/// The turns of each edge walked from its tail (+1 left, −1 right), the fewest in all, with `outer` the
/// outer face; nothing when the flow cannot meet every face's need.
std::optional<std::vector<std::vector<int>>> bendsOf(const PlaneRotation& g,
                                                     const std::vector<std::vector<int>>& faces, int outer) {
    const int f = int(faces.size()), source = f, sink = f + 1;
    std::vector<int> faceOf(2 * g.edges.size());
    for (int i = 0; i < f; ++i) {
        for (const int d : faces[std::size_t(i)]) {
            faceOf[std::size_t(d)] = i;
        }
    }
    MinCostFlow flow(f + 2);
    int needed = 0;
    for (int i = 0; i < f; ++i) {
        // Left turns wanted beyond the right ones: a corner at a 4-valent vertex is a left turn.
        const int corners = int(faces[std::size_t(i)].size());
        const int want = i == outer ? -4 - corners : 4 - corners;
        if (want > 0) {
            flow.add(i, sink, want, 0);
            needed += want;
        } else if (want < 0) {
            flow.add(source, i, -want, 0);
        }
    }
    constexpr int unbounded = 1 << 28;
    std::vector<std::array<int, 2>> across(g.edges.size());
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
        const int left = faceOf[2 * e], right = faceOf[2 * e + 1];
        // A unit from the face left of the edge to the one right of it is a right turn along the edge.
        across[e] = {flow.add(left, right, unbounded, 1), flow.add(right, left, unbounded, 1)};
    }
    if (flow.run(source, sink) != needed) {
        return std::nullopt;
    }
    std::vector<std::vector<int>> turns(g.edges.size());
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
        const int right = flow.flow(across[e][0]), left = flow.flow(across[e][1]);
        const int net = left - right;
        turns[e].assign(std::size_t(std::abs(net)), net > 0 ? 1 : -1);
    }
    return turns;
}

// ---------------------------------------------------------------------------------------------------------
// The orthogonal representation as a grid graph, cut into rectangles and compacted.

/// Unit directions: 0 east, 1 north, 2 west, 3 south.
int turned(int direction, int by) {
    return ((direction + by) % 4 + 4) % 4;
}

/// The drawing's vertices (the graph's, its bends, and the points the rectangle cuts add) and its straight
/// segments as half-edges (h and h ^ 1 are twins), each leaving its vertex in one of the four directions.
class GridGraph {
public:
    int addVertex() {
        out_.push_back({-1, -1, -1, -1});
        return int(out_.size()) - 1;
    }

    /// A segment from u to v leaving u in `direction`; false when either end already has one that way.
    bool addSegment(int u, int v, int direction) {
        const int back = turned(direction, 2);
        if (out_[std::size_t(u)][std::size_t(direction)] != -1 ||
            out_[std::size_t(v)][std::size_t(back)] != -1) {
            return false;
        }
        const int h = int(half_.size());
        half_.push_back({u, v, direction});
        half_.push_back({v, u, back});
        out_[std::size_t(u)][std::size_t(direction)] = h;
        out_[std::size_t(v)][std::size_t(back)] = h + 1;
        return true;
    }

    /// Splits the segment of half-edge h at a new vertex; h then ends there. Returns the vertex.
    int split(int h) {
        const int x = addVertex();
        const Half was = half_[std::size_t(h)];
        const int twin = h ^ 1;
        half_[std::size_t(h)].to = x;
        half_[std::size_t(twin)].from = x;
        out_[std::size_t(x)][std::size_t(turned(was.direction, 2))] = twin;
        out_[std::size_t(was.to)][std::size_t(turned(was.direction, 2))] = -1; // the new segment takes it
        addSegment(x, was.to, was.direction);
        return x;
    }

    /// The half-edge after h round the face on its left: at the vertex it reaches, the leftmost way on.
    int next(int h) const {
        const Half& a = half_[std::size_t(h)];
        for (const int by : {1, 0, 3}) {
            if (const int o = out_[std::size_t(a.to)][std::size_t(turned(a.direction, by))]; o != -1) {
                return o;
            }
        }
        return h ^ 1;
    }

    /// The turn from h to the half-edge after it: +1 left, 0 straight on, −1 right, 2 back.
    int turn(int h) const {
        const int t = turned(half_[std::size_t(next(h))].direction, -half_[std::size_t(h)].direction);
        return t == 3 ? -1 : t;
    }

    /// The face left of h, as its half-edges from h.
    std::vector<int> face(int h) const {
        std::vector<int> f;
        int e = h;
        do {
            f.push_back(e);
            e = next(e);
        } while (e != h && f.size() <= half_.size());
        return f;
    }

    int from(int h) const { return half_[std::size_t(h)].from; }
    int to(int h) const { return half_[std::size_t(h)].to; }
    int direction(int h) const { return half_[std::size_t(h)].direction; }
    int halfCount() const { return int(half_.size()); }
    int vertexCount() const { return int(out_.size()); }
    bool free(int v, int direction) const { return out_[std::size_t(v)][std::size_t(direction)] == -1; }

private:
    struct Half {
        int from, to, direction;
    };
    std::vector<Half> half_;
    std::vector<std::array<int, 4>> out_;
};

/// Cuts every face but the outside of the box into rectangles: while a face has a reflex corner followed
/// by two convex ones (a "front"), a segment from the reflex corner straight on to the side after them cuts
/// a rectangle off. A face whose turns add up to a full left turn and still has a reflex corner has a front
/// (the runs of left turns between its right turns cannot all be single). False when a face is not closed
/// as a drawing's face is.
bool cutIntoRectangles(GridGraph& grid, int outside) {
    for (bool cut = true; cut;) {
        cut = false;
        std::vector<bool> seen(std::size_t(grid.halfCount()), false);
        for (int h0 = 0; h0 < grid.halfCount() && !cut; ++h0) {
            if (seen[std::size_t(h0)]) {
                continue;
            }
            const std::vector<int> face = grid.face(h0);
            std::vector<int> corners; // positions in `face` of the half-edges that turn at their end
            int total = 0;
            for (std::size_t i = 0; i < face.size(); ++i) {
                seen[std::size_t(face[i])] = true;
                const int t = grid.turn(face[i]);
                if (t == 2) {
                    return false;
                }
                if (t != 0) {
                    corners.push_back(int(i));
                    total += t;
                }
            }
            const bool isOutside = std::find(face.begin(), face.end(), outside) != face.end();
            if (isOutside ? total != -4 : total != 4) {
                return false;
            }
            if (isOutside) {
                continue;
            }
            const std::size_t k = corners.size();
            for (std::size_t c = 0; c < k && !cut; ++c) {
                const int reflex = face[std::size_t(corners[c])];
                if (grid.turn(reflex) != -1 || grid.turn(face[std::size_t(corners[(c + 1) % k])]) != 1 ||
                    grid.turn(face[std::size_t(corners[(c + 2) % k])]) != 1) {
                    continue;
                }
                const int side = face[(std::size_t(corners[(c + 2) % k]) + 1) % face.size()];
                const int corner = grid.to(reflex), ahead = grid.direction(reflex);
                if (!grid.free(corner, ahead) || grid.direction(side) != turned(ahead, 1)) {
                    return false;
                }
                const int x = grid.split(side);
                if (!grid.addSegment(corner, x, ahead)) {
                    return false;
                }
                cut = true;
            }
            if (!cut && k != 4) {
                return false; // a reflex corner and no front: not a face of a drawing
            }
        }
    }
    return true;
}

/// Longest paths of unit segments: the coordinate along `axis` (0 x, 1 y) of every vertex, or nothing when
/// the segments' order has a cycle.
std::optional<std::vector<double>> compact(const GridGraph& grid, int axis) {
    const int n = grid.vertexCount();
    UnionFind lines(static_cast<std::size_t>(n)); // vertices joined by segments square to the axis
    for (int h = 0; h < grid.halfCount(); h += 2) {
        if (grid.direction(h) % 2 != axis) {
            lines.unite(grid.from(h), grid.to(h));
        }
    }
    std::vector<std::vector<int>> after(static_cast<std::size_t>(n));
    std::vector<int> before(std::size_t(n), 0);
    for (int h = 0; h < grid.halfCount(); ++h) {
        if (grid.direction(h) == axis) { // east, or north
            const int a = lines.find(grid.from(h)), b = lines.find(grid.to(h));
            after[std::size_t(a)].push_back(b);
            ++before[std::size_t(b)];
        }
    }
    std::vector<double> at(std::size_t(n), 0.0);
    std::vector<int> ready;
    for (int v = 0; v < n; ++v) {
        if (lines.find(v) == v && before[std::size_t(v)] == 0) {
            ready.push_back(v);
        }
    }
    int placed = 0, lineCount = 0;
    for (int v = 0; v < n; ++v) {
        lineCount += lines.find(v) == v ? 1 : 0;
    }
    while (!ready.empty()) {
        const int v = ready.back();
        ready.pop_back();
        ++placed;
        for (const int w : after[std::size_t(v)]) {
            at[std::size_t(w)] = std::max(at[std::size_t(w)], at[std::size_t(v)] + 1.0);
            if (--before[std::size_t(w)] == 0) {
                ready.push_back(w);
            }
        }
    }
    if (placed != lineCount) {
        return std::nullopt;
    }
    std::vector<double> coordinate(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) {
        coordinate[std::size_t(v)] = at[std::size_t(lines.find(v))];
    }
    return coordinate;
}

/// Shortens a grid drawing (its points and the axis-parallel segments between them) along `axis` (0 x,
/// 1 y) as far as it goes: the points joined by segments square to the axis move together, and of two such
/// lines whose extents across the axis meet, the one before stays before, a unit or more. A rectangle cut
/// holds parts apart that could come closer (a row of loops each held out by the last); this keeps only
/// what keeps the drawing plane. Returns whether anything moved.
bool compactOnce(std::vector<Vec2>& points, const std::vector<std::array<int, 2>>& segments, int axis) {
    const int n = int(points.size()), across = 1 - axis;
    UnionFind lines(static_cast<std::size_t>(n));
    for (const auto& [a, b] : segments) {
        if (points[std::size_t(a)][axis] == points[std::size_t(b)][axis]) {
            lines.unite(a, b);
        }
    }
    std::vector<int> line(static_cast<std::size_t>(n), -1);
    std::vector<double> at, low, high;
    for (int v = 0; v < n; ++v) {
        const int r = lines.find(v);
        if (line[std::size_t(r)] == -1) {
            line[std::size_t(r)] = int(at.size());
            at.push_back(points[std::size_t(v)][axis]);
            low.push_back(points[std::size_t(v)][across]);
            high.push_back(points[std::size_t(v)][across]);
        }
        const std::size_t l = std::size_t(line[std::size_t(r)]);
        line[std::size_t(v)] = int(l);
        low[l] = std::min(low[l], points[std::size_t(v)][across]);
        high[l] = std::max(high[l], points[std::size_t(v)][across]);
    }
    const std::size_t m = at.size();
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });
    // Longest paths in the order the lines stand in: each as far back as the lines before it that it meets
    // allow.
    std::vector<double> moved(m, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
        const std::size_t b = order[i];
        for (std::size_t j = 0; j < i; ++j) {
            const std::size_t a = order[j];
            if (at[a] < at[b] && low[a] <= high[b] && low[b] <= high[a]) {
                moved[b] = std::max(moved[b], moved[a] + 1.0);
            }
        }
    }
    bool changed = false;
    for (int v = 0; v < n; ++v) {
        const double to = moved[std::size_t(line[std::size_t(v)])];
        changed = changed || to != points[std::size_t(v)][axis];
        points[std::size_t(v)][axis] = to;
    }
    return changed;
}

/// The direction every dart leaves its vertex in: the vertex's darts counterclockwise a right angle apart,
/// and an edge arriving as its turns take it. None when the turns round a vertex do not agree.
std::optional<std::vector<int>> dartDirections(const PlaneRotation& g, const std::vector<int>& slot,
                                               const std::vector<std::vector<int>>& turns) {
    std::vector<int> leaves(2 * g.edges.size(), -1), base(std::size_t(g.vertices), -1);
    std::vector<int> stack = {0};
    base[0] = 0;
    while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        const auto& r = g.rotation[std::size_t(v)];
        for (std::size_t s = 0; s < r.size(); ++s) {
            const int d = r[s];
            leaves[std::size_t(d)] = turned(base[std::size_t(v)], int(s));
            int arrives = leaves[std::size_t(d)];
            for (const int t : turns[std::size_t(d / 2)]) {
                arrives += d % 2 == 0 ? t : -t;
            }
            const int w = headOf(g, d), wBase = turned(arrives + 2, -slot[std::size_t(d ^ 1)]);
            if (base[std::size_t(w)] == -1) {
                base[std::size_t(w)] = wBase;
                stack.push_back(w);
            } else if (base[std::size_t(w)] != wBase) {
                return std::nullopt;
            }
        }
    }
    return leaves;
}

/// The grid graph of an orthogonal representation: the graph's vertices, a vertex at every bend, the
/// segments between them.
struct BentGrid {
    GridGraph grid;
    /// Per edge, the grid vertices of its bends from its tail.
    std::vector<std::vector<int>> bendVertices;
    /// Per edge, the half-edges of its first and its last segment, from its tail.
    std::vector<int> firstHalf, lastHalf;
    int bends = 0;
};

/// The grid graph of the edges' turns, leaving their vertices in the directions `leaves`; none when two
/// segments would leave a vertex the same way or an edge would not arrive as its head expects.
std::optional<BentGrid> bentGrid(const PlaneRotation& g, const std::vector<std::vector<int>>& turns,
                                 const std::vector<int>& leaves) {
    BentGrid bent;
    GridGraph& grid = bent.grid;
    for (int v = 0; v < g.vertices; ++v) {
        grid.addVertex();
    }
    bent.bendVertices.resize(g.edges.size());
    bent.firstHalf.resize(g.edges.size());
    bent.lastHalf.resize(g.edges.size());
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
        int at = g.edges[e][0], heading = leaves[2 * e];
        bent.firstHalf[e] = grid.halfCount();
        for (const int t : turns[e]) {
            const int b = grid.addVertex();
            if (!grid.addSegment(at, b, heading)) {
                return std::nullopt;
            }
            bent.bendVertices[e].push_back(b);
            heading = turned(heading, t);
            at = b;
            ++bent.bends;
        }
        bent.lastHalf[e] = grid.halfCount();
        if (heading != turned(leaves[2 * e + 1], 2) || !grid.addSegment(at, g.edges[e][1], heading)) {
            return std::nullopt;
        }
    }
    return bent;
}

/// Joins the outer face (the face left of half-edge `start`) to a box round the drawing: from one of its
/// reflex corners (it has four more right turns than left), straight on to the box. Returns the outside's
/// half-edge (the box's first side walked clockwise, from its corner back to the joint), or -1.
int joinToBox(GridGraph& grid, int start) {
    int reflex = -1;
    for (const int h : grid.face(start)) {
        if (grid.turn(h) == -1) {
            reflex = h;
            break;
        }
    }
    if (reflex == -1) {
        return -1;
    }
    const int heading = grid.direction(reflex), corner = grid.to(reflex);
    const int w = grid.addVertex();
    std::array<int, 4> box{};
    for (int& c : box) {
        c = grid.addVertex();
    }
    const int outside = grid.halfCount() + 3;
    if (!grid.addSegment(corner, w, heading) || !grid.addSegment(w, box[0], turned(heading, 1)) ||
        !grid.addSegment(box[0], box[1], turned(heading, 2)) ||
        !grid.addSegment(box[1], box[2], turned(heading, 3)) || !grid.addSegment(box[2], box[3], heading) ||
        !grid.addSegment(box[3], w, turned(heading, 1))) {
        return -1;
    }
    return outside;
}

/// A drawing's own points (its vertices, then its bends), the segments between them, and each edge as the
/// chain of its points from its tail to its head.
struct GridPoints {
    std::vector<Vec2> points;
    std::vector<std::array<int, 2>> segments;
    std::vector<std::vector<int>> chain;
};

/// The drawing's own points at the grid coordinates x and y, the cuts and the box left out.
GridPoints ownPoints(const PlaneRotation& g, const std::vector<std::vector<int>>& bendVertices,
                     const std::vector<double>& x, const std::vector<double>& y) {
    GridPoints own;
    for (int v = 0; v < g.vertices; ++v) {
        own.points.emplace_back(x[std::size_t(v)], y[std::size_t(v)]);
    }
    own.chain.resize(g.edges.size());
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
        std::vector<int>& chain = own.chain[e];
        chain.push_back(g.edges[e][0]);
        for (const int b : bendVertices[e]) {
            chain.push_back(int(own.points.size()));
            own.points.emplace_back(x[std::size_t(b)], y[std::size_t(b)]);
        }
        chain.push_back(g.edges[e][1]);
        for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
            own.segments.push_back({chain[i], chain[i + 1]});
        }
    }
    return own;
}

/// The drawing of the points (the first `vertices` of them the graph's), moved to start at 0 on each axis.
OrthogonalDrawing drawingOf(int vertices, const GridPoints& own) {
    OrthogonalDrawing drawing;
    Vec2 low = Vec2::Constant(INFINITY), high = Vec2::Constant(-INFINITY);
    for (int v = 0; v < vertices; ++v) {
        drawing.vertex.push_back(own.points[std::size_t(v)]);
    }
    for (const std::vector<int>& chain : own.chain) {
        drawing.bends.emplace_back();
        for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
            drawing.bends.back().push_back(own.points[std::size_t(chain[i])]);
        }
    }
    for (const Vec2& p : drawing.vertex) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    for (const auto& bends : drawing.bends) {
        for (const Vec2& p : bends) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
    }
    for (Vec2& p : drawing.vertex) {
        p -= low;
    }
    for (auto& bends : drawing.bends) {
        for (Vec2& p : bends) {
            p -= low;
        }
    }
    drawing.width = high.x() - low.x();
    drawing.height = high.y() - low.y();
    return drawing;
}

/// The drawing round one outer face.
std::optional<OrthogonalDrawing> drawRound(const PlaneRotation& g, const std::vector<int>& slot,
                                           const std::vector<std::vector<int>>& faces, int outer,
                                           int& bendCount) {
    const auto turns = bendsOf(g, faces, outer);
    if (!turns) {
        return std::nullopt;
    }
    const auto leaves = dartDirections(g, slot, *turns);
    if (!leaves) {
        return std::nullopt;
    }
    std::optional<BentGrid> bent = bentGrid(g, *turns, *leaves);
    if (!bent) {
        return std::nullopt;
    }
    bendCount = bent->bends;
    GridGraph& grid = bent->grid;
    const int d0 = faces[std::size_t(outer)].front();
    const int start =
        d0 % 2 == 0 ? bent->firstHalf[std::size_t(d0 / 2)] : bent->lastHalf[std::size_t(d0 / 2)] ^ 1;
    const int outside = joinToBox(grid, start);
    if (outside == -1 || !cutIntoRectangles(grid, outside)) {
        return std::nullopt;
    }
    const auto x = compact(grid, 0), y = compact(grid, 1);
    if (!x || !y) {
        return std::nullopt;
    }
    // The drawing's own points compacted along each axis in turn until neither moves.
    GridPoints own = ownPoints(g, bent->bendVertices, *x, *y);
    for (int pass = 0; pass < 20; ++pass) {
        const bool movedX = compactOnce(own.points, own.segments, 0),
                   movedY = compactOnce(own.points, own.segments, 1);
        if (!movedX && !movedY) {
            break;
        }
    }
    return drawingOf(g.vertices, own);
}

} // namespace

std::vector<std::vector<int>> planeFaces(const PlaneRotation& g) {
    std::vector<std::vector<int>> faces;
    const auto slot = slotsOf(g);
    if (!slot) {
        return faces;
    }
    std::vector<bool> used(2 * g.edges.size(), false);
    for (std::size_t start = 0; start < used.size(); ++start) {
        std::vector<int> face;
        for (int d = int(start); !used[std::size_t(d)];) {
            used[std::size_t(d)] = true;
            face.push_back(d);
            const auto& r = g.rotation[std::size_t(headOf(g, d))];
            d = r[(std::size_t((*slot)[std::size_t(d ^ 1)]) + r.size() - 1) % r.size()];
        }
        if (!face.empty()) {
            faces.push_back(std::move(face));
        }
    }
    return faces;
}

std::optional<OrthogonalDrawing> drawOrthogonally(const PlaneRotation& g,
                                                  const std::vector<int>& outerFaces) {
    const auto slot = slotsOf(g);
    if (!slot || g.vertices == 0) {
        return std::nullopt;
    }
    for (const auto& r : g.rotation) {
        if (r.size() != 4) {
            return std::nullopt;
        }
    }
    const std::vector<std::vector<int>> faces = planeFaces(g);
    if (int(faces.size()) != int(g.edges.size()) - g.vertices + 2) {
        return std::nullopt; // not connected, or not planar
    }
    std::optional<OrthogonalDrawing> best;
    int fewestBends = 0;
    for (const int outer : outerFaces) {
        if (outer < 0 || outer >= int(faces.size())) {
            continue;
        }
        int bends = 0;
        auto drawing = drawRound(g, *slot, faces, outer, bends);
        if (!drawing) {
            continue;
        }
        const double span = std::max(drawing->width, drawing->height);
        if (!best || span < std::max(best->width, best->height) ||
            (span == std::max(best->width, best->height) && bends < fewestBends)) {
            best = std::move(drawing);
            fewestBends = bends;
        }
    }
    return best;
}

std::vector<int> largestFaces(const PlaneRotation& g, std::size_t count) {
    const std::vector<std::vector<int>> faces = planeFaces(g);
    std::vector<int> order(faces.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return faces[std::size_t(a)].size() > faces[std::size_t(b)].size();
    });
    order.resize(std::min(order.size(), count));
    return order;
}

std::optional<OrthogonalDrawing> drawOrthogonally(const PlaneRotation& g) {
    return drawOrthogonally(g, largestFaces(g, 6));
}

} // namespace ou::knot

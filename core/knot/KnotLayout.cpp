#include "knot/KnotLayout.h"

#include "check/SceneCheck.h"
#include "knot/CirclePacking.h"
#include "knot/CodeReaders.h"
#include "knot/Identify.h"
#include "knot/OrthogonalDrawing.h"
#include "knot/PlaneGraph.h"
#include "knot/ReginaLink.h"
#include "model/UnionFind.h"

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <condition_variable>
#include <map>
#include <mutex>
#include <numbers>
#include <numeric>
#include <set>
#include <thread>
#include <unordered_map>
#include <utilities/randutils.h>

namespace ou::knot {

using namespace detail; // the plane graph, the code readers and the circle packing

namespace {

/// The piece drawn orthogonally (OrthogonalDrawing.h) round whichever of its six faces of most arcs spans
/// least, each bend rounded: a quarter circle (see cornerRadius), given to the curve as its two ends and
/// its middle with their directions; an arc that runs straight, its middle. Nothing when the drawing fails.
/// The rotation system of a piece's crossings (numbered in the piece's order) and arcs (in `arcs`' order).
PlaneRotation pieceRotation(const PlaneGraph& g, const std::vector<int>& piece, std::vector<int>& arcs) {
    PlaneRotation rotation;
    std::map<int, int> vertexOf, edgeOf;
    for (const int k : piece) {
        vertexOf[k] = rotation.vertices++;
    }
    for (std::size_t a = 0; a < g.arcs.size(); ++a) {
        if (vertexOf.count(g.arcs[a].tail)) {
            edgeOf[int(a)] = int(arcs.size());
            arcs.push_back(int(a));
            rotation.edges.push_back({vertexOf.at(g.arcs[a].tail), vertexOf.at(g.arcs[a].head)});
        }
    }
    for (const int k : piece) {
        std::vector<int> darts;
        for (const End& e : g.rotation[std::size_t(k)]) {
            darts.push_back(2 * edgeOf.at(e.arc) + (e.head ? 1 : 0));
        }
        rotation.rotation.push_back(std::move(darts));
    }
    return rotation;
}

/// The radius of the quarter circle that rounds a grid drawing's bend at `corner`, between the segments
/// back to `from` and on to `to`: half the shorter of them, less where another segment of the drawing comes
/// within a unit of the square the quarter circle lies in (a long arc's wide curve swept across a strand
/// running by), but never under half a unit (the grid keeps everything else a unit away from a corner).
double cornerRadius(const Vec2& from, const Vec2& corner, const Vec2& to,
                    const std::vector<std::array<Vec2, 2>>& segments) {
    const Vec2 back = (from - corner).normalized(), on = (to - corner).normalized();
    double radius = 0.5 * std::min((from - corner).norm(), (to - corner).norm());
    for (const auto& [a, b] : segments) {
        const bool own = (a == corner && (b == from || b == to)) || (b == corner && (a == from || a == to));
        if (own) {
            continue;
        }
        // The segment in the corner's frame (u back along the first segment, v on along the second).
        const Vec2 p(back.dot(a - corner), on.dot(a - corner)), q(back.dot(b - corner), on.dot(b - corner));
        const Vec2 low = p.cwiseMin(q), high = p.cwiseMax(q);
        if (high.x() < 0 || high.y() < 0) {
            continue; // not in the quadrant the curve rounds into
        }
        const double enters = std::max({low.x(), low.y(), 0.0});
        radius = std::min(radius, std::max(0.5, enters - 1.0));
    }
    return radius;
}

std::optional<PieceDrawing> drawPieceOrthogonally(const PlaneGraph& g, const std::vector<int>& piece) {
    std::vector<int> arcs;
    const PlaneRotation rotation = pieceRotation(g, piece, arcs);
    const auto drawn = drawOrthogonally(rotation);
    if (!drawn) {
        return std::nullopt;
    }
    PieceDrawing drawing;
    drawing.unit = 1.0;
    for (std::size_t i = 0; i < piece.size(); ++i) {
        drawing.crossing[piece[i]] = drawn->vertex[i];
    }
    std::vector<std::vector<Vec2>> lines;
    std::vector<std::array<Vec2, 2>> segments;
    for (std::size_t e = 0; e < arcs.size(); ++e) {
        const Arc& arc = g.arcs[std::size_t(arcs[e])];
        std::vector<Vec2> line = {drawing.crossing.at(arc.tail)};
        line.insert(line.end(), drawn->bends[e].begin(), drawn->bends[e].end());
        line.push_back(drawing.crossing.at(arc.head));
        for (std::size_t i = 0; i + 1 < line.size(); ++i) {
            segments.push_back({line[i], line[i + 1]});
        }
        lines.push_back(std::move(line));
    }
    for (std::size_t e = 0; e < arcs.size(); ++e) {
        const std::vector<Vec2>& line = lines[e];
        std::vector<Vec2>& points = drawing.along[arcs[e]];
        std::vector<Vec2>& heading = drawing.heading[arcs[e]];
        const auto add = [&](const Vec2& p, const Vec2& direction) {
            if (points.empty() || (points.back() - p).norm() > 1e-9) {
                points.push_back(p);
                heading.push_back(direction);
            }
        };
        if (line.size() == 2) {
            add(0.5 * (line[0] + line[1]), (line[1] - line[0]).normalized());
            continue;
        }
        for (std::size_t i = 1; i + 1 < line.size(); ++i) {
            const Vec2 back = (line[i - 1] - line[i]).normalized(), on = (line[i + 1] - line[i]).normalized();
            const double r = cornerRadius(line[i - 1], line[i], line[i + 1], segments);
            const Vec2 centre = line[i] + r * (back + on);
            add(line[i] + r * back, -back);
            add(centre - r * (back + on) / std::sqrt(2.0), (on - back) / std::sqrt(2.0));
            add(line[i] + r * on, on);
        }
    }
    return drawing;
}

// ---------------------------------------------------------------------------------------------------------
// From the drawing to ropes.

/// One component's centreline in the unit drawing, with where it passes its crossings.
struct Curve {
    std::vector<Vec2> points; ///< dense, closed
    /// Indices into `points` of its passages, and whether each goes over.
    std::vector<std::pair<int, bool>> passages;
};

constexpr int spanSamples = 24;

/// The largest diagram laid out, and the most spheres its ropes may take.
constexpr int maxLayoutCrossings = 400;
constexpr double maxLayoutSpheres = 2e6;

/// The directions the two strands take through each crossing of the piece ([0] under, [1] over): as the
/// drawing has them (from the arc point before to the one after), turned apart to a right angle about their
/// bisectors, the crossing's sign kept. Where strands cross at a shallow angle, the one lifted over the other
/// runs beside it for a long way and no scale keeps them apart.
std::map<int, std::array<Vec2, 2>> crossingDirections(const KnotCode& code, const PlaneGraph& g,
                                                      const PieceDrawing& drawing) {
    std::map<int, std::array<Vec2, 2>> found;
    for (std::size_t c = 0; c < code.components.size(); ++c) {
        const auto& passages = code.components[c];
        const int m = int(passages.size());
        for (int j = 0; j < m; ++j) {
            const int k = std::abs(passages[j]) - 1;
            if (!drawing.crossing.count(k)) {
                continue;
            }
            const int in = g.componentArcs[c][std::size_t((j + m - 1) % m)],
                      out = g.componentArcs[c][std::size_t(j)];
            const Vec2 d = drawing.along.at(out).front() - drawing.along.at(in).back();
            found[k][passages[j] > 0 ? 1 : 0] = d.norm() > 0 ? Vec2(d.normalized()) : Vec2::UnitX();
        }
    }
    for (auto& [k, d] : found) {
        const Vec2 sum = d[1] + d[0], difference = d[1] - d[0];
        if (sum.norm() < 1e-9 || difference.norm() < 1e-9) {
            continue;
        }
        const Vec2 a = sum.normalized(), b = difference.normalized();
        d[1] = (a + b).normalized();
        d[0] = (a - b).normalized();
    }
    return found;
}

/// The component as a cubic Hermite curve through its crossings and arc points: through a crossing along
/// the direction found for it, elsewhere along the chord of its neighbours, each span's tangents as long as
/// the span.
Curve curveOf(const KnotCode& code, const PlaneGraph& g, const PieceDrawing& drawing,
              const std::map<int, std::array<Vec2, 2>>& directions, int component) {
    std::vector<Vec2> control;
    std::vector<std::optional<Vec2>> fixed;
    Curve curve;
    const auto& passages = code.components[std::size_t(component)];
    for (std::size_t j = 0; j < passages.size(); ++j) {
        const int k = std::abs(passages[j]) - 1;
        curve.passages.push_back({int(control.size()) * spanSamples, passages[j] > 0});
        control.push_back(drawing.crossing.at(k));
        fixed.push_back(directions.at(k)[passages[j] > 0 ? 1 : 0]);
        const int arc = g.componentArcs[std::size_t(component)][j];
        const auto& points = drawing.along.at(arc);
        const auto heading = drawing.heading.find(arc);
        for (std::size_t i = 0; i < points.size(); ++i) {
            control.push_back(points[i]);
            fixed.push_back(heading == drawing.heading.end() ? std::nullopt
                                                             : std::optional(heading->second[i]));
        }
    }
    const int m = int(control.size());
    std::vector<Vec2> direction(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
        const Vec2 chord = control[std::size_t((i + 1) % m)] - control[std::size_t((i + m - 1) % m)];
        direction[std::size_t(i)] = fixed[std::size_t(i)] ? *fixed[std::size_t(i)]
                                    : chord.norm() > 0    ? Vec2(chord.normalized())
                                                          : Vec2::UnitX();
    }
    for (int i = 0; i < m; ++i) {
        const Vec2 &p0 = control[std::size_t(i)], &p1 = control[std::size_t((i + 1) % m)];
        const double length = (p1 - p0).norm();
        const Vec2 m0 = direction[std::size_t(i)] * length, m1 = direction[std::size_t((i + 1) % m)] * length;
        for (int s = 0; s < spanSamples; ++s) {
            const double t = double(s) / spanSamples, t2 = t * t, t3 = t2 * t;
            curve.points.push_back((2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 +
                                   (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1);
        }
    }
    return curve;
}

/// The depth of a rope at arc length `s` from the passage at `from` (depth `high` or not) to the next one,
/// `d` further on: 3 r over a crossing and for a plateau of 1.5 r past it (the strand below is a rope's
/// width), r under one, and between them a cosine step over what is left of the stretch; between two
/// crossings passed over, down to the ground and up again when there is room for both steps.
double depthBetween(double s, double d, bool fromHigh, bool toHigh, double radius) {
    const double low = radius, high = 3.0 * radius, plateau = 1.5 * radius, step = 4.5 * radius;
    const auto cosine = [](double u) {
        return 0.5 * (1.0 - std::cos(std::numbers::pi * std::clamp(u, 0.0, 1.0)));
    };
    if (!fromHigh && !toHigh) {
        return low;
    }
    if (fromHigh && toHigh) {
        if (d < 2.0 * (plateau + step)) {
            return high;
        }
        const double down = cosine((s - plateau) / step), up = cosine((d - plateau - s) / step);
        return high - (high - low) * std::min(down, up);
    }
    if (fromHigh) {
        return high - (high - low) * cosine((s - plateau) / std::max(d - plateau, 1e-9));
    }
    return low + (high - low) * cosine(s / std::max(d - plateau, 1e-9));
}

/// Spheres along a closed curve (scaled by `scale`, shifted by `offset`) at a spacing of at most half a
/// radius, at the depths of depthBetween.
std::vector<Vec3> spheresAlong(const Curve& curve, double scale, const Vec2& offset, double radius) {
    const std::size_t m = curve.points.size();
    std::vector<double> arc(m + 1, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
        arc[i + 1] = arc[i] + scale * (curve.points[(i + 1) % m] - curve.points[i]).norm();
    }
    const double length = arc[m];
    const int count = std::max(8, int(std::ceil(length / (0.5 * radius))));
    const double spacing = length / count;
    const std::size_t passages = curve.passages.size();
    std::vector<Vec3> spheres;
    std::size_t i = 0, j = 0; // the dense point before the sphere, the passage before it
    for (int k = 0; k < count; ++k) {
        const double s = k * spacing;
        while (i + 1 < m && arc[i + 1] <= s) {
            ++i;
        }
        while (j + 1 < passages && arc[std::size_t(curve.passages[j + 1].first)] <= s) {
            ++j;
        }
        const double t = (s - arc[i]) / std::max(arc[i + 1] - arc[i], 1e-12);
        const Vec2 p = offset + scale * ((1.0 - t) * curve.points[i] + t * curve.points[(i + 1) % m]);
        double z = radius;
        if (passages > 0) {
            // The curve starts at its first passage, so every sphere lies after one.
            const double at = arc[std::size_t(curve.passages[j].first)];
            const double next = j + 1 < passages ? arc[std::size_t(curve.passages[j + 1].first)] : length;
            z = depthBetween(s - at, next - at, curve.passages[j].second,
                             curve.passages[(j + 1) % passages].second, radius);
        }
        spheres.push_back(Vec3(p.x(), p.y(), z));
    }
    return spheres;
}

/// Whether any two spheres of the ropes interpenetrate (chain neighbours apart).
bool interpenetrate(const std::vector<std::vector<Vec3>>& ropes, double radius) {
    const double cell = 2.0 * radius;
    std::unordered_map<std::int64_t, std::vector<std::pair<int, int>>> grid;
    const auto key = [&](int x, int y) { return (std::int64_t(x) << 32) ^ std::int64_t(std::uint32_t(y)); };
    for (std::size_t r = 0; r < ropes.size(); ++r) {
        for (std::size_t i = 0; i < ropes[r].size(); ++i) {
            grid[key(int(std::floor(ropes[r][i].x() / cell)), int(std::floor(ropes[r][i].y() / cell)))]
                .push_back({int(r), int(i)});
        }
    }
    const double limit = 2.0 * radius * 0.999;
    for (std::size_t r = 0; r < ropes.size(); ++r) {
        const int n = int(ropes[r].size());
        const double spacing = n > 1 ? (ropes[r][1] - ropes[r][0]).norm() : 0.0;
        for (int i = 0; i < n; ++i) {
            const Vec3& p = ropes[r][i];
            const int cx = int(std::floor(p.x() / cell)), cy = int(std::floor(p.y() / cell));
            for (int dx = -1; dx <= 1; ++dx) {
                for (int dy = -1; dy <= 1; ++dy) {
                    const auto it = grid.find(key(cx + dx, cy + dy));
                    if (it == grid.end()) {
                        continue;
                    }
                    for (const auto& [q, j] : it->second) {
                        if (q == int(r)) {
                            const int steps = std::min(std::abs(i - j), n - std::abs(i - j));
                            if (j <= i || geometry::areChainNeighbours(steps * spacing, radius)) {
                                continue;
                            }
                        } else if (q < int(r)) {
                            continue;
                        }
                        if ((ropes[std::size_t(q)][std::size_t(j)] - p).norm() < limit) {
                            return true;
                        }
                    }
                }
            }
        }
    }
    return false;
}

/// Round the top view's bends sharper than `limit` (k·r) of a closed chain of spheres: each such sphere is
/// moved part of the way towards the middle of its neighbours, a few dozen times over. A curve's tightest
/// turns are short (where it leaves a crossing at a right angle into a small face): rounded, they need no
/// larger scale. Depths are kept; what this moves is checked with the rest.
void roundBends(std::vector<Vec3>& points, double radius, double limit) {
    const int n = int(points.size());
    for (int pass = 0; pass < 60; ++pass) {
        bool sharp = false;
        for (int i = 0; i < n; ++i) {
            const Vec2 a = points[std::size_t((i + n - 1) % n)].head<2>(),
                       b = points[std::size_t(i)].head<2>(), c = points[std::size_t((i + 1) % n)].head<2>();
            const Vec2 u = b - a, v = c - b;
            const double lu = u.norm(), lv = v.norm();
            if (!(lu > 0 && lv > 0)) {
                continue;
            }
            const double turn = std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
            const double kr = turn / (0.5 * (lu + lv)) * radius;
            if (kr > limit) {
                sharp = true;
                const Vec2 middle = 0.5 * (a + c);
                points[std::size_t(i)].head<2>() += 0.5 * (1.0 - limit / kr) * (middle - b);
            }
        }
        if (!sharp) {
            break;
        }
    }
}

/// The sharpest bend of the ropes in the top view, as k·r (see check::largestCurvature).
double sharpestBend(const std::vector<std::vector<Vec3>>& ropes, double radius) {
    double sharpest = 0.0;
    for (const auto& rope : ropes) {
        std::vector<Vec3> flat = rope;
        for (Vec3& p : flat) {
            p.z() = 0.0;
        }
        sharpest = std::max(sharpest, check::largestCurvature(flat, true, radius));
    }
    return sharpest;
}

std::vector<Vec3> circleOfSpheres(const Vec2& centre, double radius) {
    const double ring = 3.0 * radius;
    const int count = int(std::ceil(2.0 * std::numbers::pi * ring / (0.5 * radius)));
    std::vector<Vec3> points;
    for (int i = 0; i < count; ++i) {
        const double a = 2.0 * std::numbers::pi * i / count;
        points.push_back(Vec3(centre.x() + ring * std::cos(a), centre.y() + ring * std::sin(a), radius));
    }
    return points;
}

/// The crossings of the diagram's longest twist: of the sets of crossings joined by bigons (faces of two
/// arcs), the largest.
int longestTwist(const PlaneGraph& g, int crossings) {
    UnionFind twists(static_cast<std::size_t>(crossings));
    for (const auto& f : g.faces) {
        if (f.size() == 2) {
            twists.unite(g.arcs[std::size_t(f[0] / 2)].tail, g.arcs[std::size_t(f[0] / 2)].head);
        }
    }
    std::map<int, int> size;
    int longest = 0;
    for (int k = 0; k < crossings; ++k) {
        longest = std::max(longest, ++size[twists.find(k)]);
    }
    return longest;
}

/// The larger side of a scene's bounds from above.
double width(const Scene& scene) {
    const Bounds b = scene.bounds();
    return std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
}

/// The width of the layout of a diagram before its settle (infinite when it cannot be laid out).
double layoutWidth(const KnotCode& code) {
    KnotLayoutOptions quick;
    quick.settle = false;
    const KnotLayoutResult laid = layOutKnot(code, quick);
    return laid.scene ? width(*laid.scene) : INFINITY;
}

/// Where the greedy moves stop above `fewest` crossings (the knot's crossing number, when its name says),
/// Regina's exhaustive search over diagrams up to three crossings larger goes on down, as far as `fewest`
/// (10_34's braid closure stopped at 12 crossings, and 71 of the 165 knots of 8 to 10 crossings above their
/// crossing number: a non-minimal diagram lays out with a small loop or clasp that sets the scale). The
/// search may reflect the diagram (Regina says so): where the HOMFLY-PT polynomial changed, the result is
/// reflected back, so that 7_5 stays 7_5 and not its mirror image.
bool simplifyTowards(
    regina::Link& link, int fewest,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max()) {
    if (int(link.size()) <= fewest) {
        return true;
    }
    const auto homfly = link.homfly();
    bool stopped = false;
    for (int round = 0; round < 8 && int(link.size()) > fewest && !stopped; ++round) {
        bool smaller = false;
        for (const int height : {1, 2, 3}) {
            // The search polls its tracker; a watcher cancels it when the clock passes the deadline.
            regina::ProgressTrackerOpen tracker;
            std::mutex mutex;
            std::condition_variable finished;
            bool done = false;
            std::thread watcher([&] {
                std::unique_lock lock(mutex);
                if (!finished.wait_until(lock, deadline, [&] { return done; })) {
                    tracker.cancel();
                }
            });
            const bool simpler = link.simplifyExhaustive(height, 1, &tracker);
            {
                std::lock_guard lock(mutex);
                done = true;
            }
            finished.notify_one();
            watcher.join();
            if (simpler) {
                link.intelligentSimplify();
                smaller = true;
                break;
            }
            if (tracker.isCancelled()) {
                stopped = true;
                break;
            }
        }
        if (!smaller) {
            break;
        }
    }
    if (link.homfly() != homfly) {
        link.reflect();
    }
    return !stopped;
}

/// A knot diagram that is reduced (no crossing that a circle meeting the diagram only there would cut off)
/// and alternating: minimal, by Kauffman, Murasugi and Thistlethwaite (the Tait conjecture).
bool reducedAlternating(const regina::Link& link) {
    if (link.countComponents() != 1 || link.size() == 0) {
        return false;
    }
    std::vector<std::size_t> sequence;
    std::vector<int> levels;
    const regina::StrandRef start = link.component(0);
    regina::StrandRef s = start;
    do {
        sequence.push_back(s.crossing()->index());
        levels.push_back(s.strand());
        s = s.next();
    } while (s != start);
    for (std::size_t i = 0; i < levels.size(); ++i) {
        if (levels[i] == levels[(i + 1) % levels.size()]) {
            return false;
        }
    }
    // Nugatory: no other crossing is met exactly once between the crossing's two passages.
    for (std::size_t i = 0; i < sequence.size(); ++i) {
        const std::size_t j =
            std::size_t(std::find(sequence.begin() + std::ptrdiff_t(i) + 1, sequence.end(), sequence[i]) -
                        sequence.begin());
        if (j == sequence.size()) {
            continue; // the second passage, met already
        }
        std::map<std::size_t, int> between;
        for (std::size_t k = i + 1; k < j; ++k) {
            ++between[sequence[k]];
        }
        if (std::none_of(between.begin(), between.end(), [](const auto& b) { return b.second == 1; })) {
            return false;
        }
    }
    return true;
}

/// The crossing number a name gives ("10_34", "7_4*", "11n_34", "13ah_0001", "3_1#4_1", "L6a4"), or −1.
int crossingsInName(const std::string& name) {
    int total = 0;
    std::size_t from = 0;
    while (from <= name.size()) {
        const std::size_t to = std::min(name.find('#', from), name.size());
        std::string part = name.substr(from, to - from);
        if (part.starts_with("T(") && part.ends_with(")") && part.find(',') != std::string::npos) {
            // A torus knot or link: (p − 1) q crossings for p ≤ q.
            const std::string inside = part.substr(2, part.size() - 3);
            const int p = std::abs(std::atoi(inside.c_str()));
            const int q = std::abs(std::atoi(inside.substr(inside.find(',') + 1).c_str()));
            if (p == 0 || q == 0) {
                return -1;
            }
            total += (std::min(p, q) - 1) * std::max(p, q);
            from = to + 1;
            continue;
        }
        if (part.starts_with('L') || part.starts_with('K')) {
            part.erase(0, 1);
        }
        if (const auto hat = part.find('^'); hat != std::string::npos) {
            part = part.substr(0, hat) + "_"; // Rolfsen's link names, "6^3_2"
        }
        std::size_t digits = 0;
        while (digits < part.size() && std::isdigit(static_cast<unsigned char>(part[digits]))) {
            ++digits;
        }
        if (digits == 0 || digits > 2 || digits == part.size() ||
            (part[digits] != '_' && part[digits] != 'a' && part[digits] != 'n')) {
            return -1;
        }
        total += std::stoi(part.substr(0, digits));
        from = to + 1;
    }
    return total;
}

/// Of a few diagrams of fewest crossings that Regina's simplification reaches (its moves are random: each
/// try from where the last left the random engine, the first from the same seed every time, so that a name
/// gives the same diagram whatever ran before it), the one that lays out smallest: one knot's diagrams can
/// lay out at very different sizes (10_165: 72 r or 140 r wide). `fewest`: the crossing number, or −1.
regina::Link compactDiagram(const regina::Link& link, int fewest) {
    regina::RandomEngine::reseedWithDefault();
    std::optional<regina::Link> best;
    double bestWidth = INFINITY;
    for (int attempt = 0; attempt < 4; ++attempt) {
        regina::Link tried(link);
        tried.intelligentSimplify();
        if (fewest >= 0) {
            simplifyTowards(tried, fewest);
        }
        if (best && tried.size() > best->size()) {
            continue;
        }
        const double width = layoutWidth(codeOf(tried));
        if (!best || tried.size() < best->size() || width < bestWidth) {
            best = std::move(tried);
            bestWidth = width;
        }
    }
    return std::move(*best);
}

} // namespace

std::optional<KnotSource> knotSourceNamed(const std::string& name) {
    static const std::map<std::string, KnotSource> names = {{"knot", KnotSource::Name},
                                                            {"pd", KnotSource::Pd},
                                                            {"dt", KnotSource::Dt},
                                                            {"gauss", KnotSource::Gauss},
                                                            {"braid", KnotSource::Braid}};
    const auto it = names.find(name);
    return it == names.end() ? std::nullopt : std::optional(it->second);
}

KnotReadResult readKnot(KnotSource source, const std::string& text, const std::filesystem::path& censusFile) {
    KnotReadResult result;
    std::optional<KnotCode> code;
    std::optional<regina::Link> link;
    switch (source) {
    case KnotSource::Name:
        link = detail::namedLink(text, censusFile, result.error);
        if (link) {
            link = compactDiagram(*link, crossingsInName(text));
        }
        break;
    case KnotSource::Pd:
        link = pdLink(text, result.error);
        break;
    case KnotSource::Dt:
        link = dtLink(text, result.error);
        break;
    case KnotSource::Gauss:
        code = gaussCodeOf(text, result.error);
        break;
    case KnotSource::Braid:
        link = braidLink(text, result.error);
        break;
    }
    if (link) {
        code = codeOf(*link);
    }
    if (!code) {
        return result;
    }
    if (std::string e = codeError(*code); !e.empty()) {
        result.error = e;
        return result;
    }
    if (std::string e = planarityError(planeGraph(*code), code->crossingCount()); !e.empty()) {
        result.error = e;
        return result;
    }
    result.code = std::move(code);
    return result;
}

namespace {

/// How a piece is drawn: on a grid, as a circle packing (moved by the Möbius transformation that spreads it
/// least, or as it is), or as the packing that shows its symmetry (drawPieceSymmetrically).
enum class Drawer { Orthogonal, PackingMoved, Packing, Symmetric };

/// The drawing of one piece by the drawer asked for; none, with `error` saying why, when it has none.
std::optional<PieceDrawing> drawPieceWith(const PlaneGraph& g, const std::vector<int>& piece, Drawer drawer,
                                          double alpha, std::string& error) {
    std::optional<PieceDrawing> drawing;
    if (drawer == Drawer::Orthogonal) {
        drawing = drawPieceOrthogonally(g, piece);
        if (!drawing) {
            error = "the diagram has no grid drawing";
        }
    } else if (drawer == Drawer::Symmetric) {
        drawing = drawPieceSymmetrically(g, piece, alpha);
        if (!drawing) {
            error = "the diagram has no symmetric drawing";
        }
    } else {
        drawing = drawPiece(g, piece, drawer == Drawer::PackingMoved, error);
    }
    return drawing;
}

/// The length of each stretch of the curves from one passage to the next, in the drawing's units.
std::vector<double> stretchLengths(const std::vector<Curve>& curves) {
    std::vector<double> stretches;
    for (const Curve& curve : curves) {
        for (std::size_t j = 0; j < curve.passages.size(); ++j) {
            const int from = curve.passages[j].first;
            const int to =
                j + 1 < curve.passages.size() ? curve.passages[j + 1].first : int(curve.points.size());
            double length = 0.0;
            for (int i = from; i < to; ++i) {
                length += (curve.points[std::size_t((i + 1) % curve.points.size())] - curve.points[i]).norm();
            }
            stretches.push_back(length);
        }
    }
    return stretches;
}

/// The length of all the curves at `scale`, in radii.
double lengthInRadii(const std::vector<Curve>& curves, double scale, double radius) {
    double length = 0.0;
    for (const Curve& curve : curves) {
        for (std::size_t i = 0; i < curve.points.size(); ++i) {
            length += scale / radius * (curve.points[(i + 1) % curve.points.size()] - curve.points[i]).norm();
        }
    }
    return length;
}

/// The ropes of one piece's curves at the smallest scale that works, placed from `right` on (which moves
/// past them); none when no scale tried keeps them apart. The scale grows in steps of 4% (10% for a circle
/// packing) from one where the typical (median) stretch between two crossings is as long as a ramp up and
/// down, until no two spheres interpenetrate and no bend is sharper than k·r 0.45 (a rope laid out tighter
/// than the simulation's bend limit with room to spare is kinked by its first settle where it also bends
/// over a crossing).
std::optional<std::vector<std::vector<Vec3>>> ropesOfPiece(const std::vector<Curve>& curves,
                                                           const PieceDrawing& drawing, double enlarge,
                                                           double radius, double& right) {
    std::vector<double> stretches = stretchLengths(curves);
    Vec2 low = Vec2::Constant(INFINITY), high = Vec2::Constant(-INFINITY);
    for (const Curve& curve : curves) {
        for (const Vec2& p : curve.points) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
    }
    std::nth_element(stretches.begin(), stretches.begin() + stretches.size() / 2, stretches.end());
    double scale = drawing.unit > 0
                       ? enlarge * 5.0 * radius / drawing.unit
                       : enlarge * 12.0 * radius / std::max(stretches[stretches.size() / 2], 1e-9);
    std::vector<std::vector<Vec3>> pieceRopes;
    const double growth = drawing.unit > 0 ? 1.04 : 1.1;
    for (int attempt = 0; attempt < 60; ++attempt, scale *= growth) {
        const Vec2 offset(right - scale * low.x() + radius, -scale * 0.5 * (low.y() + high.y()));
        pieceRopes.clear();
        if (!(lengthInRadii(curves, scale, radius) < 2.0 * maxLayoutSpheres)) {
            break; // a drawing this uneven would need more spheres than any scene holds
        }
        for (const Curve& curve : curves) {
            pieceRopes.push_back(spheresAlong(curve, scale, offset, radius));
            roundBends(pieceRopes.back(), radius, 0.45);
        }
        if (!interpenetrate(pieceRopes, radius) && sharpestBend(pieceRopes, radius) <= 0.46) {
            right += scale * (high.x() - low.x()) + 6.0 * radius;
            return pieceRopes;
        }
    }
    return std::nullopt;
}

/// The scene of closed ropes of the given spheres, centred on the origin, named after `name`.
Scene sceneOfRopes(const std::vector<std::vector<Vec3>>& ropes, double radius, const std::string& name) {
    Vec2 low = Vec2::Constant(INFINITY), high = Vec2::Constant(-INFINITY);
    for (const auto& rope : ropes) {
        for (const Vec3& p : rope) {
            low = low.cwiseMin(p.head<2>());
            high = high.cwiseMax(p.head<2>());
        }
    }
    const Vec2 centre = 0.5 * (low + high);
    Scene scene;
    for (std::size_t c = 0; c < ropes.size(); ++c) {
        SceneObject o;
        o.id = "rope-" + std::to_string(c + 1);
        o.name = ropes.size() == 1 ? name : name + " " + std::to_string(c + 1);
        o.color = Scene::paletteColor(c);
        Rope rope;
        rope.radius = radius;
        rope.closed = true;
        for (const Vec3& p : ropes[c]) {
            rope.points.push_back(Vec3(p.x() - centre.x(), p.y() - centre.y(), p.z()));
        }
        o.shape = std::move(rope);
        scene.objects.push_back(std::move(o));
    }
    return scene;
}

/// Check that the laid-out scene shows the code's diagram and, with `settle`, settle it and check that it
/// is whole; false, with the error (and failure) in `result`, when it is not.
bool settleAndCheck(Scene& scene, const KnotCode& code, const KnotLayoutOptions& options,
                    KnotLayoutResult& result) {
    // What was laid out is the code's diagram: as many crossings seen from above (a stray crossing of two
    // spans that no sphere overlap caught would change the knot).
    if (const std::size_t seen = buildDiagram(scene).crossingCount(); int(seen) != code.crossingCount()) {
        result.error = "the layout came out with " + std::to_string(seen) + " crossings instead of " +
                       std::to_string(code.crossingCount());
        return false;
    }
    if (options.settle) {
        physics::SettleOptions settle;
        settle.deadline = options.deadline;
        result.settle = physics::settle(scene, settle);
        if (result.settle.timedOut) {
            result.error = "the layout took longer than its time limit while the ropes settled";
            return false;
        }
        const check::CheckReport whole = check::checkScene(scene);
        if (!whole.whole()) {
            result.error = "the laid-out ropes did not settle whole (" + whole.problems(scene).front() + ")";
            result.failure = KnotLayoutResult::Failure::NotWhole;
            return false;
        }
    }
    return true;
}

/// The layout at `enlarge` times the smallest scale tried, of a code that layOutKnot has checked.
KnotLayoutResult layOutAt(const KnotCode& code, const KnotLayoutOptions& options, double enlarge,
                          Drawer drawer, double alpha = 1.0) {
    KnotLayoutResult result;
    const double radius = options.radius;
    const PlaneGraph g = planeGraph(code);
    if (std::string e = planarityError(g, code.crossingCount()); !e.empty()) {
        result.error = e;
        return result;
    }
    std::vector<std::vector<Vec3>> ropes(code.components.size());
    double right = 0.0; // where the next piece goes, left to right
    for (const auto& piece : piecesOf(g, code.crossingCount())) {
        const std::optional<PieceDrawing> drawing = drawPieceWith(g, piece, drawer, alpha, result.error);
        if (!drawing) {
            return result;
        }
        const auto directions = crossingDirections(code, g, *drawing);
        std::vector<int> components;
        std::vector<Curve> curves;
        for (std::size_t c = 0; c < code.components.size(); ++c) {
            const auto& p = code.components[c];
            if (!p.empty() && std::count(piece.begin(), piece.end(), std::abs(p[0]) - 1) > 0) {
                components.push_back(int(c));
                curves.push_back(curveOf(code, g, *drawing, directions, int(c)));
            }
        }
        std::optional<std::vector<std::vector<Vec3>>> pieceRopes =
            ropesOfPiece(curves, *drawing, enlarge, radius, right);
        if (!pieceRopes) {
            result.error = "the diagram could not be laid out without its ropes passing through each other";
            return result;
        }
        for (std::size_t i = 0; i < components.size(); ++i) {
            ropes[std::size_t(components[i])] = std::move((*pieceRopes)[i]);
        }
    }
    for (std::size_t c = 0; c < code.components.size(); ++c) {
        if (code.components[c].empty()) {
            ropes[c] = circleOfSpheres(Vec2(right + 4.0 * radius, 0.0), radius);
            right += 10.0 * radius;
        }
    }
    Scene scene = sceneOfRopes(ropes, radius, options.name.empty() ? "Knot" : options.name);
    if (!settleAndCheck(scene, code, options, result)) {
        return result;
    }
    result.scene = std::move(scene);
    return result;
}

} // namespace

PlaneRotation planeRotation(const KnotCode& code) {
    std::vector<int> crossings(static_cast<std::size_t>(code.crossingCount())), arcs;
    std::iota(crossings.begin(), crossings.end(), 0);
    return pieceRotation(planeGraph(code), crossings, arcs);
}

KnotLayoutResult layOutKnot(const KnotCode& code, const KnotLayoutOptions& options) {
    KnotLayoutResult result;
    if (!(options.radius > 0.0) || !std::isfinite(options.radius)) {
        result.error = "the radius must be a positive number";
        return result;
    }
    if (code.crossingCount() > maxLayoutCrossings) {
        result.error = "the diagram has " + std::to_string(code.crossingCount()) + " crossings; at most " +
                       std::to_string(maxLayoutCrossings) + " are laid out";
        return result;
    }
    if (std::string e = codeError(code); !e.empty()) {
        result.error = e;
        return result;
    }
    // The grid drawing; but a twist of all the crossings or all but two (the torus knots T(2, n) and the
    // twist knots) the circle packing may lay out narrower, as a ring of crossings (9_1 27 r wide where the
    // grid draws a row 48 r long, 10_1 43 r where the grid takes 49 r), and then it is taken. (Tried on every
    // diagram, the packing was narrower only on those, and took six times as long as the grid drawing.)
    std::vector<Drawer> drawers = {Drawer::Orthogonal, Drawer::PackingMoved, Drawer::Packing};
    const int n = code.crossingCount();
    const bool twist = n >= 3 && longestTwist(planeGraph(code), n) >= n - 2;
    double symmetricAlpha = 1.0;
    if (twist || (n >= 3 && n <= maxSymmetricCrossings)) {
        KnotLayoutOptions unsettled = options;
        unsettled.settle = false;
        // Unsettled, one scale: the three drawings compared by their width.
        std::vector<std::pair<Drawer, KnotLayoutResult>> tried;
        tried.emplace_back(Drawer::Orthogonal, layOutAt(code, unsettled, 1.0, Drawer::Orthogonal));
        if (twist) {
            tried.emplace_back(Drawer::PackingMoved, layOutAt(code, unsettled, 1.0, Drawer::PackingMoved));
        }
        if (n <= maxSymmetricCrossings) {
            // The symmetric drawing opened as much as lays it out narrowest.
            for (const double alpha : {1.0, 0.8, 0.6, 0.45, 0.3}) {
                KnotLayoutResult r = layOutAt(code, unsettled, 1.0, Drawer::Symmetric, alpha);
                if (!r.scene) {
                    break; // no symmetric drawing (or none that lays out: opening it more will not help)
                }
                if (tried.back().first != Drawer::Symmetric ||
                    width(*r.scene) < width(*tried.back().second.scene)) {
                    if (tried.back().first == Drawer::Symmetric) {
                        tried.pop_back();
                    }
                    tried.emplace_back(Drawer::Symmetric, std::move(r));
                    symmetricAlpha = alpha;
                }
            }
        }
        // The narrowest; the symmetric drawing wherever it is no wider than the narrowest of the others.
        std::size_t pick = tried.size();
        for (std::size_t i = 0; i < tried.size(); ++i) {
            if (!tried[i].second.scene) {
                continue;
            }
            const double w = width(*tried[i].second.scene);
            if (pick == tried.size() || w < width(*tried[pick].second.scene) ||
                (tried[i].first == Drawer::Symmetric && w <= width(*tried[pick].second.scene) * (1 + 1e-3))) {
                pick = i;
            }
        }
        if (pick < tried.size()) {
            drawers.erase(std::remove(drawers.begin(), drawers.end(), tried[pick].first), drawers.end());
            drawers.insert(drawers.begin(), tried[pick].first);
            if (!options.settle) {
                return std::move(tried[pick].second);
            }
        }
    }
    // Where the settle still kinks a rope over a crossing (a tight loop over another strand), more room.
    // Where a drawing does not lay out, the next: the grid, the circle packing moved by a Möbius
    // transformation, the packing as it is (where its straight arcs between points no longer keep apart).
    for (const Drawer drawer : drawers) {
        for (const double enlarge : {1.0, 1.3, 1.7}) {
            result = layOutAt(code, options, enlarge, drawer, symmetricAlpha);
            if (result.scene || result.failure != KnotLayoutResult::Failure::NotWhole) {
                break;
            }
        }
        if (result.scene) {
            break;
        }
    }
    return result;
}

KnotLayoutResult tidyKnot(const Scene& scene, const DiagramOptions& diagram,
                          const KnotLayoutOptions& options) {
    const Diagram d = buildDiagram(scene, diagram);
    if (d.components.empty()) {
        KnotLayoutResult result;
        result.error = "the scene has no rope to draw";
        return result;
    }
    regina::Link link = detail::toRegina(d);
    regina::RandomEngine::reseedWithDefault();
    link.intelligentSimplify();
    KnotLayoutResult::Minimal minimal = KnotLayoutResult::Minimal::NotKnown;
    if (link.size() == 0 || reducedAlternating(link)) {
        minimal = KnotLayoutResult::Minimal::Proved;
    } else if (link.countComponents() == 1) {
        // As many crossings as the table's knot: nothing to search for.
        // (Or as many as every table knot its invariants fit: 11n_34 and its mutant 11n_42.)
        const KnotIdentification id = identify(d);
        const auto asMany = [&](const std::string& name) {
            return crossingsInName(name) == int(link.size());
        };
        if ((id.inTable && asMany(id.knot)) ||
            (!id.candidates.empty() && std::all_of(id.candidates.begin(), id.candidates.end(), asMany))) {
            minimal = KnotLayoutResult::Minimal::Proved;
        } else if (link.size() <= 12) {
            // The greedy moves stop at a local minimum; a small knot is worth the exhaustive search, for as
            // long as it is given.
            const auto limit = std::chrono::steady_clock::now() +
                               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(std::max(0.0, options.searchSeconds)));
            if (simplifyTowards(link, 0, std::min(limit, options.deadline))) {
                minimal = KnotLayoutResult::Minimal::Searched;
            }
        }
    }
    KnotLayoutResult result = layOutKnot(codeOf(link), options);
    result.crossings = int(link.size());
    result.minimal = minimal;
    return result;
}

} // namespace ou::knot

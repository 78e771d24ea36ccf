// Sections 3.1 and 4.1: the layer swap from the click to the settled scene.

#include "swap/LayerSwap.h"

#include "check/SceneCheck.h"
#include "model/Polyline.h"
#include "physics/Simulator.h"
#include "swap/LayerOrder.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

namespace ou::swap {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double thicknessOf(const Scene& scene, int object) {
    const SceneObject& o = scene.objects[object];
    return o.thickness();
}

/// The one place where the simulation is called after a swap: the scene as it was before is the rest shape,
/// and contacts are resolved towards the new order.
physics::SettleReport settleScene(Scene& scene, const Scene& before, const physics::ContactOrder& order,
                                  Clock::time_point deadline,
                                  const std::function<void(const Scene&)>& onStep) {
    physics::SettleOptions options;
    options.order = &order;
    options.deadline = deadline;
    options.onStep = onStep;
    return physics::settle(scene, options, &before);
}

/// The layer of `region` that is the same piece of object as `layer` (same object, shared fractions).
int matchLayer(const layers::Region& region, const layers::Layer& layer) {
    int best = -1, bestShared = 0;
    for (std::size_t k = 0; k < region.layers.size(); ++k) {
        const auto& other = region.layers[k];
        if (other.object != layer.object) {
            continue;
        }
        int shared = 0;
        for (int f : other.fractions) {
            shared += std::binary_search(layer.fractions.begin(), layer.fractions.end(), f) ? 1 : 0;
        }
        if (shared > bestShared) {
            bestShared = shared;
            best = int(k);
        }
    }
    return best;
}

/// How far a point is from a region's outline (its rings).
double distanceToRegion(const layers::Region& region, const Vec2& at) {
    double best = INFINITY;
    for (const auto& ring : region.rings) {
        for (std::size_t a = 0, b = ring.size() - 1; a < ring.size(); b = a++) {
            const Vec2 p = ring[b], d = ring[a] - ring[b];
            const double t =
                d.squaredNorm() > 0 ? std::clamp((at - p).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            best = std::min(best, (p + t * d - at).norm());
        }
    }
    return best;
}

/// Check a changed scene: the request holds at the point and no layers interpenetrate or violate validity.
std::string checkResult(const Scene& scene, const Vec2& at, const layers::Layer& top,
                        const layers::Layer& second, const layers::LayerOptions& options,
                        const layers::ApparentLayers& before, const std::set<int>& searched) {
    const layers::ApparentLayers after(scene, options);
    // The simulation may move the crossing a little: look for the two layers at the point or, failing that,
    // in the nearest region within a few thicknesses that holds them both.
    const double near = 4.0 * std::max(thicknessOf(scene, top.object), thicknessOf(scene, second.object));
    int a = -1, b = -1;
    double bestDistance = INFINITY;
    for (const auto& reg : after.regions()) {
        if (reg.layers.size() < 2) {
            continue;
        }
        const int ta = matchLayer(reg, top), tb = matchLayer(reg, second);
        if (ta < 0 || tb < 0 || ta == tb) {
            continue;
        }
        const double distance = after.regionAt(at.x(), at.y()) == reg.id ? 0.0 : distanceToRegion(reg, at);
        if (distance < bestDistance) {
            bestDistance = distance;
            a = ta;
            b = tb;
        }
    }
    if (a < 0 || bestDistance > near + 1e-12) {
        return "after the swap the two layers no longer overlap at the point";
    }
    if (b > a) {
        return "the depths could not bring the second layer above the top one";
    }
    // Only where the swap changed orders (elsewhere the scene is as it was).
    const auto changedHere = [&](const layers::Region& reg) {
        return searched.contains(before.regionAt(reg.sample.x(), reg.sample.y()));
    };
    for (const auto& reg : after.regions()) {
        if (!changedHere(reg)) {
            continue;
        }
        for (std::size_t k = 0; k + 1 < reg.layers.size(); ++k) {
            bool foldPair = false;
            for (const auto& e : reg.edges) {
                foldPair = foldPair || (e.layers[k].kind == layers::LayerCrossing::Folds &&
                                        e.layers[k].layer == int(k + 1));
            }
            if (foldPair) {
                continue; // the two sides of a fold meet at the fold line
            }
            const double need = 0.05 * (thicknessOf(scene, reg.layers[k].object) +
                                        thicknessOf(scene, reg.layers[k + 1].object));
            // A pair that was as close before the swap (near a fold or a bend) is not the swap's doing.
            const int was = before.regionAt(reg.sample.x(), reg.sample.y());
            const auto& old = before.regions()[was].layers;
            if (old.size() == reg.layers.size() && old[k].depth - old[k + 1].depth < need) {
                continue;
            }
            if (reg.layers[k].depth - reg.layers[k + 1].depth < need) {
                return "layers " + std::to_string(k) + " and " + std::to_string(k + 1) + " (" +
                       std::to_string(reg.layers[k].depth) + ", " + std::to_string(reg.layers[k + 1].depth) +
                       ") would interpenetrate near (" + std::to_string(reg.sample.x()) + ", " +
                       std::to_string(reg.sample.y()) + ")";
            }
        }
    }
    std::set<int> seen;
    for (const auto& reg : after.regions()) {
        if (reg.layers.size() < 2 || seen.contains(reg.id) || !changedHere(reg)) {
            continue;
        }
        const LayerProblem p = buildLayerProblem(after, reg.id);
        for (const auto& pr : p.regions) {
            seen.insert(pr.source);
        }
        if (p.droppedConstraints > 0) {
            return "the result would violate " + std::to_string(p.droppedConstraints) +
                   " layer constraint(s) near (" + std::to_string(reg.sample.x()) + ", " +
                   std::to_string(reg.sample.y()) + ")";
        }
    }
    return {};
}

/// The regions of a single cloth layer reachable from the problem's regions by layers that continue across
/// their boundaries, through such regions only.
std::vector<int> clothFollowers(const Scene& scene, const layers::ApparentLayers& apparent,
                                const LayerProblem& problem) {
    const auto& regions = apparent.regions();
    std::vector<char> seen(regions.size(), 0);
    std::vector<int> queue, found;
    for (const auto& r : problem.regions) {
        seen[std::size_t(r.source)] = 1;
        queue.push_back(r.source);
    }
    while (!queue.empty()) {
        const int r = queue.back();
        queue.pop_back();
        for (const auto& edge : regions[std::size_t(r)].edges) {
            const int n = edge.neighbour;
            if (n < 0 || seen[std::size_t(n)] || regions[std::size_t(n)].layers.size() != 1 ||
                !scene.objects[std::size_t(regions[std::size_t(n)].layers[0].object)].isCloth()) {
                continue;
            }
            bool continues = false;
            for (const auto& lb : edge.layers) {
                continues = continues || lb.kind == layers::LayerCrossing::Continues;
            }
            if (continues) {
                seen[std::size_t(n)] = 1;
                queue.push_back(n);
                found.push_back(n);
            }
        }
    }
    std::sort(found.begin(), found.end());
    return found;
}

} // namespace

std::vector<std::vector<double>> solveLayerDepths(const Scene& scene, const layers::ApparentLayers& apparent,
                                                  const LayerProblem& problem, const LayerOrders& orders) {
    const auto& regions = apparent.regions();
    std::vector<int> base(problem.regions.size());
    int n = 0;
    std::map<int, int> index; // region id -> problem index
    for (std::size_t k = 0; k < problem.regions.size(); ++k) {
        base[k] = n;
        n += problem.regions[k].layers;
        index[problem.regions[k].source] = int(k);
    }
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<double> rhs;
    const auto row = [&](std::initializer_list<std::pair<int, double>> terms, double value, double weight) {
        const int r = int(rhs.size());
        for (const auto& [v, c] : terms) {
            triplets.emplace_back(r, v, weight * c);
        }
        rhs.push_back(weight * value);
    };
    std::vector<double> halfThickness(n, 0.0);
    for (std::size_t k = 0; k < problem.regions.size(); ++k) {
        const auto& region = regions[problem.regions[k].source];
        // Consecutive layers of the new order differ by their mean thickness.
        const auto& order = orders[k];
        for (std::size_t m = 0; m + 1 < order.size(); ++m) {
            const double gap = 0.5 * (thicknessOf(scene, region.layers[order[m]].object) +
                                      thicknessOf(scene, region.layers[order[m + 1]].object));
            row({{base[k] + order[m], 1.0}, {base[k] + order[m + 1], -1.0}}, gap, 1.0);
        }
        for (int i = 0; i < problem.regions[k].layers; ++i) {
            halfThickness[base[k] + i] = 0.5 * thicknessOf(scene, region.layers[i].object);
            // The centre stays: each layer is held weakly at its old depth, a fixture's firmly (it never
            // moves: what lies on it or under it moves instead).
            const bool fixed = scene.objects[std::size_t(region.layers[i].object)].isFixed();
            row({{base[k] + i, 1.0}}, region.layers[i].depth, fixed ? 1000.0 : 0.1);
        }
        // Connected layers across region boundaries are at one depth.
        std::set<std::pair<int, int>> done;
        for (const auto& edge : region.edges) {
            for (std::size_t i = 0; i < edge.layers.size(); ++i) {
                const auto& lb = edge.layers[i];
                if (lb.kind != layers::LayerCrossing::Continues || edge.neighbour < 0) {
                    continue;
                }
                const auto it = index.find(edge.neighbour);
                if (it != index.end()) {
                    if (edge.neighbour > region.id &&
                        done.insert({int(i), base[it->second] + lb.layer}).second) {
                        row({{base[k] + int(i), 1.0}, {base[it->second] + lb.layer, -1.0}}, 0.0, 1.0);
                    }
                } else if (done.insert({int(i), -1 - edge.neighbour * 64 - lb.layer}).second) {
                    // Outside the searched regions nothing moves: hold the layer near its neighbour there.
                    row({{base[k] + int(i), 1.0}}, regions[edge.neighbour].layers[lb.layer].depth, 0.3);
                }
            }
        }
    }
    Eigen::SparseMatrix<double> A(Eigen::Index(rhs.size()), n);
    A.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), Eigen::Index(rhs.size()));
    const Eigen::SparseMatrix<double> normal = A.transpose() * A;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    Eigen::VectorXd d = solver.solve(A.transpose() * b);
    if (solver.info() != Eigen::Success || !d.allFinite()) {
        d = Eigen::VectorXd::Zero(n);
        for (std::size_t k = 0; k < problem.regions.size(); ++k) {
            for (int i = 0; i < problem.regions[k].layers; ++i) {
                d[base[k] + i] = regions[problem.regions[k].source].layers[i].depth;
            }
        }
    }
    // Nothing below the ground: lift everything by the deepest shortfall.
    double lift = 0.0;
    for (int v = 0; v < n; ++v) {
        lift = std::max(lift, halfThickness[v] - d[v]);
    }
    std::vector<std::vector<double>> out(problem.regions.size());
    for (std::size_t k = 0; k < problem.regions.size(); ++k) {
        for (int i = 0; i < problem.regions[k].layers; ++i) {
            out[k].push_back(d[base[k] + i] + lift);
        }
    }
    return out;
}

namespace {

/// A fraction's points held at a layer's depth, a row of the per-object least squares.
struct DepthTarget {
    std::vector<int> points;
    double depth;
    /// Weight of each point (empty: their mean).
    std::vector<double> weights = {};
};

/// The face's vertices held at the depth with their barycentric weights at q, when the face covers q.
std::optional<DepthTarget> targetAtPoint(const Cloth& cloth, const std::vector<int>& pts, const Vec2& q,
                                         double depth) {
    const Vec2 a = cloth.vertices[pts[0]].head<2>(), b = cloth.vertices[pts[1]].head<2>(),
               c = cloth.vertices[pts[2]].head<2>();
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(area) > 1e-18) {
        const double u = ((b - q).x() * (c - q).y() - (b - q).y() * (c - q).x()) / area;
        const double v = ((c - q).x() * (a - q).y() - (c - q).y() * (a - q).x()) / area;
        const double w = 1.0 - u - v;
        if (u >= 0 && v >= 0 && w >= 0) {
            return DepthTarget{pts, depth, {u, v, w}};
        }
    }
    return std::nullopt;
}

/// The targets of one layer of a searched region: its fractions inside the region, at the layer's depth.
std::vector<DepthTarget> layerTargets(const SceneObject& o, const layers::Layer& layer,
                                      const layers::Region& region, double depth) {
    std::vector<DepthTarget> mine;
    double nearest = INFINITY;
    DepthTarget fallback{{}, depth};
    for (int f : layer.fractions) {
        std::vector<int> pts;
        Vec2 centre;
        if (o.isRope()) {
            pts = {f};
            centre = o.rope().points[f].head<2>();
        } else {
            const Face& t = o.cloth().faces[f];
            pts = {t[0], t[1], t[2]};
            centre =
                (o.cloth().vertices[t[0]] + o.cloth().vertices[t[1]] + o.cloth().vertices[t[2]]).head<2>() /
                3.0;
        }
        if (insideRings(region.rings, centre)) {
            mine.push_back({pts, depth});
        }
        if (!o.isRope()) {
            // The face that covers the region's sample holds the layer there, where the result is checked:
            // its depth at the sample itself (barycentric), for small regions that hold no face's centre.
            if (std::optional<DepthTarget> atSample = targetAtPoint(o.cloth(), pts, region.sample, depth)) {
                mine.push_back(std::move(*atSample));
            }
        }
        const double dist = (centre - region.sample).norm();
        if (dist < nearest) {
            nearest = dist;
            fallback.points = pts;
        }
    }
    // A layer none of whose fractions lies inside is held by the one nearest the region's sample.
    if (mine.empty() && !fallback.points.empty()) {
        mine.push_back(fallback);
    }
    return mine;
}

/// The targets of every object with a layer in a searched region, per object (possibly none).
std::map<int, std::vector<DepthTarget>> depthTargets(const Scene& scene,
                                                     const layers::ApparentLayers& apparent,
                                                     const LayerProblem& problem,
                                                     const std::vector<std::vector<double>>& depths) {
    std::map<int, std::vector<DepthTarget>> targets;
    for (std::size_t k = 0; k < problem.regions.size(); ++k) {
        const auto& region = apparent.regions()[problem.regions[k].source];
        for (std::size_t i = 0; i < region.layers.size(); ++i) {
            const auto& layer = region.layers[i];
            if (scene.objects[std::size_t(layer.object)].isFixed()) {
                continue; // a fixture stays where it is
            }
            auto& list = targets[layer.object];
            const std::vector<DepthTarget> mine =
                layerTargets(scene.objects[layer.object], layer, region, depths[k][i]);
            list.insert(list.end(), mine.begin(), mine.end());
        }
    }
    return targets;
}

/// A sparse least-squares problem over the heights of one object's points, built row by row.
struct HeightRows {
    std::vector<Eigen::Triplet<double>> triplets;
    std::vector<double> rhs;
};

/// Which of n points some target holds.
std::vector<char> heldPoints(const std::vector<DepthTarget>& targets, int n) {
    std::vector<char> held(n, 0);
    for (const DepthTarget& t : targets) {
        for (int p : t.points) {
            held[p] = 1;
        }
    }
    return held;
}

/// Spheres within a few radii along the rope of a moved one may move too: the rope rises and falls there.
void widenAlongRope(std::vector<char>& involved, bool closed) {
    const int n = int(involved.size());
    const int reach = 6;
    std::vector<char> near = involved;
    for (int p = 0; p < n; ++p) {
        if (!involved[p]) {
            continue;
        }
        for (int d = -reach; d <= reach; ++d) {
            const int q = p + d;
            if (closed || (q >= 0 && q < n)) {
                near[std::size_t((q % n + n) % n)] = 1;
            }
        }
    }
    involved = std::move(near);
}

/// A row per target: the (weighted) mean height of its points at its depth.
void addTargetRows(const std::vector<DepthTarget>& targets, HeightRows& rows) {
    for (const DepthTarget& t : targets) {
        const int r = int(rows.rhs.size());
        for (std::size_t j = 0; j < t.points.size(); ++j) {
            const double w = t.weights.empty() ? 1.0 / double(t.points.size()) : t.weights[j];
            rows.triplets.emplace_back(r, t.points[j], w);
        }
        rows.rhs.push_back(t.depth);
    }
}

/// Rows that keep the shape: the height differences along the rope or along the cloth's mesh edges.
void addShapeRows(const SceneObject& o, const std::vector<Vec3>& points, HeightRows& rows) {
    const int n = int(points.size());
    const auto keepDifference = [&](int a, int b, double w) {
        const int r = int(rows.rhs.size());
        rows.triplets.emplace_back(r, a, w);
        rows.triplets.emplace_back(r, b, -w);
        rows.rhs.push_back(w * (points[a].z() - points[b].z()));
    };
    if (o.isRope()) {
        const int segs = o.rope().closed ? n : n - 1;
        for (int k = 0; k < segs; ++k) {
            keepDifference(k, (k + 1) % n, 0.05);
        }
    } else {
        std::set<std::pair<int, int>> edges;
        for (const Face& f : o.cloth().faces) {
            for (int e = 0; e < 3; ++e) {
                edges.insert({std::min(f[e], f[(e + 1) % 3]), std::max(f[e], f[(e + 1) % 3])});
            }
        }
        for (const auto& [a, b] : edges) {
            keepDifference(a, b, 0.05);
        }
    }
}

/// Rows that hold each point at its height: weakly where it may move, firmly elsewhere.
void addHoldRows(const std::vector<Vec3>& points, const std::vector<char>& involved, HeightRows& rows) {
    for (int p = 0; p < int(points.size()); ++p) {
        const double w = involved[p] ? 0.02 : 1.0;
        rows.triplets.emplace_back(int(rows.rhs.size()), p, w);
        rows.rhs.push_back(w * points[p].z());
    }
}

/// The least-squares heights of n points; nothing when the solve fails.
std::optional<Eigen::VectorXd> solveHeights(const HeightRows& rows, int n) {
    Eigen::SparseMatrix<double> A(Eigen::Index(rows.rhs.size()), n);
    A.setFromTriplets(rows.triplets.begin(), rows.triplets.end());
    const Eigen::VectorXd b =
        Eigen::Map<const Eigen::VectorXd>(rows.rhs.data(), Eigen::Index(rows.rhs.size()));
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A.transpose() * A);
    const Eigen::VectorXd z = solver.solve(A.transpose() * b);
    if (solver.info() != Eigen::Success || !z.allFinite()) {
        return std::nullopt;
    }
    return z;
}

/// Move an object's points to the heights that meet its targets and keep its shape, none below the ground.
void applyTargets(SceneObject& o, const std::vector<DepthTarget>& targets) {
    std::vector<Vec3>& points = o.points();
    const int n = int(points.size());
    std::vector<char> involved = heldPoints(targets, n);
    HeightRows rows;
    addTargetRows(targets, rows);
    if (o.isRope()) {
        widenAlongRope(involved, o.rope().closed);
    }
    addShapeRows(o, points, rows);
    addHoldRows(points, involved, rows);
    const std::optional<Eigen::VectorXd> z = solveHeights(rows, n);
    if (!z) {
        return;
    }
    const double ground = o.halfThickness();
    for (int p = 0; p < n; ++p) {
        points[p].z() = std::max((*z)[p], ground);
    }
}

} // namespace

void applyLayerDepths(Scene& scene, const layers::ApparentLayers& apparent, const LayerProblem& problem,
                      const std::vector<std::vector<double>>& depths) {
    // Vertex and sphere depths by a second least-squares problem per object: inside each searched region the
    // fractions of a layer sit at the layer's depth; elsewhere the shape is kept (differences along mesh
    // edges and along the rope), and points of no searched layer stay where they are.
    for (const auto& [object, targets] : depthTargets(scene, apparent, problem, depths)) {
        applyTargets(scene.objects[object], targets);
    }
}

namespace {

/// The search's options for a swap: its time limit, cut to what is left before the swap's deadline, and its
/// cancel flag.
SearchOptions searchOptionsFor(const SwapOptions& options) {
    SearchOptions searchOptions;
    searchOptions.timeLimitSeconds = options.timeLimitSeconds;
    if (options.deadline != Clock::time_point::max()) {
        searchOptions.timeLimitSeconds =
            std::min(searchOptions.timeLimitSeconds,
                     std::max(1e-9, std::chrono::duration<double>(options.deadline - Clock::now()).count()));
    }
    searchOptions.cancel = options.cancel;
    return searchOptions;
}

/// Section 4.1.2: the best valid orders (or the alternative asked for) by the solver asked for; with
/// `countCombinations` and the exhaustive solver, the number of valid combinations goes in `result`.
SearchResult searchOrders(const LayerProblem& problem, const SwapOptions& options,
                          const SearchOptions& searchOptions, SwapResult& result) {
    SearchResult found;
    if (options.solver == Solver::Exact) {
        found = solveExact(problem, options.alternative, searchOptions);
    } else {
        bool timedOut = false;
        const std::vector<SearchResult> all = enumerateExhaustive(problem, searchOptions, &timedOut);
        if (timedOut) {
            found.status = SearchStatus::TimedOut;
        } else if (!all.empty()) {
            found = all[std::size_t(std::max(0, options.alternative)) % all.size()];
        }
        if (options.countCombinations && !timedOut) {
            result.validCombinations = std::int64_t(all.size());
        }
    }
    return found;
}

/// With `countCombinations` and the exact solver, the number of valid combinations, in `result` (the
/// exhaustive search counts them as it goes).
void countCombinations(const LayerProblem& problem, const SwapOptions& options,
                       const SearchOptions& searchOptions, SwapResult& result) {
    if (options.countCombinations && options.solver == Solver::Exact) {
        SearchOptions countOptions = searchOptions;
        countOptions.timeLimitSeconds =
            std::min(searchOptions.timeLimitSeconds, options.countTimeLimitSeconds);
        result.validCombinations = countValidCombinations(problem, countOptions);
    }
}

/// Why the search gave no orders to swap to, in words for the user; empty when it found some.
std::string searchFailure(const SearchResult& found, const LayerProblem& problem, const SwapOptions& options,
                          const SearchOptions& searchOptions) {
    if (found.status == SearchStatus::TimedOut && options.cancel != nullptr && options.cancel->load()) {
        return "the swap was cancelled; nothing changed";
    }
    if (found.status == SearchStatus::TimedOut) {
        return "the search took longer than " + std::to_string(searchOptions.timeLimitSeconds) +
               " s and was stopped; nothing changed (deactivate objects to make it smaller)";
    }
    if (found.status != SearchStatus::Found) {
        std::string message = "no valid layer order brings the second layer above the top one here";
        // Say why when it is the folds: with them free to come round each other there would be one.
        LayerProblem free = problem;
        free.foldsKeepHowTheyLie = false;
        if (solveExact(free, 0, searchOptions).status == SearchStatus::Found) {
            message += ": it would bring one fold round another at the same line (or turn a nested "
                       "fold inside out), which passes cloth through cloth";
        }
        return message;
    }
    return {};
}

/// Section 4.1.3: a copy of the scene with the layers of the problem at the depths of the new orders.
Scene withLayerDepths(const Scene& scene, const layers::ApparentLayers& apparent, const LayerProblem& problem,
                      const LayerOrders& orders) {
    Scene changed = scene.clone();
    // The depths are solved over the searched regions and the regions of one cloth layer joined to them
    // (directly or through others of one layer): those have no order to keep, and held where they were they
    // would hold a cloth at its old depths round the regions whose order changed (a spiral turned over
    // stayed between its old depths, its laps a third of a thickness apart and crossing).
    LayerProblem depthProblem = problem;
    LayerOrders depthOrders = orders;
    for (const int follower : clothFollowers(scene, apparent, problem)) {
        depthProblem.regions.push_back({follower, apparent.regions()[std::size_t(follower)].area, 1});
        depthOrders.push_back({0});
    }
    const auto depths = solveLayerDepths(scene, apparent, depthProblem, depthOrders);
    applyLayerDepths(changed, apparent, depthProblem, depths);
    return changed;
}

/// Why the changed scene is refused, in words for the user; empty when it is not. The request must hold at
/// the point with no layers interpenetrating, and a settled result must be physically whole.
std::string resultFailure(const Scene& changed, const Scene& scene, const Vec2& at,
                          const layers::ApparentLayers& apparent, int region, const LayerProblem& problem,
                          const SwapOptions& options) {
    const auto& clicked = apparent.regions()[region];
    std::set<int> searched;
    for (const auto& r : problem.regions) {
        searched.insert(r.source);
    }
    const std::string problemFound = checkResult(changed, at, clicked.layers[0], clicked.layers[1],
                                                 options.layerOptions, apparent, searched);
    if (!problemFound.empty()) {
        return "the swap failed and nothing changed: " + problemFound;
    }
    if (options.settle) {
        // The whole scene as a person sees it: a result that is not physically whole (a kink, strands or
        // cloth passing through each other, a stretched rope or cloth) is refused, unless the scene was not
        // whole before either.
        if (const auto problems = check::problemsIntroduced(changed, scene, options.wording);
            !problems.empty()) {
            return "the swap failed and nothing changed: the result would not be physically whole (" +
                   problems.front() + ")";
        }
    }
    return {};
}

} // namespace

SwapResult layerSwap(Scene& scene, const Vec2& at, const SwapOptions& options) {
    SwapResult result;
    if (!std::isfinite(at.x()) || !std::isfinite(at.y())) {
        result.message = "the point is not finite";
        return result;
    }
    auto start = Clock::now();
    const layers::ApparentLayers apparent(scene, options.layerOptions);
    result.timing.planarMapMs = msSince(start);
    const int region = apparent.regionAt(at.x(), at.y());
    if (region < 0 || apparent.regions()[region].layers.size() < 2) {
        result.message = region < 0 ? "nothing to swap here: no layer lies at the point"
                                    : "nothing to swap here: only one layer lies at the point";
        return result;
    }
    const LayerProblem problem = buildLayerProblem(apparent, region);
    result.regions = int(problem.regions.size());
    for (const auto& r : problem.regions) {
        result.layers += r.layers;
    }

    start = Clock::now();
    const SearchOptions searchOptions = searchOptionsFor(options);
    const SearchResult found = searchOrders(problem, options, searchOptions, result);
    result.timing.searchMs = msSince(start);
    result.message = searchFailure(found, problem, options, searchOptions);
    if (!result.message.empty()) {
        return result;
    }
    result.score = found.score;
    result.flippedPairs = found.flippedPairs;
    result.orders = found.orders;

    start = Clock::now();
    Scene changed = withLayerDepths(scene, apparent, problem, found.orders);
    result.timing.depthMs = msSince(start);
    if (options.onDepths) {
        options.onDepths(changed);
    }
    // Counted once the new layers can be shown: the count does not hold them back.
    countCombinations(problem, options, searchOptions, result);

    if (options.settle) {
        start = Clock::now();
        std::map<int, std::vector<int>> newOrders;
        for (std::size_t k = 0; k < problem.regions.size(); ++k) {
            newOrders[problem.regions[k].source] = found.orders[k];
        }
        const LayerOrder order(scene, apparent, newOrders);
        result.settle = settleScene(changed, scene, order, options.deadline, options.onSettleStep);
        result.settled = true;
        result.timing.settleMs = msSince(start);
        if (result.settle.timedOut) {
            result.message = "the swap took longer than its time limit while the scene settled (after " +
                             std::to_string(result.settle.steps) + " steps) and was stopped; nothing changed";
            return result;
        }
    }
    result.message = resultFailure(changed, scene, at, apparent, region, problem, options);
    if (!result.message.empty()) {
        return result;
    }
    scene = std::move(changed);
    result.ok = true;
    return result;
}

} // namespace ou::swap

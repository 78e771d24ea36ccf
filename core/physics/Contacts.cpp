// The broad phase (contact lists) and the contact solvers: spheres, cloth faces and edges, fixtures.

#include "physics/SimulatorParts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace ou::physics {

namespace detail {

namespace {

Box paddedBox(const Simulator::State& s, std::initializer_list<int> points, double pad) {
    Box b{Vec3::Constant(std::numeric_limits<double>::infinity()),
          Vec3::Constant(-std::numeric_limits<double>::infinity())};
    for (int p : points) {
        b.min = b.min.cwiseMin(s.x[p]);
        b.max = b.max.cwiseMax(s.x[p]);
    }
    b.min -= Vec3::Constant(pad);
    b.max += Vec3::Constant(pad);
    return b;
}

/// What the contact order says of point p (a sphere, or a cloth vertex through the faces round it) against
/// face f, which it meets near the ground point `at`.
int orderOfPointAndFace(const Simulator::State& s, int p, int f, const Vec2& at) {
    const int objectF = s.object[s.faces[f][0]], faceF = s.faceLocal[f];
    if (s.ropeOf[p] >= 0) {
        return s.order->above(at, s.object[p], p - s.objectBegin[s.object[p]], objectF, faceF);
    }
    // A vertex on a fold line belongs to both sides of it: only when all the faces round it agree.
    int agreed = 0;
    for (int k = s.pointFaceBegin[p]; k < s.pointFaceBegin[p + 1]; ++k) {
        const int g = s.pointFaces[k];
        const int o = s.order->above(at, s.object[p], s.faceLocal[g], objectF, faceF);
        if (o == 0 || (agreed != 0 && o != agreed)) {
            return 0;
        }
        agreed = o;
    }
    return agreed;
}

/// The same for two cloth faces.
int orderOfFaces(const Simulator::State& s, int f, int g, const Vec2& at) {
    return s.order->above(at, s.object[s.faces[f][0]], s.faceLocal[f], s.object[s.faces[g][0]],
                          s.faceLocal[g]);
}

/// The largest correction of one collision in one iteration, for points i and j.
double collisionLimit(const Simulator::State& s, const SimulationOptions& options, int i, int j) {
    return options.maxCollisionCorrection * std::min(s.size[i], s.size[j]);
}

} // namespace

void solveSphereContacts(Simulator::State& s, const SimulationOptions& options, const DragStep& drag,
                         const std::vector<char>* supported) {
    const double mu = std::max(0.0, options.friction);
    for (const auto& [i, j] : s.sphereSphere) {
        const double minD = s.contact[i] + s.contact[j];
        const Vec3 d = s.x[i] - s.x[j];
        const double len = d.norm();
        if (len >= minD) {
            continue;
        }
        if (s.invMass[i] + s.invMass[j] == 0) {
            continue;
        }
        Vec3 normal;
        if (len > 1e-9 * minD) {
            normal = d / len;
        } else {
            const Vec3 dp = s.prev[i] - s.prev[j];
            normal = dp.norm() > 1e-9 * minD ? Vec3(dp.normalized()) : Vec3(0, 0, 1);
        }
        int lower = -1; // in a drag under, the sphere of the pair that goes under
        if (drag.under >= 0 && std::abs(s.x[i].z() - s.x[j].z()) < 0.5 * minD) {
            if ((s.object[i] == drag.under) != (s.object[j] == drag.under)) {
                lower = s.object[i] == drag.under ? i : j;
            } else if (s.object[i] == drag.under && s.ropeOf[i] >= 0 && drag.dragged >= 0) {
                // The dragged rope meets itself: the part nearer the dragged sphere along the rope goes under
                // the other.
                const double ai = std::abs(s.arc[i] - s.arc[drag.dragged]);
                const double aj = std::abs(s.arc[j] - s.arc[drag.dragged]);
                if (ai != aj) {
                    lower = ai < aj ? i : j;
                }
            }
        }
        if (lower >= 0) {
            // A drag under: the other object (or the other part of the dragged rope) goes over.
            normal.z() += lower == i ? -1.0 : 1.0;
            normal.normalize();
        } else if (len < 0.5 * minD) {
            // Deep in each other (input that interpenetrates): separate by lifting one over the other, the
            // higher one (or the later one) on top, rather than by sliding them apart in the plane.
            const bool iOnTop = s.x[i].z() != s.x[j].z() ? s.x[i].z() > s.x[j].z() : i > j;
            normal.z() += iOnTop ? 1.0 : -1.0;
            normal.normalize();
        }
        // A sphere resting on the ground cannot be pushed down into it: the one on top takes the whole
        // correction (pushed half way, the lower one came back up off the ground and left the pair a hair
        // inside each other at every step).
        const bool across = s.object[i] != s.object[j];
        const auto onGround = [&](int k) {
            return s.x[k].z() <= s.contact[k] * 1.02 || (across && supported && (*supported)[std::size_t(k)]);
        };
        const double wi = onGround(i) && normal.z() < -0.5 ? 0.0 : s.invMass[i];
        const double wj = onGround(j) && normal.z() > 0.5 ? 0.0 : s.invMass[j];
        const double w = wi + wj;
        if (w == 0) {
            continue;
        }
        const double depth = std::min(minD - len, collisionLimit(s, options, i, j));
        s.x[i] += normal * (depth / w * wi);
        s.x[j] -= normal * (depth / w * wj);
        // Friction: cancel (or slow) the sliding of the two over the step.
        const Vec3 slide = (s.x[i] - s.prev[i]) - (s.x[j] - s.prev[j]);
        const Vec3 tangent = slide - slide.dot(normal) * normal;
        const Vec3 stop = tangent * (frictionFraction(mu, tangent.norm(), depth) / w);
        s.x[i] -= stop * wi;
        s.x[j] += stop * wj;
    }
}

std::vector<char> supportedSpheres(const Simulator::State& s) {
    std::vector<char> supported(s.x.size(), 0);
    for (std::size_t k = 0; k < s.x.size(); ++k) {
        supported[k] = s.ropeOf[k] >= 0 && s.x[k].z() <= s.contact[k] * 1.02;
    }
    // A few sweeps: a stack of strands is rarely more than three deep.
    for (int sweep = 0; sweep < 3; ++sweep) {
        bool changed = false;
        for (const auto& [i, j] : s.sphereSphere) {
            const Vec3 d = s.x[i] - s.x[j];
            const double reach = 1.02 * (s.contact[i] + s.contact[j]);
            if (d.squaredNorm() > reach * reach || std::abs(d.z()) < 0.5 * d.norm()) {
                continue;
            }
            const int upper = d.z() > 0 ? i : j, lower = d.z() > 0 ? j : i;
            if (supported[std::size_t(lower)] && !supported[std::size_t(upper)]) {
                supported[std::size_t(upper)] = 1;
                changed = true;
            }
        }
        if (!changed) {
            break;
        }
    }
    return supported;
}

namespace {

/// Where a point `p` meets face `f`: the direction it is pushed along and how far it lies within their
/// contact distance.
struct FaceContact {
    Vec3 bary;
    Vec3 normal;
    double depth = 0;
};

/// The normal along which point `p` is pushed off face `f`, or nothing when they do not touch. A point over
/// the face (or on it) is kept on the side it was on at the start of the step, or on the side `meant` and a
/// drag under say; a point beside the face is pushed straight away from its closest point.
std::optional<FaceContact> faceContact(const Simulator::State& s, const DragStep& drag, int p, int f,
                                       int meant, bool interiorOnly) {
    const auto& F = s.faces[f];
    const double minD = s.contact[p] + s.contact[F[0]];
    bool interior = false;
    const Vec3 bary = closestOnTriangle(s.x[p], s.x[F[0]], s.x[F[1]], s.x[F[2]], interior);
    const Vec3 closest = bary[0] * s.x[F[0]] + bary[1] * s.x[F[1]] + bary[2] * s.x[F[2]];
    const Vec3 diff = s.x[p] - closest;
    const double len = diff.norm();
    if (len >= minD && meant == 0) {
        return std::nullopt;
    }
    const Vec3 faceNormal = (s.x[F[1]] - s.x[F[0]]).cross(s.x[F[2]] - s.x[F[0]]);
    if (interiorOnly && !interior) {
        // A cloth vertex counts only over the face (or just beside its border): vertices of one flat
        // sheet are close to the neighbouring faces within the sheet's plane, which is no contact.
        const double fn = faceNormal.norm();
        if (!(fn > 0)) {
            return std::nullopt;
        }
        const double across = std::abs(diff.dot(faceNormal)) / fn;
        const double lateral = std::sqrt(std::max(0.0, len * len - across * across));
        if (lateral > 0.1 * minD || lateral > across) {
            return std::nullopt;
        }
        interior = true;
    }
    if (!interior && len > 1e-9 * minD) {
        if (len >= minD) {
            return std::nullopt;
        }
        return FaceContact{bary, diff / len, minD - len};
    }
    // The side the point was on at the start of the step.
    const Vec3 prevNormal = (s.prev[F[1]] - s.prev[F[0]]).cross(s.prev[F[2]] - s.prev[F[0]]);
    const Vec3 prevClosest = bary[0] * s.prev[F[0]] + bary[1] * s.prev[F[1]] + bary[2] * s.prev[F[2]];
    double side = (s.prev[p] - prevClosest).dot(prevNormal);
    if (side == 0) {
        side = diff.dot(faceNormal);
    }
    if (meant != 0 && std::abs(faceNormal.z()) > 0.5 * faceNormal.norm()) {
        // The side the order means, wherever the point is now: above or below the face as it lies.
        side = faceNormal.z() >= 0 ? meant : -meant;
    }
    if (drag.under >= 0 && (s.object[p] == drag.under) != (s.object[F[0]] == drag.under) &&
        std::abs(diff.dot(faceNormal)) < 0.5 * minD * faceNormal.norm()) {
        // A drag under: the dragged object's point goes below the other's face, or the other's point
        // above the dragged object's face; "below" is against the face's upward side.
        const double up = faceNormal.z() >= 0 ? 1.0 : -1.0;
        side = (s.object[p] == drag.under ? -1.0 : 1.0) * up;
    }
    const double fn = faceNormal.norm();
    if (!(fn > 0)) {
        return std::nullopt;
    }
    const Vec3 normal = faceNormal / fn * (side < 0 ? -1.0 : 1.0);
    const double distance = diff.dot(normal);
    if (distance >= minD) {
        return std::nullopt;
    }
    return FaceContact{bary, normal, minD - distance};
}

/// Pushes point `p` and face `f` apart along the contact's normal, in inverse proportion to their masses
/// (the face not at all with `upperMoves`), and stops their sliding against each other by friction.
void resolveFaceContact(Simulator::State& s, const SimulationOptions& options, int p, int f,
                        const FaceContact& contact, bool upperMoves) {
    const auto& F = s.faces[f];
    const Vec3& bary = contact.bary;
    const Vec3& normal = contact.normal;
    const double wp = s.invMass[p];
    const std::array<double, 3> wf =
        upperMoves ? std::array<double, 3>{0.0, 0.0, 0.0}
                   : std::array<double, 3>{s.invMass[F[0]], s.invMass[F[1]], s.invMass[F[2]]};
    const double w = wp + bary[0] * bary[0] * wf[0] + bary[1] * bary[1] * wf[1] + bary[2] * bary[2] * wf[2];
    if (!(w > 0)) {
        return;
    }
    const double depth = std::min(contact.depth, collisionLimit(s, options, p, F[0]));
    const double lambda = depth / w;
    s.x[p] += normal * (lambda * wp);
    for (int k = 0; k < 3; ++k) {
        s.x[F[k]] -= normal * (lambda * bary[k] * wf[std::size_t(k)]);
    }
    Vec3 slide = s.x[p] - s.prev[p];
    for (int k = 0; k < 3; ++k) {
        slide -= bary[k] * (s.x[F[k]] - s.prev[F[k]]);
    }
    const Vec3 tangent = slide - slide.dot(normal) * normal;
    const double mu = std::max(0.0, options.friction);
    const Vec3 stop = tangent * (frictionFraction(mu, tangent.norm(), depth) / w);
    s.x[p] -= stop * wp;
    for (int k = 0; k < 3; ++k) {
        s.x[F[k]] += stop * (bary[k] * wf[std::size_t(k)]);
    }
}

} // namespace

void solveFaceContacts(Simulator::State& s, const SimulationOptions& options, const DragStep& drag,
                       const std::vector<std::pair<int, int>>& contacts,
                       const std::vector<signed char>& orders, bool interiorOnly, bool upperMoves) {
    for (std::size_t c = 0; c < contacts.size(); ++c) {
        const auto [p, f] = contacts[c];
        const int meant = orders.empty() ? 0 : orders[c];
        const std::optional<FaceContact> contact = faceContact(s, drag, p, f, meant, interiorOnly);
        if (!contact) {
            continue;
        }
        // With `upperMoves`, a point resting on the face is lifted off it, the face holding; a point under a
        // face is left (lifting the face could lift it into what lies on it).
        if (upperMoves && !(contact->normal.z() >= 0)) {
            continue;
        }
        resolveFaceContact(s, options, p, f, *contact, upperMoves);
    }
}

void solveEdgeContacts(Simulator::State& s, const SimulationOptions& options) {
    for (std::size_t c = 0; c < s.edgeEdge.size(); ++c) {
        const auto [e1, e2] = s.edgeEdge[c];
        const int meant = s.edgeEdgeOrder.empty() ? 0 : s.edgeEdgeOrder[c];
        const Constraint& A = s.edges[e1];
        const Constraint& B = s.edges[e2];
        double u = 0, t = 0;
        closestOnSegments(s.x[A.a], s.x[A.b], s.x[B.a], s.x[B.b], u, t);
        if (u <= 0 || u >= 1 || t <= 0 || t >= 1) {
            continue;
        }
        const double minD = s.contact[A.a] + s.contact[B.a];
        const Vec3 pa = s.x[A.a] + u * (s.x[A.b] - s.x[A.a]);
        const Vec3 pb = s.x[B.a] + t * (s.x[B.b] - s.x[B.a]);
        const Vec3 diff = pa - pb;
        Vec3 normal;
        double distance;
        if (meant != 0 && diff.z() * meant <= 0) {
            // Layers the order stacks, on the wrong side of each other: apart along z, the first on the side
            // meant. On the right side they are an ordinary contact (below), along the line between them.
            if (diff.head<2>().squaredNorm() >= minD * minD) {
                continue;
            }
            normal = Vec3(0.0, 0.0, meant);
            distance = diff.z() * meant;
        } else {
            if (diff.squaredNorm() >= minD * minD) {
                continue;
            }
            const Vec3 prevDiff = (s.prev[A.a] + u * (s.prev[A.b] - s.prev[A.a])) -
                                  (s.prev[B.a] + t * (s.prev[B.b] - s.prev[B.a]));
            if (prevDiff.norm() > 1e-9 * minD) {
                normal = prevDiff.normalized();
            } else if (diff.norm() > 1e-9 * minD) {
                normal = diff.normalized();
            } else {
                continue;
            }
            // Neighbouring edges of one flat sheet are close within the sheet's plane: not a contact.
            auto faceNormalOf = [&](int e) {
                const auto& F = s.faces[s.edgeFace[e]];
                return Vec3((s.x[F[1]] - s.x[F[0]]).cross(s.x[F[2]] - s.x[F[0]]).normalized());
            };
            if (std::abs(normal.dot(faceNormalOf(e1))) < 0.5 &&
                std::abs(normal.dot(faceNormalOf(e2))) < 0.5) {
                continue;
            }
            distance = diff.dot(normal);
        }
        if (distance >= minD) {
            continue;
        }
        const double wa = (1 - u) * (1 - u) * s.invMass[A.a] + u * u * s.invMass[A.b];
        const double wb = (1 - t) * (1 - t) * s.invMass[B.a] + t * t * s.invMass[B.b];
        if (!(wa + wb > 0)) {
            continue;
        }
        const double lambda = std::min(minD - distance, collisionLimit(s, options, A.a, B.a)) / (wa + wb);
        s.x[A.a] += normal * (lambda * (1 - u) * s.invMass[A.a]);
        s.x[A.b] += normal * (lambda * u * s.invMass[A.b]);
        s.x[B.a] -= normal * (lambda * (1 - t) * s.invMass[B.a]);
        s.x[B.b] -= normal * (lambda * t * s.invMass[B.b]);
    }
}

bool movedPastMargin(const Simulator::State& s, const SimulationOptions& options) {
    if (s.built.size() != s.x.size()) {
        return true;
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double allowed = 0.4 * options.collisionMargin * s.size[i];
        if ((s.x[i] - s.built[i]).squaredNorm() > allowed * allowed) {
            return true;
        }
    }
    return false;
}

void solveFixtureContacts(Simulator::State& s, const Scene& scene, const SimulationOptions& options,
                          const DragStep& drag) {
    const double mu = std::max(0.0, options.friction);
    for (const int k : s.fixtures) {
        const Fixture& fixture = scene.objects[std::size_t(k)].fixture();
        const Bounds bounds = objectBounds(scene.objects[std::size_t(k)]);
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (s.invMass[i] == 0.0) {
                continue;
            }
            if (liftedOver(s, drag, k, i)) {
                const std::optional<double> top = restHeightOver(fixture, s.x[i].head<2>(), s.contact[i]);
                if (top && s.x[i].z() < *top) {
                    s.x[i].z() += std::min(*top - s.x[i].z(), options.maxCollisionCorrection * s.size[i]);
                    continue;
                }
            }
            const double reach = s.contact[i];
            if ((s.x[i].array() < bounds.min.array() - reach).any() ||
                (s.x[i].array() > bounds.max.array() + reach).any()) {
                continue;
            }
            const FixtureDistance d = fixtureDistance(fixture, s.x[i]);
            if (d.distance >= reach) {
                continue;
            }
            const double depth = std::min(reach - d.distance, options.maxCollisionCorrection * s.size[i]);
            s.x[i] += d.normal * depth;
            const Vec3 slide = s.x[i] - s.prev[i];
            const Vec3 tangent = slide - slide.dot(d.normal) * d.normal;
            s.x[i] -= tangent * frictionFraction(mu, tangent.norm(), depth);
        }
    }
}

} // namespace detail

using namespace detail;

namespace {

/// How far the broad phase looks round each point: its contact distance and the collision margin, and for
/// the faces, with an order to resolve towards, a thickness and a half further (parts that passed through
/// each other are contacts too: the swap's depths leave them up to two thicknesses through).
struct ContactReach {
    const Simulator::State& s;
    const SimulationOptions& options;
    double through = 0.0;

    double pad(int p) const { return s.contact[p] + options.collisionMargin * s.size[p]; }
    double facePad(int p) const { return pad(p) + through * s.size[p]; }
    double between(int p, int q) const {
        return s.contact[p] + s.contact[q] + options.collisionMargin * std::max(s.size[p], s.size[q]);
    }
};

void findSphereContacts(Simulator::State& s, const ContactReach& reach) {
    const int np = static_cast<int>(s.x.size());
    // Spheres against spheres, except chain neighbours.
    s.sphereBoxes.clear();
    s.sphereIndex.clear();
    double cell = 0.0;
    for (int i = 0; i < np; ++i) {
        if (s.ropeOf[i] >= 0) {
            s.sphereBoxes.push_back(paddedBox(s, {i}, reach.pad(i)));
            s.sphereIndex.push_back(i);
            cell = std::max(cell, 2.0 * reach.pad(i));
        }
    }
    s.sphereHash.build(s.sphereBoxes, cell);
    s.sphereHash.selfPairs([&](int ia, int ib) {
        const int a = s.sphereIndex[ia], b = s.sphereIndex[ib];
        const int ra = s.ropeOf[a], rb = s.ropeOf[b];
        if (ra == rb) {
            const RopeInfo& rope = s.ropes[ra];
            double d = std::abs(s.arc[a] - s.arc[b]);
            if (rope.closed) {
                d = std::min(d, rope.length - d);
            }
            if (areChainNeighbours(d, rope.radius)) {
                return;
            }
        }
        const double r = reach.between(a, b);
        if ((s.x[a] - s.x[b]).squaredNorm() < r * r) {
            s.sphereSphere.emplace_back(a, b);
        }
    });
}

void findFaceContacts(Simulator::State& s, const ContactReach& reach) {
    const int np = static_cast<int>(s.x.size());
    // Spheres and cloth vertices against faces.
    s.faceBoxes.resize(s.faces.size());
    for (std::size_t f = 0; f < s.faces.size(); ++f) {
        const auto& F = s.faces[f];
        s.faceBoxes[f] = paddedBox(s, {F[0], F[1], F[2]}, reach.facePad(F[0]));
    }
    s.faceHash.build(s.faceBoxes, 0.0);
    for (int p = 0; p < np; ++p) {
        if (s.fixed[p]) {
            continue;
        }
        const bool sphere = s.ropeOf[p] >= 0;
        s.faceHash.query(paddedBox(s, {p}, reach.facePad(p)), [&](int f) {
            const auto& F = s.faces[f];
            if (p == F[0] || p == F[1] || p == F[2]) {
                return;
            }
            bool interior = false;
            const Vec3 bary = closestOnTriangle(s.x[p], s.x[F[0]], s.x[F[1]], s.x[F[2]], interior);
            const Vec3 closest = bary[0] * s.x[F[0]] + bary[1] * s.x[F[1]] + bary[2] * s.x[F[2]];
            const double r = reach.between(p, F[0]) + reach.through * std::max(s.size[p], s.size[F[0]]);
            if ((s.x[p] - closest).squaredNorm() < r * r) {
                (sphere ? s.sphereFace : s.vertexFace).emplace_back(p, f);
                if (s.order) {
                    (sphere ? s.sphereFaceOrder : s.vertexFaceOrder)
                        .push_back(static_cast<signed char>(orderOfPointAndFace(s, p, f, closest.head<2>())));
                }
            }
        });
    }
}

void findEdgeContacts(Simulator::State& s, const ContactReach& reach) {
    // Cloth edges against cloth edges.
    s.edgeBoxes.resize(s.edges.size());
    for (std::size_t e = 0; e < s.edges.size(); ++e) {
        s.edgeBoxes[e] = paddedBox(s, {s.edges[e].a, s.edges[e].b}, reach.facePad(s.edges[e].a));
    }
    s.edgeHash.build(s.edgeBoxes, 0.0);
    s.edgeHash.selfPairs([&](int ea, int eb) {
        const Constraint& e1 = s.edges[ea];
        const Constraint& e2 = s.edges[eb];
        if (e1.a == e2.a || e1.a == e2.b || e1.b == e2.a || e1.b == e2.b) {
            return;
        }
        double u = 0, t = 0;
        closestOnSegments(s.x[e1.a], s.x[e1.b], s.x[e2.a], s.x[e2.b], u, t);
        const Vec3 diff =
            (s.x[e1.a] + u * (s.x[e1.b] - s.x[e1.a])) - (s.x[e2.a] + t * (s.x[e2.b] - s.x[e2.a]));
        const double r = reach.between(e1.a, e2.a) + reach.through * s.size[e1.a];
        if (diff.squaredNorm() < r * r) {
            s.edgeEdge.emplace_back(ea, eb);
        }
    });
    // The hash hands the pairs over cell by cell; in edge order the solver's passes walk the points in
    // memory order instead of jumping about (a large cloth no longer slows down faster than it grows).
    std::sort(s.edgeEdge.begin(), s.edgeEdge.end());
    if (s.order) {
        for (const auto& [ea, eb] : s.edgeEdge) {
            const Constraint &A = s.edges[ea], &B = s.edges[eb];
            double u = 0, t = 0;
            closestOnSegments(s.x[A.a], s.x[A.b], s.x[B.a], s.x[B.b], u, t);
            const Vec3 mid =
                0.5 * ((s.x[A.a] + u * (s.x[A.b] - s.x[A.a])) + (s.x[B.a] + t * (s.x[B.b] - s.x[B.a])));
            s.edgeEdgeOrder.push_back(
                static_cast<signed char>(orderOfFaces(s, s.edgeFace[ea], s.edgeFace[eb], mid.head<2>())));
        }
    }
}

} // namespace

void Simulator::findContacts(State& s, const SimulationOptions& options) {
    const ContactReach reach{s, options, s.order ? 1.5 : 0.0};
    s.sphereSphere.clear();
    s.sphereFace.clear();
    s.vertexFace.clear();
    s.edgeEdge.clear();
    s.sphereFaceOrder.clear();
    s.vertexFaceOrder.clear();
    s.edgeEdgeOrder.clear();
    findSphereContacts(s, reach);
    if (s.faces.empty()) {
        return;
    }
    findFaceContacts(s, reach);
    findEdgeContacts(s, reach);
}

} // namespace ou::physics

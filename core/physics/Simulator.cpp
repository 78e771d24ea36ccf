#include "physics/Simulator.h"

#include "physics/SimulatorParts.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ou::physics {

using namespace detail;

void Simulator::setContactOrder(const ContactOrder* order) {
    state_->order = order;
    state_->contactsStale = true;
}

Simulator::Simulator(Scene& scene, const SimulationOptions& options, const Scene* rest)
    : scene_(scene), options_(options), state_(std::make_unique<State>()) {
    options_.solverIterations = std::clamp(options_.solverIterations, 1, 1000);
    options_.timeStep =
        std::isfinite(options_.timeStep) ? std::clamp(options_.timeStep, 1e-6, 1.0) : 1.0 / 60;
    captureRestShape(rest);
}

Simulator::~Simulator() = default; // State is complete here
void Simulator::captureRestShape(const Scene* rest) {
    captureRestShape(rest, false);
}

void Simulator::reshape() {
    captureRestShape(nullptr, true);
}

void Simulator::captureRestShape(const Scene* rest, bool keepLengths) {
    State& s = *state_;
    if (s.signature != State::signatureOf(scene_) || s.x.empty()) {
        s.build(scene_);
    }
    s.load(scene_);
    std::vector<Vec3> restPositions = s.x;
    if (rest && State::signatureOf(*rest) == s.signature) {
        for (std::size_t k = 0; k < rest->objects.size(); ++k) {
            const auto& pts = rest->objects[k].points();
            for (std::size_t i = 0; i < pts.size(); ++i) {
                if (finite(pts[i])) {
                    restPositions[s.objectBegin[k] + i] = pts[i];
                }
            }
        }
    }
    // A cloth rests in the shape it knows (Cloth::restVertices, the rest scene's when given): its edges at
    // their lengths there, its clusters in that shape. Taken from a settled cloth instead, its drape would
    // be its rest and each settle would let it sag further (a folded napkin settled again crept a quarter
    // of its thickness, settled once more as far again). A cloth that knows none rests as it is now, and
    // the simulation records that as its rest shape (writeBack): settled again, it is held to the same.
    s.clothRest.assign(scene_.objects.size(), {});
    for (std::size_t k = 0; k < scene_.objects.size(); ++k) {
        if (!scene_.objects[k].isCloth()) {
            continue;
        }
        const bool fromRest = rest && State::signatureOf(*rest) == s.signature;
        const Cloth& known = (fromRest ? rest->objects[k] : scene_.objects[k]).cloth();
        const auto begin = restPositions.begin() + s.objectBegin[k];
        if (known.knowsRest()) {
            std::copy(known.restVertices.begin(), known.restVertices.end(), begin);
        }
        s.clothRest[k].assign(begin, restPositions.begin() + s.objectBegin[k + 1]);
    }
    s.capture(scene_, options_, restPositions, keepLengths);
    s.contactsStale = true;
}

double Simulator::kineticEnergy() const {
    double e = 0.0;
    for (const Vec3& v : state_->v) {
        e += 0.5 * v.squaredNorm();
    }
    return e;
}

void Simulator::stopMotion(double fraction) {
    for (Vec3& v : state_->v) {
        v *= 1.0 - std::clamp(fraction, 0.0, 1.0);
    }
}

Vec3 Simulator::position(int object, int point) const {
    const auto& objects = scene_.objects;
    if (object < 0 || object >= static_cast<int>(objects.size()) || point < 0 ||
        point >= static_cast<int>(objects[object].pointCount())) {
        return Vec3::Zero();
    }
    return objects[object].points()[point];
}

bool Simulator::setDrag(const DragTarget& drag) {
    const auto& objects = scene_.objects;
    if (drag.object < 0 || drag.object >= static_cast<int>(objects.size()) || drag.point < 0 ||
        drag.point >= static_cast<int>(objects[drag.object].pointCount()) || !finite(drag.target) ||
        objects[drag.object].isFixed()) {
        return false;
    }
    DragTarget d = drag;
    std::erase_if(d.heldDepths, [&](const std::pair<int, double>& h) {
        return h.first < 0 || h.first >= static_cast<int>(objects[drag.object].pointCount()) ||
               !std::isfinite(h.second);
    });
    drag_ = std::move(d);
    return true;
}

void Simulator::setDragDepth(double z) {
    if (drag_ && std::isfinite(z)) {
        drag_->target.z() = z;
    }
}

void Simulator::clearDrag() {
    drag_.reset();
}

void Simulator::step() {
    State& s = *state_;
    if (s.signature != State::signatureOf(scene_)) {
        captureRestShape();
        drag_.reset();
    }
    s.load(scene_);
    s.start = s.x;
    holdPins(s, scene_);
    DragStep drag = moveDragged(s, options_, drag_ ? &*drag_ : nullptr);
    predict(s, options_);
    s.bendLambdaPlane.assign(s.x.size(), 0.0);
    s.bendLambdaLift.assign(s.x.size(), 0.0);

    // Broad phase: the pairs closer than their contact distance plus a margin, kept over several steps (a
    // Verlet list) until some point has moved more than 40% of the margin since they were found, so that no
    // pair outside the list can have come into contact.
    if (s.contactsStale || movedPastMargin(s, options_)) {
        findContacts(s, options_);
        s.built = s.x;
        s.contactsStale = false;
    }

    // Constraint projection, Gauss-Seidel, stage by stage.
    for (int it = 0; it < options_.solverIterations; ++it) {
        matchShapes(s, options_, drag);
        solveSphereContacts(s, options_, drag);
        solveFaceContacts(s, options_, drag, s.sphereFace, s.sphereFaceOrder, false);
        solveFaceContacts(s, options_, drag, s.vertexFace, s.vertexFaceOrder, true);
        solveEdgeContacts(s, options_);
        solveBending(s, options_, drag, it);
        solveDistances(s, drag, it);
        solveFixtureContacts(s, scene_, options_, drag);
        solveGroundAndHeld(s, drag);
    }
    applyGroundFriction(s, options_, drag);
    // The rope chains once more after friction: it takes back part of each grounded sphere's slide, and
    // where one strand pressed on another it held rope segments up to 5% short that the lengths had just
    // put right.
    // The bend limit too: friction held the spheres of a kink pressed to the ground where they were, and the
    // kink stayed. And the sphere contacts last, so that a step ends with strands resting on each other
    // rather than a hair inside (the bends and lengths after them pressed an over-strand 1-2% into the one
    // below; a sphere that rests through others on the ground is held as one on it, under another object);
    // rope on cloth too, without friction (friction there takes back what the lengths just put
    // right: a thin rope lying over a folded napkin kept 7% of stretch, and without the faces here it
    // rested 7% inside the cloth). Twice: once, the contacts left the segment over the top of a crossing 4%
    // long.
    SimulationOptions frictionless = options_;
    frictionless.friction = 0.0;
    const std::vector<char> supported = supportedSpheres(s);
    for (int pass = 0; pass < 2; ++pass) {
        solveDistances(s, drag, options_.solverIterations + pass, false);
        solveBending(s, options_, drag, options_.solverIterations + pass, true);
        solveSphereContacts(s, options_, drag, &supported);
        solveFaceContacts(s, frictionless, drag, s.sphereFace, s.sphereFaceOrder, false);
        solveFixtureContacts(s, scene_, options_, drag);
    }
    // And the cloth edges that friction left stretched beyond what it holds (see applyGroundFriction): a
    // strip pushed up onto another kept 5% of stretch. Only those: the others, projected after friction
    // every step, slid the cloth along the ground by their last correction and it never came to rest.
    for (const Constraint& c : s.edges) {
        if (clothEdgeTaut(s, c)) {
            projectDistance(s, c);
        }
    }
    // The taut edges drew the cloth back into the rope resting on it, and the ground lifted what the contacts
    // pressed into it back into what lay on it: once more the rope on the cloth, the lower of the two
    // holding and the upper lifted off it (a thin rope on a folded napkin, or a napkin on a thin rope, rested
    // 2-3% inside the other), which lifts nothing into the ground.
    solveFaceContacts(s, frictionless, drag, s.sphereFace, s.sphereFaceOrder, false);
    solveGroundAndHeld(s, drag);
    solveFaceContacts(s, frictionless, drag, s.sphereFace, s.sphereFaceOrder, false, true);
    lastMotion_ = updateVelocities(s, options_, drag);
    writeBack(s, scene_);
    ++steps_;
}

double Simulator::sharpestBend() const {
    const State& s = *state_;
    double worst = 0.0;
    for (const RopeInfo& rope : s.ropes) {
        forEachBend(rope, [&](int a, int b, int c) {
            const Vec3 u = s.x[b] - s.x[a], v = s.x[c] - s.x[b];
            const double mean = 0.5 * (u.norm() + v.norm());
            if (mean > 0) {
                worst = std::max(worst, std::atan2(u.cross(v).norm(), u.dot(v)) / mean * rope.radius);
            }
        });
    }
    return worst;
}

double Simulator::relaxBends(double fraction, int iterations,
                             std::chrono::steady_clock::time_point deadline) {
    State& s = *state_;
    if (s.signature != State::signatureOf(scene_)) {
        captureRestShape();
        drag_.reset();
    }
    if (!(options_.maxBend > 0) || s.ropes.empty()) {
        return sharpestBend();
    }
    // A projection onto what the rope may be, not a motion: no gravity, no friction (friction would hold
    // each sphere of a kink where the step began, which is what kept the kink), the limit a little under
    // the one the steps keep so that the settle that follows has room. Pins hold; a drag is not applied.
    SimulationOptions relaxed = options_;
    relaxed.maxBend = std::clamp(fraction, 0.1, 1.0) * options_.maxBend;
    relaxed.friction = 0.0;
    relaxed.bendingLength = 0.0;
    s.load(scene_);
    holdPins(s, scene_);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (s.ropeOf[i] < 0) {
            s.invMass[i] = 0.0; // cloth keeps its shape: its edges are not projected here
        }
    }
    s.start = s.x;
    s.prev = s.x;
    s.groundDepth.assign(s.x.size(), 0.0);
    findContacts(s, relaxed);
    s.built = s.x;
    DragStep none;
    const double goal = relaxed.maxBend * 1.01;
    for (int it = 0; it < iterations; ++it) {
        if (it % 8 == 0 && (sharpestBend() <= goal || std::chrono::steady_clock::now() > deadline)) {
            break;
        }
        solveBending(s, relaxed, none, it, true);
        solveDistances(s, none, it, false);
        solveSphereContacts(s, relaxed, none);
        solveFaceContacts(s, relaxed, none, s.sphereFace, s.sphereFaceOrder, false);
        solveFixtureContacts(s, scene_, relaxed, none);
        solveGroundAndHeld(s, none);
        // The broad phase again once a point has moved 40% of the margin, as a step finds it.
        if (movedPastMargin(s, relaxed)) {
            findContacts(s, relaxed);
            s.built = s.x;
        }
    }
    // Never a runaway or a value that is not finite: then the scene stays as it was.
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!finite(s.x[i]) || (s.x[i] - s.start[i]).norm() > 10.0 * s.size[i]) {
            s.x = s.start;
            break;
        }
    }
    std::fill(s.v.begin(), s.v.end(), Vec3::Zero());
    writeBack(s, scene_);
    s.contactsStale = true;
    return sharpestBend();
}

namespace {

/// Every point of the scene, object by object, into `into`.
void flattenPoints(const Scene& scene, std::vector<Vec3>& into) {
    into.clear();
    for (const SceneObject& o : scene.objects) {
        into.insert(into.end(), o.points().begin(), o.points().end());
    }
}

/// The scene's points put back where `points` (flattenPoints) says.
void restorePoints(Scene& scene, const std::vector<Vec3>& points) {
    std::size_t i = 0;
    for (SceneObject& o : scene.objects) {
        for (Vec3& p : o.points()) {
            p = points[i++];
        }
    }
}

/// Each point's size, as the sleep measures motion: a rope's radius, a cloth's thickness, 0 for a fixture's
/// (which never moves).
std::vector<double> pointSizes(const Scene& scene) {
    std::vector<double> sizes;
    for (const SceneObject& o : scene.objects) {
        const double size = o.isRope() ? o.rope().radius : o.isCloth() ? o.cloth().thickness : 0.0;
        sizes.insert(sizes.end(), o.pointCount(), size);
    }
    return sizes;
}

/// How far the point that moved most is from where it was in `then` (flattenPoints).
double farthestFrom(const Scene& scene, const std::vector<Vec3>& then) {
    double farthest = 0.0;
    std::size_t i = 0;
    for (const SceneObject& o : scene.objects) {
        for (const Vec3& p : o.points()) {
            farthest = std::max(farthest, (p - then[i++]).squaredNorm());
        }
    }
    return std::sqrt(farthest);
}

/// How far the point that moved most from `letGo` is, in its own size (fixtures left out).
double farthestInSizes(const std::vector<Vec3>& now, const std::vector<Vec3>& letGo,
                       const std::vector<double>& sizes) {
    double farthest = 0.0;
    for (std::size_t i = 0; i < now.size(); ++i) {
        if (sizes[i] > 0) {
            farthest = std::max(farthest, (now[i] - letGo[i]).norm() / sizes[i]);
        }
    }
    return farthest;
}

/// The half thickness of the thinnest object: what the settle's tolerances are measured in.
double smallestHalfThickness(const Scene& scene) {
    double smallest = std::numeric_limits<double>::infinity();
    for (const SceneObject& o : scene.objects) {
        smallest = std::min(smallest, o.halfThickness());
    }
    return smallest;
}

/// Kinetic damping, as in form-finding by dynamic relaxation: past a peak of the kinetic energy (it fell
/// since the step before), every point is stopped (by `damping`), and the next step's energy is no peak.
void dampAtEnergyPeak(Simulator& sim, double& energy, double damping) {
    const double now = sim.kineticEnergy();
    if (damping > 0 && now < energy) {
        sim.stopMotion(damping);
        energy = 0.0;
    } else {
        energy = now;
    }
}

} // namespace

SettleReport settle(Scene& scene, const SettleOptions& options, const Scene* rest) {
    const auto started = std::chrono::steady_clock::now();
    SettleReport report;
    if (std::all_of(scene.objects.begin(), scene.objects.end(),
                    [](const SceneObject& o) { return o.pointCount() == 0; })) {
        report.converged = true;
        return report;
    }
    const double tolerance = options.tolerance * smallestHalfThickness(scene);
    Simulator sim(scene, options.simulation, rest);
    sim.setContactOrder(options.order);
    const int maxSteps = std::max(0, options.maxSteps);
    const int minSteps = std::clamp(options.minSteps, 0, maxSteps);
    // At rest under its rest shape is not yet at rest: the scene written out is loaded again with its own
    // shape as the rest (clusters, bends), and what shape matching still pulled towards would move it again.
    // So once at rest, the shape is taken again and the scene let go once more, until it stays where it is
    // (a scene loaded at rest then moved 1/20 of a radius over 20 steps; each round takes that about half).
    //
    // At rest is also going nowhere: contacts that the order resolves against a fold can leave a few points
    // cycling over two or three steps by a hundredth of a thickness, for ever. So the motion is also measured
    // over the last `window` steps (the largest distance of any point from where it was then, per step).
    constexpr int window = 60;
    std::vector<std::vector<Vec3>> history(window);
    // Only ropes need the rounds: their shape matching and bends hold their top view, while a cloth's
    // clusters are weak (clothShapeStiffness) and its shape is what its edges and contacts make it; a folded
    // cloth took three rounds of a second each to be found at rest again.
    const bool ropes = std::any_of(scene.objects.begin(), scene.objects.end(),
                                   [](const SceneObject& o) { return o.isRope(); });
    // Where every point was when let go, and its size (0 for a fixture's, which never move): for the sleep.
    std::vector<Vec3> letGo;
    flattenPoints(scene, letGo);
    const std::vector<double> sizes = pointSizes(scene);
    const int rounds = ropes ? options.rounds : 0;
    int roundStart = 0;
    int relaxations = 0;
    double energy = 0.0;
    for (int round = 0; report.steps < maxSteps;) {
        if (std::chrono::steady_clock::now() > options.deadline) {
            report.timedOut = true;
            break;
        }
        sim.step();
        ++report.steps;
        if (options.onStep) {
            options.onStep(scene);
        }
        report.finalMotion = sim.lastMotion();
        dampAtEnergyPeak(sim, energy, options.kineticDamping);
        std::vector<Vec3>& then = history[std::size_t(report.steps % window)];
        if (report.steps - roundStart > window && report.finalMotion >= tolerance) {
            report.finalMotion = std::min(report.finalMotion, farthestFrom(scene, then) / window);
        }
        flattenPoints(scene, then);
        if (report.steps == minSteps && minSteps > 0 && options.sleepDistance > 0) {
            if (farthestInSizes(then, letGo, sizes) < options.sleepDistance) {
                restorePoints(scene, letGo);
                report.converged = report.asleep = true;
                report.finalMotion = 0.0;
                break;
            }
        }
        const int inRound = report.steps - roundStart;
        const bool atRest = inRound >= minSteps && report.finalMotion < tolerance;
        // A kink that stays: friction holds a loop pulled tight over another strand (its static friction
        // cancels, every iteration, the slide the bend limit makes), or the contacts press a bend past the
        // limit. Found at rest, or still there after relaxAfter steps of motion, it is rounded without
        // friction and the scene let go again from there.
        if (ropes && relaxations < options.relaxations &&
            (atRest || inRound >= std::max(1, options.relaxAfter)) && options.simulation.maxBend > 0 &&
            sim.sharpestBend() > 1.1 * options.simulation.maxBend) {
            ++relaxations;
            sim.relaxBends(0.9, 3000, options.deadline);
            sim.reshape();
            roundStart = report.steps;
            energy = 0.0; // stopped: the next step's energy is no peak
            continue;
        }
        if (ropes && !atRest && options.reshapeEvery > 0 && inRound > 0 &&
            inRound % options.reshapeEvery == 0) {
            sim.reshape();
        }
        if (atRest) {
            // Still: at rest as soon as it may be, with room to spare, so that the same scene loaded again
            // is at rest in as many steps.
            const bool still = inRound == minSteps;
            if (still || round >= rounds) {
                report.converged = true;
                break;
            }
            ++round;
            roundStart = report.steps;
            sim.reshape();
            sim.stopMotion();
        }
    }
    report.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return report;
}

} // namespace ou::physics

#pragma once

// The simulation that settles every operation (paper section 4): shape matching (Müller et al. 2005) over
// overlapping clusters, distance constraints along rope chains and cloth edges, position-based collision
// projection (sphere-sphere, sphere-face, vertex-face, edge-edge), the ground and gravity.
//
// Conventions: z is up, the ground is z = 0. A rope sphere of radius r rests at z >= r, a cloth's mid-surface
// at z >= t/2. The simulation is deterministic: the same scene and the same calls give the same bits.

#include "geometry/RopeChain.h"
#include "model/Scene.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ou::physics {

/// How the simulation steps. Lengths "× size" are relative to the size of each point: the sphere radius of a
/// rope, the thickness of a cloth.
struct SimulationOptions {
    /// Time step, in seconds.
    double timeStep = 1.0 / 60.0;
    /// Gauss-Seidel iterations of the constraint projection per step.
    int solverIterations = 4;
    /// Shape-matching stiffness of rope clusters per iteration, in [0, 1]: the fraction of the way to the
    /// goal positions.
    double shapeStiffness = 0.3;
    /// The same for cloth clusters. Low: the edges already keep a cloth from stretching, and a stiff cluster
    /// would resist bending (a card would not drape over a rope).
    double clothShapeStiffness = 0.02;
    /// Fraction of the shape-matching correction applied along z, in [0, 1]. Small, so that what the rest
    /// shape keeps is the top view (the knot, the fold) while gravity drapes strands over what lies below;
    /// 0 by default, so z follows gravity, the ground and the collisions alone.
    double verticalShapeWeight = 0.0;
    /// Rope clusters: spheres on each side of a cluster's centre (a cluster has 2 × halfWidth + 1 spheres);
    /// clusters start every halfWidth spheres, so each sphere belongs to two or three clusters.
    int ropeClusterHalfWidth = 3;
    /// Velocity damping per step, in [0, 1).
    double damping = 0.06;
    /// Extra damping of the horizontal velocity of points touching the ground, in [0, 1).
    double groundFriction = 0.3;
    /// Coulomb friction coefficient of contacts (between objects and with the ground; rope on rope and on a
    /// table is 0.5-1), as position-based
    /// friction: a sliding motion smaller than this × the penetration resolved is cancelled (static
    /// friction), a larger one is slowed by that much (kinetic friction).
    double friction = 0.8;
    /// Gravity along −z, in scene units per second squared.
    double gravity = 9.81;
    /// Broad-phase margin × size: pairs closer than their contact distance plus this margin are checked in
    /// every iteration; the list is found again once a point has moved 40% of the margin.
    double collisionMargin = 0.5;
    /// Largest correction of one collision in one iteration × size: interpenetrating input is pushed apart
    /// over several steps instead of exploding.
    double maxCollisionCorrection = 0.2;
    /// Largest motion of any point in one step × size (a velocity clamp).
    double maxStepMotion = 0.5;
    /// Largest motion of a dragged point towards its target in one step × size.
    double maxDragStep = 0.5;
    /// Rope bending stiffness, as a length × radius: the length over which a rope's own weight bends it,
    /// (EI / weight per length)^(1/3), the elastica's natural length. A strand lifted over another comes down
    /// in an arc about this long. Out of the ground plane a rope rests straight; in the plane it keeps the
    /// bends of its top view (the knot), no sharper than `maxBend`. 0 turns elastic bending off.
    double bendingLength = 4.0;
    /// The tightest bend of a rope, as k·r (the turning angle between neighbouring segments over their mean
    /// length, times the radius): its centreline never turns on a radius under radius / maxBend. 0.5 is the
    /// bend of a rope round another of its own size. 0 turns the limit off.
    double maxBend = 0.5;
};

/// One drag: a point of an object follows a target.
struct DragTarget {
    /// Object index in the scene.
    int object = -1;
    /// Point index in the object: a sphere of a rope or a vertex of a cloth.
    int point = -1;
    /// Where the point goes: x, y in the view, z its depth (z up). Reached at most `maxDragStep` per step.
    /// Use `Simulator::position()` to keep the current depth.
    Vec3 target = Vec3::Zero();
    /// Intact drag: the whole object moves rigidly with the point in the view (x, y; the depths follow the
    /// simulation and `heldDepths`). Otherwise (boundary, deformable drag) the
    /// point alone is held and the rest of the object follows through the simulation.
    bool intact = false;
    /// Further points of the dragged object whose depth the caller sets (layer-aware intact drags adjust
    /// the advancing front): point index and z. Each is held at that depth for the step.
    std::vector<std::pair<int, double>> heldDepths;
    /// A drag under: where the dragged object meets another at about the same depth, the other goes over it
    /// (contacts push the other object up instead of aside). A drag over needs no hint: the caller lifts
    /// the dragged point above what it meets.
    bool passUnder = false;
    /// Where the dragged rope has passed over a rail or a ring: the fixture's object index, the point of its
    /// axis there in the view and the axis's direction. A rope on the ground could slip under a raised rail
    /// as it follows its dragged end; each of its spheres that comes to such a place is lifted over the
    /// fixture instead.
    struct FixtureCrossing {
        int fixture = -1;
        Vec2 at = Vec2::Zero();
        Vec2 along = Vec2::UnitX();
    };
    std::vector<FixtureCrossing> overFixtures;
};

/// The order meant between overlapping parts of the scene, where it is known: after a swap, the new layer
/// order of every region; during a drag, the order the scene had, the dragged object over (or under) what it
/// newly meets. The simulation resolves cloth contacts towards it, also between parts that new depths left on
/// the wrong sides of each other, instead of keeping each on the side it started on.
class ContactOrder {
public:
    virtual ~ContactOrder() = default;
    /// +1 when fraction `a` (a sphere of a rope, a face of a cloth) of object `objectA` is meant to lie above
    /// fraction `b` of object `objectB` where they meet near the ground point `at`, −1 when below, 0 when
    /// nothing is known.
    virtual int above(const Vec2& at, int objectA, int a, int objectB, int b) const = 0;
};

/// The stateful simulator of one scene. It keeps a reference to the scene and writes the positions back
/// after every step; the scene must outlive it. Edits of point positions between steps are picked up.
class Simulator {
public:
    /// `rest`, when given, is the scene whose shape is the rest shape (see captureRestShape).
    explicit Simulator(Scene& scene, const SimulationOptions& options = {}, const Scene* rest = nullptr);
    ~Simulator();
    Simulator(const Simulator&) = delete;
    Simulator& operator=(const Simulator&) = delete;

    /// Take the current shape of every object as its rest shape (cluster shapes, chain and edge lengths,
    /// bends). Called by the constructor; call again at the start of each interaction. With `rest`, a scene
    /// of the same objects and points, its shape instead: the scene before an operation changed it (a swap
    /// sets new depths, which stretch the rope and cloth where they rise; those lengths are not the rest).
    void captureRestShape(const Scene* rest = nullptr);
    /// Take the current shape as the rest shape (cluster shapes, bends, each rope's spacing as the median of
    /// its segments, as a load does) but keep the cloth's edge lengths: a cloth's edges are what it is made
    /// of, and a stretched edge taken as its rest would stay stretched.
    void reshape();

    /// One time step. Velocities persist between steps.
    void step();

    /// Drag a point (replaces any current drag). A target that is not finite, or an object or point that
    /// does not exist, is ignored and the call returns false.
    bool setDrag(const DragTarget& drag);
    /// Change the depth (z) of the current drag's target.
    void setDragDepth(double z);
    void clearDrag();
    /// Resolve contacts towards this order from the next step on (null: keep each part on the side of what it
    /// touches that it is on). Not owned: it must outlive its use.
    void setContactOrder(const ContactOrder* order);
    const std::optional<DragTarget>& drag() const { return drag_; }

    /// Largest distance any point moved in the last step, in scene units (0 before the first step).
    double lastMotion() const { return lastMotion_; }
    /// The kinetic energy of the points (unit mass each) after the last step.
    double kineticEnergy() const;
    /// Take this fraction of every point's velocity away (1: stop every point where it is).
    void stopMotion(double fraction = 1.0);
    /// The sharpest bend of any rope, as k·r (the turning angle between neighbouring segments over their mean
    /// length, times the radius, as the whole-scene check measures it); 0 without ropes.
    double sharpestBend() const;
    /// Round every rope bend sharper than `fraction` × maxBend, as a projection rather than a step: the bend
    /// limit, the rope lengths, the contacts without friction and the ground, until no bend is sharper or
    /// `iterations` have passed, or the clock passes `deadline`. Velocities are stopped. Returns the sharpest
    /// bend left, as k·r.
    double
    relaxBends(double fraction = 0.9, int iterations = 3000,
               std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());
    /// Steps taken since construction.
    std::int64_t stepCount() const { return steps_; }

    /// Current position of a point of an object.
    Vec3 position(int object, int point) const;

    const SimulationOptions& options() const { return options_; }
    Scene& scene() { return scene_; }

    struct State; // the simulated points, clusters, constraints and contacts

private:
    static void findContacts(State& state, const SimulationOptions& options);
    void captureRestShape(const Scene* rest, bool keepLengths);

    Scene& scene_;
    SimulationOptions options_;
    std::unique_ptr<State> state_;
    std::optional<DragTarget> drag_;
    double lastMotion_ = 0.0;
    std::int64_t steps_ = 0;
};

/// The clock time `seconds` from now: the deadline of an operation with that time limit (none, the end of
/// time, for 0, a negative or an infinite limit, or one too long to be told).
inline std::chrono::steady_clock::time_point deadlineAfter(double seconds) {
    const auto now = std::chrono::steady_clock::now();
    if (!(seconds > 0) || !(seconds < 1e9)) {
        return std::chrono::steady_clock::time_point::max();
    }
    return now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(seconds));
}

/// When `settle` stops.
struct SettleOptions {
    SimulationOptions simulation;
    /// Motion below which the scene is at rest: the largest motion of a point in one step, as a fraction of
    /// the smallest size in the scene (sphere radius, half cloth thickness).
    double tolerance = 1e-3;
    /// The step limit.
    int maxSteps = 2000;
    /// At least this many steps, so that a scene let go at rest gets time to start moving.
    int minSteps = 10;
    /// Sleep: a scene whose every point stays within this fraction of its size (a rope's radius, a cloth's
    /// thickness) of where it was over the first `minSteps` steps was at rest when let go. It is left
    /// exactly as it was, as a physics engine lets an island sleep whose bodies stay under its threshold
    /// (Box2D), instead of being stepped on until the motion of each step falls below `tolerance`: a
    /// settled folded napkin, let go again, took 25 more steps to do so, and a cow hitch on its ring, whose
    /// settle ends with the rope still easing round the ring by 0.002 r a step, 22. 0: never sleep.
    double sleepDistance = 0.05;
    /// Stop when the clock passes this (SettleReport::timedOut); the scene is then as the last step left
    /// it. An operation that settles passes its own deadline, so that its limit covers the settle too.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    /// Times the rest shape is taken again once the scene is at rest (see settle), so that the result is at
    /// rest under its own shape as well. Scenes of cloth alone take none.
    int rounds = 3;
    /// Ropes: while the scene still moves, its shape is taken as the rest shape again every this many steps
    /// (0: never), so that a settle is not a tug between where the ropes go and a shape they have left (a
    /// strand sliding off another crept for 500 steps against its own rest). The rope lengths are kept.
    int reshapeEvery = 50;
    /// Ropes bent sharper than 1.1 × maxBend are rounded (Simulator::relaxBends) once at rest, or once they
    /// have moved this many steps (at least 1) of a round without coming to rest; at most `relaxations` times
    /// a settle.
    int relaxAfter = 60;
    int relaxations = 2;
    /// Kinetic damping (dynamic relaxation): at each peak of the kinetic energy, this fraction of every
    /// point's velocity is taken away, in [0, 1]. 0 turns it off.
    double kineticDamping = 1.0;
    /// The order contacts are resolved towards (see ContactOrder), or null. Not owned.
    const ContactOrder* order = nullptr;
    /// Called after each step with the scene as the step left it, so that a view can show the settle as it
    /// runs (as the paper's prototype ran the physics live). It must not change the scene.
    std::function<void(const Scene&)> onStep;
};

struct SettleReport {
    /// True when the motion fell below the tolerance (or the scene slept); false when the step limit or the
    /// deadline was reached.
    bool converged = false;
    /// The scene was at rest when let go (SettleOptions::sleepDistance) and was left as it was.
    bool asleep = false;
    /// The deadline passed before the scene came to rest.
    bool timedOut = false;
    int steps = 0;
    /// The last step's largest motion of a point, in scene units.
    double finalMotion = 0.0;
    /// Wall-clock time, in milliseconds (the only part of the result that is not deterministic).
    double milliseconds = 0.0;
};

/// Settle the scene: capture its rest shape (of `rest` when given, as in captureRestShape) and step until
/// motion stops or the step limit is reached. `rest` is the rest shape only at the start: in a scene with
/// ropes the shape is taken again from the scene itself (Simulator::reshape: rope spacings and cloth edge
/// lengths kept) every `reshapeEvery` steps while it moves, after a rounding of kinks, and at each round.
SettleReport settle(Scene& scene, const SettleOptions& options = {}, const Scene* rest = nullptr);

} // namespace ou::physics

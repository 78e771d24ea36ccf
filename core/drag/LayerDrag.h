#pragma once

// Layer-aware dragging (paper sections 3.2 and 4.2): while a fraction is dragged, it keeps its depth order
// with what it is already over or under, and passes over (default) or under whatever it newly meets.
//
// Conventions: the view looks down −z, so "screen" positions are world (x, y) and a larger z is on top.

#include "model/Scene.h"
#include "physics/Simulator.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ou::drag {

enum class DragMode {
    Over,  ///< pass over what the dragged fraction newly meets (the default)
    Under, ///< pass under it (Shift in the app, --under in the CLI)
};

/// The fractions of a scene projected onto the screen, in a uniform 2D grid: sphere discs and cloth
/// triangles. Built from the current positions; inactive objects are left out.
class ProjectedFractions {
public:
    struct Fraction {
        FractionRef ref;
        /// Depth (z) of the fraction: the sphere centre, or the mean of the face's vertices.
        double depth = 0;
        /// Half the thickness: sphere radius, half the cloth thickness.
        double halfThickness = 0;
        bool sphere = true;
        /// Projected shape: a disc (a, radius) or a triangle (a, b, c).
        Vec2 a = Vec2::Zero(), b = Vec2::Zero(), c = Vec2::Zero();
        double radius = 0;
    };

    ProjectedFractions() = default;
    explicit ProjectedFractions(const Scene& scene) { update(scene); }

    /// Project the scene again (after a step), reusing the memory of the last projection.
    void update(const Scene& scene);

    const std::vector<Fraction>& fractions() const { return fractions_; }
    /// Indices into fractions() of those whose projection overlaps the disc, in increasing order.
    std::vector<int> overlappingDisc(const Vec2& centre, double radius) const;
    /// Indices into fractions() of those whose projection overlaps the triangle, in increasing order.
    std::vector<int> overlappingTriangle(const Vec2& a, const Vec2& b, const Vec2& c) const;

private:
    template <class Overlaps>
    std::vector<int> query(const Vec2& lo, const Vec2& hi, Overlaps overlaps) const;

    std::vector<Fraction> fractions_;
    Vec2 origin_ = Vec2::Zero();
    double cell_ = 1;
    int columns_ = 0, rows_ = 0;
    std::vector<int> cellStart_, cellItems_, next_;
    std::vector<std::pair<Vec2, Vec2>> boxes_;
};

/// The outcome of section 4.2 for one dragged fraction and one step.
struct DepthDecision {
    /// The depth (z) for the dragged point at the target.
    double depth = 0;
    /// The lower and upper bound fractions, after the mode adjustment (none: nothing below / above).
    std::optional<FractionRef> lower, upper;
    /// The bounds were closer than the thickness offsets allow: the depth is their middle, and the simulation
    /// pushes the fractions apart.
    bool squeezed = false;
    /// The fractions at the target the dragged fraction is to lie above (the lower bound and all below it)
    /// and under (the upper bound and all above it). Where the bounds are the wrong way up (what it lay
    /// above is, at the target, above what it lay under: three cards each over the next), no depth keeps
    /// both orders and the mode chooses: a drag over passes over the upper bound too, a drag under under the
    /// lower.
    std::vector<FractionRef> passesOver, passesUnder;
};

/// Section 4.2: the depth of the dragged fraction (around `point` of object `object`) when it moves from its
/// current position to `target` in the view. L: fractions below it now; L′: those at the target that are or
/// are connected to one in L, the topmost being the lower bound; likewise the upper bound; then the mode
/// adjustment, the thickness offsets, and the middle when the bounds are too close. `from` is the current
/// position (x, y) of the dragged point and `depth` its current depth.
DepthDecision dragDepth(const Scene& scene, const ProjectedFractions& projected, int object, int point,
                        const Vec2& from, double depth, const Vec2& target, DragMode mode);

/// How a drag runs.
struct LayerDragOptions {
    DragMode mode = DragMode::Over;
    /// Intact drag: the whole object moves with the point, and the depth of every fraction on its advancing
    /// front is adjusted. Otherwise a boundary (deformable) drag: the area around the dragged point.
    bool intact = false;
    physics::SimulationOptions simulation;
};

/// One drag of one point, step by step. Keeps the scene by reference; the scene must outlive it.
class LayerDrag {
public:
    /// Starts the drag of `point` (sphere or vertex index) of object `object`. Throws std::invalid_argument
    /// when they do not exist.
    LayerDrag(Scene& scene, int object, int point, const LayerDragOptions& options = {});
    ~LayerDrag();
    LayerDrag(const LayerDrag&) = delete;
    LayerDrag& operator=(const LayerDrag&) = delete;

    void setMode(DragMode mode);
    DragMode mode() const { return options_.mode; }

    /// One drag step: the depth of the dragged fraction (and for an intact drag of the advancing front) at
    /// `target` (x, y), then `simulationSteps` steps of the simulation towards it. Returns the decision for
    /// the dragged fraction. A target that is not finite is ignored.
    DepthDecision moveTo(const Vec2& target, int simulationSteps = 1);

    /// Release the point and settle the scene.
    physics::SettleReport finish(const physics::SettleOptions& options = {});
    /// After finish(): what makes the result not physically whole (check::problemsIntroduced against the
    /// scene the drag began with), or empty.
    const std::vector<std::string>& problems() const { return problems_; }

    physics::Simulator& simulator() { return *simulator_; }

private:
    class Order;

    /// The dragged cloth's edges pressed short, lengthened in the view (lengthenPressedEdges), but not
    /// where that would move a face into another.
    void lengthenPressedCloth();

    Scene& scene_;
    Scene start_; ///< the scene when the drag began
    int object_, point_;
    LayerDragOptions options_;
    /// With cloth in the scene: the order its contacts are resolved towards (see Order).
    std::unique_ptr<Order> order_;
    std::unique_ptr<physics::Simulator> simulator_;
    std::vector<std::string> problems_;
    ProjectedFractions projected_;
    double depth_ = 0; // the dragged point's target depth in the last step
    /// Where this drag passed the dragged rope over a rail or a ring (its followers are lifted over there).
    std::vector<physics::DragTarget::FixtureCrossing> overFixtures_;

    /// Adds the places where the dragged point, going to `target`, passes over a fixture.
    void noteFixturesPassedOver(const DepthDecision& decision, const Vec2& target);
};

/// What `dragAlong` did.
struct DragReport {
    int dragSteps = 0;
    physics::SettleReport settle;
    /// The lower and upper bound fractions of the last drag step that had one.
    std::optional<FractionRef> lastLower, lastUpper;
    /// What makes the result not physically whole (check::checkScene: kinks, strands or cloth through each
    /// other, stretch against the scene before), when the scene before was whole; empty when it is.
    std::vector<std::string> problems;
    /// The drag steps the path asked for, and whether the time limit stopped the drag before them (the
    /// scene is then left as it was).
    int plannedSteps = 0;
    bool cutShort = false;
};

/// Drag `point` of object `object` along the straight path to `to` (x, y) in `steps` drag steps (0: enough
/// that no step moves more than a quarter of the radius or thickness), then settle, and check the result.
/// A drag that would take longer than `timeLimitSeconds` (> 0; wall clock) stops there, changes nothing and
/// says so (`cutShort`).
DragReport dragAlong(Scene& scene, int object, int point, const Vec2& to,
                     const LayerDragOptions& options = {}, int steps = 0, double timeLimitSeconds = 0.0);

/// Cloth pressed short in its plane (edges under 99% of their length in `rest`, the same mesh) lengthened
/// back to 99% in the top view alone, the depths kept: a card pushed in under two others comes to rest
/// pressed 4-6% short, pinched between the ground and the cards on it, which no friction-free settle keeps.
/// Pinned vertices stay. Returns whether any vertex moved.
bool lengthenPressedEdges(Cloth& cloth, const Cloth& rest, const std::vector<int>& pinned);

/// The longest step of a drag, in the top view: a quarter of a rope's radius or of a cloth's thickness, so
/// that no step carries the dragged point past what it should pass over or under.
double dragStepLength(const SceneObject& object);

/// The number of steps `dragAlong` takes by default for that path (at most 1,000,000).
int defaultDragSteps(const Scene& scene, int object, int point, const Vec2& to);

} // namespace ou::drag

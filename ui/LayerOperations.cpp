#include "LayerOperations.h"

#include "check/SceneCheck.h"
#include "drag/LayerDrag.h"
#include "swap/LayerSwap.h"

#include <algorithm>
#include <cmath>

namespace ou::ui {

SwapOutcome swapLayersAt(const Scene& scene, const Vec2& point, int alternative,
                         const std::atomic<bool>& cancel, std::function<void(const Scene&)> onDepths,
                         std::function<void(const Scene&)> onSettleStep) {
    Scene changed = scene.clone();
    swap::SwapOptions options;
    options.alternative = alternative;
    options.cancel = &cancel;
    options.wording = check::Wording::Plain;
    options.onDepths = std::move(onDepths);
    options.onSettleStep = std::move(onSettleStep);
    // For "result 2 of 3", and to know when the cycle is back at the start; a count that takes longer than
    // a fifth of a second is left unknown (the cycle then wraps from the last to the best).
    options.countCombinations = true;
    options.countTimeLimitSeconds = 0.2;
    const swap::SwapResult result = swap::layerSwap(changed, point, options);
    if (!result.ok || cancel.load()) {
        return {std::nullopt, result.ok ? "the swap was cancelled; nothing changed" : result.message};
    }
    return {std::move(changed), result.message, result.validCombinations};
}

namespace {

/// Section 4.2 through core/drag: the grabbed point follows the cursor, its depth keeps the order with
/// what it is over or under and passes over (or under) what it newly meets; the simulation keeps the rest
/// of the scene physical.
class LayerDragSession : public DragSession {
public:
    LayerDragSession(const Scene& scene, int object, int point, bool intact)
        : working_(scene.clone()), start_(scene.clone()), intact_(intact) {
        drag::LayerDragOptions options;
        options.intact = intact;
        drag_ = std::make_unique<drag::LayerDrag>(working_, object, point, options);
        const SceneObject& o = working_.objects[std::size_t(object)];
        stepLength_ = drag::dragStepLength(o);
        last_ = o.points()[std::size_t(point)].head<2>();
    }

    Scene moveTo(const Vec2& target, bool under) override {
        drag_->setMode(under ? drag::DragMode::Under : drag::DragMode::Over);
        // Steps as short as the core's own dragAlong takes (drag::dragStepLength), but at most 64 for one
        // move of the mouse, so that the view keeps up: a faster move takes longer steps.
        const double distance = (target - last_).norm();
        const int steps = int(std::clamp(std::ceil(distance / stepLength_), 1.0, 64.0));
        for (int i = 1; i <= steps; ++i) {
            drag_->moveTo(last_ + (target - last_) * (double(i) / steps), 1);
        }
        last_ = target;
        return working_.clone();
    }

    Scene finish() override {
        drag_->finish();
        if (!drag_->problems().empty()) {
            // The same problems, in a user's words.
            const auto plain = check::problemsIntroduced(working_, start_, check::Wording::Plain);
            problem_ = plain.empty() ? drag_->problems().front() : plain.front();
        }
        return working_.clone();
    }

    std::string description() const override { return intact_ ? "moving it whole" : "pulling it"; }
    std::string problem() const override { return problem_; }

private:
    Scene working_, start_;
    std::string problem_;
    std::unique_ptr<drag::LayerDrag> drag_;
    bool intact_;
    double stepLength_ = 0.125;
    Vec2 last_;
};

/// Ctrl-drag of a fixture: it moves as a whole in the ground plane (a post stays on the ground, a rod or ring
/// keeps its height), and the simulation pushes what it meets aside; released, the scene settles.
class FixtureMoveSession : public DragSession {
public:
    FixtureMoveSession(const Scene& scene, int object, const Vec2& grabbed)
        : working_(scene.clone()), start_(scene.clone()), object_(object), last_(grabbed) {
        simulator_ = std::make_unique<physics::Simulator>(working_);
    }

    Scene moveTo(const Vec2& target, bool) override {
        if (!target.allFinite()) {
            return working_.clone();
        }
        // In steps of at most half the fixture's tube radius, so that what it meets is pushed, not jumped.
        Fixture& f = working_.objects[std::size_t(object_)].fixture();
        const Vec2 motion = target - last_;
        const int steps = int(std::clamp(std::ceil(motion.norm() / (0.5 * f.tubeRadius())), 1.0, 64.0));
        for (int i = 0; i < steps; ++i) {
            for (Vec3& p : working_.objects[std::size_t(object_)].fixture().points) {
                p.head<2>() += motion / steps;
            }
            simulator_->step();
        }
        last_ = target;
        return working_.clone();
    }

    Scene finish() override {
        physics::settle(working_);
        problems_ = check::problemsIntroduced(working_, start_, check::Wording::Plain);
        return working_.clone();
    }

    std::string description() const override { return "moving it"; }
    std::string problem() const override { return problems_.empty() ? std::string() : problems_.front(); }

private:
    Scene working_, start_;
    int object_;
    Vec2 last_;
    std::unique_ptr<physics::Simulator> simulator_;
    std::vector<std::string> problems_;
};

} // namespace

int pointOfPick(const Scene& scene, const PickHit& hit) {
    if (hit.object < 0 || std::size_t(hit.object) >= scene.objects.size() || hit.fraction < 0) {
        return -1;
    }
    const SceneObject& object = scene.objects[std::size_t(hit.object)];
    if (object.isRope() || object.isFixed()) {
        return object.isRope() ? hit.fraction : 0;
    }
    // The vertex of the picked face nearest to where the press landed.
    const Face& face = object.cloth().faces[std::size_t(hit.fraction)];
    int point = face[0];
    for (int v : face) {
        if ((object.cloth().vertices[std::size_t(v)] - hit.point).norm() <
            (object.cloth().vertices[std::size_t(point)] - hit.point).norm()) {
            point = v;
        }
    }
    return point;
}

std::unique_ptr<DragSession> beginDrag(const Scene& scene, const PickHit& grab, bool intact) {
    if (grab.object < 0 || std::size_t(grab.object) >= scene.objects.size()) {
        return nullptr;
    }
    const SceneObject& object = scene.objects[std::size_t(grab.object)];
    if (!object.active || grab.fraction < 0) {
        return nullptr;
    }
    if (object.isFixed()) {
        // Fixed: only Ctrl-drag moves it, as a whole.
        return intact ? std::make_unique<FixtureMoveSession>(scene, grab.object, grab.point.head<2>())
                      : nullptr;
    }
    const int point = pointOfPick(scene, grab);
    try {
        return std::make_unique<LayerDragSession>(scene, grab.object, point, intact);
    } catch (const std::exception&) {
        return nullptr;
    }
}

} // namespace ou::ui

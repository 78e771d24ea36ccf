#pragma once

// The two calls the Swap and Drag tools make into core/: the layer swap (core/swap) and a drag session
// (core/drag's LayerDrag with the settle), each behind one function, so that the tools see outcomes and a
// session rather than core's options and reports.

#include "model/Picking.h"
#include "model/Scene.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace ou::ui {

struct SwapOutcome {
    /// The scene after the swap; nullopt when there is nothing to swap there (see `message`).
    std::optional<Scene> scene;
    std::string message;
    /// How many valid results the click has (-1: too many to count in time).
    std::int64_t results = -1;
};

/// Section 4.1: swap the two top layers at the ground point `point`; `alternative` = 0 for the best
/// result, 1, 2, ... for the next ones (a repeated click cycles them). The result is settled, checked as a
/// whole and its valid results counted: the undo entry's result. `onDepths`, when given, is called with
/// the layers at their new depths (section 4.1.3's least squares) before the settle, and `onSettleStep`
/// with the scene after each step of the settle, on the swap's thread: what the view shows while the swap
/// runs. May take long: runs off the UI thread and stops early when `cancel` becomes true.
SwapOutcome swapLayersAt(const Scene& scene, const Vec2& point, int alternative,
                         const std::atomic<bool>& cancel, std::function<void(const Scene&)> onDepths = {},
                         std::function<void(const Scene&)> onSettleStep = {});

/// One drag of one object, from the press to the release (core/drag's LayerDrag with the simulation).
class DragSession {
public:
    virtual ~DragSession() = default;
    /// The scene with the grabbed point moved towards the ground point `target` (the simulation runs a
    /// few steps), passing over what it newly meets, or under it when `under`.
    virtual Scene moveTo(const Vec2& target, bool under) = 0;
    /// Release: settle the scene and return it. May take long: runs off the UI thread.
    virtual Scene finish() = 0;
    /// Describes the kind of drag for the status bar.
    virtual std::string description() const = 0;
    /// After finish(): why the result is not physically whole (the whole-scene check against the scene the
    /// drag began with, when that one was whole), in a user's words, or empty.
    virtual std::string problem() const { return {}; }
};

/// The point (sphere of a rope, the nearest vertex of the picked face of a cloth) a pick lands on; −1 for
/// none.
int pointOfPick(const Scene& scene, const PickHit& hit);

/// Start dragging at `grab` (what the press picked). `intact` moves the object whole (Ctrl, or a cloth's
/// interior), otherwise the drag deforms it. Returns nullptr when the object cannot be dragged.
std::unique_ptr<DragSession> beginDrag(const Scene& scene, const PickHit& grab, bool intact);

} // namespace ou::ui

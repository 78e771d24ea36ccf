#pragma once

// The view's tools: Swap, Drag and Draw rope. A tool turns mouse input on the view into one call on the
// scene (LayerOperations.h, model/RopeSketch.h) wrapped in an undo command.

#include "Document.h"
#include "LayerOperations.h"
#include "drag/Lead.h"
#include "model/Picking.h"

#include <QObject>
#include <QPointF>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace ou::ui {

/// One mouse event on the view, in the terms the tools need.
struct ViewInput {
    /// Logical pixels, origin top left.
    QPointF screen;
    Ray ray;
    /// Where the ray meets the ground (z = 0), if it does.
    std::optional<Vec3> ground;
    Qt::KeyboardModifiers modifiers;
};

/// Runs `work` off the UI thread (with a busy indicator and Cancel), then `done` on the UI thread unless
/// cancelled. Returns false when it cannot start now (another task is running).
using BackgroundRunner = std::function<bool(
    const QString& label, std::function<void(const std::atomic<bool>&)> work, std::function<void()> done)>;

struct QueuedSwap;

class Tool : public QObject {
    Q_OBJECT
public:
    explicit Tool(Document* document, QObject* parent = nullptr) : QObject(parent), document_(document) {}

    virtual QString name() const = 0;
    /// What the tool does now, for the status bar.
    virtual QString hint() const = 0;

    virtual void press(const ViewInput&) {}
    virtual void move(const ViewInput&) {}
    virtual void release(const ViewInput&) {}
    /// Escape: abandon what is under way and restore the scene. Returns true when something was cancelled.
    virtual bool cancel() { return false; }
    /// True while a press-drag-release is under way.
    virtual bool busy() const { return false; }

    /// The rope being sketched, if any, drawn over the scene.
    virtual std::optional<Rope> preview() const { return std::nullopt; }

Q_SIGNALS:
    void hintChanged();
    void previewChanged();
    /// A message for the user (an operation that could not be done, and why).
    void message(const QString& text);
    /// An operation (a swap, a whole drag, a drawn rope) is complete and on the undo stack.
    void operationFinished(const QString& label);
    /// Objects for the view to draw in place of the scene's until the scene changes (an operation's result
    /// before it is done); nullopt: the scene again.
    void interimChanged(const std::optional<std::vector<SceneObject>>& objects);

protected:
    /// A new number for the undo entries of one edit that merge (the edit and its settled result).
    static int newEditSerial();
    /// Whether the newest undo entry is the one of edit `serial`: nothing was undone or done since.
    bool isTopEntryOf(int serial) const;

    Document* document_;

private:
    static int nextSerial_;
};

/// Swap: a click swaps the layers under the cursor. Clicking again at the same place swaps the result again
/// where it had one valid result (a crossing swaps back), and where it had more cycles them, best first,
/// then the layers as they were. The swap runs through the background runner (off the UI thread,
/// cancellable): the new layers are shown at their new depths at once, and the settle as it comes. Clicks
/// made while a swap runs wait in order, each applied to the result of the one before; every swap is one
/// undo entry holding its settled result.
class SwapTool : public Tool {
    Q_OBJECT
public:
    SwapTool(Document* document, BackgroundRunner runner, QObject* parent = nullptr);
    QString name() const override { return tr("Swap"); }
    QString hint() const override;
    void release(const ViewInput& input) override;
    /// No click waiting and no swap under way.
    bool isIdle() const { return clicks_.empty() && !swapping_; }
    /// The runner ended a task: when the user cancelled this tool's swap, the clicks waiting are dropped;
    /// otherwise a click that waited for another task starts.
    void runnerFinished(bool cancelled);
    /// The view has drawn the last picture of the swap going: the worker may hand it the next.
    void interimDrawn();
    /// How long after a swap starts the view shows it going, unless it is done by then (55 ms; the tests
    /// take 0 to see it going on any machine).
    void setShownAfter(std::chrono::milliseconds delay) { shownAfter_ = delay; }

private:
    /// Start the swap of the first click waiting, unless one runs.
    void startNext();
    /// A swap of `base` at `target` has settled (back on the UI thread): its result becomes one undo entry,
    /// or the message says why there is none; then the next click waiting starts.
    void finishSwap(const Scene& base, QueuedSwap& outcome, const Vec2& target, int alternative);
    /// The swap whose last picture the view is to draw.
    std::weak_ptr<QueuedSwap> waiting_;
    std::chrono::milliseconds shownAfter_{55};

    BackgroundRunner runner_;
    /// Ground points of the clicks not yet started, oldest first.
    std::deque<Vec2> clicks_;
    bool swapping_ = false;
    /// The swap under way (its interim picture arrives from the worker and is dropped once it is done).
    int job_ = 0;
    std::optional<Vec2> lastPoint_;
    /// Where the crossing the last swap was made at lies now, when it was a crossing of ropes.
    std::optional<Vec2> followed_;
    int alternative_ = 0;
    /// The entry the last click left on top of the undo stack: its swap, or (showing the layers as they
    /// were) the entry before it.
    const QUndoCommand* lastCommand_ = nullptr;
    bool lastWasSwap_ = false;  ///< the last click's entry is a swap (not the layers as they were)
    std::int64_t results_ = -1; ///< valid results at the last click's point (-1: not known)
};

/// Drag: left drag on an object; Ctrl (or a cloth's interior) moves it intact; Shift passes under. The
/// simulation runs during the drag; release settles (off the UI thread). One undo entry per drag; Escape
/// restores the scene from before the drag.
class DragTool : public Tool {
    Q_OBJECT
public:
    DragTool(Document* document, BackgroundRunner runner, QObject* parent = nullptr);
    QString name() const override { return tr("Drag"); }
    QString hint() const override;
    void press(const ViewInput& input) override;
    void move(const ViewInput& input) override;
    void release(const ViewInput& input) override;
    bool cancel() override;
    bool busy() const override { return session_ != nullptr; }
    /// Pin the point under the input (Alt-click, or P), or let it go; false when nothing is there.
    bool togglePinAt(const ViewInput& input);
    /// Shift changed while dragging: redo the last move with the new mode.
    void setUnder(bool under);

    ~DragTool() override;

private:
    class Worker;
    void apply(const Vec2& target);
    /// A move the worker made: shown, unless it belongs to a drag that has ended (`generation`).
    void moveDone(int generation, Scene dragged);
    /// The worker's moves stopped and what it has made taken up: the session is the UI thread's again.
    void stopWorker();

    BackgroundRunner runner_;
    std::unique_ptr<DragSession> session_;
    /// Once a move takes longer than a frame, the moves run on a thread of their own (Worker).
    std::unique_ptr<Worker> worker_;
    int generation_ = 0;
    Vec2 last_ = Vec2::Zero();
    bool under_ = false;
    bool moved_ = false; ///< the view shows the drag as a preview (not yet in the document)
    Scene dragged_;      ///< the scene as dragged so far: the preview, and the undo entry at release
    int serial_ = 0;
};

/// Lead: press on a rope's end and move; the end goes where the mouse goes and the rope lies where the end
/// has been (drag/Lead): the rope already laid stays put, the standing part slides in along its own line.
/// Where the end meets rope already lying there it passes over, or under while Shift is held. Release
/// settles (off the UI thread); one undo entry per lead; Escape restores the scene from before it.
class LeadTool : public Tool {
    Q_OBJECT
public:
    LeadTool(Document* document, BackgroundRunner runner, QObject* parent = nullptr);
    QString name() const override { return tr("Lead"); }
    QString hint() const override;
    void press(const ViewInput& input) override;
    void move(const ViewInput& input) override;
    void release(const ViewInput& input) override;
    bool cancel() override;
    bool busy() const override { return session_ != nullptr; }
    /// Shift changed while leading: the crossings made from now on pass under (or over).
    void setUnder(bool under);

    struct Session;

private:
    void apply(const Vec2& target);

    BackgroundRunner runner_;
    std::shared_ptr<Session> session_;
    bool under_ = false;
    bool moved_ = false;
    bool toldRanOut_ = false;
    std::size_t crossingsTold_ = 0;
    int serial_ = 0;
};

/// Insert ▸ Post, Rail, Ring: press to place, drag to size (a post's or ring's radius; a rail from where
/// the press was to where the release is), release to add it as one undo entry. Sizes follow the thickest
/// rope in the scene. A fixture that would pass through a rope or a cloth is refused.
class InsertFixtureTool : public Tool {
    Q_OBJECT
public:
    InsertFixtureTool(Document* document, FixtureKind kind, QObject* parent = nullptr);
    QString name() const override;
    QString hint() const override;
    void press(const ViewInput& input) override;
    void move(const ViewInput& input) override;
    void release(const ViewInput& input) override;
    bool cancel() override;
    bool busy() const override { return placing_; }

    /// The fixture a press at `at` and a release at `to` place, with sizes for ropes of `ropeRadius`.
    static Fixture fixtureFor(FixtureKind kind, const Vec2& at, const Vec2& to, double ropeRadius);

private:
    void showPreview(const Vec2& to);

    FixtureKind kind_;
    bool placing_ = false;
    Vec2 at_ = Vec2::Zero();
};

/// Draw rope: sketch a stroke on the ground; it becomes a rope resampled at its spacing, over what it
/// crosses (under with Shift), closed when it ends near its start.
class DrawRopeTool : public Tool {
    Q_OBJECT
public:
    DrawRopeTool(Document* document, BackgroundRunner runner, QObject* parent = nullptr);
    QString name() const override { return tr("Draw rope"); }
    QString hint() const override;
    void press(const ViewInput& input) override;
    void move(const ViewInput& input) override;
    void release(const ViewInput& input) override;
    bool cancel() override;
    bool busy() const override { return drawing_; }
    std::optional<Rope> preview() const override;

    /// Radius of the ropes drawn next, in scene units.
    void setRadius(double radius) { radius_ = radius; }
    double radius() const { return radius_; }

private:
    BackgroundRunner runner_;
    std::vector<Vec3> stroke_;
    bool drawing_ = false;
    bool under_ = false;
    double radius_ = 0.5;
};

} // namespace ou::ui

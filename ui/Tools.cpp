#include "Tools.h"

#include "SceneCommands.h"
#include "drag/DrawRope.h"
#include "io/PlaceFixture.h"
#include "knot/Diagram.h"
#include "knot/Drawing.h"
#include "model/RopeSketch.h"

#include <QElapsedTimer>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace ou::ui {

// --- Swap -------------------------------------------------------------------------------------------------

SwapTool::SwapTool(Document* document, BackgroundRunner runner, QObject* parent)
    : Tool(document, parent), runner_(std::move(runner)) {
    // Another scene (opened, or objects added or removed): the clicks waiting were made on the one before.
    connect(document_, &Document::structureChanged, this, [this] { clicks_.clear(); });
}

QString SwapTool::hint() const {
    return tr("Click where layers overlap to swap the top two; click again to swap back, or where there are "
              "several results to cycle them");
}

void SwapTool::release(const ViewInput& input) {
    if (!input.ground) {
        return;
    }
    clicks_.emplace_back(input.ground->x(), input.ground->y());
    startNext();
}

void SwapTool::runnerFinished(bool cancelled) {
    if (cancelled && swapping_) {
        swapping_ = false;
        clicks_.clear();
        Q_EMIT interimChanged(std::nullopt);
        Q_EMIT message(tr("The swap was cancelled; nothing changed"));
        return;
    }
    startNext();
}

/// What a swap's worker hands the view as it goes: the layers at their new depths at once, then the settle
/// as it runs (a picture whenever the view has drawn the last one), then the settled result.
struct QueuedSwap {
    SwapOutcome settled;
    /// Whether the view has drawn the last picture handed to it (or none was handed yet): the worker hands
    /// the next only then, so that pictures never queue up behind a slow renderer.
    std::atomic<bool> viewReady{true};
};

namespace {

/// How far from a click the crossing it swapped may lie: two of the thickest rope's radii.
double followReach(const Scene& scene) {
    double radius = 0.0;
    for (const SceneObject& o : scene.objects) {
        if (o.isRope()) {
            radius = std::max(radius, o.rope().radius);
        }
    }
    return 2.0 * radius;
}

} // namespace

void SwapTool::interimDrawn() {
    if (auto waiting = waiting_.lock()) {
        waiting->viewReady = true;
    }
    waiting_.reset();
}

void SwapTool::startNext() {
    while (!swapping_ && !clicks_.empty()) {
        const Vec2 point = clicks_.front();
        QUndoStack* stack = document_->undoStack();
        const QUndoCommand* top = stack->index() > 0 ? stack->command(stack->index() - 1) : nullptr;
        // A click near the previous one, with nothing done in between: where that swap had one valid result,
        // this one swaps its result (a crossing swaps back; ten clicks are ten swaps); where it had more, it
        // asks for the next of them, after the last the layers as they were, then the best again.
        const double near = 0.25;
        const bool again = lastPoint_ && top == lastCommand_ && (lastWasSwap_ || results_ >= 0) &&
                           (point - *lastPoint_).norm() < near;
        const bool cycle = again && lastWasSwap_ && results_ != 1;
        // Again at a crossing that the last swap's settle moved: at the same crossing where it lies now (it
        // shifts a fifth of a radius or so a swap, and the fifth click at one point missed it).
        const Vec2 target = again && !cycle && followed_ ? *followed_ : point;
        const int alternative = cycle ? alternative_ + 1 : 0;
        if (cycle) {
            stack->undo();
            if (results_ >= 0 && alternative >= results_) {
                // Past the last result: the layers as they were, the last of the cycle.
                clicks_.pop_front();
                alternative_ = alternative;
                lastCommand_ = stack->index() > 0 ? stack->command(stack->index() - 1) : nullptr;
                lastWasSwap_ = false;
                Q_EMIT message(
                    tr("Layers as they were: result %1 of %1; click again for the best").arg(results_ + 1));
                continue;
            }
        }
        auto base = std::make_shared<const Scene>(document_->scene().clone());
        auto outcome = std::make_shared<QueuedSwap>();
        const int job = job_ + 1;
        const bool started = runner_(
            tr("Swapping layers"),
            [this, base, outcome, target, alternative, job](const std::atomic<bool>& cancel) {
                // One swap, as `overunder-cli swap` makes it (the result is the core's, bit for bit). The
                // view shows it as it goes: the swapped layers and the settle as it runs, from a moment after
                // the click on, a picture whenever the view has drawn the last. A settle done by then is
                // shown at once as it ended, in one picture: a frame drawn against the settle would delay
                // both.
                const auto begun = std::chrono::steady_clock::now();
                const auto show = [this, outcome, job, begun, after = shownAfter_](const Scene& now) {
                    if (std::chrono::steady_clock::now() - begun < after ||
                        !outcome->viewReady.exchange(false)) {
                        return;
                    }
                    std::weak_ptr<QueuedSwap> waiting = outcome;
                    QMetaObject::invokeMethod(
                        this,
                        [this, job, waiting, objects = now.objects] {
                            if (swapping_ && job == job_) {
                                waiting_ = waiting;
                                Q_EMIT interimChanged(objects);
                            }
                        },
                        Qt::QueuedConnection);
                };
                outcome->settled = swapLayersAt(*base, target, alternative, cancel, show, show);
            },
            [this, base, outcome, target, alternative] { finishSwap(*base, *outcome, target, alternative); });
        if (!started) {
            // Another task runs (a drag's settle): the click waits for it (runnerFinished).
            if (cycle) {
                stack->redo();
            }
            Q_EMIT message(tr("The swap waits for the running task"));
            return;
        }
        clicks_.pop_front();
        swapping_ = true;
        job_ = job;
        alternative_ = alternative;
        lastPoint_ = point;
    }
}

void SwapTool::finishSwap(const Scene& base, QueuedSwap& outcome, const Vec2& target, int alternative) {
    swapping_ = false;
    SwapOutcome& result = outcome.settled;
    if (!(document_->scene() == base)) {
        // Undone or edited meanwhile: the result belongs to a scene that is gone.
        result.scene.reset();
        result.message = "the scene changed while the swap ran; nothing was swapped";
    }
    if (!result.scene) {
        followed_.reset();
        Q_EMIT interimChanged(std::nullopt);
        Q_EMIT message(tr("Not swapped: %1").arg(QString::fromStdString(result.message)));
        lastCommand_ = nullptr;
        lastWasSwap_ = false;
        results_ = -1;
        startNext();
        return;
    }
    auto* command = new ReplaceScene(
        document_, alternative == 0 ? tr("Swap layers") : tr("Swap layers (%1)").arg(alternative + 1),
        std::move(*result.scene));
    document_->undoStack()->push(command);
    followed_ = knot::followCrossing(base, target, document_->scene(), followReach(base));
    lastCommand_ = command;
    lastWasSwap_ = true;
    results_ = result.results;
    Q_EMIT operationFinished(command->text());
    // The layers as they were count as the last result of a cycle.
    Q_EMIT message(
        results_ == 1 ? tr("Swapped; click again to swap back")
        : results_ >= 0
            ? tr("Swapped: result %1 of %2; click again for the next").arg(alternative + 1).arg(results_ + 1)
            : tr("Swapped: result %1; click again for the next").arg(alternative + 1));
    startNext();
}

// --- Drag -------------------------------------------------------------------------------------------------

int Tool::nextSerial_ = 1;

int Tool::newEditSerial() {
    return nextSerial_++;
}

bool Tool::isTopEntryOf(int serial) const {
    const QUndoStack* stack = document_->undoStack();
    if (stack->index() == 0) {
        return false;
    }
    // The serial, not the entry's address: an entry undone and deleted may leave its address to another.
    const auto* top = dynamic_cast<const ReplaceScene*>(stack->command(stack->index() - 1));
    return top != nullptr && top->dragSerial() == serial;
}

DragTool::DragTool(Document* document, BackgroundRunner runner, QObject* parent)
    : Tool(document, parent), runner_(std::move(runner)) {}

QString DragTool::hint() const {
    if (session_) {
        return tr("Dragging: %1; Shift passes under, Escape cancels")
            .arg(QString::fromStdString(session_->description()));
    }
    return tr("Drag a rope or a cloth's edge to pull it; Ctrl (or a cloth's interior) moves it whole; Shift "
              "passes under; P over a point holds it in place (P again lets go)");
}

void DragTool::press(const ViewInput& input) {
    const Scene& scene = document_->scene();
    const std::optional<PickHit> hit = pick(scene, input.ray);
    if (!hit || !input.ground) {
        return;
    }
    const SceneObject& object = scene.objects[std::size_t(hit->object)];
    if (input.modifiers & Qt::AltModifier) {
        togglePinAt(input);
        return;
    }
    if (!object.active) {
        Q_EMIT message(tr("%1 is inactive; activate it in the outliner to drag it")
                           .arg(QString::fromStdString(object.name)));
        return;
    }
    if (object.isFixed() && !(input.modifiers & Qt::ControlModifier)) {
        Q_EMIT message(tr("%1 is fixed: Ctrl-drag moves it").arg(QString::fromStdString(object.name)));
        return;
    }
    const bool intact = (input.modifiers & Qt::ControlModifier) ||
                        (object.isCloth() && !isBoundaryFace(object.cloth(), hit->fraction));
    // A press without the release of the drag before (the window system lost it): that drag's moves stop
    // before its session goes.
    worker_.reset();
    ++generation_;
    session_ = beginDrag(scene, *hit, intact);
    if (!session_) {
        return;
    }
    under_ = input.modifiers & Qt::ShiftModifier;
    last_ = Vec2(input.ground->x(), input.ground->y());
    moved_ = false;
    serial_ = newEditSerial();
    Q_EMIT hintChanged();
}

namespace {

/// A mouse move that takes longer than this moves the drag's later moves to a thread of their own.
constexpr qint64 kSlowMoveMs = 30;

} // namespace

/// The moves of a drag whose moves take longer than a frame (a long rope), on a thread of their own: the
/// view draws the last one while the next is made, and moves that come meanwhile fold into the newest, as
/// the window system folds mouse moves while the UI thread is busy.
class DragTool::Worker {
public:
    Worker(DragTool* tool, DragSession* session, int generation)
        : tool_(tool), session_(session), generation_(generation), thread_([this] { run(); }) {}
    /// Waits for the move under way; the moves not yet begun are dropped.
    ~Worker() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            quit_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;

    void moveTo(const Vec2& target, bool under) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            pending_ = std::make_pair(target, under);
        }
        wake_.notify_one();
    }

private:
    void run() {
        for (;;) {
            std::pair<Vec2, bool> move;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
                if (quit_) {
                    return;
                }
                move = *pending_;
                pending_.reset();
            }
            Scene dragged = session_->moveTo(move.first, move.second);
            QMetaObject::invokeMethod(
                tool_,
                [tool = tool_, generation = generation_, dragged = std::move(dragged)]() mutable {
                    tool->moveDone(generation, std::move(dragged));
                },
                Qt::QueuedConnection);
        }
    }

    DragTool* tool_;
    DragSession* session_;
    int generation_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<std::pair<Vec2, bool>> pending_;
    bool quit_ = false;
    std::thread thread_; // last: it starts once the rest is set
};

DragTool::~DragTool() {
    worker_.reset();
}

void DragTool::apply(const Vec2& target) {
    last_ = target;
    if (worker_) {
        worker_->moveTo(target, under_);
        return;
    }
    // Shown as a preview, not yet in the document: the drag becomes one undo entry at release, so that a
    // cancelled drag leaves the document and the undo stack as they were (a push here cleared the Redo of an
    // undone drag, and Escape could not bring it back).
    QElapsedTimer clock;
    clock.start();
    dragged_ = session_->moveTo(target, under_);
    Q_EMIT interimChanged(dragged_.objects);
    moved_ = true;
    if (clock.elapsed() > kSlowMoveMs) {
        worker_ = std::make_unique<Worker>(this, session_.get(), ++generation_);
    }
}

void DragTool::moveDone(int generation, Scene dragged) {
    if (generation != generation_ || !worker_) {
        return;
    }
    dragged_ = std::move(dragged);
    moved_ = true;
    Q_EMIT interimChanged(dragged_.objects);
}

void DragTool::stopWorker() {
    if (!worker_) {
        return;
    }
    worker_.reset();
    ++generation_; // what it posted and is not yet shown is older than what comes now
    // The session has every move the worker made: the last one again (a step of no length) hands it over.
    dragged_ = session_->moveTo(last_, under_);
    moved_ = true;
}

void DragTool::move(const ViewInput& input) {
    if (!session_ || !input.ground) {
        return;
    }
    under_ = input.modifiers & Qt::ShiftModifier;
    apply(Vec2(input.ground->x(), input.ground->y()));
}

void DragTool::setUnder(bool under) {
    if (!session_ || under == under_) {
        return;
    }
    under_ = under;
    if (moved_) {
        apply(last_);
    }
}

void DragTool::release(const ViewInput& input) {
    if (!session_) {
        return;
    }
    stopWorker();
    if (input.ground) {
        under_ = input.modifiers & Qt::ShiftModifier;
        const Vec2 target(input.ground->x(), input.ground->y());
        if (!moved_ || target != last_) {
            apply(target);
        }
    }
    // Settle off the UI thread; the settled scene folds into this drag's entry if nothing happened since.
    std::shared_ptr<DragSession> session(std::move(session_));
    Q_EMIT hintChanged();
    if (!moved_) {
        return;
    }
    // The drag's one undo entry, from the scene before it to the scene as dragged; the preview gives way to
    // it.
    Q_EMIT interimChanged(std::nullopt);
    document_->undoStack()->push(new ReplaceScene(document_, tr("Drag"), std::move(dragged_), serial_));
    dragged_ = Scene();
    moved_ = false;
    auto settled = std::make_shared<Scene>();
    const int serial = serial_;
    runner_(
        tr("Settling"), [session, settled](const std::atomic<bool>&) { *settled = session->finish(); },
        [this, settled, serial, session] {
            if (!isTopEntryOf(serial)) {
                return; // undone or followed by another edit meanwhile: the settled result no longer applies
            }
            QUndoStack* stack = document_->undoStack();
            stack->push(new ReplaceScene(document_, tr("Drag"), std::move(*settled), serial));
            Q_EMIT operationFinished(tr("Drag"));
            // Never a broken result in silence (the CLI refuses it): say what is wrong; Undo takes it back.
            if (const std::string problem = session->problem(); !problem.empty()) {
                Q_EMIT message(
                    tr("The drag left the scene not physically whole: %1. Edit ▸ Undo takes it back.")
                        .arg(QString::fromStdString(problem)));
            }
        });
}

bool DragTool::togglePinAt(const ViewInput& input) {
    if (session_) {
        return false; // not in the middle of a drag
    }
    const Scene& scene = document_->scene();
    const std::optional<PickHit> found = pick(scene, input.ray);
    const int point = found ? pointOfPick(scene, *found) : -1;
    if (point < 0) {
        Q_EMIT message(tr("Nothing to pin here: point at a rope or a cloth"));
        return false;
    }
    const PickHit& hit = *found;
    Scene changed = scene.clone();
    SceneObject& object = changed.objects[std::size_t(hit.object)];
    const bool pinned = object.isPinned(point);
    object.setPinned(point, !pinned);
    const QString what = pinned ? tr("Unpin") : tr("Pin");
    document_->undoStack()->push(new ReplaceScene(document_, what, std::move(changed)));
    Q_EMIT message(pinned ? tr("%1 is free to move there again").arg(QString::fromStdString(object.name))
                          : tr("%1 is held there, as a hand holds it to the table; press P over it again to "
                               "let go")
                                .arg(QString::fromStdString(object.name)));
    return true;
}

bool DragTool::cancel() {
    if (!session_) {
        return false;
    }
    worker_.reset();
    ++generation_;
    session_.reset();
    if (moved_) {
        // Nothing of the drag is in the document or on the undo stack: the preview goes.
        Q_EMIT interimChanged(std::nullopt);
        dragged_ = Scene();
    }
    moved_ = false;
    Q_EMIT hintChanged();
    return true;
}

// --- Lead -------------------------------------------------------------------------------------------------

/// A lead under way: the scene it leads in (the view shows copies of it) and the lead itself.
struct LeadTool::Session {
    Scene scene;
    std::unique_ptr<drag::Lead> lead;
    std::string rope;
};

LeadTool::LeadTool(Document* document, BackgroundRunner runner, QObject* parent)
    : Tool(document, parent), runner_(std::move(runner)) {}

QString LeadTool::hint() const {
    if (session_) {
        return under_
                   ? tr("Leading %1: crossings made now pass under (release Shift to pass over); Escape "
                        "cancels")
                         .arg(QString::fromStdString(session_->rope))
                   : tr("Leading %1: crossings made now pass over (hold Shift to pass under); Escape cancels")
                         .arg(QString::fromStdString(session_->rope));
    }
    return tr("Press on a rope's end and move: the rope lies where the end goes, the standing part comes "
              "in; Shift passes under; P holds a point so the rope comes in no further");
}

void LeadTool::press(const ViewInput& input) {
    if (!input.ground) {
        return;
    }
    const Scene& scene = document_->scene();
    const Vec2 ground(input.ground->x(), input.ground->y());
    // The rope end under the cursor: a picked sphere near an end, or the nearest end within a diameter of
    // the ground point.
    int object = -1;
    drag::RopeEnd end = drag::RopeEnd::Last;
    const std::optional<PickHit> hit = pick(scene, input.ray);
    auto nearEnd = [&](int k, int sphere) {
        const Rope& rope = scene.objects[std::size_t(k)].rope();
        const int reach = int(std::ceil(3.0 * rope.radius / rope.restSpacing()));
        if (sphere <= reach) {
            end = drag::RopeEnd::First;
            return true;
        }
        if (sphere >= int(rope.points.size()) - 1 - reach) {
            end = drag::RopeEnd::Last;
            return true;
        }
        return false;
    };
    if (hit && scene.objects[std::size_t(hit->object)].isRope()) {
        const SceneObject& o = scene.objects[std::size_t(hit->object)];
        if (o.rope().closed) {
            Q_EMIT message(
                tr("%1 is a closed loop: it has no end to lead").arg(QString::fromStdString(o.name)));
            return;
        }
        if (!nearEnd(hit->object, hit->fraction)) {
            Q_EMIT message(
                tr("Press on one of the ends of %1 to lead it").arg(QString::fromStdString(o.name)));
            return;
        }
        object = hit->object;
    } else {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
            const SceneObject& o = scene.objects[k];
            if (!o.isRope() || o.rope().closed || !o.visible || o.rope().points.size() < 3) {
                continue;
            }
            for (const bool first : {true, false}) {
                const Vec3& p = first ? o.rope().points.front() : o.rope().points.back();
                const double d = (Vec2(p.x(), p.y()) - ground).norm();
                if (d < 2.0 * o.rope().radius && d < best) {
                    best = d;
                    object = int(k);
                    end = first ? drag::RopeEnd::First : drag::RopeEnd::Last;
                }
            }
        }
        if (object < 0) {
            Q_EMIT message(tr("Nothing to lead here: press on a rope's end"));
            return;
        }
    }
    if (!scene.objects[std::size_t(object)].active) {
        Q_EMIT message(tr("%1 is inactive; activate it in the outliner to lead it")
                           .arg(QString::fromStdString(scene.objects[std::size_t(object)].name)));
        return;
    }
    auto session = std::make_shared<Session>();
    session->scene = scene.clone();
    try {
        session->lead = std::make_unique<drag::Lead>(session->scene, object, end);
    } catch (const std::invalid_argument& e) {
        Q_EMIT message(QString::fromStdString(e.what()));
        return;
    }
    session->rope = scene.objects[std::size_t(object)].name;
    session_ = std::move(session);
    under_ = input.modifiers & Qt::ShiftModifier;
    session_->lead->setMode(under_ ? drag::DragMode::Under : drag::DragMode::Over);
    moved_ = false;
    toldRanOut_ = false;
    crossingsTold_ = 0;
    serial_ = newEditSerial();
    Q_EMIT hintChanged();
}

void LeadTool::apply(const Vec2& target) {
    drag::Lead& lead = *session_->lead;
    lead.moveTo(target);
    // Shown as a preview, not yet in the document: the lead becomes one undo entry at release (as a drag).
    Q_EMIT interimChanged(session_->scene.objects);
    moved_ = true;
    if (lead.crossings().size() > crossingsTold_) {
        crossingsTold_ = lead.crossings().size();
        const drag::LeadCrossing& c = lead.crossings().back();
        const SceneObject* other = session_->scene.find(c.object);
        const QString what = other ? QString::fromStdString(other->name) : QString::fromStdString(c.object);
        Q_EMIT message(c.under ? tr("Crossing %1: under %2").arg(c.number).arg(what)
                               : tr("Crossing %1: over %2").arg(c.number).arg(what));
    }
    if (lead.ranOut() && !toldRanOut_) {
        toldRanOut_ = true;
        Q_EMIT message(
            tr("The rope is used up: the standing part has no more to give here (it comes in up to "
               "where it is held or crosses something)"));
    }
}

void LeadTool::move(const ViewInput& input) {
    if (!session_ || !input.ground) {
        return;
    }
    setUnder(input.modifiers & Qt::ShiftModifier);
    apply(Vec2(input.ground->x(), input.ground->y()));
}

void LeadTool::setUnder(bool under) {
    if (!session_ || under == under_) {
        return;
    }
    under_ = under;
    session_->lead->setMode(under ? drag::DragMode::Under : drag::DragMode::Over);
    Q_EMIT hintChanged();
}

void LeadTool::release(const ViewInput& input) {
    if (!session_) {
        return;
    }
    if (input.ground) {
        setUnder(input.modifiers & Qt::ShiftModifier);
        apply(Vec2(input.ground->x(), input.ground->y()));
    }
    std::shared_ptr<Session> session = std::move(session_);
    Q_EMIT hintChanged();
    if (moved_) {
        Q_EMIT interimChanged(std::nullopt); // the preview gives way to the document (and its entry)
    }
    if (!moved_ || session->lead->laidLength() <= 0.0) {
        moved_ = false;
        return;
    }
    // The lead's one undo entry, from the scene before it to the scene as led.
    document_->undoStack()->push(new ReplaceScene(document_, tr("Lead"), session->scene.clone(), serial_));
    moved_ = false;
    const int serial = serial_;
    const bool started = runner_(
        tr("Settling"), [session](const std::atomic<bool>&) { session->lead->finish(); },
        [this, serial, session] {
            if (!isTopEntryOf(serial)) {
                return; // undone or followed by another edit meanwhile
            }
            document_->undoStack()->push(
                new ReplaceScene(document_, tr("Lead"), session->scene.clone(), serial));
            Q_EMIT operationFinished(tr("Lead"));
            if (!session->lead->problemsInWords().empty()) {
                Q_EMIT message(
                    tr("The rope does not rest physically whole after the lead: %1. Edit ▸ Undo takes "
                       "it back.")
                        .arg(QString::fromStdString(session->lead->problemsInWords().front())));
            }
        });
    if (!started) {
        Q_EMIT operationFinished(tr("Lead")); // led, not settled: the runner is busy
    }
}

bool LeadTool::cancel() {
    if (!session_) {
        return false;
    }
    session_.reset();
    if (moved_) {
        Q_EMIT interimChanged(std::nullopt); // nothing of the lead is in the document: the preview goes
    }
    moved_ = false;
    Q_EMIT hintChanged();
    return true;
}

// --- Insert fixtures ---------------------------------------------------------------------------------------

InsertFixtureTool::InsertFixtureTool(Document* document, FixtureKind kind, QObject* parent)
    : Tool(document, parent), kind_(kind) {}

QString InsertFixtureTool::name() const {
    return kind_ == FixtureKind::Post ? tr("Post") : kind_ == FixtureKind::Rod ? tr("Rail") : tr("Ring");
}

QString InsertFixtureTool::hint() const {
    switch (kind_) {
    case FixtureKind::Post:
        return tr("Click to place a post; drag from its centre to size it");
    case FixtureKind::Rod:
        return tr("Drag from one end of the rail to the other (a click places one across the view)");
    case FixtureKind::Ring:
        return tr("Click to place a ring; drag from its centre to size it");
    }
    return {};
}

Fixture InsertFixtureTool::fixtureFor(FixtureKind kind, const Vec2& at, const Vec2& to, double ropeRadius) {
    const double r = ropeRadius > 0.0 ? ropeRadius : 0.5;
    const double dragged = (to - at).norm();
    Fixture f;
    f.kind = kind;
    switch (kind) {
    case FixtureKind::Post:
        f.points = {Vec3(at.x(), at.y(), 0.0)};
        f.radius = dragged > r ? dragged : 5.0 * r;
        f.height = std::max(12.0 * r, 1.5 * f.radius);
        break;
    case FixtureKind::Rod: {
        f.radius = 1.6 * r;
        const double height = 6.0 * r;
        const Vec2 b = dragged > 4.0 * r ? to : at + Vec2(0.0, 30.0 * r);
        const Vec2 a = dragged > 4.0 * r ? at : at - Vec2(0.0, 30.0 * r);
        f.points = {Vec3(a.x(), a.y(), height), Vec3(b.x(), b.y(), height)};
        break;
    }
    case FixtureKind::Ring:
        f.tube = 1.2 * r;
        f.radius = dragged > 2.0 * f.tube ? dragged : 12.0 * r;
        f.normal = Vec3::UnitZ();
        f.points = {Vec3(at.x(), at.y(), 4.0 * r)};
        break;
    }
    return f;
}

void InsertFixtureTool::showPreview(const Vec2& to) {
    std::vector<SceneObject> objects = document_->scene().objects;
    SceneObject o;
    o.id = "preview";
    o.name = name().toStdString();
    o.color = "#9a9a9a";
    o.shape = fixtureFor(kind_, at_, to, knot::largestRopeRadius(document_->scene()));
    objects.push_back(std::move(o));
    Q_EMIT interimChanged(objects);
}

void InsertFixtureTool::press(const ViewInput& input) {
    if (!input.ground) {
        return;
    }
    at_ = Vec2(input.ground->x(), input.ground->y());
    placing_ = true;
    showPreview(at_);
}

void InsertFixtureTool::move(const ViewInput& input) {
    if (placing_ && input.ground) {
        showPreview(Vec2(input.ground->x(), input.ground->y()));
    }
}

void InsertFixtureTool::release(const ViewInput& input) {
    if (!placing_) {
        return;
    }
    placing_ = false;
    Q_EMIT interimChanged(std::nullopt);
    const Vec2 to = input.ground ? Vec2(input.ground->x(), input.ground->y()) : at_;
    Scene after = document_->scene().clone();
    const PlacedFixture placed =
        placeFixture(after, fixtureFor(kind_, at_, to, knot::largestRopeRadius(after)), std::nullopt,
                     name().toStdString());
    if (placed.id.empty()) {
        Q_EMIT message(
            placed.passesThrough
                ? tr("The %1 would pass through what is there: place it on free ground").arg(name().toLower())
                : QString::fromStdString(placed.error));
        return;
    }
    const QString label = tr("Insert %1").arg(name());
    document_->undoStack()->push(new ReplaceScene(document_, label, std::move(after)));
    Q_EMIT operationFinished(label);
}

bool InsertFixtureTool::cancel() {
    if (!placing_) {
        return false;
    }
    placing_ = false;
    Q_EMIT interimChanged(std::nullopt);
    return true;
}

// --- Draw rope --------------------------------------------------------------------------------------------

DrawRopeTool::DrawRopeTool(Document* document, BackgroundRunner runner, QObject* parent)
    : Tool(document, parent), runner_(std::move(runner)) {}

QString DrawRopeTool::hint() const {
    if (drawing_) {
        return under_
                   ? tr("Drawing a rope under what it crosses (release Shift to pass over); Escape cancels")
                   : tr("Drawing a rope over what it crosses (hold Shift to pass under); Escape cancels");
    }
    return tr(
        "Sketch a stroke on the ground to lay a rope; end near the start to close it; Shift passes under");
}

void DrawRopeTool::press(const ViewInput& input) {
    if (!input.ground) {
        return;
    }
    stroke_ = {*input.ground};
    drawing_ = true;
    under_ = input.modifiers & Qt::ShiftModifier;
    Q_EMIT hintChanged();
    Q_EMIT previewChanged();
}

void DrawRopeTool::move(const ViewInput& input) {
    if (!drawing_ || !input.ground) {
        return;
    }
    const bool under = input.modifiers & Qt::ShiftModifier;
    if (under != under_) {
        under_ = under;
        Q_EMIT hintChanged();
    }
    if ((*input.ground - stroke_.back()).norm() > 0.25 * radius_) {
        stroke_.push_back(*input.ground);
        Q_EMIT previewChanged();
    }
}

void DrawRopeTool::release(const ViewInput& input) {
    if (!drawing_) {
        return;
    }
    if (input.ground && (*input.ground - stroke_.back()).norm() > 1e-9) {
        stroke_.push_back(*input.ground);
    }
    under_ = input.modifiers & Qt::ShiftModifier;
    drawing_ = false;
    LayRopeResult result = layRope(document_->scene(), stroke_, LayRopeOptions{radius_, under_, 3.0});
    stroke_.clear();
    Q_EMIT previewChanged();
    Q_EMIT hintChanged();
    if (result.ropeId.empty()) {
        Q_EMIT message(tr("The stroke is too short for a rope"));
        return;
    }
    const QString label = result.closed ? tr("Draw closed rope") : tr("Draw rope");
    // The rope as laid at once; settled off the UI thread, the result folds into the same entry if nothing
    // happened since (as a drag's does).
    const int serial = newEditSerial();
    auto before = std::make_shared<Scene>(document_->scene().clone());
    auto settled = std::make_shared<Scene>(result.scene.clone());
    document_->undoStack()->push(new ReplaceScene(document_, label, std::move(result.scene), serial));
    auto problems = std::make_shared<std::vector<std::string>>();
    const bool started = runner_(
        tr("Settling"),
        [before, settled, problems](const std::atomic<bool>&) {
            *problems = drag::settleDrawnRope(*settled, *before).problemsInWords;
        },
        [this, label, serial, settled, problems] {
            if (!isTopEntryOf(serial)) {
                return; // undone or followed by another edit meanwhile
            }
            document_->undoStack()->push(new ReplaceScene(document_, label, std::move(*settled), serial));
            Q_EMIT operationFinished(label);
            if (!problems->empty()) {
                Q_EMIT message(tr("The rope does not rest physically whole: %1. Edit ▸ Undo takes it back.")
                                   .arg(QString::fromStdString(problems->front())));
            }
        });
    if (!started) {
        Q_EMIT operationFinished(label); // laid, not settled: the runner is busy
    }
}

bool DrawRopeTool::cancel() {
    if (!drawing_) {
        return false;
    }
    drawing_ = false;
    stroke_.clear();
    Q_EMIT previewChanged();
    Q_EMIT hintChanged();
    return true;
}

std::optional<Rope> DrawRopeTool::preview() const {
    if (!drawing_ || stroke_.size() < 2) {
        return std::nullopt;
    }
    return sketchRope(document_->scene(), stroke_, LayRopeOptions{radius_, under_, 3.0});
}

} // namespace ou::ui

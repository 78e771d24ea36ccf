// The app as a person uses it (issue 32): a real main window under Xvfb, its OpenGL view, synthesized
// mouse input. Run under a display: `xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/overunder-bench
// --benchmark_filter=App`; without one they report an error and are skipped.
//
// BM_AppSwap/<scene>: a click (QTest::mouseClick on the view) on a crossing of a knot laid out as
// `overunder-cli new --knot NAME` lays it (or on the napkin's largest region of two layers or more), timed
// from the click to the first frame the view swaps that shows the swap (any change from the scene before),
// and to the first frame that shows the settled result (the scene the undo entry holds). Counters: the
// medians, swapped_ms and settled_ms (the settle shown as it runs, or a swap done within 55 ms shown at once
// as it ended, so that the two are then one frame), and entry_ms
// (the settled result on the undo stack), over the iterations (each starts from the scene as it was: the swap
// is undone between them, with the knot indicator and the layer index left to finish).
//
// BM_AppFrame/<width>/<height>: one frame of the window with nothing changed (update() to the frame
// swapped): what any picture costs at least; counter frame_ms, the median.
//
// BM_AppDragFollow/<example>: the Drag tool pulls the example's rope (overhand: 405 spheres;
// figure-eight-loop-steps: 2,401) by its end, onwards, by
// synthesized mouse moves at 330 px/s (a move every 10 ms, or as soon as the event loop is free); counters:
// the lag, in pixels, between the cursor and the dragged sphere as each frame shows it (lag_px the median,
// lag_max_px the largest, over the frames after the first tenth of a second), frames and moves a second.

#include "BenchApplication.h"
#include "KnotStatus.h"
#include "LayerMap.h"
#include "MainWindow.h"
#include "SceneCommands.h"
#include "Tools.h"
#include "Viewport.h"
#include "io/SceneFormat.h"
#include "knot/KnotLayout.h"
#include "layers/ApparentLayers.h"
#include "ui/SceneProbe.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <functional>
#include <memory>

namespace {

using namespace ou;

double median(std::vector<double> values) {
    if (values.empty()) {
        return -1.0;
    }
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// A knot as `overunder-cli new --knot NAME` makes it.
std::optional<Scene> knotScene(const std::string& name) {
    const knot::KnotReadResult read = knot::readKnot(knot::KnotSource::Name, name);
    if (!read.code) {
        return std::nullopt;
    }
    knot::KnotLayoutOptions options;
    options.name = name;
    knot::KnotLayoutResult laid = knot::layOutKnot(*read.code, options);
    return std::move(laid.scene);
}

/// Where to click: the first crossing of the ropes, or where the cloth lies in most layers (the largest
/// such region).
std::optional<Vec2> swapPoint(const Scene& scene) {
    const std::vector<test::Crossing> found = test::crossings(scene);
    if (!found.empty()) {
        return found.front().point;
    }
    const layers::ApparentLayers apparent(scene);
    const layers::Region* best = nullptr;
    for (const layers::Region& r : apparent.regions()) {
        if (r.layers.size() >= 2 && (best == nullptr || r.layers.size() > best->layers.size() ||
                                     (r.layers.size() == best->layers.size() && r.area > best->area))) {
            best = &r;
        }
    }
    return best != nullptr ? std::optional<Vec2>(best->sample) : std::nullopt;
}

/// The main window with a scene shown from the top, its knot indicator and layer index made; the user's
/// settings, recovery file and census index go to a folder of the benchmark's.
class App {
public:
    explicit App(Scene scene) {
        QStandardPaths::setTestModeEnabled(true);
        qputenv("XDG_CACHE_HOME", cache_.path().toUtf8());
        QSurfaceFormat::setDefaultFormat(ui::Viewport::windowFormat()); // as the app's main() sets it
        window_ = std::make_unique<ui::MainWindow>();
        window_->setErrorDialogsEnabled(false);
        window_->setUnsavedChangesHandler([] { return QMessageBox::Discard; });
        window_->resize(1400, 900);
        window_->show();
        ok_ = QTest::qWaitForWindowExposed(window_.get());
        window_->newSceneFrom(std::move(scene));
        window_->viewport()->viewTop();
        window_->viewport()->viewFit();
        settle();
    }

    bool ok() const { return ok_ && window_->viewport()->glError().isEmpty(); }
    ui::MainWindow& window() { return *window_; }
    ui::Viewport& view() { return *window_->viewport(); }

    /// Nothing under way: no task, no queued swap, the indicator and the index made, and a frame drawn of
    /// what is there.
    void settle() {
        const auto busy = [this] { return window_->tasks()->isRunning() || !window_->swapTool()->isIdle(); };
        QElapsedTimer clock;
        clock.start();
        while (busy() && clock.elapsed() < 10000) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        }
        window_->knotStatus()->wait();
        window_->layerIndex()->wait();
        window_->viewport()->update();
        QTest::qWait(100);
    }

private:
    QTemporaryDir cache_;
    std::unique_ptr<ui::MainWindow> window_;
    bool ok_ = false;
};

/// The frames the view swaps from now on: when (ms since start) and what they drew.
class FrameLog {
public:
    explicit FrameLog(ui::Viewport& view) : view_(view) {
        clock_.start();
        connection_ = QObject::connect(&view, &QOpenGLWidget::frameSwapped, [this] {
            frames_.push_back({double(clock_.nsecsElapsed()) * 1e-6, view_.drawnObjects()});
        });
    }
    ~FrameLog() { QObject::disconnect(connection_); }
    FrameLog(const FrameLog&) = delete;
    FrameLog& operator=(const FrameLog&) = delete;

    double now() const { return double(clock_.nsecsElapsed()) * 1e-6; }
    /// The time of the first frame from `from` on that passes `test`, or -1.
    double first(double from, const std::function<bool(const std::vector<SceneObject>&)>& test) const {
        for (const Frame& f : frames_) {
            if (f.ms >= from && test(f.objects)) {
                return f.ms;
            }
        }
        return -1.0;
    }
    struct Frame {
        double ms;
        std::vector<SceneObject> objects;
    };
    const std::vector<Frame>& frames() const { return frames_; }

private:
    ui::Viewport& view_;
    QElapsedTimer clock_;
    QMetaObject::Connection connection_;
    std::vector<Frame> frames_;
};

void appSwap(benchmark::State& state, const std::string& name) {
    if (bench::application() == nullptr) {
        state.SkipWithError("no display: run under xvfb-run");
        return;
    }
    std::optional<Scene> scene;
    if (name == "napkin") {
        scene = loadScene(OVERUNDER_EXAMPLES_DIR "/napkin.ovu").scene;
    } else {
        scene = knotScene(name);
    }
    if (!scene) {
        state.SkipWithError("no scene");
        return;
    }
    const std::optional<Vec2> at = swapPoint(*scene);
    App app(std::move(*scene));
    if (!app.ok() || !at) {
        state.SkipWithError("no window, no OpenGL or nothing to swap");
        return;
    }
    const QPoint click = app.view().camera().project(Vec3(at->x(), at->y(), 0.0)).toPoint();
    QUndoStack* stack = app.window().document()->undoStack();
    std::vector<double> swapped, settled, results;
    int refused = 0;
    for (auto _ : state) {
        const std::vector<SceneObject> start = app.window().document()->scene().objects;
        const int entries = stack->index();
        FrameLog log(app.view());
        double pushed = -1.0;
        const auto entry = QObject::connect(stack, &QUndoStack::indexChanged, [&] { pushed = log.now(); });
        const double clicked = log.now();
        QTest::mouseClick(&app.view(), Qt::LeftButton, Qt::NoModifier, click);
        app.settle();
        QObject::disconnect(entry);
        const std::vector<SceneObject> result = app.window().document()->scene().objects;
        const double shown = log.first(clicked, [&](const auto& objects) { return !(objects == start); });
        const double done = log.first(clicked, [&](const auto& objects) { return objects == result; });
        if (stack->index() != entries + 1 || shown < 0 || done < 0) {
            ++refused;
            state.SetIterationTime(1e-3 * (log.now() - clicked));
        } else {
            swapped.push_back(shown - clicked);
            settled.push_back(done - clicked);
            results.push_back(pushed - clicked);
            state.SetIterationTime(1e-3 * (done - clicked));
            stack->undo(); // the next click swaps the scene as it was
        }
        app.settle();
    }
    state.counters["swapped_ms"] = median(swapped);
    state.counters["settled_ms"] = median(settled);
    state.counters["entry_ms"] = median(results);
    state.counters["refused"] = refused;
}

void sendMouse(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
    QMouseEvent event(type, pos, widget->mapToGlobal(pos), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(widget, &event);
}

/// The Drag tool pulls the trefoil's rightmost sphere to the right at 330 px/s for a second. The mouse
/// moves as the window system delivers them: whenever the event loop is free, one move to where the cursor
/// is then (the moves made while a frame is drawn are folded into one, as X's motion events are).
void appDragFollow(benchmark::State& state, const std::string& name) {
    if (bench::application() == nullptr) {
        state.SkipWithError("no display: run under xvfb-run");
        return;
    }
    std::optional<Scene> scene = loadScene(std::string(OVERUNDER_EXAMPLES_DIR "/") + name + ".ovu").scene;
    if (!scene) {
        state.SkipWithError("no scene");
        return;
    }
    App app(std::move(*scene));
    if (!app.ok()) {
        state.SkipWithError("no window or no OpenGL");
        return;
    }
    app.window().setTool(app.window().dragTool());
    const Scene& now = app.window().document()->scene();
    const std::vector<Vec3>& points = now.objects[0].points();
    const int grabbed = int(points.size()) - 1;
    ui::Camera& camera = app.view().camera();
    const QPointF start = camera.project(points.back());
    // Onwards along the end's own direction, so that the rope slides after it.
    const QPointF behind = camera.project(points[points.size() - 5]);
    const QPointF towards = (start - behind) / std::hypot((start - behind).x(), (start - behind).y());
    constexpr double speed = 330.0; // px/s
    constexpr double seconds = 1.0;
    std::vector<double> lags;
    double worst = 0.0;
    int frames = 0, moves = 0;
    for (auto _ : state) {
        FrameLog log(app.view());
        const double t0 = log.now();
        const auto cursorAt = [&](double ms) {
            return start + towards * (speed * std::min(seconds, 1e-3 * (ms - t0)));
        };
        std::vector<std::pair<double, double>> shown; // (frame time, lag in px)
        const auto connection = QObject::connect(&app.view(), &QOpenGLWidget::frameSwapped, [&] {
            const double t = log.now();
            const std::vector<SceneObject>& drawn = app.view().drawnObjects();
            if (!drawn.empty() && t > t0) {
                const QPointF at = camera.project(drawn[0].points()[std::size_t(grabbed)]);
                const QPointF d = at - cursorAt(t);
                shown.emplace_back(t, std::hypot(d.x(), d.y()));
            }
        });
        sendMouse(&app.view(), QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
        QPointF last = start;
        double lastMove = t0;
        while (log.now() - t0 < 1e3 * seconds) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
            QThread::msleep(1); // not a busy wait: the renderer's threads need the cores
            // A mouse that reports every 10 ms (100 Hz).
            if (log.now() - lastMove >= 10.0) {
                lastMove = log.now();
                last = cursorAt(lastMove);
                sendMouse(&app.view(), QEvent::MouseMove, last, Qt::NoButton, Qt::LeftButton);
                ++moves;
            }
        }
        QObject::disconnect(connection);
        sendMouse(&app.view(), QEvent::MouseButtonRelease, last, Qt::LeftButton, Qt::NoButton);
        // Over the drag, after its first tenth (the rope starts at rest under the cursor).
        for (const auto& [t, lag] : shown) {
            if (t - t0 > 100.0) {
                lags.push_back(lag);
                worst = std::max(worst, lag);
                ++frames;
            }
        }
        state.SetIterationTime(1e-3 * (log.now() - t0));
        app.settle();
        app.window().document()->undoStack()->undo();
        app.settle();
    }
    state.counters["lag_px"] = median(lags);
    state.counters["lag_max_px"] = worst;
    state.counters["frames_per_s"] = double(frames) / (0.9 * seconds * double(state.iterations()));
    state.counters["moves_per_s"] = double(moves) / (seconds * double(state.iterations()));
}

/// One frame of the window with nothing changed in the scene: update() to the frame swapped.
void appFrame(benchmark::State& state) {
    if (bench::application() == nullptr) {
        state.SkipWithError("no display: run under xvfb-run");
        return;
    }
    std::optional<Scene> scene = knotScene("8_17");
    App app(std::move(*scene));
    app.window().resize(int(state.range(0)), int(state.range(1)));
    app.settle();
    std::vector<double> frames;
    for (auto _ : state) {
        FrameLog log(app.view());
        const double asked = log.now();
        app.view().update();
        while (log.frames().empty() && log.now() - asked < 2000) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        }
        frames.push_back(log.frames().empty() ? 2000 : log.frames().front().ms - asked);
        state.SetIterationTime(1e-3 * frames.back());
    }
    state.counters["frame_ms"] = median(frames);
}

const bool registered = [] {
    benchmark::RegisterBenchmark("BM_AppFrame", appFrame)
        ->Args({1400, 900})
        ->Args({700, 450})
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime()
        ->Iterations(15);
    for (const std::string name : {"overhand", "figure-eight-loop-steps"}) {
        benchmark::RegisterBenchmark(("BM_AppDragFollow/" + name).c_str(),
                                     [name](benchmark::State& state) { appDragFollow(state, name); })
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(3);
    }
    for (const std::string name : {"8_17", "10_43", "napkin"}) {
        benchmark::RegisterBenchmark(("BM_AppSwap/" + name).c_str(),
                                     [name](benchmark::State& state) { appSwap(state, name); })
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(9);
    }
    return true;
}();

} // namespace

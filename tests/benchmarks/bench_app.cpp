// The app as a person uses it (issue 32): a real main window under Xvfb, its OpenGL view, synthesized
// mouse input. Run under a display: `xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/overunder-bench
// --benchmark_filter=App`; without one they report an error and are skipped.
//
// BM_AppSwap/<scene>: a click (QTest::mouseClick on the view) on a crossing of a knot laid out as
// `overunder-cli new --knot NAME` lays it (or on the napkin's largest region of two layers or more), timed
// from the click to the first frame the view swaps that shows the swap (any change from the scene before),
// and to the first frame that shows the settled result (the scene the undo entry holds). Counters: the
// medians, swapped_ms and settled_ms, over the iterations (each starts from the scene as it was: the swap is
// undone between them, with the knot indicator and the layer index left to finish).
//
// BM_AppFrame/<width>/<height>: one frame of the window with nothing changed (update() to the frame
// swapped): what any picture costs at least; counter frame_ms, the median.
//
// BM_AppDragFollow: the Drag tool pulls a rope of the trefoil by synthesized mouse moves at 330 px/s (a move
// every 10 ms); counters: the lag, in pixels, between the cursor and the dragged sphere as the frames show it
// (median and the largest), over the frames of the drag.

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
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <benchmark/benchmark.h>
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

    /// Nothing under way: no task, no queued swap, no settle shown moving, the indicator and the index made,
    /// and a frame drawn of what is there.
    void settle() {
        const auto busy = [this] {
            return window_->tasks()->isRunning() || !window_->swapTool()->isIdle() ||
                   window_->viewport()->isEasing();
        };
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
    std::vector<double> swapped, settled;
    int refused = 0;
    for (auto _ : state) {
        const std::vector<SceneObject> start = app.window().document()->scene().objects;
        const int entries = stack->index();
        FrameLog log(app.view());
        const double clicked = log.now();
        QTest::mouseClick(&app.view(), Qt::LeftButton, Qt::NoModifier, click);
        app.settle();
        const std::vector<SceneObject> result = app.window().document()->scene().objects;
        const double shown = log.first(clicked, [&](const auto& objects) { return !(objects == start); });
        const double done = log.first(clicked, [&](const auto& objects) { return objects == result; });
        if (stack->index() != entries + 1 || shown < 0 || done < 0) {
            ++refused;
            state.SetIterationTime(1e-3 * (log.now() - clicked));
        } else {
            swapped.push_back(shown - clicked);
            settled.push_back(done - clicked);
            state.SetIterationTime(1e-3 * (done - clicked));
            stack->undo(); // the next click swaps the scene as it was
        }
        app.settle();
    }
    state.counters["swapped_ms"] = median(swapped);
    state.counters["settled_ms"] = median(settled);
    state.counters["refused"] = refused;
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

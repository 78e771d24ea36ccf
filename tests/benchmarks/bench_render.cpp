// BM_RenderFrame/<example>: one frame of the view at 1280x800 into an offscreen framebuffer (OpenGL 3.3 core;
// under Xvfb that is Mesa's llvmpipe); BM_RenderFrameMsaa4/<example> the same with 4x multisampling, as the
// app's view draws. BM_RenderFrameAfterEdit: the same after a geometry change (meshes
// and the shadow height map rebuilt, as during a drag). BM_Pick: cursor to the object and fraction under it.
// Run under a display: `xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/overunder-bench
// --benchmark_filter=Render`.

#include "BenchApplication.h"
#include "OffscreenRenderer.h"
#include "io/SceneFormat.h"
#include "model/Picking.h"

#include <QDir>
#include <benchmark/benchmark.h>
#include <memory>
#include <random>

namespace {

std::optional<ou::Scene> example(const std::string& name) {
    if (name == "empty") {
        return ou::Scene{}; // the floor: clearing and the ground alone
    }
    ou::SceneLoadResult result = ou::loadScene(std::string(OVERUNDER_EXAMPLES_DIR) + "/" + name + ".ovu");
    return std::move(result.scene);
}

void renderFrame(benchmark::State& state, const std::string& name, bool edit, int samples = 0) {
    if (ou::bench::application() == nullptr) {
        state.SkipWithError("no display: run under xvfb-run");
        return;
    }
    std::optional<ou::Scene> scene = example(name);
    if (!scene) {
        state.SkipWithError("cannot load the example");
        return;
    }
    ou::ui::OffscreenRenderer offscreen(QSize(1280, 800), samples);
    if (!offscreen.error().isEmpty()) {
        state.SkipWithError(offscreen.error().toStdString().c_str());
        return;
    }
    offscreen.setScene(*scene);
    offscreen.renderFrame(); // warm up: shaders compiled, height map drawn
    for (auto _ : state) {
        if (edit) {
            offscreen.renderer().setScene(*scene);
        }
        offscreen.renderFrame();
    }
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void pickBenchmark(benchmark::State& state) {
    std::optional<ou::Scene> scene = example("trefoil");
    if (!scene) {
        state.SkipWithError("cannot load the example");
        return;
    }
    ou::ui::Camera camera;
    camera.setViewportSize(QSize(1280, 800));
    camera.setTopView(scene->bounds());
    std::mt19937 random(7);
    std::uniform_real_distribution<double> x(0, 1280), y(0, 800);
    std::vector<ou::Ray> rays;
    for (int i = 0; i < 256; ++i) {
        rays.push_back(camera.rayAt(QPointF(x(random), y(random))));
    }
    std::size_t k = 0, hits = 0;
    for (auto _ : state) {
        const auto hit = ou::pick(*scene, rays[k++ % rays.size()]);
        hits += hit ? 1 : 0;
        benchmark::DoNotOptimize(hit);
    }
    state.counters["hit_ratio"] = double(hits) / double(std::max<std::size_t>(k, 1));
}

const bool registered = [] {
    for (const QString& file : QDir(OVERUNDER_EXAMPLES_DIR).entryList({"*.ovu"}, QDir::Files, QDir::Name)) {
        const std::string name = QFileInfo(file).completeBaseName().toStdString();
        benchmark::RegisterBenchmark(("BM_RenderFrame/" + name).c_str(),
                                     [name](benchmark::State& state) { renderFrame(state, name, false); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("BM_RenderFrameAfterEdit/" + name).c_str(),
                                     [name](benchmark::State& state) { renderFrame(state, name, true); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    // The app's view asks for 4x multisampling: the same frame with it (and its resolve), for a few examples.
    for (const std::string name : {"trefoil", "square-knot", "napkin", "bowline-steps"}) {
        benchmark::RegisterBenchmark(("BM_RenderFrameMsaa4/" + name).c_str(),
                                     [name](benchmark::State& state) { renderFrame(state, name, false, 4); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    benchmark::RegisterBenchmark("BM_RenderFrame/empty",
                                 [](benchmark::State& state) { renderFrame(state, "empty", false); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark("BM_Pick", pickBenchmark)->Unit(benchmark::kMicrosecond);
    return true;
}();

} // namespace

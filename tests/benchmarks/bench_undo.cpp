// BM_UndoMemory: 100 drags on the rope of bowline-steps.ovu, each through the app's undo command
// (ui::ReplaceScene), as the Drag tool pushes them. Counters: the bytes the undo stack holds, the scene's
// bytes (its rope and the seven steps' copies of it), and the stack's bytes per drag against the scene's: an
// entry keeps only the objects its edit changed, so a drag costs the dragged rope twice (before and after),
// not two whole scenes.

#include "Document.h"
#include "SceneCommands.h"
#include "drag/LayerDrag.h"
#include "io/SceneFormat.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <stdexcept>

namespace {

using namespace ou;

std::size_t sceneBytes(const Scene& scene) {
    std::size_t total = 0;
    for (const SceneObject& o : scene.objects) {
        total += ui::objectBytes(o);
    }
    for (const TyingStep& step : scene.steps) {
        for (const SceneObject& o : step.objects) {
            total += ui::objectBytes(o);
        }
    }
    return total;
}

void undoMemory(benchmark::State& state) {
    SceneLoadResult loaded = loadScene(OVERUNDER_EXAMPLES_DIR "/bowline-steps.ovu");
    if (!loaded.ok()) {
        state.SkipWithError(loaded.error.c_str());
        return;
    }
    constexpr int drags = 100;
    std::size_t held = 0, scene = 0;
    for (auto _ : state) {
        ui::Document document;
        document.reset(loaded.scene->clone(), {});
        const std::size_t points = document.scene().objects[0].pointCount();
        for (int k = 0; k < drags; ++k) {
            // Pull the working end a little each time (a real layer-aware drag, a few simulation steps).
            Scene working = document.scene().clone();
            drag::LayerDrag drag(working, 0, int(points) - 1);
            const Vec3 end = working.objects[0].points().back();
            const double a = 0.3 * k;
            for (int s = 1; s <= 4; ++s) {
                drag.moveTo(end.head<2>() + 0.1 * s * Vec2(std::cos(a), std::sin(a)), 2);
            }
            document.undoStack()->push(new ui::ReplaceScene(&document, "Drag", std::move(working)));
        }
        held = 0;
        for (int i = 0; i < document.undoStack()->count(); ++i) {
            held += static_cast<const ui::ReplaceScene*>(document.undoStack()->command(i))->bytes();
        }
        scene = sceneBytes(document.scene());
    }
    state.counters["stack_bytes"] = double(held);
    state.counters["scene_bytes"] = double(scene);
    state.counters["bytes_per_drag"] = double(held) / drags;
    state.counters["per_drag_over_scene"] = double(held) / drags / double(scene);
}

const auto* registered = benchmark::RegisterBenchmark("BM_UndoMemory", undoMemory) -> Iterations(1)
                             -> Unit(benchmark::kMillisecond);

} // namespace

// BM_DragStep/rope/N: the layer-aware depth of one drag step (section 4.2) in a scene of a rope of N spheres
// lying in a serpentine, the dragged end passing over a strand: projecting the fractions into the 2D grid,
// the layer lists at the current and the target position, the bounds and the depth. The simulation step is
// BM_SimStep.
//
// BM_LeadStep/N: one step of the Lead tool (a mouse move of a quarter of the rope's radius, a few pixels) on
// a rope of N spheres lying in a serpentine, its end led across the rows it lies in: the end's new trail
// point, its height over what it crosses, the crossings it makes (over), and the spheres put back on the
// rope's line.

#include "TestScenes.h"
#include "drag/LayerDrag.h"
#include "drag/Lead.h"

#include <benchmark/benchmark.h>

namespace {

using namespace ou;

Scene serpentineWithEnd(int spheres) {
    const double r = 0.5, spacing = 0.9 * r;
    Scene scene = test::serpentineRope(spheres);
    // A short rope whose end lies just beside the first row, about to be dragged over it.
    std::vector<Vec3> end;
    for (int k = 0; k < 20; ++k) {
        end.emplace_back(20 * r, -2.2 * r - (19 - k) * spacing, r);
    }
    scene.objects.push_back(test::ropeObject("end", std::move(end), r, false, "#3333cc"));
    return scene;
}

void dragStepRope(benchmark::State& state) {
    const Scene scene = serpentineWithEnd(static_cast<int>(state.range(0)));
    const Vec3 end = scene.objects[1].rope().points.back();
    const Vec2 target = end.head<2>() + Vec2(0, 0.125);
    drag::ProjectedFractions projected;
    for (auto _ : state) {
        projected.update(scene);
        const drag::DepthDecision d =
            drag::dragDepth(scene, projected, 1, 19, end.head<2>(), end.z(), target, drag::DragMode::Over);
        benchmark::DoNotOptimize(d.depth);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

const auto* registered = benchmark::RegisterBenchmark("BM_DragStep/rope", dragStepRope) -> Arg(1000)
                             -> Arg(5000) -> Unit(benchmark::kMillisecond);

void leadStep(benchmark::State& state) {
    const Scene start = test::serpentineRope(static_cast<int>(state.range(0)));
    Scene scene = start.clone();
    auto lead = std::make_unique<drag::Lead>(scene, 0, drag::RopeEnd::Last);
    Vec2 target = lead->endPoint();
    const Vec2 across(0.0, -1.0); // down across the serpentine's rows
    long crossings = 0;
    for (auto _ : state) {
        target += 0.125 * across;
        if (!lead->moveTo(target) && lead->ranOut()) {
            state.PauseTiming();
            crossings += long(lead->crossings().size());
            scene = start.clone();
            lead = std::make_unique<drag::Lead>(scene, 0, drag::RopeEnd::Last);
            target = lead->endPoint();
            state.ResumeTiming();
        }
    }
    crossings += long(lead->crossings().size());
    state.counters["crossings"] = double(crossings);
}

const auto* lead = benchmark::RegisterBenchmark("BM_LeadStep", leadStep) -> Arg(1000) -> Arg(10000)
                       -> Unit(benchmark::kMicrosecond);

} // namespace

// BM_SimStep/rope/N and BM_SimStep/cloth/N: one simulation step of a rope of N spheres lying in a serpentine
// on the ground, and of a cloth of about N vertices lying on the ground with a fold across it.

#include "BenchScenes.h"
#include "physics/Simulator.h"

#include <benchmark/benchmark.h>
#include <cmath>

namespace {

using namespace ou;
using bench::serpentineRope;

Scene foldedCloth(int vertices) {
    const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(vertices))));
    const double h = 0.1, t = 0.02;
    Cloth cloth;
    cloth.thickness = t;
    const int fold = side / 4; // the last quarter of the columns lies folded back over the third quarter
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            const int m = side - fold;
            if (i < m) {
                cloth.vertices.emplace_back(i * h, j * h, 0.5 * t);
            } else {
                cloth.vertices.emplace_back((2 * m - 1 - i) * h, j * h, 1.5 * t);
            }
        }
    }
    for (int j = 0; j + 1 < side; ++j) {
        for (int i = 0; i + 1 < side; ++i) {
            const int a = j * side + i;
            cloth.faces.push_back({a, a + 1, a + side + 1});
            cloth.faces.push_back({a, a + side + 1, a + side});
        }
    }
    SceneObject o;
    o.id = "cloth";
    o.name = "cloth";
    o.color = "#3366cc";
    o.shape = std::move(cloth);
    Scene scene;
    scene.objects.push_back(std::move(o));
    return scene;
}

void runSteps(benchmark::State& state, Scene scene) {
    physics::Simulator sim(scene);
    for (int i = 0; i < 20; ++i) { // past the first contacts
        sim.step();
    }
    for (auto _ : state) {
        sim.step();
        benchmark::DoNotOptimize(sim.lastMotion());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void simStepRope(benchmark::State& state) {
    runSteps(state, serpentineRope(static_cast<int>(state.range(0))));
}

void simStepCloth(benchmark::State& state) {
    runSteps(state, foldedCloth(static_cast<int>(state.range(0))));
}

const auto* rope = benchmark::RegisterBenchmark("BM_SimStep/rope", simStepRope) -> Arg(1000) -> Arg(5000)
                       -> Arg(20000) -> Unit(benchmark::kMillisecond);
const auto* cloth = benchmark::RegisterBenchmark("BM_SimStep/cloth", simStepCloth) -> Arg(2000) -> Arg(10000)
                        -> Arg(40000) -> Unit(benchmark::kMillisecond);

} // namespace

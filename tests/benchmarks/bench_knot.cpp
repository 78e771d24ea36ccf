// Knot diagrams and identification: what the app's live knot name costs after each edit.

#include "io/SceneFormat.h"
#include "knot/Codes.h"
#include "knot/Diagram.h"
#include "knot/Identify.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <numbers>
#include <string>

namespace {

ou::Scene example(const std::string& name) {
    auto loaded = ou::loadScene(std::string(OVERUNDER_EXAMPLES_DIR) + "/" + name);
    return loaded.ok() ? std::move(*loaded.scene) : ou::Scene();
}

/// A (2, q) torus knot of `spheres` spheres: a tangled rope with q crossings.
ou::Scene torusKnot(int q, int spheres) {
    ou::Scene scene;
    ou::SceneObject o;
    o.id = "knot";
    ou::Rope rope;
    rope.radius = 0.05;
    rope.closed = true;
    for (int i = 0; i < spheres; ++i) {
        const double t = 2.0 * std::numbers::pi * i / spheres;
        const double r = 2.0 + std::cos(q * t);
        rope.points.push_back({r * std::cos(2 * t), r * std::sin(2 * t), 0.3 - 0.2 * std::sin(q * t)});
    }
    o.shape = rope;
    scene.objects.push_back(o);
    return scene;
}

void BM_Diagram_Trefoil(benchmark::State& state) {
    const ou::Scene scene = example("trefoil.ovu");
    for (auto _ : state) {
        benchmark::DoNotOptimize(ou::knot::buildDiagram(scene));
    }
}
BENCHMARK(BM_Diagram_Trefoil)->Unit(benchmark::kMicrosecond);

void BM_Identify_Example(benchmark::State& state, const char* name) {
    const ou::Scene scene = example(name);
    ou::knot::IdentifyOptions options;
    options.useCensus = false;          // as the status bar does
    ou::knot::identify(scene, options); // the tables are built once per process
    for (auto _ : state) {
        benchmark::DoNotOptimize(ou::knot::identify(scene, options));
    }
}
BENCHMARK_CAPTURE(BM_Identify_Example, trefoil, "trefoil.ovu")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Identify_Example, square_knot, "square-knot.ovu")->Unit(benchmark::kMillisecond);

void BM_Identify_TorusKnot(benchmark::State& state) {
    const ou::Scene scene = torusKnot(int(state.range(0)), 2000);
    ou::knot::IdentifyOptions options;
    options.useCensus = false;
    ou::knot::identify(scene, options);
    for (auto _ : state) {
        benchmark::DoNotOptimize(ou::knot::identify(scene, options));
    }
}
BENCHMARK(BM_Identify_TorusKnot)->Arg(3)->Arg(7)->Arg(9)->Unit(benchmark::kMillisecond);

void BM_Diagram_ManySpheres(benchmark::State& state) {
    const ou::Scene scene = torusKnot(9, int(state.range(0)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(ou::knot::buildDiagram(scene));
    }
}
BENCHMARK(BM_Diagram_ManySpheres)->Arg(300)->Arg(3000)->Arg(30000)->Unit(benchmark::kMillisecond);

} // namespace

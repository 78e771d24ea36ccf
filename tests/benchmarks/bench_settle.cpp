// BM_Settle/<example>: the settle after a swap at the example's first crossing (its steps as a counter), and
// BM_Check/<example>: the whole-scene check of the settled result, which the swap runs after it.

#include "check/SceneCheck.h"
#include "io/SceneFormat.h"
#include "layers/ApparentLayers.h"
#include "physics/Simulator.h"
#include "swap/LayerSwap.h"

#include <benchmark/benchmark.h>
#include <stdexcept>

namespace {

using namespace ou;

/// The example before and right after the swap at its first crossing (depths set, not yet settled).
struct Swapped {
    Scene before, after;
};

Swapped swappedExample(const std::string& name) {
    auto loaded = loadScene(std::string(OVERUNDER_EXAMPLES_DIR) + "/" + name + ".ovu");
    if (!loaded.ok()) {
        throw std::runtime_error(loaded.error);
    }
    Swapped s{std::move(*loaded.scene), {}};
    s.after = s.before.clone();
    const layers::ApparentLayers apparent(s.before);
    for (const auto& region : apparent.regions()) {
        if (region.layers.size() >= 2) {
            swap::SwapOptions options;
            options.settle = false;
            swap::layerSwap(s.after, region.sample, options);
            break;
        }
    }
    return s;
}

void settleAfterSwap(benchmark::State& state, const std::string& name) {
    const Swapped s = swappedExample(name);
    int steps = 0;
    for (auto _ : state) {
        Scene scene = s.after.clone();
        steps = physics::settle(scene, {}, &s.before).steps;
        benchmark::DoNotOptimize(scene.objects.data());
    }
    state.counters["steps"] = steps;
}

void checkSettled(benchmark::State& state, const std::string& name) {
    const Swapped s = swappedExample(name);
    Scene settled = s.after.clone();
    physics::settle(settled, {}, &s.before);
    for (auto _ : state) {
        const check::CheckReport report = check::checkScene(settled, {}, &s.before);
        benchmark::DoNotOptimize(report.spherePairs.data());
    }
}

const bool registered = [] {
    for (const char* name :
         {"trefoil", "figure-eight", "cinquefoil", "overhand", "square-knot", "hopf-link", "napkin", "tie"}) {
        benchmark::RegisterBenchmark(("BM_Settle/" + std::string(name)).c_str(), settleAfterSwap, name)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("BM_Check/" + std::string(name)).c_str(), checkSettled, name)
            ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

} // namespace

// BM_PlanarMap/<example>: apparent layers (planar map, regions, layers, list graph) of the paper's Table 1
// examples and of versions ten times larger (ten copies side by side). BM_LayersRing/N and
// BM_LayersTorus/N: the same of one long rope, a ring of N spheres with no crossing and a T(2,11) torus knot
// of N spheres, to show the cost linear in the spheres (issue 32: 400k within 5.5× of 100k).

#include "TestScenes.h"
#include "io/SceneFormat.h"
#include "layers/ApparentLayers.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using ou::test::loadExample;

/// `copies` copies of the scene, side by side, not touching.
ou::Scene replicate(const ou::Scene& scene, int copies) {
    ou::Scene out;
    const ou::Bounds b = scene.bounds();
    const double step = 1.2 * (b.max.x() - b.min.x()) + 1.0;
    for (int c = 0; c < copies; ++c) {
        for (const ou::SceneObject& o : scene.objects) {
            ou::SceneObject copy = o;
            copy.id = o.id + std::string("-") + std::to_string(c);
            for (ou::Vec3& p : copy.points()) {
                p.x() += step * c;
            }
            out.objects.push_back(std::move(copy));
        }
    }
    return out;
}

void planarMap(benchmark::State& state, const std::string& name, int copies) {
    const ou::Scene scene = replicate(loadExample(name), copies);
    int regions = 0, layers = 0;
    for (auto _ : state) {
        const ou::layers::ApparentLayers al(scene);
        regions = int(al.regions().size());
        layers = al.layerCount();
        benchmark::DoNotOptimize(regions);
    }
    state.counters["regions"] = regions;
    state.counters["layers"] = layers;
}

const bool registered = [] {
    for (const char* name : {"spiral", "napkin", "scarf", "ribbon", "tie", "trefoil"}) {
        benchmark::RegisterBenchmark((std::string("BM_PlanarMap/") + name).c_str(), planarMap, name, 1)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark((std::string("BM_PlanarMap/") + name + "x10").c_str(), planarMap, name,
                                     10)
            ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

void regionAt(benchmark::State& state) {
    const ou::Scene scene = loadExample("tie");
    const ou::layers::ApparentLayers al(scene);
    const ou::Bounds b = scene.bounds();
    double t = 0.0;
    for (auto _ : state) {
        t += 0.618034;
        t -= std::floor(t);
        benchmark::DoNotOptimize(al.regionAt(b.min.x() + t * (b.max.x() - b.min.x()),
                                             b.min.y() + (1 - t) * (b.max.y() - b.min.y())));
    }
}
BENCHMARK(regionAt)->Name("BM_RegionAt/tie");

/// One closed rope of radius 1 through `points` (their z as given).
ou::Scene oneRope(std::vector<ou::Vec3> points) {
    ou::Scene scene;
    ou::SceneObject o;
    o.id = o.name = "rope";
    ou::Rope rope;
    rope.radius = 1.0;
    rope.closed = true;
    rope.points = std::move(points);
    o.shape = std::move(rope);
    scene.objects.push_back(std::move(o));
    return scene;
}

/// A ring of n spheres r/2 apart on the ground.
ou::Scene ring(int n) {
    const double R = n * 0.5 / (2 * std::numbers::pi);
    std::vector<ou::Vec3> points;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        points.emplace_back(R * std::cos(t), R * std::sin(t), 1.0);
    }
    return oneRope(std::move(points));
}

/// T(2, 11) as the curve (1 + cos(11t) / 2)(cos 2t, sin 2t), t in [0, 2π), of n spheres r/2 apart along it
/// in the top view, rising from r to 3r over each crossing it passes over.
ou::Scene torusKnot(int n) {
    constexpr int q = 11;
    const int dense = 40 * n;
    std::vector<ou::Vec3> curve;
    for (int i = 0; i < dense; ++i) {
        const double t = 2 * std::numbers::pi * i / dense;
        const double radius = 1 + 0.5 * std::cos(q * t);
        curve.emplace_back(radius * std::cos(2 * t), radius * std::sin(2 * t),
                           std::clamp(3 * std::sin(q * t), -1.0, 1.0));
    }
    std::vector<double> arc{0.0};
    for (int i = 1; i <= dense; ++i) {
        arc.push_back(arc.back() +
                      (curve[std::size_t(i % dense)] - curve[std::size_t(i - 1)]).head<2>().norm());
    }
    const double scale = n * 0.5 / arc.back();
    std::vector<ou::Vec3> points;
    for (int k = 0, j = 0; k < n; ++k) {
        const double at = k * arc.back() / n;
        while (arc[std::size_t(j + 1)] < at) {
            ++j;
        }
        const double u = (at - arc[std::size_t(j)]) / (arc[std::size_t(j + 1)] - arc[std::size_t(j)]);
        const ou::Vec3 p =
            curve[std::size_t(j)] + u * (curve[std::size_t((j + 1) % dense)] - curve[std::size_t(j)]);
        points.emplace_back(p.x() * scale, p.y() * scale, 2.0 + p.z());
    }
    return oneRope(std::move(points));
}

void longRope(benchmark::State& state, ou::Scene (*make)(int)) {
    const ou::Scene scene = make(int(state.range(0)));
    int regions = 0;
    for (auto _ : state) {
        const ou::layers::ApparentLayers al(scene);
        regions = int(al.regions().size());
        benchmark::DoNotOptimize(regions);
    }
    state.counters["regions"] = regions;
}
BENCHMARK_CAPTURE(longRope, ring, ring)
    ->Name("BM_LayersRing")
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(longRope, torus, torusKnot)
    ->Name("BM_LayersTorus")
    ->Arg(100'000)
    ->Arg(400'000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

} // namespace

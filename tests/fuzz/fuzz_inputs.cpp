// The fuzz target: the scene loader, the mesh readers, the knot code readers (the codes and names of `new
// --knot/--pd/--dt/--gauss/--braid`), and the Python module's way in: points written raw through a NumPy
// view, then what an operation does first (the scene's check) and the read-only operations it may then run.
// The first byte picks the reader (and for meshes and codes the second the format, for the Python view the
// scene); the rest is the input. Built for libFuzzer with -DOVERUNDER_FUZZ=ON (scripts/fuzz), and as the
// ordinary test `fuzz_regressions`, which runs every input in tests/data/fuzz/ (each one that ever crashed a
// reader is kept there) through the same function.

#include "check/SceneCheck.h"
#include "export/Exporter.h"
#include "io/MeshImport.h"
#include "io/SceneFormat.h"
#include "knot/KnotLayout.h"
#include "layers/ApparentLayers.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace {

/// The scenes a Python user's view writes into: a closed rope (a trefoil's curve), an open rope, a cloth.
ou::Scene viewedScene(int which) {
    ou::Scene scene;
    ou::SceneObject o;
    o.id = "o";
    o.name = "viewed";
    o.color = "#2a6fdb";
    if (which == 2) {
        ou::Cloth cloth;
        cloth.thickness = 0.05;
        for (int y = 0; y < 3; ++y) {
            for (int x = 0; x < 3; ++x) {
                cloth.vertices.emplace_back(x, y, 0.025);
            }
        }
        for (int y = 0; y < 2; ++y) {
            for (int x = 0; x < 2; ++x) {
                const int a = 3 * y + x;
                cloth.faces.push_back({a, a + 1, a + 4});
                cloth.faces.push_back({a, a + 4, a + 3});
            }
        }
        o.shape = std::move(cloth);
    } else {
        ou::Rope rope;
        rope.radius = 0.5;
        rope.closed = which == 0;
        for (int i = 0; i < 24; ++i) {
            const double t = 2.0 * M_PI * i / 24.0;
            rope.points.emplace_back(rope.closed ? 2.0 * (std::sin(t) + 2.0 * std::sin(2.0 * t)) : 0.5 * i,
                                     rope.closed ? 2.0 * (std::cos(t) - 2.0 * std::cos(2.0 * t)) : 0.0,
                                     rope.closed ? 1.5 - std::sin(3.0 * t) : 0.5);
        }
        o.shape = std::move(rope);
    }
    scene.objects.push_back(std::move(o));
    return scene;
}

/// Points written through a NumPy view (any doubles, NaN and 1e308 too), then what the Python module does:
/// every operation first checks the scene (coordinateProblem) and refuses; past the check, the read-only
/// operations run, and what save() writes, load() reads.
void pythonView(int which, std::string_view input) {
    ou::Scene scene = viewedScene(which);
    std::vector<ou::Vec3>& points = scene.objects[0].points();
    const std::size_t values = std::min(input.size() / sizeof(double), 3 * points.size());
    for (std::size_t k = 0; k < values; ++k) {
        double v = 0.0;
        std::memcpy(&v, input.data() + k * sizeof(double), sizeof v);
        points[k / 3][int(k % 3)] = v;
    }
    if (!ou::coordinateProblem(scene).empty()) {
        return; // FormatError: nothing was done
    }
    if (scene.objects[0].isCloth() && input.size() % sizeof(double) >= 4) {
        // The thickness setter: a value the setter lets through is one the loader reads.
        const double thickness = std::ldexp(double(std::uint8_t(input.back())), int(input.size() % 40) - 20);
        if (ou::clothThicknessProblem(scene.objects[0].cloth(), thickness).empty()) {
            scene.objects[0].cloth().thickness = thickness;
        }
    }
    // save(), then load(): what saveScene lets through (its own read-back), the loader reads.
    std::string text;
    if (ou::saveProblem(scene, &text).empty()) {
        ou::SceneLoadOptions options;
        options.maxElements = 200'000;
        const ou::SceneLoadResult back = ou::parseScene(text, "python.ovu", options);
        if (!back.ok() && back.error.find("the scene has more than") == std::string::npos) {
            std::fprintf(stderr, "save() wrote what load() refuses: %s\n", back.error.c_str());
            std::abort();
        }
    }
    (void)ou::layers::ApparentLayers(scene);
    (void)ou::check::checkScene(scene);
    ou::exporters::ExportOptions exportOptions;
    std::string error;
    for (const char* format : {"pd", "gauss", "dt", "svg"}) {
        (void)ou::exporters::exportText(format, scene, exportOptions, error);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) {
        return 0;
    }
    const std::string_view input(reinterpret_cast<const char*>(data) + 2, size - 2);
    switch (data[0] % 4) {
    case 0: {
        ou::SceneLoadOptions options;
        options.maxElements = 200'000; // a fuzzer's input is small; its resampling must be too
        const ou::SceneLoadResult r = ou::parseScene(input, "fuzz.ovu", options);
        if (r.ok()) {
            (void)ou::serializeScene(*r.scene);
        }
        break;
    }
    case 1: {
        static const char* const formats[] = {"obj", "off", "ply"};
        (void)ou::importMeshText(input, formats[data[1] % 3], 200'000);
        break;
    }
    case 2: {
        static const ou::knot::KnotSource sources[] = {
            ou::knot::KnotSource::Pd, ou::knot::KnotSource::Dt, ou::knot::KnotSource::Gauss,
            ou::knot::KnotSource::Braid, ou::knot::KnotSource::Name};
        if (input.size() <= 4096) { // a code longer than that is no knot a person types
            (void)ou::knot::readKnot(sources[data[1] % 5], std::string(input));
        }
        break;
    }
    default:
        if (input.size() <= 3 * 24 * sizeof(double) + 8) {
            pythonView(data[1] % 3, input);
        }
        break;
    }
    return 0;
}

#ifndef OVERUNDER_FUZZING
// fuzz_regressions: every file in the folders given (tests/data/fuzz by default) through the target; a crash
// or a sanitizer report fails the test.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::filesystem::path> folders;
    for (int i = 1; i < argc; ++i) {
        folders.emplace_back(argv[i]);
    }
    if (folders.empty()) {
        folders.emplace_back(OVERUNDER_FUZZ_REGRESSIONS_DIR);
    }
    int inputs = 0;
    for (const auto& folder : folders) {
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            if (!entry.is_regular_file() || entry.path().filename() == "README.md") {
                continue;
            }
            std::ifstream in(entry.path(), std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            ++inputs;
        }
    }
    std::cout << inputs << " input(s) read without a crash\n";
    return inputs > 0 ? 0 : 1;
}
#endif

// overunder-cli draw: lay a new rope along a stroke, over what it crosses or under it, and settle it, as the
// app's Draw rope tool does (the same code, model/RopeSketch and drag/DrawRope).

#include "Cli.h"
#include "drag/DrawRope.h"
#include "io/Text.h"
#include "model/RopeSketch.h"

#include <cmath>
#include <iostream>
#include <sstream>

namespace ou::cli {
namespace {

int runDraw(const Args& args) {
    if (!oneSceneFile("draw", args)) {
        return BadInput;
    }
    const auto output = args.option("output");
    const auto strokeText = args.option("stroke");
    if (!requireOptions("draw", args, {"stroke", "output"})) {
        return BadInput;
    }
    std::string problem;
    const auto stroke = parseStroke(*strokeText, 2, problem);
    if (!stroke) {
        error("draw", "--stroke: " + problem);
        return BadInput;
    }
    LayRopeOptions options;
    options.under = args.flag("under");
    options.closed = args.flag("closed");
    if (!positiveOption("draw", args, "radius", options.radius, maxSceneCoordinate)) {
        return BadInput;
    }
    double length = 0.0;
    for (std::size_t i = 1; i < stroke->size(); ++i) {
        length += ((*stroke)[i] - (*stroke)[i - 1]).norm();
    }
    double timeLimit = defaultTimeLimitSeconds;
    if (!secondsOption("draw", args, "time-limit", timeLimit)) {
        return BadInput;
    }
    const auto deadline = physics::deadlineAfter(timeLimit);
    auto scene = loadOrReport("draw", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    // Refused before anything is made: the rope with what the scene holds already within the elements a
    // scene may have (a stroke 1e6 long made 4M spheres and ran on at 6.8 GB).
    double elements = length / (0.5 * options.radius);
    for (const SceneObject& o : scene->objects) {
        elements += double(o.pointCount()) + (o.isCloth() ? double(o.cloth().faces.size()) : 0.0);
    }
    if (!(elements <= double(SceneLoadOptions{}.maxElements))) {
        // As a number (2e+303 for a radius of 1e-300), never an integer cast that overflows.
        error("draw", "the rope would have " + formatNumber(std::round(length / (0.5 * options.radius))) +
                          " spheres, and with what the scene holds more than the " +
                          std::to_string(SceneLoadOptions{}.maxElements) +
                          " elements a scene may have: draw a shorter stroke or a thicker rope");
        return BadInput;
    }
    LayRopeResult result = layRope(*scene, *stroke, options);
    if (result.ropeId.empty()) {
        error("draw", "the stroke is too short for a rope of radius " + std::to_string(options.radius) +
                          " (it needs at least two radii)");
        return CannotDo;
    }
    if (options.closed && !result.scene.objects.back().rope().closed) {
        error("draw", "--closed: the stroke is too short to close into a loop of radius " +
                          formatNumber(options.radius) +
                          " (a loop needs room to bend round); nothing was written");
        return CannotDo;
    }
    drag::DrawnRopeSettle settled;
    if (!args.flag("no-settle")) {
        settled = drag::settleDrawnRope(result.scene, *scene, deadline);
        if (settled.settle.timedOut) {
            error("draw", "the rope took longer than " + formatNumber(timeLimit) +
                              " s to settle and was stopped after " + std::to_string(settled.settle.steps) +
                              " steps; nothing was written (a longer --time-limit)");
            return CannotDo;
        }
        if (!settled.problems.empty()) {
            error("draw", "the rope would not rest physically whole, so nothing was written: " +
                              settled.problems.front());
            return CannotDo;
        }
    }
    if (const int code = saveOrReport("draw", result.scene, *output); code != Success) {
        return code;
    }
    const Rope& rope = result.scene.objects.back().rope();
    if (args.flag("json")) {
        printJson({{"file", args.positional[0]},
                   {"output", *output},
                   {"object", result.ropeId},
                   {"closed", rope.closed},
                   {"spheres", rope.points.size()},
                   {"under", options.under},
                   {"settle_steps", settled.settle.steps},
                   {"settle_converged", settled.settle.converged}});
    } else {
        std::cout << result.ropeId << ": " << (rope.closed ? "closed" : "open") << " rope of "
                  << rope.points.size() << " spheres, " << (options.under ? "under" : "over")
                  << " what it crosses";
        if (!args.flag("no-settle")) {
            std::cout << ", settled in " << settled.settle.steps << " steps";
        }
        std::cout << "; wrote " << *output << "\n";
    }
    return Success;
}

const Registrar drawCommand{
    {"draw",
     "Lay a new rope along a stroke, over what it crosses (or under it), and settle it, as the app's Draw "
     "rope "
     "tool does.",
     "SCENE --stroke \"X,Y X,Y ...\" [--under] [--radius R] [--closed] [--no-settle] [--time-limit S] -o OUT "
     "[--json]",
     {{"stroke", true, "the stroke's points in the top view, spaces between them", "\"X,Y X,Y ...\""},
      {"under", false, "pass under what the stroke crosses, lifting it (default: over)"},
      {"radius", true, "sphere radius of the new rope (default 0.5)", "R"},
      {"closed", false,
       "close the rope into a loop (it closes by itself when the stroke ends near its start)"},
      {"no-settle", false, "lay the rope but do not run the simulation"},
      {"time-limit", true, "stop a settle that takes longer than this, writing nothing (default 60)",
       "SECONDS"},
      {"output", true, "the changed scene (also -o)", "OUT"},
      {"json", false, "print the new rope's id and size as JSON"}},
     runDraw}};

} // namespace
} // namespace ou::cli

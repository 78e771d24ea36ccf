// overunder-cli drag: a layer-aware drag of one fraction along a straight path, then settling.

#include "Cli.h"
#include "drag/LayerDrag.h"
#include "io/Text.h"
#include "report/JsonReports.h"

#include <cmath>
#include <iostream>
#include <sstream>

namespace ou::cli {
namespace {

std::string formatSeconds(double s) {
    std::ostringstream out;
    out << s << " s";
    return out.str();
}

int runDrag(const Args& args) {
    if (!oneSceneFile("drag", args)) {
        return BadInput;
    }
    const auto output = args.option("output");
    const auto id = args.option("object");
    const auto fraction = args.option("fraction");
    const auto to = args.option("to");
    if (!requireOptions("drag", args, {"object", "fraction", "to", "output"})) {
        return BadInput;
    }
    const auto target = parsePoint2(*to);
    if (!target) {
        error("drag", "--to needs X,Y (two finite numbers), not '" + *to + "'");
        return BadInput;
    }
    if (std::abs(target->x()) > maxSceneCoordinate || std::abs(target->y()) > maxSceneCoordinate) {
        error("drag", "--to " + *to + " lies beyond the " + std::to_string(int(maxSceneCoordinate)) +
                          " scene units a scene may span");
        return BadInput;
    }
    double timeLimit = defaultTimeLimitSeconds;
    if (!secondsOption("drag", args, "time-limit", timeLimit)) {
        return BadInput;
    }
    const auto index = parseWhole(*fraction);
    if (!index) {
        error("drag", "--fraction needs a whole number, not '" + *fraction + "'");
        return BadInput;
    }
    int steps = 0;
    if (const auto s = args.option("steps")) {
        const auto v = parseWhole(*s);
        if (!v || *v < 1 || *v > 1'000'000) {
            error("drag", "--steps needs a whole number from 1 to 1000000, not '" + *s + "'");
            return BadInput;
        }
        steps = static_cast<int>(*v);
    }
    auto scene = loadOrReport("drag", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    const auto object = objectOrReport("drag", *scene, *id, args.positional[0]);
    if (!object || !fractionInRange("drag", scene->objects[*object], *id, *index)) {
        return BadInput;
    }
    if (scene->objects[*object].isFixed()) {
        error("drag", "'" + *id + "' is a fixed " + fixtureKindName(scene->objects[*object].fixture().kind) +
                          ": the layer drag moves ropes and cloth round it, never it (in the app, Ctrl-drag "
                          "moves it as a whole)");
        return BadInput;
    }
    drag::LayerDragOptions options;
    options.mode = args.flag("under") ? drag::DragMode::Under : drag::DragMode::Over;
    options.intact = args.flag("intact");
    const drag::DragReport report = drag::dragAlong(
        *scene, static_cast<int>(*object), static_cast<int>(*index), *target, options, steps, timeLimit);
    if (report.cutShort) {
        const std::string when =
            report.dragSteps < report.plannedSteps
                ? "after " + std::to_string(report.dragSteps) + " of its " +
                      std::to_string(report.plannedSteps) + " steps"
                : "while the scene settled after its " + std::to_string(report.plannedSteps) + " steps";
        error("drag", "the drag took longer than " + formatSeconds(timeLimit) + " and was stopped " + when +
                          "; nothing was written (a shorter path, fewer --steps or a longer --time-limit)");
        return CannotDo;
    }
    if (!report.problems.empty()) {
        error("drag", "the drag failed and nothing was written: the result would not be physically whole (" +
                          report.problems.front() + ")");
        return CannotDo;
    }
    if (const int code = saveOrReport("drag", *scene, *output); code != Success) {
        return code;
    }
    if (args.flag("json")) {
        nlohmann::json j = report::dragJson(*scene, report, options.mode, options.intact);
        j["file"] = args.positional[0];
        j["output"] = *output;
        printJson(j);
    } else {
        std::cout << "dragged " << *id << " fraction " << *index << " in " << report.dragSteps << " steps ("
                  << (options.mode == drag::DragMode::Under ? "under" : "over") << "), then "
                  << (report.settle.converged ? "settled" : "reached the step limit") << " after "
                  << report.settle.steps << " steps; wrote " << *output << "\n";
    }
    return Success;
}

const Registrar dragCommand{
    {"drag",
     "Drag a fraction (sphere or vertex) along a straight path, passing over (or under) what it meets, then "
     "settle.",
     "SCENE --object ID --fraction K --to X,Y [--under] [--intact] [--steps N] [--time-limit S] -o OUT "
     "[--json]",
     {{"object", true, "id of the dragged object", "ID"},
      {"fraction", true, "sphere (rope) or vertex (cloth) index", "K"},
      {"to", true, "where the fraction goes, in the top view", "X,Y"},
      {"under", false, "pass under what it meets (default: over)"},
      {"intact", false, "move the whole object rigidly (default: the rest follows the fraction)"},
      {"steps", true, "drag steps (default: no step longer than a quarter radius or thickness)", "N"},
      {"time-limit", true, "stop a drag that takes longer than this, changing nothing (default 60)",
       "SECONDS"},
      {"output", true, "the result (also -o)", "OUT"},
      {"json", false, "print the drag and settle report as JSON"}},
     runDrag}};

} // namespace
} // namespace ou::cli

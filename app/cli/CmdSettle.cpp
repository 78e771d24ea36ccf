// overunder-cli settle: let the simulation bring a scene to rest.

#include "Cli.h"
#include "io/Text.h"
#include "physics/Simulator.h"
#include "report/JsonReports.h"

#include <cmath>
#include <iostream>

namespace ou::cli {
namespace {

int runSettle(const Args& args) {
    if (!oneSceneFile("settle", args)) {
        return BadInput;
    }
    const auto output = args.option("output");
    if (!output) {
        error("settle", "missing -o OUT (see --help)");
        return BadInput;
    }
    physics::SettleOptions options;
    if (const auto steps = args.option("max-steps")) {
        const auto v = parseNumber(*steps);
        if (!v || *v < 1 || *v > 1e7 || std::floor(*v) != *v) {
            error("settle", "--max-steps needs a whole number from 1 to 10000000, not '" + *steps + "'");
            return BadInput;
        }
        options.maxSteps = static_cast<int>(*v);
    }
    if (!positiveOption("settle", args, "tolerance", options.tolerance)) {
        return BadInput;
    }
    double timeLimit = defaultTimeLimitSeconds;
    if (!secondsOption("settle", args, "time-limit", timeLimit)) {
        return BadInput;
    }
    auto scene = loadOrReport("settle", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    options.deadline = physics::deadlineAfter(timeLimit);
    const physics::SettleReport report = physics::settle(*scene, options);
    if (report.timedOut) {
        error("settle", "the settle took longer than " + formatNumber(timeLimit) +
                            " s and was stopped after " + std::to_string(report.steps) +
                            " steps; nothing was written (a longer --time-limit)");
        return CannotDo;
    }
    if (const int code = saveOrReport("settle", *scene, *output); code != Success) {
        return code;
    }
    if (args.flag("json")) {
        nlohmann::json j = report::settleJson(report);
        j["file"] = args.positional[0];
        j["output"] = *output;
        printJson(j);
    } else {
        std::cout << (report.asleep      ? "already at rest (unchanged)"
                      : report.converged ? "settled"
                                         : "step limit reached")
                  << " after " << report.steps << " steps (final motion " << formatNumber(report.finalMotion)
                  << ", " << formatNumber(report.milliseconds) << " ms); wrote " << *output << "\n";
    }
    return Success;
}

const Registrar settleCommand{
    {"settle",
     "Run the simulation until the scene is at rest (or the step limit) and write the result.",
     "SCENE -o OUT [--max-steps N] [--tolerance X] [--time-limit S] [--json]",
     {{"output", true, "the settled scene (also -o)", "OUT"},
      {"max-steps", true, "step limit (default 2000)", "N"},
      {"tolerance", true, "rest when no point moves more than X times the smallest radius in a step (1e-3)",
       "X"},
      {"time-limit", true, "stop a settle that takes longer than this, writing nothing (default 60)",
       "SECONDS"},
      {"json", false, "print steps, convergence, final motion and time as JSON"}},
     runSettle}};

} // namespace
} // namespace ou::cli

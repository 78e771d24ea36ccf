// overunder-cli swap: the layer swap at a point (sections 3.1 and 4.1).

#include "Cli.h"
#include "report/JsonReports.h"
#include "swap/LayerSwap.h"

#include <iostream>

namespace ou::cli {
namespace {

int runSwap(const Args& args) {
    if (!oneSceneFile("swap", args)) {
        return BadInput;
    }
    const auto atText = args.option("at");
    if (!atText) {
        error("swap", "missing --at X,Y (the clicked point)");
        return BadInput;
    }
    const auto at = parsePoint2(*atText);
    if (!at) {
        error("swap", "--at: expected two numbers X,Y, got \"" + *atText + "\"");
        return BadInput;
    }
    const auto out = args.option("output");
    const bool json = args.flag("json");
    if (!out && !json) {
        error("swap", "missing -o OUT (where to write the result)");
        return BadInput;
    }
    swap::SwapOptions options;
    if (const auto solver = args.option("solver")) {
        if (*solver == "exact") {
            options.solver = swap::Solver::Exact;
        } else if (*solver == "exhaustive") {
            options.solver = swap::Solver::Exhaustive;
        } else {
            error("swap", "--solver: expected exact or exhaustive, got \"" + *solver + "\"");
            return BadInput;
        }
    }
    if (const auto k = args.option("alternative")) {
        try {
            std::size_t used = 0;
            options.alternative = std::stoi(*k, &used);
            if (used != k->size() || options.alternative < 0) {
                throw std::invalid_argument("k");
            }
        } catch (const std::exception&) {
            error("swap", "--alternative: expected a whole number >= 0, got \"" + *k + "\"");
            return BadInput;
        }
    }
    // --time-limit bounds the whole swap, its settle too (60 s by default); the search alone stops after 2 s
    // unless the limit is shorter.
    double timeLimit = defaultTimeLimitSeconds;
    if (!secondsOption("swap", args, "time-limit", timeLimit)) {
        return BadInput;
    }
    options.timeLimitSeconds = std::min(options.timeLimitSeconds, timeLimit);
    options.countCombinations = args.flag("count");
    options.settle = !args.flag("no-settle");
    auto scene = loadOrReport("swap", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    options.deadline = physics::deadlineAfter(timeLimit);
    const swap::SwapResult result = swap::layerSwap(*scene, *at, options);
    if (!result.ok) {
        error("swap", result.message);
        return CannotDo;
    }
    if (!result.message.empty()) {
        std::cerr << "overunder-cli swap: note: " << result.message << "\n";
    }
    if (out) {
        if (const int code = saveOrReport("swap", *scene, *out); code != Success) {
            return code;
        }
    }
    if (json) {
        printJson(report::swapJson(result, options.countCombinations));
    } else {
        std::cout << "swapped: " << result.flippedPairs << " pair(s) of layers reversed in " << result.regions
                  << " region(s), score " << result.score;
        if (options.countCombinations) {
            std::cout << ", " << result.validCombinations << " valid combination(s)";
        }
        std::cout << "\n";
    }
    return Success;
}

const Registrar swapCommand{
    {"swap",
     "Swap the two top layers at a point, with the least change elsewhere (the paper's layer swap).",
     "SCENE --at X,Y -o OUT [--solver exact|exhaustive] [--alternative K] [--count] [--json]",
     {{"at", true, "the clicked point, in scene units", "X,Y"},
      {"output", true, "write the changed scene here (also -o OUT)", "OUT"},
      {"solver", true, "exact (default) or exhaustive (the paper's enumeration)", "NAME"},
      {"alternative", true, "take the K-th next best result (0 = best); cycles after the last", "K"},
      {"count", false, "also count all valid combinations"},
      {"time-limit", true,
       "stop a swap (search and settle) that takes longer than this, changing nothing (default 60; the "
       "search alone stops after 2)",
       "SECONDS"},
      {"no-settle", false, "set depths but do not run the simulation"},
      {"json", false, "print one JSON object"}},
     runSwap}};

} // namespace
} // namespace ou::cli

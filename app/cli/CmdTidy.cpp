// overunder-cli tidy: a closed rope replaced by its knot's simplified diagram, as Edit ▸ Tidy Knot does (the
// same code, knot/Tidy).

#include "Cli.h"
#include "knot/Tidy.h"

#include <iostream>

namespace ou::cli {
namespace {

const char* minimalName(knot::KnotLayoutResult::Minimal minimal) {
    switch (minimal) {
    case knot::KnotLayoutResult::Minimal::Proved:
        return "proved";
    case knot::KnotLayoutResult::Minimal::Searched:
        return "searched";
    case knot::KnotLayoutResult::Minimal::NotKnown:
        return "not known";
    }
    return "not known";
}

int runTidy(const Args& args) {
    if (!oneSceneFile("tidy", args) || !requireOptions("tidy", args, {"output"})) {
        return BadInput;
    }
    double timeLimit = defaultTimeLimitSeconds;
    if (!secondsOption("tidy", args, "time-limit", timeLimit)) {
        return BadInput;
    }
    double search = 5.0;
    if (!secondsOption("tidy", args, "search", search)) {
        return BadInput;
    }
    auto scene = loadOrReport("tidy", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    knot::KnotLayoutOptions options;
    options.deadline = physics::deadlineAfter(timeLimit);
    options.searchSeconds = search;
    const knot::TidyResult tidy = knot::tidyRope(*scene, args.option("object"), options);
    if (!tidy.scene) {
        error("tidy", tidy.error + "; nothing was written");
        return CannotDo;
    }
    if (const int code = saveOrReport("tidy", *tidy.scene, *args.option("output")); code != Success) {
        return code;
    }
    const SceneObject* rope = tidy.scene->find(tidy.objectId);
    if (args.flag("json")) {
        printJson({{"file", args.positional[0]},
                   {"output", *args.option("output")},
                   {"object", tidy.objectId},
                   {"name", rope ? rope->name : std::string()},
                   {"knot", tidy.knot},
                   {"crossings", tidy.crossings},
                   {"minimal", minimalName(tidy.minimal)}});
    } else {
        std::cout << "tidied " << tidy.objectId << " into a diagram of " << tidy.crossings << " crossing(s) ("
                  << (tidy.knot.empty() ? std::string("not named") : tidy.knot) << "; fewest crossings "
                  << minimalName(tidy.minimal) << "); wrote " << *args.option("output") << "\n";
    }
    return Success;
}

const Registrar tidyCommand{
    {"tidy",
     "Replace a closed rope by its knot's simplified diagram, laid out as new lays one out, where it lay.",
     "SCENE [--object ID] [--search S] [--time-limit S] -o OUT [--json]",
     {{"object", true, "the closed rope to tidy (default: the scene's only closed rope)", "ID"},
      {"search", true,
       "the longest the exhaustive search for a smaller diagram runs, where the diagram is not known to be "
       "minimal (default 5)",
       "SECONDS"},
      {"time-limit", true, "stop a tidy that takes longer than this, changing nothing (default 60)",
       "SECONDS"},
      {"output", true, "the result (also -o)", "OUT"},
      {"json", false, "print the knot, its crossings and whether they are the fewest, as JSON"}},
     runTidy}};

} // namespace
} // namespace ou::cli

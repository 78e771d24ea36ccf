// overunder-cli pin: hold points of an object in place (or let them go), as a hand holds the standing part.

#include "Cli.h"

#include <iostream>
#include <sstream>

namespace ou::cli {
namespace {

/// "K" or "K1,K2,..." as whole numbers.
std::optional<std::vector<long long>> parseIndices(const std::string& text) {
    std::vector<long long> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto v = parseWhole(item);
        if (!v) {
            return std::nullopt;
        }
        out.push_back(*v);
    }
    if (out.empty() || text.back() == ',') {
        return std::nullopt;
    }
    return out;
}

int runPin(const Args& args) {
    if (!oneSceneFile("pin", args)) {
        return BadInput;
    }
    const auto output = args.option("output");
    const auto id = args.option("object");
    const auto fraction = args.option("fraction");
    if (!requireOptions("pin", args, {"object", "fraction", "output"})) {
        return BadInput;
    }
    const auto indices = parseIndices(*fraction);
    if (!indices) {
        error("pin", "--fraction needs a whole number or a list K1,K2,..., not '" + *fraction + "'");
        return BadInput;
    }
    auto scene = loadOrReport("pin", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    const auto object = objectOrReport("pin", *scene, *id, args.positional[0]);
    if (!object) {
        return BadInput;
    }
    SceneObject& o = scene->objects[*object];
    if (o.isFixed()) {
        // A fixture does not move: there is nothing to hold, and a pin on it would be a key the loader drops.
        error("pin",
              "'" + *id + "' is a fixed " + fixtureKindName(o.fixture().kind) +
                  ": it never moves, so it has no points to pin (pin the rope or cloth that lies on it)");
        return BadInput;
    }
    for (const long long k : *indices) {
        if (!fractionInRange("pin", o, *id, k)) {
            return BadInput;
        }
    }
    const bool off = args.flag("off");
    for (const long long k : *indices) {
        o.setPinned(int(k), !off);
    }
    if (const int code = saveOrReport("pin", *scene, *output); code != Success) {
        return code;
    }
    if (args.flag("json")) {
        printJson({{"file", args.positional[0]}, {"output", *output}, {"object", *id}, {"pinned", o.pinned}});
    } else {
        std::cout << *id << ": " << o.pinned.size() << " pinned point(s); wrote " << *output << "\n";
    }
    return Success;
}

const Registrar pinCommand{
    {"pin",
     "Hold points of an object in place (the simulation never moves them), or let them go with --off.",
     "SCENE --object ID --fraction K[,K...] [--off] -o OUT [--json]",
     {{"object", true, "id of the object", "ID"},
      {"fraction", true, "sphere (rope) or vertex (cloth) indices", "K[,K...]"},
      {"off", false, "let the points go instead"},
      {"output", true, "the changed scene (also -o)", "OUT"},
      {"json", false, "print the object's pinned points as JSON"}},
     runPin}};

} // namespace
} // namespace ou::cli

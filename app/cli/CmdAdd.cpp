// overunder-cli add: place a post, a rod (a rail) or a ring in the scene, as Insert ▸ Post, Rail and Ring do
// in the app.

#include "Cli.h"
#include "io/PlaceFixture.h"

#include <iostream>
#include <sstream>

namespace ou::cli {
namespace {

/// "X,Y,Z" as three finite numbers.
std::optional<Vec3> parsePoint3(const std::string& text) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto v = parseNumber(item);
        if (!v) {
            return std::nullopt;
        }
        values.push_back(*v);
    }
    if (values.size() != 3 || text.back() == ',') {
        return std::nullopt;
    }
    return Vec3(values[0], values[1], values[2]);
}

bool numberOption(const Args& args, const char* name, double& value) {
    const auto text = args.option(name);
    if (!text) {
        error("add", std::string("--") + name + " is required");
        return false;
    }
    const auto v = parseNumber(*text);
    if (!v) {
        error("add", std::string("--") + name + " needs a number, not '" + *text + "'");
        return false;
    }
    value = *v;
    return true;
}

bool pointOption(const Args& args, const char* name, Vec3& point) {
    const auto text = args.option(name);
    const auto p = text ? parsePoint3(*text) : std::nullopt;
    if (!p) {
        error("add",
              std::string("--") + name + " needs X,Y,Z (three numbers), not '" + text.value_or("") + "'");
        return false;
    }
    point = *p;
    return true;
}

/// The fixture the options describe, or nothing (the error printed).
std::optional<Fixture> fixtureFrom(const Args& args) {
    const int kinds =
        int(bool(args.option("post"))) + int(bool(args.option("rod"))) + int(bool(args.option("ring")));
    if (kinds != 1) {
        error("add", "give exactly one of --post X,Y, --rod X1,Y1,Z1:X2,Y2,Z2 and --ring X,Y,Z");
        return std::nullopt;
    }
    Fixture f;
    if (const auto post = args.option("post")) {
        const auto c = parsePoint2(*post);
        if (!c) {
            error("add", "--post needs X,Y (two numbers), not '" + *post + "'");
            return std::nullopt;
        }
        f.kind = FixtureKind::Post;
        f.points = {Vec3(c->x(), c->y(), 0.0)};
        if (!numberOption(args, "radius", f.radius) || !numberOption(args, "height", f.height)) {
            return std::nullopt;
        }
    } else if (const auto rod = args.option("rod")) {
        const auto colon = rod->find(':');
        const auto a = colon == std::string::npos ? std::nullopt : parsePoint3(rod->substr(0, colon));
        const auto b = colon == std::string::npos ? std::nullopt : parsePoint3(rod->substr(colon + 1));
        if (!a || !b) {
            error("add", "--rod needs X1,Y1,Z1:X2,Y2,Z2 (its two ends), not '" + *rod + "'");
            return std::nullopt;
        }
        f.kind = FixtureKind::Rod;
        f.points = {*a, *b};
        if (!numberOption(args, "radius", f.radius)) {
            return std::nullopt;
        }
    } else {
        f.kind = FixtureKind::Ring;
        f.points.resize(1);
        if (!pointOption(args, "ring", f.points[0]) || !pointOption(args, "normal", f.normal) ||
            !numberOption(args, "radius", f.radius) || !numberOption(args, "tube", f.tube)) {
            return std::nullopt;
        }
    }
    return f;
}

int runAdd(const Args& args) {
    if (!oneSceneFile("add", args) || !requireOptions("add", args, {"output"})) {
        return BadInput;
    }
    const std::string output = *args.option("output");
    const auto fixture = fixtureFrom(args);
    if (!fixture) {
        return BadInput;
    }
    auto scene = loadOrReport("add", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    const PlacedFixture placed = placeFixture(*scene, *fixture, args.option("id"), args.option("name"));
    if (placed.id.empty()) {
        error("add", placed.error + (placed.passesThrough ? "; nothing was written" : ""));
        return placed.passesThrough ? CannotDo : BadInput;
    }
    if (const int code = saveOrReport("add", *scene, output); code != Success) {
        return code;
    }
    const char* kind = fixtureKindName(fixture->kind);
    if (args.flag("json")) {
        printJson({{"file", args.positional[0]}, {"output", output}, {"id", placed.id}, {"kind", kind}});
    } else {
        std::cout << "added " << kind << " " << placed.id << "; wrote " << output << "\n";
    }
    return Success;
}

const Registrar addCommand{
    {"add",
     "Place a post, a rod (a rail or bar) or a ring in the scene.",
     "SCENE (--post X,Y --radius R --height H | --rod X1,Y1,Z1:X2,Y2,Z2 --radius R | --ring X,Y,Z "
     "--normal NX,NY,NZ --radius R --tube T) [--id ID] [--name NAME] -o OUT [--json]",
     {{"post", true, "a post standing on the ground at this point", "X,Y"},
      {"rod", true, "a rod between these two points (the centres of its rounded ends)", "X1,Y1,Z1:X2,Y2,Z2"},
      {"ring", true, "a ring centred here", "X,Y,Z"},
      {"normal", true, "the ring's axis", "NX,NY,NZ"},
      {"radius", true, "a post's or rod's radius; a ring's, from its centre to its tube's centre", "R"},
      {"height", true, "how high the post stands", "H"},
      {"tube", true, "the ring's tube radius (smaller than --radius)", "T"},
      {"id", true, "the new object's id (default: post-1, rod-1, ring-1, ...)", "ID"},
      {"name", true, "its display name (default: its id)", "NAME"},
      {"output", true, "the result (also -o)", "OUT"},
      {"json", false, "print the new object's id as JSON"}},
     runAdd}};

} // namespace
} // namespace ou::cli

// overunder-cli check: is the scene physically whole? (interpenetration, sharp bends, crossing cloth,
// stretch)

#include "Cli.h"
#include "check/SceneCheck.h"
#include "report/JsonReports.h"

#include <algorithm>
#include <iostream>

namespace ou::cli {
namespace {

int runCheck(const Args& args) {
    if (!oneSceneFile("check", args)) {
        return BadInput;
    }
    check::CheckOptions options;
    const auto limit = [&](const char* name, double& value, double low, double high) {
        const auto text = args.option(name);
        if (!text) {
            return true;
        }
        const auto v = parseNumber(*text);
        if (!v || *v < low || *v > high) {
            error("check", std::string("--") + name + " needs a number from " + std::to_string(low) + " to " +
                               std::to_string(high) + ", not '" + *text + "'");
            return false;
        }
        value = *v;
        return true;
    };
    if (!limit("max-kr", options.maxCurvature, 0.0, 100.0) ||
        !limit("max-stretch", options.maxStretch, 0.0, 10.0) ||
        !limit("tolerance", options.penetrationTolerance, 0.0, 1.0)) {
        return BadInput;
    }
    const auto scene = loadOrReport("check", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    std::optional<Scene> rest;
    if (const auto restFile = args.option("rest")) {
        rest = loadOrReport("check", *restFile);
        if (!rest) {
            return BadInput;
        }
        if (const std::string differs = check::sameShape(*scene, *rest); !differs.empty()) {
            error("check", *restFile + ": not the rest scene of " + args.positional[0] + ": " + differs);
            return BadInput;
        }
    }
    const check::CheckReport report = check::checkScene(*scene, options, rest ? &*rest : nullptr);
    if (args.flag("json")) {
        nlohmann::json j = report::checkJson(*scene, report);
        j["file"] = args.positional[0];
        printJson(j);
    } else {
        std::cout << args.positional[0] << ": " << (report.whole() ? "whole" : "not whole") << "\n";
        for (const check::RopeReport& r : report.ropes) {
            std::cout << "  " << scene->objects[std::size_t(r.object)].id << ": largest k·r "
                      << r.largestCurvature;
            if (r.at >= 0) {
                std::cout << " at sphere " << r.at;
            }
            if (r.stretch) {
                std::cout << ", stretch " << 100.0 * *r.stretch << "%";
            }
            std::cout << "\n";
        }
        for (const check::ClothReport& c : report.cloths) {
            std::cout << "  " << scene->objects[std::size_t(c.object)].id << ": cloth";
            if (c.stretch) {
                std::cout << ", stretch " << 100.0 * *c.stretch << "%";
            }
            std::cout << "\n";
        }
        std::cout << "  " << report.spherePairs.size() << " interpenetrating sphere pair(s), "
                  << report.sphereFaces.size() << " sphere(s) in cloth, " << report.facePairs.size()
                  << " crossing face pair(s)";
        if (std::any_of(scene->objects.begin(), scene->objects.end(),
                        [](const SceneObject& o) { return o.isFixed(); })) {
            std::cout << ", " << report.inFixtures.size() << " inside a fixed object";
        }
        std::cout << "\n";
        for (const std::string& p : report.problems(*scene)) {
            std::cout << "  - " << p << "\n";
        }
    }
    return report.whole() ? Success : CannotDo;
}

const Registrar checkCommand{
    {"check",
     "Check that the scene is physically whole: no interpenetrating spheres, no rope bent sharper than k·r "
     "0.6, "
     "no cloth faces passing through each other or rope inside cloth, and (with --rest) nothing stretched "
     "more "
     "than 4%. Exit status 0 when whole, 1 when not.",
     "SCENE [--rest REST] [--json] [--max-kr X] [--max-stretch X] [--tolerance X]",
     {{"rest", true, "measure each object's stretch against this scene (same objects)", "REST"},
      {"json", false, "print the whole report as JSON"},
      {"max-kr", true, "largest bend allowed, as k·r (default 0.6)", "X"},
      {"max-stretch", true, "largest stretch allowed, as a fraction (default 0.04)", "X"},
      {"tolerance", true, "interpenetration below this fraction of the contact distance is contact (0.02)",
       "X"}},
     runCheck}};

} // namespace
} // namespace ou::cli

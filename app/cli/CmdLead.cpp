// overunder-cli lead: lead a rope's end along a path, laying rope where it goes and passing over (or under)
// what it meets, as the app's Lead tool does (the same code, drag/Lead), then settle.

#include "Cli.h"
#include "drag/Lead.h"
#include "report/JsonReports.h"

#include <iostream>
#include <sstream>

namespace ou::cli {
namespace {

/// "K" or "K1,K2,..." as crossing numbers from 1.
std::optional<std::set<int>> parseCrossingNumbers(const std::string& text) {
    std::set<int> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto v = parseWhole(item);
        if (!v || *v < 1 || *v > 1'000'000) {
            return std::nullopt;
        }
        out.insert(int(*v));
    }
    if (out.empty() || text.back() == ',') {
        return std::nullopt;
    }
    return out;
}

std::string lengthText(double length) {
    std::ostringstream out;
    out.precision(3);
    out << length;
    return out.str();
}

/// What the options ask of a lead, each checked.
struct LeadRequest {
    std::string id, end, output;
    std::vector<Vec2> path; ///< the waypoints the end goes through, in the top view
    std::set<int> under;    ///< the crossings, from 1, that go under
    bool allUnder = false;
    double timeLimit = defaultTimeLimitSeconds;
};

/// The lead the options ask for, or nothing (the error printed).
std::optional<LeadRequest> leadRequest(const Args& args) {
    if (!oneSceneFile("lead", args)) {
        return std::nullopt;
    }
    if (!requireOptions("lead", args, {"object", "end", "path", "output"})) {
        return std::nullopt;
    }
    LeadRequest request;
    request.id = *args.option("object");
    request.end = *args.option("end");
    request.output = *args.option("output");
    if (request.end != "first" && request.end != "last") {
        error("lead", "--end is first or last, not '" + request.end + "'");
        return std::nullopt;
    }
    std::string problem;
    const auto stroke = parseStroke(*args.option("path"), 1, problem);
    if (!stroke) {
        error("lead", "--path: " + problem);
        return std::nullopt;
    }
    for (const Vec3& p : *stroke) {
        request.path.emplace_back(p.x(), p.y());
    }
    if (const auto u = args.option("under"); u && *u == "all") {
        request.allUnder = true;
    } else if (u) {
        const auto numbers = parseCrossingNumbers(*u);
        if (!numbers) {
            error("lead", "--under needs crossing numbers from 1, K or K1,K2,..., or all, not '" + *u + "'");
            return std::nullopt;
        }
        request.under = *numbers;
    }
    if (!secondsOption("lead", args, "time-limit", request.timeLimit)) {
        return std::nullopt;
    }
    return request;
}

/// Whether the object has an end to lead: an open rope of three spheres or more (otherwise the error
/// printed).
bool canLead(const SceneObject& o, const std::string& id) {
    if (!o.isRope() || o.rope().closed) {
        error("lead", "'" + id + "' is " +
                          (o.isRope() ? std::string("a closed rope: it has no end to lead")
                                      : std::string("not a rope: only a rope's end is led")));
        return false;
    }
    if (o.rope().points.size() < 3) {
        error("lead", "'" + id + "' is too short to lead (fewer than three spheres)");
        return false;
    }
    return true;
}

/// Whether the lead's result may be written: the rope lasted the path, the settle ended in time, the result
/// is physically whole and the end made every crossing --under names (otherwise the error printed).
bool leadSucceeded(const drag::LeadReport& report, const LeadRequest& request) {
    if (report.ranOut) {
        error("lead", "the rope is too short for the path: the end laid " + lengthText(report.laidLength) +
                          " scene units and the standing part had no more to give (it stops at its first "
                          "pinned point or where it crosses something); nothing was written");
        return false;
    }
    if (report.settle.timedOut) {
        error("lead", "the settle after the lead took longer than " + lengthText(request.timeLimit) +
                          " s and was stopped; nothing was written (a longer --time-limit)");
        return false;
    }
    if (!report.problems.empty()) {
        error("lead", "the lead failed and nothing was written: the result would not be physically whole (" +
                          report.problems.front() + ")");
        return false;
    }
    for (const int k : request.under) {
        if (k > int(report.crossings.size())) {
            error("lead", "--under names crossing " + std::to_string(k) + " but the end made only " +
                              std::to_string(report.crossings.size()) + "; nothing was written");
            return false;
        }
    }
    return true;
}

/// What the lead did, as JSON with --json, otherwise a sentence.
void printLead(const Args& args, const LeadRequest& request, const drag::LeadReport& report) {
    if (args.flag("json")) {
        nlohmann::json j = report::leadJson(report);
        j["file"] = args.positional[0];
        j["output"] = request.output;
        j["object"] = request.id;
        j["end"] = request.end;
        printJson(j);
        return;
    }
    int unders = 0;
    for (const drag::LeadCrossing& c : report.crossings) {
        unders += c.under ? 1 : 0;
    }
    std::cout << "led the " << request.end << " end of " << request.id << " " << lengthText(report.laidLength)
              << " scene units, making " << report.crossings.size() << " crossing(s) ("
              << report.crossings.size() - std::size_t(unders) << " over, " << unders << " under), then "
              << (report.settle.converged ? "settled" : "reached the step limit") << " after "
              << report.settle.steps << " steps; wrote " << request.output << "\n";
}

int runLead(const Args& args) {
    const auto request = leadRequest(args);
    if (!request) {
        return BadInput;
    }
    auto scene = loadOrReport("lead", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    const auto object = objectOrReport("lead", *scene, request->id, args.positional[0]);
    if (!object) {
        return BadInput;
    }
    if (!canLead(scene->objects[*object], request->id)) {
        return BadInput;
    }
    const drag::RopeEnd end = request->end == "first" ? drag::RopeEnd::First : drag::RopeEnd::Last;
    const drag::LeadReport report = drag::leadAlong(
        *scene, int(*object), end, request->path, request->under, physics::deadlineAfter(request->timeLimit),
        request->allUnder ? drag::DragMode::Under : drag::DragMode::Over);
    if (!leadSucceeded(report, *request)) {
        return CannotDo;
    }
    if (const int code = saveOrReport("lead", *scene, request->output); code != Success) {
        return code;
    }
    printLead(args, *request, report);
    return Success;
}

const Registrar leadCommand{
    {"lead",
     "Lead a rope's end along a path: the rope lies where the end has been, passing over what it meets (or "
     "under the crossings named), then settle.",
     "SCENE --object ID --end first|last --path \"X,Y X,Y ...\" [--under K[,K...]|all] [--time-limit S] -o "
     "OUT "
     "[--json]",
     {{"object", true, "id of the rope", "ID"},
      {"end", true, "which end is led: first or last", "first|last"},
      {"path", true, "waypoints the end goes through in the top view, spaces between them",
       "\"X,Y X,Y ...\""},
      {"under", true,
       "the crossings (counted along the path from 1) that go under, or all of them; the rest go over",
       "K[,K...]|all"},
      {"time-limit", true, "stop a settle that takes longer than this, changing nothing (default 60)",
       "SECONDS"},
      {"output", true, "the result (also -o)", "OUT"},
      {"json", false, "print the crossings made and the settle as JSON"}},
     runLead}};

} // namespace
} // namespace ou::cli

// overunder-cli identify: which knot or link the ropes of a scene form.

#include "Cli.h"
#include "knot/Identify.h"
#include "report/JsonReports.h"

#include <iostream>

namespace ou::cli {
namespace {

int runIdentify(const Args& args) {
    if (!oneSceneFile("identify", args)) {
        return BadInput;
    }
    const auto scene = loadOrReport("identify", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    knot::IdentifyOptions options;
    if (args.flag("each-rope")) {
        options.diagram.closure = knot::Closure::EachRope;
    }
    options.useCensus = !args.flag("no-census");
    const auto convention = conventionOption("identify", args);
    if (!convention) {
        return BadInput;
    }
    const knot::KnotIdentification id = knot::inConvention(knot::identify(*scene, options), *convention);
    for (const std::string& w : id.warnings) {
        std::cerr << "warning: " << args.positional[0] << ": " << w << std::endl;
    }
    if (args.flag("json")) {
        printJson(report::identifyJson(id));
        return Success;
    }
    std::cout << id.summary() << "\n";
    std::cout << "  components " << id.components << ", crossings " << id.crossings << " ("
              << id.simplifiedCrossings << " after simplification), writhe " << id.writhe << "\n";
    if (!id.jones.empty()) {
        std::cout << "  Jones   " << id.jones << "\n  HOMFLY  " << id.homfly << "\n";
    }
    for (const knot::FixtureLinking& l : id.fixtureLinking) {
        std::string ropes;
        for (const std::string& r : l.ropes) {
            ropes += (ropes.empty() ? "" : ", ") + r;
        }
        std::cout << "  " << ropes << " round " << l.fixture << ": linking number " << l.value << "\n";
    }
    if (!id.note.empty()) {
        std::cout << "  " << id.note << "\n";
    }
    return Success;
}

const Registrar identify{
    {"identify",
     "Name the knot or link of a scene's ropes (open ropes are closed outside the picture).",
     "SCENE [--json] [--each-rope] [--no-census] [--convention knotatlas|knotinfo]",
     {{"json", false, "print one JSON object instead of text"},
      {"convention", true,
       "which mirror image a name means: knotatlas (default; 3_1 is the left-handed trefoil) or knotinfo",
       "NAME"},
      {"each-rope", false, "close every open rope by itself (one component per rope)"},
      {"no-census", false, "do not search Regina's census of 11 to 14 crossings"}},
     runIdentify}};

} // namespace
} // namespace ou::cli

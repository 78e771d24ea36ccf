// overunder-cli info: what a scene holds.

#include "Cli.h"
#include "io/Text.h"
#include "report/JsonReports.h"

#include <iostream>

namespace ou::cli {

namespace {

std::string point(const Vec3& p, int coordinates = 3) {
    std::string s = std::string("(") + formatNumber(p.x()) + ", " + formatNumber(p.y());
    if (coordinates == 3) {
        s += ", " + formatNumber(p.z());
    }
    return s + ")";
}

/// "radius 1 at (0, 0), 8 high", "radius 0.8 from (0, -8, 3) to (0, 8, 3)", "radius 3, tube 0.4, at ...".
std::string fixtureSummary(const Fixture& f) {
    switch (f.kind) {
    case FixtureKind::Post:
        return "radius " + formatNumber(f.radius) + " at " + point(f.points[0], 2) + ", " +
               formatNumber(f.height) + " high";
    case FixtureKind::Rod:
        return "radius " + formatNumber(f.radius) + " from " + point(f.points[0]) + " to " +
               point(f.points[1]);
    case FixtureKind::Ring:
        return "radius " + formatNumber(f.radius) + ", tube " + formatNumber(f.tube) + ", centre " +
               point(f.points[0]) + ", normal " + point(f.normal);
    }
    return {};
}

} // namespace
namespace {

int runInfo(const Args& args) {
    if (!oneSceneFile("info", args)) {
        return BadInput;
    }
    const std::string file = args.positional[0];
    const auto scene = loadOrReport("info", file);
    if (!scene) {
        return BadInput;
    }
    if (args.flag("json")) {
        nlohmann::json j = report::infoJson(*scene);
        j["file"] = file;
        printJson(j);
        return Success;
    }
    std::cout << file << ": " << scene->objects.size() << " object(s)\n";
    for (const SceneObject& o : scene->objects) {
        const Bounds b = objectBounds(o);
        std::cout << "  " << o.id << (o.name != o.id ? " \"" + o.name + "\"" : "") << "  "
                  << (o.isRope()    ? "rope"
                      : o.isCloth() ? "cloth"
                                    : fixtureKindName(o.fixture().kind))
                  << ", ";
        if (o.isFixed()) {
            std::cout << "fixed, " << fixtureSummary(o.fixture());
        } else if (o.isRope()) {
            std::cout << o.rope().points.size() << " spheres of radius " << formatNumber(o.rope().radius)
                      << (o.rope().closed ? ", closed" : ", open") << ", length "
                      << formatNumber(o.rope().length());
        } else {
            std::cout << o.cloth().vertices.size() << " vertices, " << o.cloth().faces.size()
                      << " faces, thickness " << formatNumber(o.cloth().thickness);
        }
        std::cout << (o.visible ? "" : ", hidden") << (o.active ? "" : ", inactive");
        if (!o.pinned.empty()) {
            std::cout << ", " << o.pinned.size() << " pinned";
        }
        std::cout << "\n";
        std::cout << "      bounds (" << formatNumber(b.min.x()) << ", " << formatNumber(b.min.y()) << ", "
                  << formatNumber(b.min.z()) << ") to (" << formatNumber(b.max.x()) << ", "
                  << formatNumber(b.max.y()) << ", " << formatNumber(b.max.z()) << ")\n";
    }
    return Success;
}

const Registrar info{{"info",
                      "Describe the objects of a scene: id, kind, spheres or vertices and faces, bounds.",
                      "SCENE [--json]",
                      {{"json", false, "print one JSON object instead of text"}},
                      runInfo}};

} // namespace
} // namespace ou::cli

// Argument checks shared by the subcommands: one wording of each message for every command that takes the
// option.

#include "Cli.h"

#include <cmath>
#include <sstream>

namespace ou::cli {

bool oneSceneFile(const std::string& command, const Args& args) {
    if (args.positional.size() != 1) {
        error(command, "expected one scene file (see --help)");
        return false;
    }
    return true;
}

bool requireOptions(const std::string& command, const Args& args, std::initializer_list<const char*> names) {
    std::string list;
    bool missing = false;
    std::size_t i = 0;
    for (const char* name : names) {
        missing = missing || !args.option(name);
        const std::string spelled = std::string(name) == "output" ? "-o" : std::string("--") + name;
        list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + spelled;
        ++i;
    }
    if (missing) {
        error(command, list + " are required (see --help)");
        return false;
    }
    return true;
}

std::optional<std::size_t> objectOrReport(const std::string& command, const Scene& scene,
                                          const std::string& id, const std::string& file) {
    const auto index = scene.indexOf(id);
    if (!index) {
        error(command, "no object with id '" + id + "' in " + file);
    }
    return index;
}

bool fractionInRange(const std::string& command, const SceneObject& object, const std::string& id,
                     long long k) {
    const std::size_t points = object.pointCount();
    if (k < 0 || static_cast<std::size_t>(k) >= points) {
        error(command, "object '" + id + "' has " + std::to_string(points) + " " +
                           (object.isRope()    ? "spheres"
                            : object.isCloth() ? "vertices"
                                               : "placing points") +
                           "; --fraction " + std::to_string(k) + " is out of range");
        return false;
    }
    return true;
}

bool secondsOption(const std::string& command, const Args& args, const char* name, double& seconds) {
    const auto text = args.option(name);
    if (!text) {
        return true;
    }
    const double v = parseNumber(*text).value_or(-1.0);
    if (!(v > 0)) {
        error(command,
              std::string("--") + name + ": expected a positive number of seconds, got \"" + *text + "\"");
        return false;
    }
    seconds = v;
    return true;
}

bool positiveOption(const std::string& command, const Args& args, const char* name, double& value,
                    double max) {
    const auto text = args.option(name);
    if (!text) {
        return true;
    }
    const auto v = parseNumber(*text);
    if (!v || !(*v > 0) || *v > max) {
        error(command, std::string("--") + name + " needs a positive number, not '" + *text + "'");
        return false;
    }
    value = *v;
    return true;
}

std::optional<knot::NameConvention> conventionOption(const std::string& command, const Args& args) {
    const std::string name = args.option("convention").value_or("knotatlas");
    const auto convention = knot::nameConventionNamed(name);
    if (!convention) {
        error(command, "--convention is knotatlas or knotinfo, not '" + name + "'");
    }
    return convention;
}

std::optional<std::vector<Vec3>> parseStroke(const std::string& text, std::size_t minPoints,
                                             std::string& problem) {
    std::vector<Vec3> points;
    std::stringstream in(text);
    std::string item;
    while (in >> item) {
        const auto p = parsePoint2(item);
        if (!p) {
            problem = "point " + std::to_string(points.size() + 1) + " '" + item + "' is not X,Y";
            return std::nullopt;
        }
        if (std::abs(p->x()) > maxSceneCoordinate || std::abs(p->y()) > maxSceneCoordinate) {
            problem = "point " + std::to_string(points.size() + 1) + " '" + item + "' lies beyond " +
                      std::to_string(int(maxSceneCoordinate)) + " scene units";
            return std::nullopt;
        }
        points.emplace_back(p->x(), p->y(), 0.0);
    }
    if (points.size() < minPoints) {
        const char* const words[] = {"no", "one point", "two points", "three points"};
        problem = "needs at least " +
                  (minPoints < 4 ? std::string(words[minPoints]) : std::to_string(minPoints) + " points") +
                  " \"X,Y X,Y ...\"";
        return std::nullopt;
    }
    return points;
}

} // namespace ou::cli

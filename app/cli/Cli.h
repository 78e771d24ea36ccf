#pragma once

// overunder-cli: subcommands register themselves here; main() dispatches.
// Exit codes: 0 success, 1 the operation cannot be done, 2 bad input (arguments or files).

#include "io/SceneFormat.h"
#include "knot/Identify.h"

#include <QtGui/QGuiApplication>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ou::cli {

enum Exit : int { Success = 0, CannotDo = 1, BadInput = 2 };

/// Parsed arguments of one subcommand: positionals, `--name value` options and `--flag` switches.
class Args {
public:
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::vector<std::string> flags;

    bool flag(const std::string& name) const;
    std::optional<std::string> option(const std::string& name) const;
};

struct OptionSpec {
    std::string name; ///< without the leading "--"
    bool takesValue = false;
    std::string help;
    std::string valueName = "VALUE";
};

struct Command {
    std::string name;
    std::string summary;
    std::string usage; ///< after "overunder-cli NAME "
    std::vector<OptionSpec> options;
    std::function<int(const Args&)> run;
};

/// Register a subcommand (at static initialisation time).
struct Registrar {
    explicit Registrar(Command command);
};

const std::map<std::string, Command>& commands();

/// The usage text of a command, for --help and for argument errors.
std::string helpText(const Command& command);

/// Print an error to stderr as "overunder-cli NAME: message".
void error(const std::string& command, const std::string& message);

/// Load the scene or print the loader's message; warnings go to stderr.
std::optional<Scene> loadOrReport(const std::string& command, const std::string& file);

/// Parse "X,Y" into two finite numbers.
std::optional<Vec2> parsePoint2(const std::string& text);

/// A finite number written out in full ("0.6", "1e-3"; not "0.6x" or "inf").
std::optional<double> parseNumber(const std::string& text);

/// A whole number written out in full ("12", "-3"; not "12x" or "1.5").
std::optional<long long> parseWhole(const std::string& text);

/// Print one JSON object on stdout.
void printJson(const nlohmann::json& value);

/// Save or report the error; returns the exit code.
int saveOrReport(const std::string& command, const Scene& scene, const std::string& file);

// Checks that several commands make of their arguments (Checks.cpp). Each prints the error as error() does
// and returns false (or nullopt) when the argument does not fit; the caller then exits with BadInput.

/// Exactly one positional argument, the scene file.
bool oneSceneFile(const std::string& command, const Args& args);

/// All the options given ("output" stands for -o); otherwise "--a, --b and -o are required".
bool requireOptions(const std::string& command, const Args& args, std::initializer_list<const char*> names);

/// The index of the object with this id in the scene read from `file`.
std::optional<std::size_t> objectOrReport(const std::string& command, const Scene& scene,
                                          const std::string& id, const std::string& file);

/// Whether `k` is a sphere (rope) or vertex (cloth) of the object, given as --fraction.
bool fractionInRange(const std::string& command, const SceneObject& object, const std::string& id,
                     long long k);

/// "X,Y X,Y ..." (spaces between the points, a comma inside each) as ground points (z = 0), at least
/// `minPoints` of them, each within the span a scene may have (draw --stroke, lead --path).
std::optional<std::vector<Vec3>> parseStroke(const std::string& text, std::size_t minPoints,
                                             std::string& problem);

/// The --time-limit of a long operation (new, settle, swap, drag, draw) when none is given, in seconds: it
/// bounds all the operation does, its settle too.
inline constexpr double defaultTimeLimitSeconds = 60.0;

/// `--name SECONDS`, a positive number, into `seconds` when given (--time-limit).
bool secondsOption(const std::string& command, const Args& args, const char* name, double& seconds);

/// `--name X`, a positive number at most `max`, into `value` when given (--radius, --tolerance).
bool positiveOption(const std::string& command, const Args& args, const char* name, double& value,
                    double max = std::numeric_limits<double>::infinity());

/// `--convention knotatlas|knotinfo`; the Knot Atlas's when not given.
std::optional<knot::NameConvention> conventionOption(const std::string& command, const Args& args);

} // namespace ou::cli

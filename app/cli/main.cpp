// overunder-cli: everything a user can do in the app, from the command line.

#include "Cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace ou::cli {

bool Args::flag(const std::string& name) const {
    return std::find(flags.begin(), flags.end(), name) != flags.end();
}

std::optional<std::string> Args::option(const std::string& name) const {
    const auto it = options.find(name);
    if (it == options.end()) {
        return std::nullopt;
    }
    return it->second;
}

namespace {
std::map<std::string, Command>& registry() {
    static std::map<std::string, Command> r;
    return r;
}
} // namespace

Registrar::Registrar(Command command) {
    std::string name = command.name;
    registry().emplace(std::move(name), std::move(command));
}

const std::map<std::string, Command>& commands() {
    return registry();
}

std::string helpText(const Command& command) {
    std::string text =
        "Usage: overunder-cli " + command.name + " " + command.usage + "\n\n" + command.summary + "\n";
    if (!command.options.empty()) {
        text += "\nOptions:\n";
        for (const OptionSpec& o : command.options) {
            std::string left = "  --" + o.name + (o.takesValue ? " " + o.valueName : "");
            left.resize(std::max<std::size_t>(left.size() + 2, 26), ' ');
            text += left + o.help + "\n";
        }
    }
    text += "  --help                  show this help\n";
    return text;
}

void error(const std::string& command, const std::string& message) {
    std::cerr << "overunder-cli" << (command.empty() ? "" : " " + command) << ": " << message << std::endl;
}

std::optional<Scene> loadOrReport(const std::string& command, const std::string& file) {
    SceneLoadResult result = loadScene(file);
    for (const std::string& warning : result.warnings) {
        std::cerr << "warning: " << warning << std::endl;
    }
    if (!result.ok()) {
        error(command, result.error);
        return std::nullopt;
    }
    return std::move(result.scene);
}

std::optional<Vec2> parsePoint2(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) {
        return std::nullopt;
    }
    try {
        std::size_t used = 0;
        const std::string xs = text.substr(0, comma), ys = text.substr(comma + 1);
        const double x = std::stod(xs, &used);
        if (used != xs.size()) {
            return std::nullopt;
        }
        const double y = std::stod(ys, &used);
        if (used != ys.size() || !std::isfinite(x) || !std::isfinite(y)) {
            return std::nullopt;
        }
        return Vec2(x, y);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

std::optional<double> parseNumber(const std::string& text) {
    // Decimal only: std::stod also reads hexadecimal (0x10 as 16), which the whole-number options refuse.
    if (text.find_first_of("xX") != std::string::npos) {
        return std::nullopt;
    }
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) {
            return std::nullopt;
        }
        return v;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

std::optional<long long> parseWhole(const std::string& text) {
    try {
        std::size_t used = 0;
        const long long v = std::stoll(text, &used);
        if (used != text.size()) {
            return std::nullopt;
        }
        return v;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void printJson(const nlohmann::json& value) {
    std::cout << value.dump(2) << std::endl;
}

int saveOrReport(const std::string& command, const Scene& scene, const std::string& file) {
    const std::string message = saveScene(scene, file);
    if (!message.empty()) {
        error(command, message);
        return CannotDo;
    }
    return Success;
}

namespace {

void printOverview() {
    std::cout << "Usage: overunder-cli COMMAND [ARGS...]\n\nDesign knots, ropes and cloth from one top-down "
                 "view.\n\n"
                 "Commands:\n";
    for (const auto& [name, command] : commands()) {
        std::string left = "  " + name;
        left.resize(std::max<std::size_t>(left.size() + 2, 14), ' ');
        // The first sentence of the summary; `COMMAND --help` has the rest.
        const std::string& summary = command.summary;
        const auto stop = summary.find(". ");
        std::cout << left << (stop == std::string::npos ? summary : summary.substr(0, stop + 1)) << "\n";
    }
    std::cout << "\nRun 'overunder-cli COMMAND --help' for the options of a command.\n"
                 "Exit status: 0 success, 1 the operation cannot be done, 2 bad input.\n";
}

/// Parse the arguments of one command against its option specs; nullopt (and a message) when they do not fit.
std::optional<Args> parseArgs(const Command& command, int argc, char** argv) {
    Args args;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a.rfind("--", 0) == 0 && a.size() > 2) {
            std::string name = a.substr(2);
            std::optional<std::string> inlineValue;
            if (const auto eq = name.find('='); eq != std::string::npos) {
                inlineValue = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            const auto spec = std::find_if(command.options.begin(), command.options.end(),
                                           [&](const OptionSpec& o) { return o.name == name; });
            if (spec == command.options.end()) {
                error(command.name, "unknown option --" + name + " (see --help)");
                return std::nullopt;
            }
            if (spec->takesValue) {
                if (inlineValue) {
                    args.options[name] = *inlineValue;
                } else if (i + 1 < argc) {
                    args.options[name] = argv[++i];
                } else {
                    error(command.name, "--" + name + " needs a value");
                    return std::nullopt;
                }
            } else {
                if (inlineValue) {
                    error(command.name, "--" + name + " takes no value");
                    return std::nullopt;
                }
                args.flags.push_back(name);
            }
        } else if (a == "-o") {
            if (i + 1 >= argc) {
                error(command.name, "-o needs a file name");
                return std::nullopt;
            }
            args.options["output"] = argv[++i];
        } else {
            args.positional.push_back(a);
        }
    }
    return args;
}

} // namespace

} // namespace ou::cli

int main(int argc, char** argv) {
    using namespace ou::cli;
    if (argc < 2) {
        printOverview();
        return BadInput;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printOverview();
        return Success;
    }
    const auto it = commands().find(name);
    if (it == commands().end()) {
        error("", "unknown command '" + name + "' (see overunder-cli --help)");
        return BadInput;
    }
    const Command& command = it->second;
    for (int i = 2; i < argc; ++i) {
        if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
            std::cout << helpText(command);
            return Success;
        }
    }
    const auto args = parseArgs(command, argc - 2, argv + 2);
    if (!args) {
        return BadInput;
    }
    try {
        return command.run(*args);
    } catch (const std::exception& e) {
        error(name, std::string("internal error: ") + e.what());
        return CannotDo;
    }
}

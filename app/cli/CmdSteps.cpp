// overunder-cli steps: the step sheet of a knot-tying sequence, as a PDF or one PNG or SVG per step.

#include "Cli.h"
#include "export/Exporter.h"
#include "steps/TyingSteps.h"

#include <QtGui/QGuiApplication>
#include <iostream>
#include <memory>

namespace ou::cli {
namespace {

std::optional<std::pair<int, int>> parseGrid(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) {
        return std::nullopt;
    }
    try {
        std::size_t a = 0, b = 0;
        const int columns = std::stoi(text.substr(0, x), &a);
        const int rows = std::stoi(text.substr(x + 1), &b);
        // Each factor before their product: 65536 × 65536 overflowed an int to 0.
        if (a != x || b != text.size() - x - 1 || columns < 1 || rows < 1 || columns > 64 || rows > 64 ||
            columns * rows > 64) {
            return std::nullopt;
        }
        return std::make_pair(columns, rows);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

/// `--add CAPTION`: append the scene's current objects as a new step, and write the scene.
int addStep(const Args& args, const std::string& caption) {
    const auto output = args.option("output");
    if (!output) {
        error("steps", "--add needs -o OUT (the scene with the new step)");
        return BadInput;
    }
    auto scene = loadOrReport("steps", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    scene->steps.push_back(steps::capture(*scene, caption));
    const int code = saveOrReport("steps", *scene, *output);
    if (code == Success) {
        std::cout << "step " << scene->steps.size() << ": " << caption << "\n";
    }
    return code;
}

int runSteps(const Args& args) {
    if (!oneSceneFile("steps", args)) {
        return BadInput;
    }
    if (const auto caption = args.option("add")) {
        if (args.option("format")) {
            error("steps", "--add and --format do not go together");
            return BadInput;
        }
        return addStep(args, *caption);
    }
    const auto format = args.option("format");
    const auto output = args.option("output");
    if (!format || !output) {
        error("steps", "needs --format pdf|png|svg and -o OUT");
        return BadInput;
    }
    const std::unique_ptr<exporters::StepsExporter> exporter = exporters::createStepsExporter(*format);
    if (!exporter) {
        error("steps", "unknown format '" + *format + "' (pdf, png or svg)");
        return BadInput;
    }
    exporters::StepSheetOptions options;
    options.arrows = !args.flag("no-arrows");
    if (const auto grid = args.option("grid")) {
        const auto cells = parseGrid(*grid);
        if (!cells) {
            error("steps",
                  "--grid needs COLUMNSxROWS with at most 64 cells, such as 2x3, not '" + *grid + "'");
            return BadInput;
        }
        options.grid = true;
        options.columns = cells->first;
        options.rows = cells->second;
    }
    const auto scene = loadOrReport("steps", args.positional[0]);
    if (!scene) {
        return BadInput;
    }
    if (scene->steps.empty()) {
        error("steps", args.positional[0] + ": the scene has no tying steps");
        return CannotDo;
    }
    const auto app = exporters::applicationForPainting("overunder-cli");
    if (!exporter->write(*scene, *output, options)) {
        error("steps", exporter->errorString());
        return CannotDo;
    }
    for (const auto& file : exporter->writtenFiles()) {
        std::cout << file.string() << "\n";
    }
    return Success;
}

const Registrar stepsCommand{
    {"steps",
     "Export the scene's tying steps as a step sheet. A PDF has one page per step (or a grid of steps per "
     "page); PNG and SVG give one knot diagram per step (OUT-01.png, OUT-02.png, ...). Arrows show where the "
     "moving strand goes next.",
     "SCENE --format pdf|png|svg -o OUT [--grid COLUMNSxROWS] [--no-arrows]\n"
     "       overunder-cli steps SCENE --add CAPTION -o OUT",
     {{"format", true, "pdf, png or svg", "FORMAT"},
      {"output", true, "the output file (same as -o); for png and svg the base name of the numbered files",
       "OUT"},
      {"grid", true, "PDF: a grid of steps per page, such as 2x3", "CxR"},
      {"no-arrows", false, "leave out the arrows showing where the moving strand goes"},
      {"add", true,
       "append the scene as it is now as a new step with this caption, and write the scene to OUT",
       "CAPTION"}},
     runSteps}};

} // namespace
} // namespace ou::cli

#pragma once

// Everything Overunder writes besides its own scenes, behind one interface: the knot diagram as a picture
// (SVG, PDF, PNG, TikZ), its codes as text (PD, Gauss, DT), the 3D tubes and cloth as OBJ, and the step sheet
// of a tying sequence (a PDF, one PNG or SVG per step, an animated GIF, or an HTML page with a 3D view of
// each step). overunder-cli export and steps, the app's File > Export Diagram and Export Steps and the Python
// module list whatever is registered here.
//
// Each format is a FileFormat: a name, a file filter, a suffix, and a write() that returns false and leaves
// the reason in errorString() (the old file then untouched, as every writer replaces a file only when the
// whole file is written).

#include "io/FileFormat.h"
#include "knot/Diagram.h"
#include "knot/Identify.h"
#include "model/Scene.h"

#include <QtGui/QGuiApplication>
#include <QtGui/QImage>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ou::exporters {

/// How the diagram is drawn: the ropes' own projection, or the knot's simplified diagram laid out anew
/// (knot::tidyKnot, the ropes at the scene's largest rope radius).
enum class DiagramLayout { Rope, Tidy };

/// How ropes are drawn in a picture.
enum class DrawingStyle {
    /// Thin lines in the ropes' colours, each under-strand broken at its crossing: the knot tables' look.
    Line,
    /// Bands of the rope's width with a dark outline and a clean white gap where a strand passes under
    /// another; on a step sheet the working end in the rope's full colour and the standing part paler: the
    /// knot books' look.
    Band,
    /// The ropes as shaded tubes seen from above, the higher over the lower, as the 3D view shows them: for
    /// a tight knot, whose crossings a flat drawing cannot show (PNG and PDF; on a step sheet, the last
    /// step).
    Tube
};

/// "line", "band" or "tube", as the CLI's --style takes it.
std::string styleName(DrawingStyle style);
/// The style of a name, or nothing for a name that is neither.
std::optional<DrawingStyle> styleFromName(const std::string& name);

struct ExportOptions {
    /// Print the crossing numbers (as in the codes) beside the crossings.
    bool crossingNumbers = false;
    /// Draw one arrow per component showing its orientation (the orientation the codes use).
    bool orientationArrows = false;
    /// Width of PNG images in pixels (the height follows the picture); SVG uses it as its width in px.
    int imageWidth = 800;
    /// How the knot diagram is made from the ropes (closure of open ropes, hidden or inactive ropes).
    knot::DiagramOptions diagram;
    DiagramLayout layout = DiagramLayout::Rope;
    /// Lines (the knot tables' look, for papers) or bands; for SVG, PDF and PNG (TikZ always draws lines).
    DrawingStyle style = DrawingStyle::Line;
    /// Sides of the polygon around each rope sphere in OBJ tubes (>= 3).
    int tubeSides = 12;
    /// When set, a picture is titled with its knot's name in this convention (the SVG's <title>, the PDF's
    /// and the PNG's Title, a TikZ comment), as `identify` names it; unset, the title is "Knot diagram". The
    /// codes and OBJ have no place for a name.
    std::optional<knot::NameConvention> nameConvention;
};

struct StepSheetOptions {
    /// Bands like rope in a knot book (the working end stronger), or the knot tables' thin lines.
    DrawingStyle style = DrawingStyle::Band;
    /// PDF: `columns` × `rows` steps per page (1 × 1: a page per step); 0 × 0 chooses the grid that fits the
    /// steps on the fewest pages that read well (automaticGrid).
    int columns = 0;
    int rows = 0;
    /// Draw an arrow from where the moving strand is to where it goes in the next step.
    bool arrows = true;
    /// A strand that moves less than this (in units of the largest rope radius) gets no arrow.
    double arrowThreshold = 2.0;
    /// Width of each PNG or SVG image and of the GIF animation, in pixels.
    int imageWidth = 800;
    /// GIF and HTML: the pictures drawn between one step and the next (5 to 60), so that the rope moves
    /// smoothly (steps::interpolate).
    int framesBetweenSteps = 10;
    /// GIF and HTML: how long each step is held, and how long the move to the next takes, in seconds.
    double holdSeconds = 1.5;
    double moveSeconds = 0.6;
};

/// A page of a step sheet: `columns` × `rows` steps on an A4 page.
struct SheetGrid {
    int columns = 1;
    int rows = 1;
    bool landscape = false;
};

/// The grid that puts `steps` steps on the fewest A4 pages (15 mm margins) with each step's drawing, its
/// frame `aspect` (width over height) wide, at least 35 mm across its shorter side under its caption; of
/// those, the grid that draws the steps largest.
SheetGrid automaticGrid(std::size_t steps, double aspect);

/// What every format has: its name, how a file dialog offers it, and why the last write failed.
using io::FileFormat;

/// A format for the knot diagram (or, for OBJ, the 3D scene).
class DiagramExporter : public FileFormat {
public:
    /// Write the scene in `options.layout`. On failure returns false with the reason in errorString() (no
    /// tidy diagram, the format cannot express the scene, the file cannot be written); the old file is then
    /// untouched.
    bool write(const Scene& scene, const std::filesystem::path& file, const ExportOptions& options);

protected:
    /// Write `drawn`, the scene already in its layout.
    virtual bool writeDrawn(const Scene& drawn, const std::filesystem::path& file,
                            const ExportOptions& options) = 0;
};

/// A format for the tying steps of a scene: a step sheet, or one file per step.
class StepsExporter : public FileFormat {
public:
    /// Write the scene's steps. On failure returns false with the reason in errorString() (no steps, bad
    /// options, a file that cannot be written); no file is then changed (the files of one write are
    /// replaced all or none).
    bool write(const Scene& scene, const std::filesystem::path& file, const StepSheetOptions& options);
    /// The files a write of `steps` steps to `file` would write (one for a sheet, one per step for
    /// images): what to ask about before replacing them.
    virtual std::vector<std::filesystem::path> filesFor(const std::filesystem::path& file,
                                                        std::size_t steps) const {
        (void)steps;
        return {file};
    }
    /// The files the last write wrote, in order (one for a sheet, one per step for images).
    const std::vector<std::filesystem::path>& writtenFiles() const { return written_; }

protected:
    /// Write the steps of `scene` (it has some, the options are valid and a QGuiApplication exists); push
    /// every file written onto written_.
    virtual bool writeSteps(const Scene& scene, const std::filesystem::path& file,
                            const StepSheetOptions& options) = 0;

    std::vector<std::filesystem::path> written_;
};

/// A new diagram exporter for a format name, or nullptr.
std::unique_ptr<DiagramExporter> createDiagramExporter(const std::string& name);

/// The names of all diagram formats, in menu order: svg, pdf, png, tikz, pd, gauss, dt, obj.
std::vector<std::string> diagramExporterNames();

/// A new steps exporter for a format name, or nullptr.
std::unique_ptr<StepsExporter> createStepsExporter(const std::string& name);

/// The names of all steps formats, in menu order: pdf, png, svg, gif, html.
std::vector<std::string> stepsExporterNames();

/// The title of a picture of the scene: "Knot diagram", or with `nameConvention` set "Knot diagram: 3_1*
/// (Knot Atlas convention)" when `identify` names the knot.
std::string pictureTitle(const Scene& scene, const ExportOptions& options);

/// The picture and text formats as text (for the text formats and for tests): the SVG document, the TikZ
/// picture, the codes, of the scene as its ropes lie. Empty with `error` set when the format cannot express
/// the scene (DT of a link).
std::string exportText(const std::string& format, const Scene& scene, const ExportOptions& options,
                       std::string& error);

/// The file of step `index` (from 0) for a base name: "sheet.png" gives "sheet-01.png", "sheet-02.png", ...
std::filesystem::path stepFileName(const std::filesystem::path& base, std::size_t index, std::size_t count);

/// The scene's knot as the step sheets draw its last step (bands, posts as discs, framed on the knotted part
/// of the ropes), on a white square `size` pixels wide: a thumbnail of a finished knot.
QImage finishedKnotPicture(const Scene& scene, int size);

/// Text in PDF and PNG pictures is painted with Qt's fonts, which need a QGuiApplication: when the process
/// has no application yet, a new one (offscreen unless QT_QPA_PLATFORM says otherwise; no window is shown),
/// to keep alive while painting; otherwise nullptr. `name` is the program's name.
std::unique_ptr<QGuiApplication> applicationForPainting(const char* name);

} // namespace ou::exporters

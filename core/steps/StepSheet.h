#pragma once

// The step sheet of a knot-tying sequence: every step drawn as a knot diagram with its number and
// caption, and an arrow where the moving strand goes next. As a PDF (one page per step, or a grid of steps
// per page), or one PNG or SVG per step. Painting uses Qt (PDF and PNG need a QGuiApplication for the
// captions).

#include "model/Scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace ou::steps {

struct StepSheetOptions {
    /// PDF: false gives one page per step, true a grid of `columns` × `rows` steps per page.
    bool grid = false;
    int columns = 2;
    int rows = 3;
    /// Draw an arrow from where the moving strand is to where it goes in the next step.
    bool arrows = true;
    /// A strand that moves less than this (in units of the largest rope radius) gets no arrow.
    double arrowThreshold = 2.0;
    /// Width of each PNG or SVG image, in pixels.
    int imageWidth = 800;
};

/// Write the step sheet as a PDF. Returns an empty string on success, otherwise the message; the old file is
/// left untouched on failure.
std::string writeStepSheetPdf(const Scene& scene, const std::filesystem::path& file,
                              const StepSheetOptions& options = {});

/// The file of step `index` (from 0) for a base name: "sheet.png" gives "sheet-01.png", "sheet-02.png", ...
std::filesystem::path stepFileName(const std::filesystem::path& base, std::size_t index, std::size_t count);

/// Write one image per step, "png" or "svg", named by stepFileName. Returns an empty string on success;
/// `written` receives the files written.
std::string writeStepImages(const Scene& scene, const std::filesystem::path& base, const std::string& format,
                            const StepSheetOptions& options = {},
                            std::vector<std::filesystem::path>* written = nullptr);

} // namespace ou::steps

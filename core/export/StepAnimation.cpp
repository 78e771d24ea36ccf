// The tying as an animated GIF: each step held with its caption, the rope moving smoothly to the next
// (steps::interpolate), every picture painted as the step sheet paints a step, in one frame.

#include "export/Exporter.h"
#include "export/GifWriter.h"
#include "export/StepPainting.h"
#include "io/OutputFile.h"

#include <QtGui/QPainter>
#include <algorithm>
#include <cmath>

namespace ou::exporters {

namespace {

class StepAnimation : public StepsExporter {
public:
    std::string name() const override { return "gif"; }
    std::string fileFilter() const override { return "Animated GIF of the tying (*.gif)"; }
    std::string suffix() const override { return "gif"; }

protected:
    bool writeSteps(const Scene& scene, const std::filesystem::path& file,
                    const StepSheetOptions& options) override {
        // The sheet's frame (its arrows included, so that the animation and the sheet frame the knot
        // alike); the motion itself shows where the rope goes, so the pictures have no arrows.
        detail::Sheet sheet = detail::prepareSheet(scene, options);
        for (detail::StepPicture& step : sheet.steps) {
            step.arrows.clear();
        }
        const int width = options.imageWidth;
        const double margin = 0.04 * width;
        const detail::StepText text{0.032 * width, 0.026 * width};
        const double band = detail::textBandHeight(sheet, text, width - 2.0 * margin);
        const int height = std::clamp(
            int(std::lround(detail::stepPictureHeight(sheet, width - 2.0 * margin, band) + 2.0 * margin)), 16,
            std::min(4 * width, 65535));
        // The steps' pictures are held while the moves between them are painted one at a time.
        if (!detail::picturesFit(sheet.steps.size() + 1, width, height, error_)) {
            error_ = file.string() + ": " + error_;
            return false;
        }
        const QRectF box(margin, margin, width - 2.0 * margin, height - 2.0 * margin);
        const auto paint = [&](const detail::StepPicture& picture) {
            QImage image(width, height, QImage::Format_RGB32);
            image.fill(Qt::white);
            QPainter painter(&image);
            detail::paintStep(painter, sheet, picture, box, text, band);
            painter.end();
            return image;
        };
        // The steps themselves hold every colour the moves between them show: their colours are the palette.
        std::vector<QImage> held;
        for (const detail::StepPicture& step : sheet.steps) {
            held.push_back(paint(step));
        }
        const std::vector<QRgb> palette = gifPalette(held, detail::sheetColors(sheet));

        // Streamed to the file, every write checked (the frames of a long tying need not fit in memory).
        io::OutputFile output(file);
        if (!output.open()) {
            error_ = output.errorString();
            return false;
        }
        io::OutputDevice out(output);
        GifWriter gif(out, width, height, palette);
        const int hold = int(std::lround(100.0 * options.holdSeconds));
        const int frames = options.framesBetweenSteps;
        const int between = std::max(2, int(std::lround(100.0 * options.moveSeconds / (frames + 1))));
        bool ok = true;
        for (std::size_t i = 0; ok && i < scene.steps.size(); ++i) {
            // The last step is held twice as long before the animation starts again.
            ok = gif.addFrame(held[i], i + 1 == scene.steps.size() ? 2 * hold : hold);
            if (i + 1 == scene.steps.size()) {
                break;
            }
            // The move to the next step keeps this step's title and caption: each caption is shown with its
            // own picture, and changes when the next step's picture is there.
            for (int k = 1; ok && k <= frames; ++k) {
                const double t = double(k) / double(frames + 1);
                const auto objects = steps::interpolate(scene.steps[i], scene.steps[i + 1], t);
                const detail::StepPicture& shown = sheet.steps[i];
                ok = gif.addFrame(paint(detail::pictureOf(sheet, objects, shown.title, shown.caption)),
                                  between);
            }
        }
        if (!ok || !gif.finish()) {
            // The file's own message when the disk refused (it names the file and the reason).
            error_ = !output.errorString().empty() ? output.errorString()
                                                   : file.string() + ": " + gif.errorString();
            output.discard();
            return false;
        }
        if (!output.commit()) {
            error_ = output.errorString();
            return false;
        }
        written_.push_back(file);
        return true;
    }
};

} // namespace

std::unique_ptr<StepsExporter> createStepAnimation() {
    return std::make_unique<StepAnimation>();
}

} // namespace ou::exporters

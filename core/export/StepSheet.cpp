// The step sheet of a knot-tying sequence: every step drawn as a knot diagram with its number and caption,
// and an arrow where the moving strand goes next. As a PDF (one page per step, or a grid of steps per page),
// or one PNG or SVG per step.

#include "export/Exporter.h"
#include "knot/Drawing.h"
#include "steps/TyingSteps.h"

#include <QtCore/QBuffer>
#include <QtCore/QCoreApplication>
#include <QtCore/QSaveFile>
#include <QtGui/QGuiApplication>
#include <QtGui/QImage>
#include <QtGui/QPainter>
#include <QtGui/QPainterPath>
#include <QtGui/QPdfWriter>
#include <QtSvg/QSvgGenerator>
#include <algorithm>
#include <cmath>
#include <optional>

namespace ou::exporters {

using steps::MotionArrow;
using steps::motionArrows;

namespace {

/// One step ready to paint: its knot drawing and the arrows to the next step, in world (x, y).
struct StepPicture {
    std::string title;
    std::string caption;
    knot::DiagramDrawing drawing;
    /// The colour of each rope ("#rrggbb"), by index in the step's objects.
    std::vector<std::string> ropeColors;
    std::vector<MotionArrow> arrows;
};

struct Sheet {
    std::vector<StepPicture> steps;
    /// The frame every step is drawn in, at one scale and place: the knot as it ends up, with every crossing
    /// and every arrow of every step. What lies outside (a standing part not yet drawn in, a long tail) is
    /// cut off at the frame's edge, as a rope running out of the picture is in a knot book.
    Vec2 min = Vec2::Zero(), max = Vec2::Zero();
    double radius = 0.0;
};

Scene sceneOf(const TyingStep& step) {
    Scene scene;
    scene.objects = step.objects;
    return scene;
}

Sheet prepare(const Scene& scene, const StepSheetOptions& options) {
    Sheet sheet;
    for (const TyingStep& step : scene.steps) {
        sheet.radius = std::max(sheet.radius, knot::largestRopeRadius(sceneOf(step)));
    }
    bool framed = false;
    auto include = [&](const Vec2& lo, const Vec2& hi) {
        sheet.min = framed ? sheet.min.cwiseMin(lo) : lo;
        sheet.max = framed ? sheet.max.cwiseMax(hi) : hi;
        framed = true;
    };
    for (std::size_t i = 0; i < scene.steps.size(); ++i) {
        const TyingStep& step = scene.steps[i];
        StepPicture picture;
        picture.title = "Step " + std::to_string(i + 1);
        picture.caption = step.caption;
        const Scene stepScene = sceneOf(step);
        picture.drawing = knot::drawDiagram(knot::buildDiagram(stepScene), sheet.radius);
        for (const SceneObject& o : step.objects) {
            picture.ropeColors.push_back(o.color);
        }
        if (options.arrows && i + 1 < scene.steps.size()) {
            picture.arrows = motionArrows(step, scene.steps[i + 1], options.arrowThreshold * sheet.radius);
        }
        sheet.steps.push_back(std::move(picture));
    }
    // The frame: the last step that has a drawing, every crossing and every arrow, and a margin.
    for (auto it = sheet.steps.rbegin(); it != sheet.steps.rend(); ++it) {
        if (!it->drawing.strands.empty()) {
            include(it->drawing.min, it->drawing.max);
            break;
        }
    }
    for (const StepPicture& picture : sheet.steps) {
        for (const knot::CrossingMark& c : picture.drawing.crossings) {
            include(c.point, c.point);
        }
        for (const MotionArrow& a : picture.arrows) {
            include(a.start.cwiseMin(a.end), a.start.cwiseMax(a.end)); // the path holds both, when it is set
            for (const Vec2& w : a.path) {
                include(w, w);
            }
        }
    }
    if (!framed) {
        sheet.min = Vec2(-1, -1);
        sheet.max = Vec2(1, 1);
    } else {
        const Vec2 margin = Vec2::Constant(3.0 * sheet.radius);
        sheet.min -= margin;
        sheet.max += margin;
    }
    return sheet;
}

QColor colorOf(const StepPicture& step, const knot::DrawnStrand& strand) {
    // As the view colours it: the rope's own colour, or the palette's by the rope's index.
    if (strand.object >= 0 && strand.object < int(step.ropeColors.size())) {
        const QColor own(QString::fromStdString(step.ropeColors[std::size_t(strand.object)]));
        return own.isValid()
                   ? own
                   : QColor(QString::fromStdString(Scene::paletteColor(std::size_t(strand.object))));
    }
    const std::string& c = strand.component >= 0 && strand.component < int(step.drawing.colors.size())
                               ? step.drawing.colors[std::size_t(strand.component)]
                               : std::string();
    const QColor component(QString::fromStdString(c));
    return component.isValid() ? component
                               : QColor(QString::fromStdString(
                                     Scene::paletteColor(std::size_t(std::max(0, strand.component)))));
}

/// Paint one step into `box` (painter units): number and caption on top, the diagram below, seen from above.
void paintStep(QPainter& painter, const Sheet& sheet, const StepPicture& step, const QRectF& box) {
    // About 13 pt on an A4 page, and proportionally smaller in a grid cell or a small image.
    const double textHeight = std::max(10.0, std::min(box.height() * 0.07, box.width() * 0.04));
    QFont font(QStringLiteral("sans-serif"));
    font.setPixelSize(std::max(1, int(std::lround(textHeight * 0.7))));
    painter.setFont(font);
    painter.setPen(Qt::black);
    const QRectF titleBox(box.left(), box.top(), box.width(), textHeight);
    QFont bold = font;
    bold.setBold(true);
    painter.setFont(bold);
    painter.drawText(titleBox, Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(step.title));
    painter.setFont(font);
    const QRectF captionBox(box.left(), box.top() + textHeight, box.width(), 2.0 * textHeight);
    painter.drawText(captionBox, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                     QString::fromStdString(step.caption));

    const QRectF area(box.left(), box.top() + 3.2 * textHeight, box.width(), box.height() - 3.2 * textHeight);
    const Vec2 size = (sheet.max - sheet.min).cwiseMax(Vec2(1e-9, 1e-9));
    const double margin = 0.05;
    const double scale = std::min(area.width() / size.x(), area.height() / size.y()) * (1.0 - 2.0 * margin);
    const QPointF centre = area.center();
    const Vec2 mid = 0.5 * (sheet.min + sheet.max);
    const auto page = [&](const Vec2& w) {
        return QPointF(centre.x() + (w.x() - mid.x()) * scale, centre.y() - (w.y() - mid.y()) * scale);
    };
    const double lineWidth = std::max(1.0, 0.9 * sheet.radius * scale);

    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setClipRect(area);
    for (const knot::DrawnStrand& s : step.drawing.strands) {
        if (s.points.size() < 2) {
            continue;
        }
        QPainterPath path(page(s.points[0]));
        for (std::size_t i = 1; i < s.points.size(); ++i) {
            path.lineTo(page(s.points[i]));
        }
        painter.setPen(QPen(colorOf(step, s), lineWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(path);
    }
    // Arrows: where the moving strand goes next, dashed along its way, with a head.
    for (const MotionArrow& a : step.arrows) {
        std::vector<QPointF> way;
        for (const Vec2& w : a.path.empty() ? std::vector<Vec2>{a.start, a.end} : a.path) {
            const QPointF q = page(w);
            if (way.empty() || std::hypot(q.x() - way.back().x(), q.y() - way.back().y()) >= 1.0) {
                way.push_back(q);
            }
        }
        double length = 0.0;
        for (std::size_t k = 1; k < way.size(); ++k) {
            length += std::hypot(way[k].x() - way[k - 1].x(), way[k].y() - way[k - 1].y());
        }
        if (way.size() < 2 || length < 1.0) {
            continue;
        }
        const double head = std::min(length * 0.4, 4.0 * lineWidth);
        // The head points along the way's last stretch of about its own length.
        const QPointF to = way.back();
        std::size_t last = 0; // the last point of the way before the head
        for (std::size_t k = way.size() - 1; k-- > 0;) {
            last = k;
            if (std::hypot(to.x() - way[k].x(), to.y() - way[k].y()) >= head) {
                break;
            }
        }
        const QPointF back = way[last];
        const QPointF d = to - back;
        const double dl = std::hypot(d.x(), d.y());
        if (!(dl > 0)) {
            continue;
        }
        const QPointF u = d / dl, n(-u.y(), u.x());
        QPainterPath dashed(way.front());
        for (std::size_t k = 1; k <= last; ++k) {
            dashed.lineTo(way[k]);
        }
        dashed.lineTo(to - u * head * 0.8);
        QPen pen(QColor(40, 40, 40), std::max(1.0, 0.4 * lineWidth), Qt::DashLine, Qt::RoundCap,
                 Qt::RoundJoin);
        painter.setPen(pen);
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(dashed);
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(40, 40, 40));
        const QPointF tri[3] = {to, to - u * head + n * head * 0.45, to - u * head - n * head * 0.45};
        painter.drawPolygon(tri, 3);
    }
    painter.restore();
}

bool haveGuiApplication() {
    return qobject_cast<QGuiApplication*>(QCoreApplication::instance()) != nullptr;
}

std::optional<std::string> checkInput(const Scene& scene, const StepSheetOptions& options) {
    if (scene.steps.empty()) {
        return "the scene has no tying steps (add steps in the app's Steps dock)";
    }
    if (!haveGuiApplication()) {
        return "painting the step sheet needs a QGuiApplication (the app and overunder-cli create one)";
    }
    if (options.grid && (options.columns < 1 || options.rows < 1 || options.columns * options.rows > 64)) {
        return "the grid must have between 1 and 64 cells";
    }
    if (options.imageWidth < 16 || options.imageWidth > 20000) {
        return "the image width must be between 16 and 20000 pixels";
    }
    return std::nullopt;
}

/// The step sheet as a PDF on A4 pages.
class StepSheetPdf : public StepsExporter {
public:
    std::string name() const override { return "pdf"; }
    std::string fileFilter() const override { return "PDF step sheet (*.pdf)"; }
    std::string suffix() const override { return "pdf"; }

protected:
    bool writeSteps(const Scene& scene, const std::filesystem::path& file,
                    const StepSheetOptions& options) override {
        const Sheet sheet = prepare(scene, options);
        QSaveFile out(QString::fromStdString(file.string()));
        if (!out.open(QIODevice::WriteOnly)) {
            error_ = file.string() + ": cannot write: " + out.errorString().toStdString();
            return false;
        }
        {
            QPdfWriter writer(&out);
            writer.setPageSize(QPageSize(QPageSize::A4));
            // Landscape for a grid wider than tall, or for one wide diagram a page; portrait otherwise.
            const Vec2 frame = sheet.max - sheet.min;
            const bool wide = options.grid ? options.columns > options.rows : frame.x() > frame.y();
            writer.setPageOrientation(wide ? QPageLayout::Landscape : QPageLayout::Portrait);
            writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
            writer.setResolution(144);
            writer.setCreator(QStringLiteral("Overunder"));
            writer.setTitle(QStringLiteral("Tying steps"));
            QPainter painter(&writer);
            const QRectF pageBox(QPointF(0, 0), QSizeF(writer.width(), writer.height()));
            const int perPage = options.grid ? options.columns * options.rows : 1;
            const int columns = options.grid ? options.columns : 1;
            const int rows = options.grid ? options.rows : 1;
            const double cellW = pageBox.width() / columns, cellH = pageBox.height() / rows;
            for (std::size_t i = 0; i < sheet.steps.size(); ++i) {
                const int slot = int(i % std::size_t(perPage));
                if (i > 0 && slot == 0) {
                    writer.newPage();
                }
                const QRectF cell(pageBox.left() + (slot % columns) * cellW,
                                  pageBox.top() + (slot / columns) * cellH, cellW, cellH);
                const double pad = options.grid ? 0.04 * std::min(cellW, cellH) : 0.0;
                paintStep(painter, sheet, sheet.steps[i], cell.adjusted(pad, pad, -pad, -pad));
            }
            painter.end();
        }
        if (!out.commit()) {
            error_ = file.string() + ": cannot save: " + out.errorString().toStdString();
            return false;
        }
        written_.push_back(file);
        return true;
    }
};

/// One PNG or SVG image per step, named by stepFileName.
class StepImages : public StepsExporter {
public:
    explicit StepImages(bool png) : png_(png) {}
    std::string name() const override { return png_ ? "png" : "svg"; }
    std::string fileFilter() const override {
        return png_ ? "PNG image per step (*.png)" : "SVG diagram per step (*.svg)";
    }
    std::string suffix() const override { return name(); }

protected:
    bool writeSteps(const Scene& scene, const std::filesystem::path& base,
                    const StepSheetOptions& options) override {
        const Sheet sheet = prepare(scene, options);
        const Vec2 size = (sheet.max - sheet.min).cwiseMax(Vec2(1e-9, 1e-9));
        const int width = options.imageWidth;
        // The diagram's aspect, plus the title and caption band on top.
        const int height = std::clamp(int(std::lround(width * size.y() / size.x() / 0.8)), 16, 4 * width);
        for (std::size_t i = 0; i < sheet.steps.size(); ++i) {
            // A base name without a suffix takes the format's ("steps" gives "steps-01.png").
            std::filesystem::path named = base;
            if (!named.has_extension()) {
                named.replace_extension(suffix());
            }
            const std::filesystem::path file = stepFileName(named, i, sheet.steps.size());
            QSaveFile out(QString::fromStdString(file.string()));
            if (!out.open(QIODevice::WriteOnly)) {
                error_ = file.string() + ": cannot write: " + out.errorString().toStdString();
                return false;
            }
            const QRectF box(0.04 * width, 0.04 * width, width * 0.92, height - 0.08 * width);
            if (png_) {
                QImage image(width, height, QImage::Format_ARGB32_Premultiplied);
                image.fill(Qt::white);
                QPainter painter(&image);
                paintStep(painter, sheet, sheet.steps[i], box);
                painter.end();
                if (!image.save(&out, "PNG")) {
                    out.cancelWriting();
                    error_ = file.string() + ": cannot encode the PNG image";
                    return false;
                }
            } else {
                QSvgGenerator svg;
                svg.setOutputDevice(&out);
                svg.setSize(QSize(width, height));
                svg.setViewBox(QRect(0, 0, width, height));
                svg.setTitle(QString::fromStdString(sheet.steps[i].title));
                svg.setDescription(QString::fromStdString(sheet.steps[i].caption));
                QPainter painter(&svg);
                painter.fillRect(QRectF(0, 0, width, height), Qt::white);
                paintStep(painter, sheet, sheet.steps[i], box);
                painter.end();
            }
            if (!out.commit()) {
                error_ = file.string() + ": cannot save: " + out.errorString().toStdString();
                return false;
            }
            written_.push_back(file);
        }
        return true;
    }

private:
    bool png_;
};

} // namespace

bool StepsExporter::write(const Scene& scene, const std::filesystem::path& file,
                          const StepSheetOptions& options) {
    error_.clear();
    written_.clear();
    if (const auto problem = checkInput(scene, options)) {
        error_ = file.string() + ": " + *problem;
        return false;
    }
    return writeSteps(scene, file, options);
}

std::unique_ptr<StepsExporter> createStepsExporter(const std::string& name) {
    if (name == "pdf") {
        return std::make_unique<StepSheetPdf>();
    }
    if (name == "png" || name == "svg") {
        return std::make_unique<StepImages>(name == "png");
    }
    return nullptr;
}

std::vector<std::string> stepsExporterNames() {
    return {"pdf", "png", "svg"};
}

std::filesystem::path stepFileName(const std::filesystem::path& base, std::size_t index, std::size_t count) {
    const int digits = std::max(2, int(std::to_string(count).size()));
    std::string number = std::to_string(index + 1);
    number.insert(0, std::size_t(std::max(0, digits - int(number.size()))), '0');
    std::filesystem::path name = base;
    name.replace_filename(base.stem().string() + "-" + number + base.extension().string());
    return name;
}

} // namespace ou::exporters

// The diagram formats: pictures painted with QPainter (PDF, PNG), text (SVG, TikZ, the codes, OBJ).

#include "export/Bands.h"
#include "export/Exporter.h"
#include "export/Picture.h"
#include "export/TextFormats.h"
#include "export/Tubes.h"
#include "io/Curves.h"
#include "io/OutputFile.h"
#include "io/PLink.h"
#include "knot/Drawing.h"
#include "knot/KnotLayout.h"

#include <QtCore/QBuffer>
#include <QtGui/QGuiApplication>
#include <QtGui/QImage>
#include <QtGui/QPageSize>
#include <QtGui/QPainter>
#include <QtGui/QPainterPath>
#include <QtGui/QPdfWriter>
#include <QtSvg/QSvgGenerator>
#include <functional>

namespace ou::exporters {

namespace {

/// How a text format writes a scene: the text, or an empty text and the reason in `error`.
using TextWriter = std::string (*)(const Scene& scene, const ExportOptions& options, std::string& error);

/// A format written as text by its TextWriter; an SVG in the band style is painted as the PNG is.
class TextExporter : public DiagramExporter {
public:
    TextExporter(std::string name, std::string filter, std::string suffix, TextWriter text, bool paintsBands)
        : name_(std::move(name)), filter_(std::move(filter)), suffix_(std::move(suffix)), text_(text),
          paintsBands_(paintsBands) {}

    std::string name() const override { return name_; }
    std::string fileFilter() const override { return filter_; }
    std::string suffix() const override { return suffix_; }

protected:
    bool writeDrawn(const Scene& scene, const std::filesystem::path& file,
                    const ExportOptions& options) override {
        if (paintsBands_ && options.style == DrawingStyle::Band) {
            return writeBandSvg(scene, file, options);
        }
        std::string reason;
        const std::string text = text_(scene, options, reason);
        if (!reason.empty()) {
            error_ = reason;
            return false;
        }
        error_ = io::writeFile(file, text);
        return error_.empty();
    }

private:
    /// The band style has outlines and gaps painted over one another: the SVG is painted as the PNG is.
    bool writeBandSvg(const Scene& scene, const std::filesystem::path& file, const ExportOptions& options);

    std::string name_, filter_, suffix_;
    TextWriter text_;
    bool paintsBands_;
};

/// The strands as bands of the rope's width (DrawingStyle::Band).
void paintBandStrands(QPainter& painter, const detail::Picture& p) {
    detail::BandStyle style;
    style.width = std::max(2.0, p.ropeWidth);
    style.outline = std::max(1.0, 0.1 * style.width);
    style.halo = std::max(1.0, 0.16 * style.width);
    std::vector<detail::BandStrand> bands;
    for (const detail::Picture::Strand& s : p.strands) {
        detail::BandStrand band{QColor(QString::fromStdString(s.color)), {}, {}, s.width};
        for (const Vec2& q : s.points) {
            band.points.emplace_back(q.x(), q.y());
        }
        bands.push_back(std::move(band));
    }
    std::vector<QPointF> crossings;
    for (const Vec2& c : p.crossings) {
        crossings.emplace_back(c.x(), c.y());
    }
    std::vector<detail::BandDisc> discs;
    for (const detail::Picture::Disc& d : p.discs) {
        discs.push_back(
            {QColor(QString::fromStdString(d.color)), QPointF(d.centre.x(), d.centre.y()), d.radius});
    }
    detail::paintDiscs(painter, discs, style);
    detail::paintBands(painter, bands, crossings, style);
}

/// Paint the picture with QPainter (page units are the painter's units).
void paint(QPainter& painter, const detail::Picture& p, DrawingStyle style) {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(QRectF(0, 0, p.width, p.height), Qt::white);
    if (style == DrawingStyle::Band) {
        paintBandStrands(painter, p);
    } else {
        // A post as a disc of its colour edged with a thin line, under the strands.
        for (const detail::Picture::Disc& d : p.discs) {
            const QColor color(QString::fromStdString(d.color));
            painter.setPen(QPen(color.darker(160), 0.5 * p.lineWidth));
            painter.setBrush(color);
            painter.drawEllipse(QPointF(d.centre.x(), d.centre.y()), d.radius, d.radius);
        }
        for (const detail::Picture::Strand& s : p.strands) {
            QPainterPath path(QPointF(s.points[0].x(), s.points[0].y()));
            for (std::size_t i = 1; i < s.points.size(); ++i) {
                path.lineTo(s.points[i].x(), s.points[i].y());
            }
            painter.setPen(QPen(QColor(QString::fromStdString(s.color)), p.lineWidth, Qt::SolidLine,
                                Qt::RoundCap, Qt::RoundJoin));
            painter.setBrush(Qt::NoBrush);
            painter.drawPath(path);
        }
    }
    painter.setPen(Qt::NoPen);
    for (const detail::Picture::Arrow& a : p.arrows) {
        painter.setBrush(QColor(QString::fromStdString(a.color)));
        const QPointF tri[3] = {{a.tip.x(), a.tip.y()}, {a.left.x(), a.left.y()}, {a.right.x(), a.right.y()}};
        painter.drawPolygon(tri, 3);
    }
    if (!p.labels.empty()) {
        QFont font(QStringLiteral("sans-serif"));
        font.setPixelSize(std::max(1, int(std::lround(p.fontSize))));
        painter.setFont(font);
        painter.setPen(Qt::black);
        for (const detail::Picture::Label& l : p.labels) {
            const QRectF box(l.at.x() - 2.0 * p.fontSize, l.at.y() - p.fontSize, 4.0 * p.fontSize,
                             2.0 * p.fontSize);
            painter.drawText(box, Qt::AlignCenter, QString::fromStdString(l.text));
        }
    }
}

bool TextExporter::writeBandSvg(const Scene& scene, const std::filesystem::path& file,
                                const ExportOptions& options) {
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
        error_ = "band style pictures paint with Qt and need a QGuiApplication (the app and overunder-cli "
                 "create one)";
        return false;
    }
    const detail::Picture p = detail::layOut(scene, options, double(options.imageWidth));
    // Painted into memory, then written and checked in one piece.
    QBuffer out;
    out.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&out);
    const QSize size(int(std::lround(p.width)), std::max(1, int(std::lround(p.height))));
    svg.setSize(size);
    svg.setViewBox(QRectF(0, 0, p.width, p.height));
    svg.setTitle(QString::fromStdString(pictureTitle(scene, options)));
    svg.setDescription(QStringLiteral("Exported by Overunder: the ropes seen from above as bands, each "
                                      "under-strand broken at its crossing"));
    QPainter painter(&svg);
    paint(painter, p, DrawingStyle::Band);
    painter.end();
    error_ = io::writeFile(file, out.data());
    return error_.empty();
}

class PainterExporter : public DiagramExporter {
public:
    explicit PainterExporter(bool pdf) : pdf_(pdf) {}

    std::string name() const override { return pdf_ ? "pdf" : "png"; }
    std::string fileFilter() const override {
        return pdf_ ? "PDF knot diagram (*.pdf)" : "PNG knot diagram (*.png)";
    }
    std::string suffix() const override { return pdf_ ? "pdf" : "png"; }

protected:
    bool writeDrawn(const Scene& scene, const std::filesystem::path& file,
                    const ExportOptions& options) override {
        if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
            error_ = "PDF and PNG export paint with Qt and need a QGuiApplication (the app and overunder-cli "
                     "create one)";
            return false;
        }
        if (options.imageWidth < 16 || options.imageWidth > 20000) {
            error_ =
                "image width must be between 16 and 20000 pixels, not " + std::to_string(options.imageWidth);
            return false;
        }
        if (options.style == DrawingStyle::Tube) {
            return writeTubes(scene, file, options);
        }
        const detail::Picture p = detail::layOut(scene, options, double(options.imageWidth));
        // Painted into memory, then written and checked in one piece.
        QBuffer out;
        out.open(QIODevice::WriteOnly);
        if (pdf_) {
            // One point per page unit: the page is as large as the picture.
            QPdfWriter writer(&out);
            writer.setResolution(72);
            writer.setPageSize(QPageSize(QSizeF(p.width, p.height), QPageSize::Point));
            writer.setPageMargins(QMarginsF(0, 0, 0, 0));
            writer.setCreator(QStringLiteral("Overunder"));
            writer.setTitle(QString::fromStdString(pictureTitle(scene, options)));
            QPainter painter(&writer);
            paint(painter, p, options.style);
            painter.end();
        } else {
            QImage image(int(std::lround(p.width)), std::max(1, int(std::lround(p.height))),
                         QImage::Format_ARGB32_Premultiplied);
            image.fill(Qt::white);
            QPainter painter(&image);
            paint(painter, p, options.style);
            painter.end();
            image.setText(QStringLiteral("Title"), QString::fromStdString(pictureTitle(scene, options)));
            if (!image.save(&out, "PNG")) {
                error_ = file.string() + ": cannot encode the PNG image";
                return false;
            }
        }
        error_ = io::writeFile(file, out.data());
        return error_.empty();
    }

private:
    /// The ropes as shaded tubes (DrawingStyle::Tube): the ropes themselves, not a knot diagram.
    bool writeTubes(const Scene& scene, const std::filesystem::path& file, const ExportOptions& options) {
        const QSizeF size = detail::tubesSize(scene.objects, double(options.imageWidth));
        QBuffer out;
        out.open(QIODevice::WriteOnly);
        const QString title = QString::fromStdString(pictureTitle(scene, options));
        if (pdf_) {
            QPdfWriter writer(&out);
            writer.setResolution(72);
            writer.setPageSize(QPageSize(size, QPageSize::Point));
            writer.setPageMargins(QMarginsF(0, 0, 0, 0));
            writer.setCreator(QStringLiteral("Overunder"));
            writer.setTitle(title);
            QPainter painter(&writer);
            detail::paintTubes(painter, scene.objects, QRectF(QPointF(0, 0), size));
            painter.end();
        } else {
            QImage image(int(std::lround(size.width())), std::max(1, int(std::lround(size.height()))),
                         QImage::Format_ARGB32_Premultiplied);
            image.fill(Qt::white);
            QPainter painter(&image);
            detail::paintTubes(painter, scene.objects, QRectF(QPointF(0, 0), size));
            painter.end();
            image.setText(QStringLiteral("Title"), title);
            if (!image.save(&out, "PNG")) {
                error_ = file.string() + ": cannot encode the PNG image";
                return false;
            }
        }
        error_ = io::writeFile(file, out.data());
        return error_.empty();
    }

    bool pdf_;
};

} // namespace

std::string pictureTitle(const Scene& scene, const ExportOptions& options) {
    std::string title = "Knot diagram";
    if (!options.nameConvention) {
        return title;
    }
    knot::IdentifyOptions identifyOptions;
    identifyOptions.diagram = options.diagram;
    const knot::KnotIdentification id =
        knot::inConvention(knot::identify(scene, identifyOptions), *options.nameConvention);
    if (!id.knot.empty()) {
        title += ": " + id.knot +
                 (*options.nameConvention == knot::NameConvention::KnotInfo ? " (KnotInfo convention)"
                                                                            : " (Knot Atlas convention)");
    }
    return title;
}

std::unique_ptr<QGuiApplication> applicationForPainting(const char* name) {
    if (QCoreApplication::instance()) {
        return nullptr;
    }
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    static int argc = 1;
    static std::string program = name; // argv must outlive the application
    static char* argv[] = {program.data(), nullptr};
    return std::make_unique<QGuiApplication>(argc, argv);
}

namespace {

/// Every diagram format, in the order the CLI's help, the app's Export dialog and the Python module list
/// them: its name, how its exporter is made, and for a text format how it writes its text.
struct DiagramFormat {
    const char* name;
    std::function<std::unique_ptr<DiagramExporter>()> make;
    TextWriter text = nullptr;
};

DiagramFormat textFormat(const char* name, const char* filter, const char* suffix, TextWriter text,
                         bool paintsBands = false) {
    return {name,
            [=]() -> std::unique_ptr<DiagramExporter> {
                return std::make_unique<TextExporter>(name, filter, suffix, text, paintsBands);
            },
            text};
}

// The text formats' writers, as TextWriters.
std::string svgWriter(const Scene& scene, const ExportOptions& options, std::string&) {
    return detail::svgText(scene, options);
}
std::string tikzWriter(const Scene& scene, const ExportOptions& options, std::string&) {
    return detail::tikzText(scene, options);
}
std::string pdWriter(const Scene& scene, const ExportOptions& options, std::string&) {
    return detail::pdFileText(scene, options);
}
std::string gaussWriter(const Scene& scene, const ExportOptions& options, std::string&) {
    return detail::gaussFileText(scene, options);
}
std::string dtWriter(const Scene& scene, const ExportOptions& options, std::string& error) {
    return detail::dtFileText(scene, options, error).value_or(std::string());
}
std::string objWriter(const Scene& scene, const ExportOptions& options, std::string&) {
    return detail::objText(scene, options);
}
std::string xyzWriter(const Scene& scene, const ExportOptions&, std::string&) {
    return io::xyzText(scene);
}
std::string vectWriter(const Scene& scene, const ExportOptions&, std::string&) {
    return io::vectText(scene);
}
std::string lnkWriter(const Scene& scene, const ExportOptions&, std::string&) {
    return io::lnkText(scene);
}

const std::vector<DiagramFormat>& diagramFormats() {
    static const std::vector<DiagramFormat> formats = {
        textFormat("svg", "SVG knot diagram (*.svg)", "svg", svgWriter, true),
        {"pdf", [] { return std::unique_ptr<DiagramExporter>(std::make_unique<PainterExporter>(true)); }},
        {"png", [] { return std::unique_ptr<DiagramExporter>(std::make_unique<PainterExporter>(false)); }},
        textFormat("tikz", "TikZ picture for LaTeX (*.tikz *.tex)", "tikz", tikzWriter),
        // Each code its own suffix (all three were .txt, and one export replaced another's file).
        textFormat("pd", "PD code (*.pd *.txt)", "pd", pdWriter),
        textFormat("gauss", "Gauss code (*.gauss *.txt)", "gauss", gaussWriter),
        textFormat("dt", "DT code (*.dt *.txt)", "dt", dtWriter),
        textFormat("obj", "Wavefront OBJ of tubes and cloth (*.obj)", "obj", objWriter),
        textFormat("xyz", "3D curve, x y z per line, as KnotPlot reads (*.xyz *.txt)", "xyz", xyzWriter),
        textFormat("vect", "3D curve as Geomview VECT (*.vect)", "vect", vectWriter),
        textFormat("lnk", "PLink link projection, for SnapPy (*.lnk)", "lnk", lnkWriter),
    };
    return formats;
}

} // namespace

std::unique_ptr<DiagramExporter> createDiagramExporter(const std::string& name) {
    for (const DiagramFormat& f : diagramFormats()) {
        if (name == f.name) {
            return f.make();
        }
    }
    return nullptr;
}

bool DiagramExporter::write(const Scene& scene, const std::filesystem::path& file,
                            const ExportOptions& options) {
    error_.clear();
    if (options.layout == DiagramLayout::Rope) {
        return writeDrawn(scene, file, options);
    }
    knot::KnotLayoutOptions tidyOptions;
    if (const double r = knot::largestRopeRadius(scene); r > 0) {
        tidyOptions.radius = r;
    }
    const knot::KnotLayoutResult tidy = knot::tidyKnot(scene, options.diagram, tidyOptions);
    if (!tidy.scene) {
        error_ = "no tidy diagram: " + tidy.error;
        return false;
    }
    return writeDrawn(*tidy.scene, file, options);
}

std::vector<std::string> diagramExporterNames() {
    std::vector<std::string> names;
    for (const DiagramFormat& f : diagramFormats()) {
        names.emplace_back(f.name);
    }
    return names;
}

std::string exportText(const std::string& format, const Scene& scene, const ExportOptions& options,
                       std::string& error) {
    error.clear();
    for (const DiagramFormat& f : diagramFormats()) {
        if (format == f.name && f.text != nullptr) {
            return f.text(scene, options, error);
        }
    }
    error = "'" + format + "' is not a text format";
    return {};
}

} // namespace ou::exporters

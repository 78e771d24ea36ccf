// Exporters: SVG, TikZ, PDF, PNG pictures of the knot diagram, the codes as text, OBJ tubes and cloth.

#include "KnotScenes.h"
#include "TestScenes.h"
#include "TestSupport.h"
#include "export/Bands.h"
#include "export/Exporter.h"
#include "export/Picture.h"
#include "io/SceneFormat.h"
#include "knot/Diagram.h"

#include <QtCore/QFile>
#include <QtCore/QProcess>
#include <QtCore/QTemporaryDir>
#include <QtCore/QXmlStreamReader>
#include <QtGui/QGuiApplication>
#include <QtGui/QImage>
#include <QtGui/QPainter>
#include <QtTest/QtTest>

using namespace ou;
using namespace ou::test;

namespace {

void compareGolden(const std::string& actual, const QString& name) {
    ou::test::compareGolden(actual, "knot", name);
}

/// An SVG as the golden comparison reads it: each element in order, its name, its attributes that are not
/// geometry, its text, and its geometry as numbers (a path's points, a coordinate or size).
struct SvgElement {
    QString name;
    QMap<QString, QString> attributes; ///< all but the geometric ones
    QMap<QString, double> numbers;     ///< x, y, width, height, viewBox's size, font-size, stroke-width...
    QList<QPointF> points;             ///< a path's points, in order
    QString text;
};

QList<SvgElement> readSvg(const QString& svg, QString& error) {
    QList<SvgElement> out;
    QXmlStreamReader xml(svg);
    static const QStringList geometric = {"x",     "y",      "cx",        "cy",          "r",
                                          "width", "height", "font-size", "stroke-width"};
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            SvgElement e;
            e.name = xml.name().toString();
            for (const QXmlStreamAttribute& a : xml.attributes()) {
                const QString key = a.name().toString(), value = a.value().toString();
                bool number = false;
                const double v = value.toDouble(&number);
                if (key == "d") {
                    const QStringList tokens = value.split(' ', Qt::SkipEmptyParts);
                    for (int i = 0; i + 2 < tokens.size(); i += 3) {
                        e.points.push_back({tokens[i + 1].toDouble(), tokens[i + 2].toDouble()});
                    }
                    if (value.endsWith('Z')) {
                        e.attributes["closed"] = "Z";
                    }
                } else if (key == "viewBox") {
                    const QStringList box = value.split(' ', Qt::SkipEmptyParts);
                    for (int i = 0; i < box.size(); ++i) {
                        e.numbers["viewBox" + QString::number(i)] = box[i].toDouble();
                    }
                } else if (geometric.contains(key) && number) {
                    e.numbers[key] = v;
                } else {
                    e.attributes[key] = value;
                }
            }
            out.push_back(e);
        } else if (xml.isCharacters() && !xml.isWhitespace() && !out.isEmpty()) {
            out.back().text += xml.text().toString();
        }
    }
    if (xml.hasError()) {
        error = xml.errorString();
    }
    return out;
}

double polylineLength(const QList<QPointF>& points) {
    double length = 0;
    for (int i = 1; i < points.size(); ++i) {
        length += QLineF(points[i - 1], points[i]).length();
    }
    return length;
}

/// Compare an SVG with its golden file by structure, not by its coordinates' digits: the same elements in
/// the same order with the same classes, colours and texts, every number within `tolerance` pixels (a
/// size within 2%), and each path starting and ending within `tolerance` of the golden one's ends with a
/// length within 2% of it, however many points either has (a change of resampling moves the points, not
/// the drawing). OVERUNDER_UPDATE_GOLDEN=1 rewrites the file.
void compareSvgGolden(const std::string& actual, const QString& name, double tolerance = 1.5) {
    const QString path = ou::test::goldenPath("knot", name);
    if (qEnvironmentVariableIsSet("OVERUNDER_UPDATE_GOLDEN")) {
        ou::test::compareGolden(actual, "knot", name);
        return;
    }
    QString error;
    const QList<SvgElement> want = readSvg(ou::test::readTextFile(path), error);
    QVERIFY2(error.isEmpty() && !want.isEmpty(), qPrintable(path + ": " + error));
    const QList<SvgElement> got = readSvg(QString::fromStdString(actual), error);
    QVERIFY2(error.isEmpty(), qPrintable("not well-formed: " + error));
    QCOMPARE(got.size(), want.size());
    for (int i = 0; i < want.size(); ++i) {
        const SvgElement &g = got[i], &w = want[i];
        const QString where = QStringLiteral("%1: element %2 <%3>").arg(name).arg(i).arg(w.name);
        QCOMPARE(g.name, w.name);
        QVERIFY2(g.attributes == w.attributes, qPrintable(where + ": attributes differ"));
        QCOMPARE(g.text, w.text);
        QCOMPARE(g.numbers.keys(), w.numbers.keys());
        for (auto it = w.numbers.begin(); it != w.numbers.end(); ++it) {
            const double allowed = std::max(tolerance, 0.02 * std::abs(it.value()));
            QVERIFY2(std::abs(g.numbers[it.key()] - it.value()) <= allowed,
                     qPrintable(where + QStringLiteral(": %1 is %2, not %3")
                                            .arg(it.key())
                                            .arg(g.numbers[it.key()])
                                            .arg(it.value())));
        }
        QCOMPARE(g.points.isEmpty(), w.points.isEmpty());
        if (!w.points.isEmpty()) {
            QVERIFY2(QLineF(g.points.front(), w.points.front()).length() <= tolerance &&
                         QLineF(g.points.back(), w.points.back()).length() <= tolerance,
                     qPrintable(where + ": the path's ends moved"));
            const double length = polylineLength(w.points);
            QVERIFY2(std::abs(polylineLength(g.points) - length) <= std::max(tolerance, 0.02 * length),
                     qPrintable(where + QStringLiteral(": the path is %1 long, not %2")
                                            .arg(polylineLength(g.points))
                                            .arg(length)));
        }
    }
}

struct SvgStrands {
    int strands = 0;
    QList<QPointF> ends; ///< both end points of every strand path
    bool ok = false;
};

/// Parse the SVG (it must be well-formed XML) and collect its strand paths ("M x y L x y ...").
SvgStrands parseSvg(const QString& svg) {
    SvgStrands out;
    QXmlStreamReader xml(svg);
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QStringLiteral("path") &&
            xml.attributes().value("class") == QStringLiteral("strand")) {
            ++out.strands;
            const QStringList tokens = xml.attributes().value("d").toString().split(' ', Qt::SkipEmptyParts);
            QList<QPointF> points;
            for (int i = 0; i + 2 < tokens.size(); i += 3) {
                points.push_back({tokens[i + 1].toDouble(), tokens[i + 2].toDouble()});
            }
            if (!points.isEmpty()) {
                out.ends.push_back(points.front());
                out.ends.push_back(points.back());
            }
        }
    }
    out.ok = !xml.hasError();
    return out;
}

double toSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - a - t * ab).norm();
}

double cross(const Vec2& a, const Vec2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

bool insideTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
    return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

/// The distance from p to the filled triangle abc.
double toTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    if (insideTriangle(p, a, b, c)) {
        return 0.0;
    }
    return std::min({toSegment(p, a, b), toSegment(p, b, c), toSegment(p, c, a)});
}

/// Whether segment pq passes through the box of a crossing number (centred at `at`, its text's size).
bool throughBox(const Vec2& p, const Vec2& q, const Vec2& at, const Vec2& half) {
    // Sampled finely: the page's segments are a few pixels long.
    for (int k = 0; k <= 20; ++k) {
        const Vec2 x = p + (q - p) * (k / 20.0);
        if (std::abs(x.x() - at.x()) < half.x() && std::abs(x.y() - at.y()) < half.y()) {
            return true;
        }
    }
    return false;
}

} // namespace

class TestExport : public QObject {
    Q_OBJECT

private Q_SLOTS:

    void arrowsAndNumbersCoverNoCrossing() {
        // On the page: no arrowhead within a gap (the under-strand's break) of any crossing, nor over another
        // strand; no crossing number within half a gap of a crossing, nor crossed by a strand.
        exporters::ExportOptions options;
        options.crossingNumbers = options.orientationArrows = true;
        for (const char* name : {"3_1", "4_1", "8_17", "10_123", "Borromean rings", "7^2_1", "L6n1"}) {
            const Scene scene = test::knotLaidOut(name);
            const exporters::detail::Picture p = exporters::detail::layOut(scene, options, 800.0);
            const double gap = p.fontSize / knot::labelFontInGaps;
            QVERIFY(!p.crossings.empty());
            QCOMPARE(p.arrows.size(), scene.objects.size());
            QCOMPARE(p.labels.size(), p.crossings.size());
            for (const auto& a : p.arrows) {
                for (const Vec2& c : p.crossings) {
                    const double d = toTriangle(c, a.tip, a.left, a.right);
                    QVERIFY2(d > gap,
                             qPrintable(QStringLiteral("%1: an arrow %2 px from a crossing (gap %3 px)")
                                            .arg(name)
                                            .arg(d)
                                            .arg(gap)));
                }
                const Vec2 centre = (a.tip + a.left + a.right) / 3.0;
                for (const auto& s : p.strands) {
                    for (std::size_t k = 0; s.component != a.component && k + 1 < s.points.size(); ++k) {
                        QVERIFY2(toSegment(centre, s.points[k], s.points[k + 1]) > gap,
                                 qPrintable(QStringLiteral("%1: an arrow on another strand").arg(name)));
                    }
                }
            }
            for (const auto& l : p.labels) {
                const Vec2 half(0.3 * p.fontSize * double(l.text.size()), 0.4 * p.fontSize);
                for (const Vec2& c : p.crossings) {
                    QVERIFY2(
                        (c - l.at).cwiseAbs().x() > half.x() + 0.5 * gap ||
                            (c - l.at).cwiseAbs().y() > half.y() + 0.5 * gap,
                        qPrintable(
                            QStringLiteral("%1: number %2 on a crossing").arg(name).arg(l.text.c_str())));
                }
                for (const auto& s : p.strands) {
                    for (std::size_t k = 0; k + 1 < s.points.size(); ++k) {
                        QVERIFY2(!throughBox(s.points[k], s.points[k + 1], l.at, half),
                                 qPrintable(QStringLiteral("%1: a strand through number %2")
                                                .arg(name)
                                                .arg(l.text.c_str())));
                    }
                }
            }
        }
    }

    void numbersOnlyOnDrawnCrossings() {
        // An open rope's ends are joined outside the picture; a crossing of that closure is not drawn and
        // gets no number, and each drawn one gets its own (as the codes number them).
        const SceneLoadResult loaded =
            loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / "clove-hitch-steps.ovu");
        QVERIFY(loaded.scene);
        exporters::ExportOptions options;
        options.crossingNumbers = true;
        const exporters::detail::Picture p = exporters::detail::layOut(*loaded.scene, options, 800.0);
        const knot::Diagram d = knot::buildDiagram(*loaded.scene, options.diagram);
        int drawn = 0;
        for (const auto& c : d.crossings) {
            drawn += c.onClosure ? 0 : 1;
        }
        QVERIFY(drawn < int(d.crossings.size())); // the example has closure crossings
        QCOMPARE(int(p.labels.size()), drawn);
        QCOMPARE(int(p.crossings.size()), drawn);
    }
    void bandsLeaveAGapOnlyUnderTheStrandOver() {
        // A hairpin (a strand bent back round a turn as tight as its width) passing over a straight strand
        // broken under it, just before the turn: the white gap separates the broken strand's ends from the
        // hairpin, and never cuts into the hairpin's own band where it comes back (a white crescent at a
        // tight bend of the overhand's step sheet).
        const double w = 20.0, turn = 0.6 * w, x0 = 300.0, y0 = 200.0, cross = 295.0;
        exporters::detail::BandStyle style;
        style.width = w;
        style.outline = 2.0;
        style.halo = 3.2;
        std::vector<QPointF> hairpin;
        for (int i = 0; i <= 40; ++i) {
            hairpin.emplace_back(x0 - 200.0 + 5.0 * i, y0);
        }
        for (int i = 1; i < 20; ++i) {
            const double a = M_PI / 2 - M_PI * i / 20.0;
            hairpin.emplace_back(x0 + turn * std::cos(a), y0 + turn - turn * std::sin(a));
        }
        for (int i = 0; i <= 40; ++i) {
            hairpin.emplace_back(x0 - 5.0 * i, y0 + 2.0 * turn);
        }
        // The broken strand: vertical at x = cross, from above, stopping short of the hairpin's upper leg.
        const double stop = 0.5 * w + style.outline + 0.5 * style.halo;
        const std::vector<exporters::detail::BandStrand> strands{
            {QColor("#2980b9"), hairpin, {}, 0.0},
            {QColor("#c0392b"), {QPointF(cross, 60), QPointF(cross, y0 - stop)}, {}, 0.0}};
        QImage image(400, 400, QImage::Format_RGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        exporters::detail::paintBands(painter, strands, {QPointF(cross, y0)}, style);
        painter.end();
        // From the hairpin's upper leg down through its lower leg, below the crossing and towards the turn:
        // band and outline, never the page's white.
        for (double x = x0 - 60; x <= x0 - 4; x += 2) {
            for (double y = y0 + 0.5 * w; y <= y0 + 2.0 * turn + 0.4 * w; y += 1) {
                QVERIFY2(qGray(image.pixel(int(x), int(y))) < 240,
                         qPrintable(QStringLiteral("white at (%1, %2)").arg(x).arg(y)));
            }
        }
        // The gap is there: white between the broken strand's end and the hairpin's outline.
        QCOMPARE(image.pixel(int(cross), int(y0 - 0.5 * w - style.outline - 0.5)), QColor(Qt::white).rgb());
    }

    void everyFormatIsRegistered() {
        for (const std::string& name : exporters::diagramExporterNames()) {
            const auto e = exporters::createDiagramExporter(name);
            QVERIFY2(e, name.c_str());
            QCOMPARE(e->name(), name);
            QVERIFY(
                QString::fromStdString(e->fileFilter()).contains("*." + QString::fromStdString(e->suffix())));
        }
        QVERIFY(!exporters::createDiagramExporter("bmp"));
    }

    void svgMatchesGoldenFile() {
        std::string error;
        exporters::ExportOptions options;
        compareSvgGolden(exporters::exportText("svg", torusKnotScene(3, false), options, error),
                         "trefoil-right.svg");
        options.crossingNumbers = options.orientationArrows = true;
        compareSvgGolden(exporters::exportText("svg", hopfScene(), options, error),
                         "hopf-numbers-arrows.svg");
    }

    void svgHasOneGapPerCrossing_data() {
        QTest::addColumn<int>("which");
        QTest::newRow("trefoil") << 0;
        QTest::newRow("cinquefoil") << 1;
        QTest::newRow("Hopf link") << 2;
        QTest::newRow("Borromean rings, turned (8 crossings)") << 3;
    }

    void svgHasOneGapPerCrossing() {
        QFETCH(int, which);
        const Scene scene = which == 0   ? torusKnotScene(3, false)
                            : which == 1 ? torusKnotScene(5, false, 400)
                            : which == 2 ? hopfScene()
                                         : borromeanScene();
        const int crossings = int(knot::buildDiagram(scene).crossingCount());
        QVERIFY(crossings >= 2);
        std::string error;
        const SvgStrands svg =
            parseSvg(QString::fromStdString(exporters::exportText("svg", scene, {}, error)));
        QVERIFY(svg.ok);
        // Closed curves: every gap ends one strand and starts the next, so strands = gaps = crossings.
        QCOMPARE(svg.strands, crossings);
        // And every strand end is at a gap: another strand end is just across it.
        for (int i = 0; i < svg.ends.size(); ++i) {
            double nearest = 1e9;
            for (int j = 0; j < svg.ends.size(); ++j) {
                if (j != i) {
                    nearest = std::min(nearest, QLineF(svg.ends[i], svg.ends[j]).length());
                }
            }
            QVERIFY2(nearest < 60.0, qPrintable(QString::number(nearest)));
        }
    }

    void tikzMatchesGoldenFile() {
        std::string error;
        exporters::ExportOptions options;
        options.crossingNumbers = true;
        const std::string tikz = exporters::exportText("tikz", torusKnotScene(3, false), options, error);
        QVERIFY(tikz.find("\\begin{tikzpicture}") != std::string::npos);
        compareGolden(tikz, "trefoil-right.tikz");
    }

    void codesMatchGoldenFiles() {
        QTemporaryDir dir;
        const Scene scene = torusKnotScene(3, false);
        std::string all;
        for (const char* format : {"pd", "gauss", "dt"}) {
            const auto e = exporters::createDiagramExporter(format);
            const QString file = dir.filePath(format);
            QVERIFY2(e->write(scene, file.toStdString(), {}), e->errorString().c_str());
            all += "# " + std::string(format) + "\n" + readTextFile(file).toStdString();
        }
        compareGolden(all, "trefoil-right.txt");
    }

    void dtOfALinkFailsAndKeepsTheOldFile() {
        QTemporaryDir dir;
        const QString file = dir.filePath("codes.txt");
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("old");
        }
        const auto e = exporters::createDiagramExporter("dt");
        QVERIFY(!e->write(hopfScene(), file.toStdString(), {}));
        QVERIFY(QString::fromStdString(e->errorString()).contains("2 components"));
        QCOMPARE(readTextFile(file), QStringLiteral("old"));
    }

    void unwritablePlaceIsAnError() {
        const auto e = exporters::createDiagramExporter("svg");
        QVERIFY(!e->write(torusKnotScene(3, false), "/nonexistent-directory/x.svg", {}));
        QVERIFY(QString::fromStdString(e->errorString()).contains("/nonexistent-directory/x.svg"));
    }

    void pngIsAPictureOfTheRopes() {
        QTemporaryDir dir;
        const QString file = dir.filePath("trefoil.png");
        exporters::ExportOptions options;
        options.imageWidth = 300;
        options.crossingNumbers = true;
        const auto e = exporters::createDiagramExporter("png");
        QVERIFY2(e->write(torusKnotScene(3, false), file.toStdString(), options), e->errorString().c_str());
        const QImage image(file);
        QCOMPARE(image.width(), 300);
        QVERIFY(image.height() > 200);
        QCOMPARE(image.pixelColor(0, 0), QColor(Qt::white)); // the margin
        int rope = 0;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                rope += image.pixelColor(x, y) == QColor("#2980b9") ? 1 : 0;
            }
        }
        QVERIFY2(rope > 1000, qPrintable(QString::number(rope)));
    }

    void pdfIsAPdf() {
        QTemporaryDir dir;
        const QString file = dir.filePath("trefoil.pdf");
        const auto e = exporters::createDiagramExporter("pdf");
        QVERIFY2(e->write(torusKnotScene(3, false), file.toStdString(), {}), e->errorString().c_str());
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        QVERIFY(bytes.startsWith("%PDF-"));
        QVERIFY(bytes.size() > 500);
    }

    void objHasTubesAndCloth() {
        Scene scene = torusKnotScene(3, false, 50);
        scene.objects.push_back(overhandRope("open", true, 8.0, "#c0392b"));
        SceneObject cloth;
        cloth.id = "sheet";
        cloth.shape =
            Cloth{0.05, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}}, "", {}};
        scene.objects.push_back(cloth);
        std::string error;
        exporters::ExportOptions options;
        options.tubeSides = 8;
        const QString obj = QString::fromStdString(exporters::exportText("obj", scene, options, error));
        const std::size_t openPoints = scene.objects[1].rope().points.size();
        int vertices = 0, faces = 0, objects = 0;
        bool inRange = true;
        const int expectedVertices = 50 * 8 + int(openPoints) * 8 + 2 + 4;
        for (const QString& line : obj.split('\n')) {
            if (line.startsWith("v ")) {
                ++vertices;
            } else if (line.startsWith("f ")) {
                ++faces;
                for (const QString& index : line.mid(2).split(' ')) {
                    inRange = inRange && index.toInt() >= 1 && index.toInt() <= expectedVertices;
                }
            } else if (line.startsWith("o ")) {
                ++objects;
            }
        }
        QCOMPARE(objects, 3);
        QCOMPARE(vertices, expectedVertices);
        // Closed tube: 2 triangles per side per segment; open tube: one segment fewer plus two caps; cloth.
        QCOMPARE(faces, 50 * 8 * 2 + int(openPoints - 1) * 8 * 2 + 2 * 8 + 2);
        QVERIFY(inRange);
    }

    void picturesNameTheKnotInTheConventionAsked() {
        // --convention titles a picture with its knot's name as identify gives it in that convention: the
        // example trefoil is the Knot Atlas's 3_1, which KnotInfo calls 3_1* (it takes the other mirror image
        // for 3_1). Without it the title stays "Knot diagram"; codes have no place for a name.
        QTemporaryDir dir;
        const QString trefoil = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/trefoil.ovu");
        const auto run = [&](const QStringList& extra, const QString& format, QByteArray& out) {
            const QString file = dir.filePath("out." + format);
            QFile::remove(file);
            QProcess cli;
            cli.start(QStringLiteral(OVERUNDER_CLI),
                      QStringList{"export", trefoil, "--format", format, "-o", file} + extra);
            cli.waitForFinished(test::processTimeoutMs);
            QFile f(file);
            out = f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
            return cli.exitCode();
        };
        QByteArray svg;
        QCOMPARE(run({}, "svg", svg), 0);
        QVERIFY(svg.contains("<title>Knot diagram</title>"));
        QCOMPARE(run({"--convention", "knotatlas"}, "svg", svg), 0);
        QVERIFY2(svg.contains("<title>Knot diagram: 3_1 (Knot Atlas convention)</title>"),
                 svg.left(400).constData());
        QCOMPARE(run({"--convention", "knotinfo"}, "svg", svg), 0);
        QVERIFY2(svg.contains("<title>Knot diagram: 3_1* (KnotInfo convention)</title>"),
                 svg.left(400).constData());
        QByteArray tikz;
        QCOMPARE(run({"--convention", "knotinfo"}, "tikz", tikz), 0);
        QVERIFY(tikz.contains("\n% Knot diagram: 3_1* (KnotInfo convention)\n"));
        QByteArray png;
        QCOMPARE(run({"--convention", "knotinfo"}, "png", png), 0);
        QCOMPARE(QImage::fromData(png).text("Title"),
                 QStringLiteral("Knot diagram: 3_1* (KnotInfo convention)"));
        QByteArray pd;
        QCOMPARE(run({"--convention", "knotinfo"}, "pd", pd), 2);
        QVERIFY(pd.isEmpty());
        QCOMPARE(run({"--convention", "rolfsen"}, "svg", svg), 2);
    }

    void cliExportWritesEveryFormat() {
        QTemporaryDir dir;
        const QString scene = dir.filePath("trefoil.ovu");
        QVERIFY(saveScene(torusKnotScene(3, false), scene.toStdString()).empty());
        for (const std::string& format : exporters::diagramExporterNames()) {
            const QString out = dir.filePath("out." + QString::fromStdString(format));
            QProcess cli;
            cli.start(QStringLiteral(OVERUNDER_CLI),
                      {"export", scene, "--format", QString::fromStdString(format), "-o", out, "--numbers"});
            QVERIFY(cli.waitForFinished(test::processTimeoutMs));
            QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
            QVERIFY2(QFile(out).size() > 0, format.c_str());
        }
        QProcess bad;
        bad.start(QStringLiteral(OVERUNDER_CLI),
                  {"export", scene, "--format", "bmp", "-o", dir.filePath("x")});
        QVERIFY(bad.waitForFinished(test::processTimeoutMs));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(bad.readAllStandardError().contains("unknown format"));
    }
};

int main(int argc, char** argv) {
    // PNG and PDF painting needs a QGuiApplication; no window is shown.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QGuiApplication app(argc, argv);
    TestExport test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_export.moc"

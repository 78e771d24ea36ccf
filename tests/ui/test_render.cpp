// The renderer draws real frames under Xvfb: every example shows something, and at each crossing of the
// trefoil (found from the scene) the upper strand is the one drawn on top.

#include "OffscreenRenderer.h"
#include "SceneProbe.h"
#include "TestSupport.h"
#include "io/SceneFormat.h"

#include <QDir>
#include <QtTest>

using namespace ou;
using namespace ou::ui;

namespace {

Scene loadExample(const QString& name) {
    return test::loadExample(name.toStdString());
}

/// Save the image when OVERUNDER_TEST_IMAGES names a folder (to look at what the test saw).
void keep(const QImage& image, const QString& name) {
    const QByteArray folder = qgetenv("OVERUNDER_TEST_IMAGES");
    if (!folder.isEmpty()) {
        image.save(QDir(QString::fromLocal8Bit(folder)).filePath(name + ".png"));
    }
}

QPoint pixelOf(const Camera& camera, const Vec3& world) {
    const QPointF p = camera.project(world);
    return {int(std::lround(p.x())), int(std::lround(p.y()))};
}

} // namespace

class TestRender : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void exampleFrameIsNotBlank_data() {
        QTest::addColumn<QString>("example");
        for (const QString& name :
             QDir(OVERUNDER_EXAMPLES_DIR).entryList({"*.ovu"}, QDir::Files, QDir::Name)) {
            QTest::newRow(qPrintable(name)) << QFileInfo(name).completeBaseName();
        }
    }

    void exampleFrameIsNotBlank() {
        QFETCH(QString, example);
        const Scene scene = loadExample(example);
        OffscreenRenderer offscreen(QSize(640, 400));
        QVERIFY2(offscreen.error().isEmpty(), qPrintable(offscreen.error()));
        offscreen.setScene(scene);
        const QImage image = offscreen.grab();
        keep(image, example);
        QCOMPARE(image.size(), QSize(640, 400));

        // Count pixels that are neither ground nor background, and pixels near each object's colour.
        int drawn = 0;
        std::vector<int> near(scene.objects.size(), 0);
        for (int y = 0; y < image.height(); y += 2) {
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                const double ground = colorDistanceToShades(c, SceneRenderer::groundColor());
                if (ground > 0.08 && test::colorDistance(c, SceneRenderer::backgroundColor()) > 0.05) {
                    ++drawn;
                }
                for (std::size_t o = 0; o < scene.objects.size(); ++o) {
                    if (colorDistanceToShades(c, QColor(QString::fromStdString(scene.objects[o].color))) <
                        0.06) {
                        ++near[o];
                    }
                }
            }
        }
        const int samples = (image.width() / 2) * (image.height() / 2);
        QVERIFY2(drawn > samples / 50,
                 qPrintable(QString("only %1 of %2 samples show an object").arg(drawn).arg(samples)));
        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            QVERIFY2(near[o] > 50, qPrintable(QString("object %1 (%2) hardly shows: %3 samples")
                                                  .arg(QString::fromStdString(scene.objects[o].id),
                                                       QString::fromStdString(scene.objects[o].color))
                                                  .arg(near[o])));
        }
    }

    // The trefoil is one rope of one colour, so the strands are told apart by the hover highlight: lighting
    // up the stretch of the over strand at a crossing must change the pixel there, lighting up the under
    // strand must not (it is hidden under the other).
    void trefoilUpperStrandIsDrawnOver() {
        const Scene scene = loadExample("trefoil");
        const std::vector<test::Crossing> crossings = test::crossings(scene);
        QCOMPARE(int(crossings.size()), 3);
        OffscreenRenderer offscreen(QSize(1280, 800));
        QVERIFY2(offscreen.error().isEmpty(), qPrintable(offscreen.error()));
        offscreen.setScene(scene);
        const QImage plain = offscreen.grab();
        keep(plain, "trefoil-plain");
        int k = 0;
        for (const test::Crossing& crossing : crossings) {
            QVERIFY2(crossing.over.z - crossing.under.z > 0.5,
                     "the example's strands should differ in height");
            const double radius = scene.objects[std::size_t(crossing.over.object)].rope().radius;
            const QPoint pixel = pixelOf(
                offscreen.camera(), Vec3(crossing.point.x(), crossing.point.y(), crossing.over.z + radius));
            offscreen.renderer().setHover(Hover{crossing.over.object, crossing.over.param});
            const QImage overLit = offscreen.grab();
            offscreen.renderer().setHover(Hover{crossing.under.object, crossing.under.param});
            const QImage underLit = offscreen.grab();
            keep(overLit, QString("trefoil-over-%1").arg(k));
            keep(underLit, QString("trefoil-under-%1").arg(k++));
            const QColor base = test::meanColor(plain, pixel.x(), pixel.y());
            const double overChange =
                test::colorDistance(test::meanColor(overLit, pixel.x(), pixel.y()), base);
            const double underChange =
                test::colorDistance(test::meanColor(underLit, pixel.x(), pixel.y()), base);
            QVERIFY2(overChange > 0.15, qPrintable(QString("over strand not on top at (%1, %2): change %3")
                                                       .arg(pixel.x())
                                                       .arg(pixel.y())
                                                       .arg(overChange)));
            QVERIFY2(underChange < 0.03,
                     qPrintable(QString("under strand shows through at (%1, %2): change %3")
                                    .arg(pixel.x())
                                    .arg(pixel.y())
                                    .arg(underChange)));
        }
    }

    // Two ropes of different colours: at each crossing the pixel takes the colour of the rope on top.
    void hopfLinkCrossingsShowTheUpperRopesColour() {
        const Scene scene = loadExample("hopf-link");
        const std::vector<test::Crossing> crossings = test::crossings(scene);
        QVERIFY(crossings.size() >= 2);
        OffscreenRenderer offscreen(QSize(1280, 800));
        QVERIFY2(offscreen.error().isEmpty(), qPrintable(offscreen.error()));
        offscreen.setScene(scene);
        const QImage image = offscreen.grab();
        keep(image, "hopf-link-crossings");
        for (const test::Crossing& crossing : crossings) {
            if (crossing.over.object == crossing.under.object) {
                continue;
            }
            const double radius = scene.objects[std::size_t(crossing.over.object)].rope().radius;
            const QPoint pixel = pixelOf(
                offscreen.camera(), Vec3(crossing.point.x(), crossing.point.y(), crossing.over.z + radius));
            const QColor seen = test::meanColor(image, pixel.x(), pixel.y());
            const QColor over(QString::fromStdString(scene.objects[std::size_t(crossing.over.object)].color));
            const QColor under(
                QString::fromStdString(scene.objects[std::size_t(crossing.under.object)].color));
            QVERIFY2(colorDistanceToShades(seen, over) < colorDistanceToShades(seen, under),
                     qPrintable(
                         QString("pixel %1 at (%2, %3) is closer to the lower rope's %4 than the upper's %5")
                             .arg(seen.name())
                             .arg(pixel.x())
                             .arg(pixel.y())
                             .arg(under.name(), over.name())));
        }
    }

    // The orbit view (perspective, tilted) sees the rope from the side: still drawn, and the ground's
    // horizon leaves background above it.
    void orbitViewDrawsTheSceneInPerspective() {
        const Scene scene = loadExample("square-knot");
        OffscreenRenderer offscreen(QSize(640, 400));
        QVERIFY2(offscreen.error().isEmpty(), qPrintable(offscreen.error()));
        offscreen.setScene(scene);
        offscreen.camera().setOrbitView(scene.bounds());
        QCOMPARE(offscreen.camera().projection(), Camera::Projection::Perspective);
        const QImage image = offscreen.grab();
        keep(image, "square-knot-orbit");
        int objectPixels = 0;
        for (int y = 0; y < image.height(); y += 2) {
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                for (const SceneObject& object : scene.objects) {
                    objectPixels +=
                        colorDistanceToShades(c, QColor(QString::fromStdString(object.color))) < 0.06;
                }
            }
        }
        QVERIFY2(objectPixels > 400, qPrintable(QString("%1 object samples").arg(objectPixels)));
        // Orbiting moves the picture.
        offscreen.camera().orbit(QPointF(80, 0));
        QVERIFY(offscreen.grab() != image);
    }

private:
    /// Distance from c to the nearest shade (a multiple) of `base`: lighting scales colours.
    static double colorDistanceToShades(QColor c, QColor base) {
        const double b[3] = {base.redF(), base.greenF(), base.blueF()};
        const double v[3] = {c.redF(), c.greenF(), c.blueF()};
        const double bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
        const double s =
            bb > 0.0 ? std::clamp((v[0] * b[0] + v[1] * b[1] + v[2] * b[2]) / bb, 0.2, 1.6) : 0.0;
        return std::sqrt(std::pow(v[0] - s * b[0], 2) + std::pow(v[1] - s * b[1], 2) +
                         std::pow(v[2] - s * b[2], 2));
    }
};

QTEST_MAIN(TestRender)
#include "test_render.moc"

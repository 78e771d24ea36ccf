// HiDPI: with a device pixel ratio of 2 the view renders twice as many pixels in each direction, and mouse
// input (in logical pixels) still lands where the picture shows it.

#include "MainWindow.h"
#include "SceneProbe.h"
#include "Tools.h"
#include "Viewport.h"
#include "io/SceneFormat.h"

#include <QMouseEvent>
#include <QtTest>

using namespace ou;
using namespace ou::ui;

class TestHiDpi : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void viewRendersAtTheDevicePixelRatioAndPicksInLogicalPixels() {
        MainWindow window;
        window.setErrorDialogsEnabled(false);
        window.resize(800, 500);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.openFile(OVERUNDER_EXAMPLES_DIR "/trefoil.ovu");
        window.tasks()->wait();
        window.layerIndex()->wait(); // the planar map the layer count reads, made off the UI thread
        Viewport* view = window.viewport();
        QCOMPARE(view->devicePixelRatio(), 2.0);

        const QImage frame = view->grabFramebuffer();
        QCOMPARE(frame.size(), view->size() * 2);

        // The pixel (in device pixels) at a crossing shows the rope, and hovering there (logical pixels)
        // counts the two strands.
        const Scene& scene = window.document()->scene();
        const auto crossings = test::crossings(scene);
        QVERIFY(!crossings.empty());
        const test::Crossing& c = crossings.front();
        const QPointF logical = view->camera().project(Vec3(c.point.x(), c.point.y(), c.over.z));
        const QColor seen = frame.pixelColor(int(2 * logical.x()), int(2 * logical.y()));
        const QColor rope(QString::fromStdString(scene.objects[0].color));
        QVERIFY2(seen.blue() > seen.red() + 40,
                 qPrintable(seen.name() + " is not the rope's " + rope.name()));
        QMouseEvent move(QEvent::MouseMove, logical, view->mapToGlobal(logical), Qt::NoButton, Qt::NoButton,
                         Qt::NoModifier);
        QApplication::sendEvent(view, &move);
        QCOMPARE(window.statusLayersText(), QString("Layers: 2"));
    }
};

int main(int argc, char* argv[]) {
    qputenv("QT_SCALE_FACTOR", "2");
    QStandardPaths::setTestModeEnabled(true);
    QSurfaceFormat::setDefaultFormat(Viewport::windowFormat());
    QApplication app(argc, argv);
    TestHiDpi test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_hidpi.moc"

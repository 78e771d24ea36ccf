// The main window under Xvfb with a real OpenGL view: outliner edits go through the undo stack, a bad file
// shows the loader's message and keeps the scene, the view draws, and mouse drags on the view draw and drag
// ropes over and under, with undo and Escape restoring the scene exactly.

#include "Autosave.h"
#include "ExampleDialog.h"
#include "ExportDialogs.h"
#include "HelpDialogs.h"
#include "KnotStatus.h"
#include "LayerMap.h"
#include "MainWindow.h"
#include "NewKnotDialog.h"
#include "ObjectCommands.h"
#include "OutlinerModel.h"
#include "SceneCommands.h"
#include "SceneProbe.h"
#include "StepsDock.h"
#include "TestScenes.h"
#include "TestSupport.h"
#include "Tools.h"
#include "Viewport.h"
#include "check/SceneCheck.h"
#include "io/SceneFormat.h"
#include "knot/Identify.h"
#include "knot/KnotLayout.h"
#include "layers/ApparentLayers.h"
#include "swap/LayerSwap.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QImageReader>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>
#include <QtTest>
#include <algorithm>

using namespace ou;
using namespace ou::ui;

namespace {

const QString trefoil = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/trefoil.ovu");

void sendMouse(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QMouseEvent event(type, pos, widget->mapToGlobal(pos), button, buttons, modifiers);
    QApplication::sendEvent(widget, &event);
}

/// Press at the first point, move through the others, release at the last: a left drag on the view.
void leftDrag(QWidget* widget, const std::vector<QPointF>& path,
              Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    sendMouse(widget, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton, modifiers);
    for (std::size_t i = 1; i < path.size(); ++i) {
        sendMouse(widget, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton, modifiers);
    }
    sendMouse(widget, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton, modifiers);
}

/// Save the view's frame when OVERUNDER_TEST_IMAGES names a folder (to look at what the test saw).
void keep(QOpenGLWidget* view, const QString& name) {
    const QByteArray folder = qgetenv("OVERUNDER_TEST_IMAGES");
    if (!folder.isEmpty()) {
        view->grabFramebuffer().save(QDir(QString::fromLocal8Bit(folder)).filePath(name + ".png"));
    }
}

/// Save a picture of the whole window when OVERUNDER_TEST_IMAGES names a folder.
void keepWindow(QWidget* window, const QString& name) {
    const QByteArray folder = qgetenv("OVERUNDER_TEST_IMAGES");
    if (!folder.isEmpty()) {
        window->grab().save(QDir(QString::fromLocal8Bit(folder)).filePath(name + ".png"));
    }
}

/// Points between two screen positions.
std::vector<QPointF> line(QPointF a, QPointF b, int steps = 24) {
    std::vector<QPointF> points;
    for (int i = 0; i <= steps; ++i) {
        points.push_back(a + (b - a) * (double(i) / steps));
    }
    return points;
}

SceneObject straightRope(const std::string& id, Vec2 from, Vec2 to, double radius, const std::string& color) {
    std::vector<Vec3> points;
    const int n = int(std::ceil((to - from).norm() / radius));
    for (int i = 0; i <= n; ++i) {
        const Vec2 p = from + (to - from) * (double(i) / n);
        points.emplace_back(p.x(), p.y(), radius);
    }
    return test::ropeObject(id, std::move(points), radius, false, color);
}

/// Two parallel ropes along x, at y = 0 and y = 3.
Scene twoRopes(double halfLength = 6.0) {
    Scene scene;
    scene.objects.push_back(straightRope("a", {-halfLength, 0}, {halfLength, 0}, 0.5, "#2980b9"));
    scene.objects.push_back(straightRope("b", {-halfLength, 3}, {halfLength, 3}, 0.5, "#c0392b"));
    return scene;
}

/// The crossings between ropes `first` and `second` (by index), each with the height of both strands.
std::vector<test::Crossing> crossingsBetween(const Scene& scene, int first, int second) {
    std::vector<test::Crossing> result;
    for (const test::Crossing& c : test::crossings(scene)) {
        if ((c.over.object == first && c.under.object == second) ||
            (c.over.object == second && c.under.object == first)) {
            result.push_back(c);
        }
    }
    return result;
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<MainWindow> window_;
    QTemporaryDir cache_;

    void openAndWait(const QString& path) {
        window_->openFile(path);
        window_->tasks()->wait();
    }

    void showScene(Scene scene) {
        window_->document()->reset(std::move(scene), {});
        window_->viewport()->viewTop();
        QCoreApplication::processEvents();
    }

    QPointF screenOf(const Vec3& world) { return window_->viewport()->camera().project(world); }

    /// The frames the view draws while a click at `point` swaps the shown scene, with the undo entries
    /// there were at each, until the swap is done and shown.
    struct SwapFrame {
        std::vector<SceneObject> objects;
        int entries;
    };
    std::vector<SwapFrame> framesOfSwapAt(const Vec2& point) {
        QUndoStack* stack = window_->document()->undoStack();
        std::vector<SwapFrame> frames;
        Viewport* view = window_->viewport();
        const auto connection = connect(view, &QOpenGLWidget::frameSwapped, this, [&] {
            frames.push_back({view->drawnObjects(), stack->count()});
        });
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier,
                          screenOf(Vec3(point.x(), point.y(), 0)).toPoint());
        waitForSwaps();
        QTest::qWait(100);
        disconnect(connection);
        return frames;
    }

    /// Until no swap is queued or running.
    void waitForSwaps() {
        QTRY_VERIFY_WITH_TIMEOUT(window_->swapTool()->isIdle() && !window_->tasks()->isRunning(), 30000);
        QCoreApplication::processEvents();
    }

    /// A left click on the view, as the user makes it, and its swap done.
    void clickAndWait(QPointF at) {
        sendMouse(window_->viewport(), QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        sendMouse(window_->viewport(), QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
        waitForSwaps();
    }

    /// A knot as `overunder-cli new --knot NAME` lays it out.
    static Scene knotNamed(const std::string& name) {
        const knot::KnotReadResult read = knot::readKnot(knot::KnotSource::Name, name);
        if (!read.code) {
            return {};
        }
        knot::KnotLayoutResult laid = knot::layOutKnot(*read.code);
        return laid.scene ? std::move(*laid.scene) : Scene{};
    }

    /// Whether the crossing nearest `at` has the same strand over in both scenes (of one rope each: the
    /// strand by its place along the rope).
    static bool sameHandsAt(const Scene& a, const Scene& b, const Vec2& at) {
        const auto nearest = [&](const Scene& scene) {
            const auto all = test::crossings(scene);
            return *std::min_element(all.begin(), all.end(), [&](const auto& p, const auto& q) {
                return (p.point - at).norm() < (q.point - at).norm();
            });
        };
        const test::Crossing x = nearest(a), y = nearest(b);
        const double n = double(a.objects[std::size_t(x.over.object)].pointCount());
        const double d = std::abs(x.over.param - y.over.param);
        return x.over.object == y.over.object && std::min(d, n - d) < 4.0;
    }

private Q_SLOTS:
    void clickAtATrefoilCrossingSwapsItAndUndoRestores() {
        openAndWait(trefoil);
        window_->viewport()->viewTop();
        QCoreApplication::processEvents();
        QVERIFY(window_->viewport()->tool() == static_cast<Tool*>(window_->swapTool())); // the default tool
        const Scene original = window_->document()->scene().clone();
        const auto before = test::crossings(original);
        QCOMPARE(int(before.size()), 3);
        QCOMPARE(knot::identify(original).knot.substr(0, 3), std::string("3_1"));

        // A left click on the first crossing, as the user would.
        const QPointF at = screenOf(Vec3(before[0].point.x(), before[0].point.y(), 0.0));
        sendMouse(window_->viewport(), QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        sendMouse(window_->viewport(), QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
        window_->tasks()->wait();
        QCoreApplication::processEvents();

        const Scene swapped = window_->document()->scene().clone();
        QVERIFY2(!(swapped == original), qPrintable(window_->statusBar()->currentMessage()));
        const auto after = test::crossings(swapped);
        QCOMPARE(int(after.size()), 3);
        // The clicked crossing changed hands, the other two did not: the trefoil became an unknot.
        int flipped = 0;
        for (const auto& c : before) {
            const auto it = std::min_element(after.begin(), after.end(), [&](const auto& a, const auto& b) {
                return (a.point - c.point).norm() < (b.point - c.point).norm();
            });
            const bool same = std::abs(it->over.param - c.over.param) < 4.0;
            flipped += same ? 0 : 1;
            if ((c.point - before[0].point).norm() < 1e-9) {
                QVERIFY(!same);
            }
        }
        QCOMPARE(flipped, 1);
        QCOMPARE(knot::identify(swapped).knot, std::string("0_1"));

        // Undo restores the scene exactly; redo swaps again.
        window_->document()->undoStack()->undo();
        QVERIFY(window_->document()->scene() == original);
        window_->document()->undoStack()->redo();
        QVERIFY(window_->document()->scene() == swapped);
    }

    void clickingAgainSwapsACrossingBack() {
        // A trefoil crossing has one valid result: the first click swaps it, the second at the same place
        // swaps the result back (a swap of its own, with its own undo entry); undo takes both back exactly.
        openAndWait(trefoil);
        window_->viewport()->viewTop();
        QCoreApplication::processEvents();
        const Scene original = window_->document()->scene().clone();
        const auto crossings = test::crossings(original);
        const Vec2 point = crossings[0].point;
        const QPointF at = screenOf(Vec3(point.x(), point.y(), 0.0));
        QUndoStack* stack = window_->document()->undoStack();
        clickAndWait(at);
        const Scene swapped = window_->document()->scene().clone();
        QVERIFY(!sameHandsAt(swapped, original, point));
        QVERIFY2(window_->statusBar()->currentMessage().contains("click again to swap back"),
                 qPrintable(window_->statusBar()->currentMessage()));
        clickAndWait(at);
        QVERIFY(sameHandsAt(window_->document()->scene(), original, point));
        QCOMPARE(stack->count(), 2);
        QCOMPARE(stack->command(1)->text(), QStringLiteral("Swap layers"));
        stack->undo();
        QVERIFY(window_->document()->scene() == swapped);
        stack->undo();
        QVERIFY(window_->document()->scene() == original);
    }

    void tenFastClicksAreTenSwaps() {
        // Issue 32: ten clicks 50 ms apart on one crossing of 8_17 are ten swaps, in order, each on the
        // result of the one before (none lost while another runs): the crossing ends as ten swaps one by one
        // in core leave it, with ten undo entries.
        Scene knot = knotNamed("8_17");
        // Each swap and its settle move the crossing a little (at the first crossing 0.18 after one, 0.71
        // after five, the rope's radius being 0.5, and the sixth click at one point missed it): the clicks
        // follow the crossing, as ten swaps in core do, each at the crossing where the last one left it.
        const Vec2 point = test::crossings(knot).front().point;
        Scene reference = knot.clone();
        Vec2 followed = point;
        for (int k = 0; k < 10; ++k) {
            const Scene before = reference.clone();
            QVERIFY(swap::layerSwap(reference, followed).ok);
            const std::optional<Vec2> next = knot::followCrossing(before, followed, reference, 1.0);
            QVERIFY(next);
            followed = *next;
        }
        QVERIFY2((followed - point).norm() > 0.5, "the crossing should have moved: the test would not tell");
        QVERIFY(window_->newSceneFrom(std::move(knot)));
        QCoreApplication::processEvents();
        const Scene original = window_->document()->scene().clone();
        const QPoint at = screenOf(Vec3(point.x(), point.y(), 0.0)).toPoint();
        for (int k = 0; k < 10; ++k) {
            QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier, at);
            QTest::qWait(50);
        }
        waitForSwaps();
        QUndoStack* stack = window_->document()->undoStack();
        QCOMPARE(stack->count(), 10);
        for (int k = 0; k < stack->count(); ++k) {
            QCOMPARE(stack->command(k)->text(), QStringLiteral("Swap layers"));
        }
        const Scene& after = window_->document()->scene();
        QVERIFY(sameHandsAt(after, reference, point));
        QVERIFY(sameHandsAt(after, original, point)); // an even number of swaps
        // Every entry holds the settled result of its swap: undoing one by one alternates the crossing.
        for (int k = 9; k >= 0; --k) {
            stack->undo();
            QCOMPARE(sameHandsAt(window_->document()->scene(), original, point), k % 2 == 0);
        }
        QVERIFY(window_->document()->scene() == original);
    }

    void theFirstFrameAfterAClickShowsTheSwappedLayers() {
        // The view shows the swap within a moment of the click. A swap done by then is shown as it ended, in
        // one frame (8_17 on this machine; a slower one shows its settle going, as below): the first frame
        // that differs from the scene before shows the crossing swapped, and the last one the settled result.
        Scene knot = knotNamed("8_17");
        const Vec2 point = test::crossings(knot).front().point;
        QVERIFY(window_->newSceneFrom(std::move(knot)));
        QTest::qWait(100);
        const Scene original = window_->document()->scene().clone();
        std::vector<SwapFrame> frames = framesOfSwapAt(point);
        QCOMPARE(window_->document()->undoStack()->count(), 1);
        const Scene& settled = window_->document()->scene();
        auto first = std::find_if(frames.begin(), frames.end(),
                                  [&](const SwapFrame& f) { return !(f.objects == original.objects); });
        QVERIFY(first != frames.end());
        Scene shown;
        shown.objects = first->objects;
        QVERIFY(!sameHandsAt(shown, original, point));
        QVERIFY(sameHandsAt(shown, settled, point));
        QVERIFY(first->entries == 0 || first->objects == settled.objects);
        QVERIFY(frames.back().objects == settled.objects);
        keepWindow(window_.get(), "swap-settled");

        // Shown going from the start (as a swap that outlasts the moment is on any machine), a longer settle
        // (the napkin folded twice, some 300 steps) is shown as it runs: the new layers before the swap's
        // entry is on the undo stack, then pictures of the settle on its way, each different, then the
        // settled result.
        window_->swapTool()->setShownAfter(std::chrono::milliseconds(0));
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/napkin.ovu"));
        const Scene napkin = window_->document()->scene().clone();
        const layers::ApparentLayers apparent(napkin);
        const layers::Region* most = nullptr;
        for (const layers::Region& r : apparent.regions()) {
            if (most == nullptr || r.layers.size() > most->layers.size() ||
                (r.layers.size() == most->layers.size() && r.area > most->area)) {
                most = &r;
            }
        }
        QVERIFY(most != nullptr && most->layers.size() >= 2);
        frames = framesOfSwapAt(most->sample);
        const Scene& folded = window_->document()->scene();
        QVERIFY(!(folded == napkin));
        first = std::find_if(frames.begin(), frames.end(),
                             [&](const SwapFrame& f) { return !(f.objects == napkin.objects); });
        QVERIFY(first != frames.end());
        QCOMPARE(first->entries, 0);
        QVERIFY(!(first->objects == folded.objects));
        const auto going = std::count_if(first, frames.end(), [&](const SwapFrame& f) {
            return f.entries == 0 && !(f.objects == napkin.objects) && !(f.objects == folded.objects);
        });
        QVERIFY2(going >= 2, qPrintable(QStringLiteral("%1 frame(s) of the settle going").arg(going)));
        QVERIFY(frames.back().objects == folded.objects);
        window_->swapTool()->setShownAfter(std::chrono::milliseconds(55));
    }

    void aRefusedSwapSaysSoAndChangesNothing() {
        openAndWait(trefoil);
        window_->viewport()->viewTop();
        QCoreApplication::processEvents();
        const Scene original = window_->document()->scene().clone();
        // Bare ground, beside the rope: nothing to swap.
        const Bounds bounds = original.bounds();
        clickAndWait(screenOf(Vec3(bounds.max.x() + 1.0, bounds.max.y() + 1.0, 0.0)));
        QVERIFY2(window_->statusBar()->currentMessage().contains("Not swapped: nothing to swap here"),
                 qPrintable(window_->statusBar()->currentMessage()));
        QCOMPARE(window_->document()->undoStack()->count(), 0);
        QVERIFY(window_->document()->scene() == original);
        QVERIFY(window_->viewport()->drawnObjects() == original.objects);
    }

    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        // The census index the knot indicator makes goes to a folder of the test's, not the user's.
        QVERIFY(cache_.isValid());
        qputenv("XDG_CACHE_HOME", cache_.path().toUtf8());
        QSurfaceFormat::setDefaultFormat(Viewport::windowFormat());
        // No recovery file left by a run that crashed: it would be offered (the test mode's data folder
        // stays between runs).
        for (const QString& leftover : QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                                           .entryList({QStringLiteral("recovery*")}, QDir::Files)) {
            QFile::remove(
                QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(leftover));
        }
    }

    void init() {
        QSettings().remove("window"); // no window state left by another test or run
        window_ = std::make_unique<MainWindow>();
        window_->setErrorDialogsEnabled(false);
        window_->setUnsavedChangesHandler([] { return QMessageBox::Discard; });
        window_->resize(900, 600);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }

    void cleanup() { window_.reset(); }

    void opensAFile() {
        QSignalSpy opened(window_.get(), &MainWindow::fileOpened);
        openAndWait(trefoil);
        QCOMPARE(opened.count(), 1);
        QCOMPARE(window_->document()->scene().objects.size(), std::size_t(1));
        QVERIFY(window_->windowTitle().contains("trefoil.ovu"));
        QCOMPARE(window_->outlinerModel()->rowCount(), 1);
    }

    void openRecentListsWhatWasOpenedAndSaved() {
        // File ▸ Open Recent: the files opened and saved, the latest first and each once; choosing one
        // opens it.
        QMenu* recent = nullptr;
        for (QMenu* menu : window_->findChildren<QMenu*>()) {
            recent = menu->title().remove('&') == QStringLiteral("Open Recent") ? menu : recent;
        }
        QVERIFY(recent != nullptr);
        openAndWait(trefoil);
        QTemporaryDir dir;
        const QString copy = dir.filePath("copy.ovu");
        QVERIFY(window_->saveAs(copy));
        openAndWait(trefoil);
        const QList<QAction*> items = recent->actions();
        QVERIFY(items.size() >= 2);
        QCOMPARE(items[0]->toolTip(), QFileInfo(trefoil).absoluteFilePath());
        QCOMPARE(items[1]->toolTip(), QFileInfo(copy).absoluteFilePath());
        QCOMPARE(
            std::count_if(items.begin(), items.end(),
                          [&](QAction* a) { return a->toolTip() == QFileInfo(trefoil).absoluteFilePath(); }),
            1);
        QSignalSpy opened(window_.get(), &MainWindow::fileOpened);
        items[1]->trigger();
        window_->tasks()->wait();
        QCOMPARE(opened.count(), 1);
        QCOMPARE(window_->document()->filePath(), QFileInfo(copy).absoluteFilePath());
    }

    void newFromKnotOpensTheKnotAsAnUntitledScene() {
        // File ▸ New from Knot…: type part of an everyday name, see the diagram, OK: the knot indicator names
        // the knot of the new, untitled scene.
        bool inMenu = false;
        for (QAction* action : window_->menuBar()->actions().front()->menu()->actions()) {
            inMenu = inMenu || action->text().remove('&') == "New from Knot…";
        }
        QVERIFY(inMenu);
        openAndWait(trefoil);
        NewKnotDialog dialog(window_.get());
        QTest::keyClicks(dialog.searchField(), "endless");
        QCOMPARE(dialog.selectedName(), QStringLiteral("7_4"));
        int shown = 0;
        for (int i = 0; i < dialog.list()->count(); ++i) {
            shown += dialog.list()->item(i)->isHidden() ? 0 : 1;
        }
        QCOMPARE(shown, 1);
        dialog.searchField()->setText("8");
        shown = 0;
        for (int i = 0; i < dialog.list()->count(); ++i) {
            shown += dialog.list()->item(i)->isHidden() ? 0 : 1;
        }
        // A crossing number lists that row of the tables: 21 knots, and 16, 10 and 3 links of 2, 3 and 4
        // components.
        QCOMPARE(shown, 21 + 16 + 10 + 3);
        // Links by their everyday names, LinkInfo's and Rolfsen's.
        dialog.searchField()->setText("Solomon");
        QCOMPARE(dialog.selectedName(), QStringLiteral("L4a1"));
        dialog.searchField()->setText("9^2_61");
        QCOMPARE(dialog.selectedName(), QStringLiteral("9^2_61"));
        // A census name the table's list does not hold is found by name, as `new` takes it, and so is a
        // torus knot.
        dialog.searchField()->setText("12n_242");
        QCOMPARE(dialog.selectedName(), QStringLiteral("12n_242"));
        dialog.searchField()->setText("T(3,4)");
        QCOMPARE(dialog.selectedName(), QStringLiteral("T(3,4)"));
        dialog.searchField()->setText("endless");
        // A bad code is explained and the dialog stays open.
        dialog.codeKind()->setCurrentIndex(1); // PD code
        dialog.codeField()->setText("[[1,2,3]]");
        dialog.accept();
        QVERIFY2(dialog.errorText().contains("four edge labels"), qPrintable(dialog.errorText()));
        QVERIFY(!dialog.takeScene());
        dialog.codeField()->clear();
        dialog.accept();
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        auto scene = dialog.takeScene();
        QVERIFY(scene);
        QVERIFY(window_->newSceneFrom(std::move(*scene)));
        QVERIFY(window_->document()->filePath().isEmpty());
        window_->knotStatus()->wait();
        QVERIFY2(window_->knotStatus()->text().startsWith("7_4"), qPrintable(window_->knotStatus()->text()));
    }

    void openExampleListsTheTyingLibraryWithThumbnails() {
        // File ▸ Open Example…: every example, the tying library first, named as a learner would name it,
        // each with a picture of its finished knot; the chosen one opens as an untitled scene with its steps
        // (saving it never writes over the example).
        bool inMenu = false;
        for (QAction* action : window_->menuBar()->actions().front()->menu()->actions()) {
            inMenu = inMenu || action->text().remove('&') == "Open Example…";
        }
        QVERIFY(inMenu);
        QCOMPARE(examplesFolder(), QStringLiteral(OVERUNDER_EXAMPLES_DIR));
        ExampleDialog dialog(examplesFolder(), window_.get());
        const int all = int(QDir(OVERUNDER_EXAMPLES_DIR).entryList({"*.ovu"}, QDir::Files).size());
        const int tying = int(QDir(OVERUNDER_EXAMPLES_DIR).entryList({"*-steps.ovu"}, QDir::Files).size());
        QCOMPARE(dialog.list()->count(), all);
        QVERIFY(tying >= 12);
        QTRY_VERIFY_WITH_TIMEOUT(dialog.thumbnailsDone(), 60000);
        QStringList names;
        int clove = -1;
        for (int i = 0; i < dialog.list()->count(); ++i) {
            const QListWidgetItem* item = dialog.list()->item(i);
            QCOMPARE(item->data(Qt::UserRole).toString().endsWith("-steps.ovu"), i < tying);
            QVERIFY2(item->flags() & Qt::ItemIsEnabled, qPrintable(item->toolTip()));
            names << item->text();
            clove = item->text() == "Clove hitch" ? i : clove;
            // The thumbnail shows the knot or the cloth: more than a few pixels away from the page's white.
            const QImage picture = item->icon().pixmap(QSize(160, 160)).toImage();
            int drawn = 0;
            for (int y = 0; y < picture.height(); y += 2) {
                for (int x = 0; x < picture.width(); x += 2) {
                    const QColor c = picture.pixelColor(x, y);
                    drawn += c.red() + c.green() + c.blue() < 3 * 255 - 150;
                }
            }
            QVERIFY2(drawn > 50, qPrintable(item->text()));
        }
        for (const char* name : {"Overhand knot", "Square knot", "Bowline", "Figure-eight knot",
                                 "Granny knot", "Sheet bend", "Clove hitch", "Cow hitch", "Two half hitches",
                                 "Round turn and two half hitches", "Hopf link"}) {
            QVERIFY2(names.contains(name), qPrintable(names.join(", ")));
        }
        QVERIFY(clove >= 0);
        dialog.list()->setCurrentRow(clove);
        const QString path = dialog.chosenPath();
        QVERIFY(path.endsWith("/clove-hitch-steps.ovu"));
        window_->openExample(path);
        window_->tasks()->wait();
        QCoreApplication::processEvents();
        QVERIFY(window_->document()->filePath().isEmpty());
        const Scene& opened = window_->document()->scene();
        QCOMPARE(opened.steps.size(), test::loadExample("clove-hitch-steps.ovu").steps.size());
        QVERIFY(opened.find("post") && opened.find("post")->isFixed());
    }

    void tidyKnotReplacesTheRopeByTheMinimalDiagram() {
        // The trefoil as the closure of the 3-strand braid σ1³σ2: four crossings. Tidied: three, the same
        // knot, one undo entry that gives the old rope back bit for bit.
        const knot::KnotReadResult read = knot::readKnot(knot::KnotSource::Braid, "1,1,1,2");
        QVERIFY(read.code);
        knot::KnotLayoutResult laid = knot::layOutKnot(*read.code);
        QVERIFY(laid.scene);
        laid.scene->objects[0].name = "working rope";
        QVERIFY(window_->newSceneFrom(std::move(*laid.scene)));
        const Scene before = window_->document()->scene().clone();
        QCOMPARE(knot::buildDiagram(before).crossingCount(), std::size_t(4));
        const std::string knotBefore = knot::identify(before).knot;
        const int entries = window_->document()->undoStack()->count();
        QCOMPARE(window_->tidyKnot(), QString());
        window_->tasks()->wait(); // off the interface thread
        const Scene& after = window_->document()->scene();
        QCOMPARE(knot::buildDiagram(after).crossingCount(), std::size_t(3));
        QCOMPARE(knot::identify(after).knot, knotBefore);
        QCOMPARE(after.objects[0].name, std::string("working rope"));
        QCOMPARE(window_->document()->undoStack()->count(), entries + 1);
        window_->document()->undoStack()->undo();
        QVERIFY(window_->document()->scene() == before);
        // Nothing to tidy: an empty scene says so and changes nothing.
        QVERIFY(window_->newSceneFrom(Scene{}));
        QVERIFY(!window_->tidyKnot().isEmpty());
        QVERIFY(window_->document()->scene().objects.empty());
        // A rope named after a knot it no longer is (a crossing swapped since) takes the tidy knot's name.
        knot::KnotLayoutResult five = knot::layOutKnot(*knot::readKnot(knot::KnotSource::Name, "5_1").code);
        QVERIFY(five.scene);
        five.scene->objects[0].name = "8_17";
        QVERIFY(window_->newSceneFrom(std::move(*five.scene)));
        QCOMPARE(window_->tidyKnot(), QString());
        window_->tasks()->wait();
        QCOMPARE(window_->document()->scene().objects[0].name, std::string("5_1"));
        QCOMPARE(
            window_->outlinerModel()->data(window_->outlinerModel()->index(0, 0), Qt::DisplayRole).toString(),
            QStringLiteral("5_1"));
    }

    void tightenPullsTheKnotTightAsOneUndoEntry() {
        // Edit ▸ Tighten by its key (Ctrl+T) on 8_19 laid out: shown as it goes (frames of the rope in
        // place of the scene's), then one undo entry with the tight rope, the same knot; undo gives the
        // loose rope back.
        QVERIFY(window_->newSceneFrom(test::knotLaidOut("8_19")));
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        const Scene before = window_->document()->scene().clone();
        const int entries = window_->document()->undoStack()->count();
        QSignalSpy frames(window_->viewport(), &Viewport::interimDrawn);
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        QTest::keyClick(window_->viewport(), Qt::Key_T, Qt::ControlModifier);
        QVERIFY(window_->tasks()->isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!window_->tasks()->isRunning(), 30000);
        QCoreApplication::processEvents();
        QVERIFY2(frames.count() >= 1, "the tightening was not shown as it went");
        const Scene& after = window_->document()->scene();
        QVERIFY(after.objects[0].rope().tight);
        QVERIFY(after.objects[0].rope().length() < 0.5 * before.objects[0].rope().length());
        QCOMPARE(knot::identify(after).knot, knot::identify(before).knot);
        QVERIFY(check::checkScene(after).whole());
        QCOMPARE(window_->document()->undoStack()->count(), entries + 1);
        QVERIFY(window_->statusBar()->currentMessage().contains("L/D"));
        window_->document()->undoStack()->undo();
        QVERIFY(window_->document()->scene() == before);

        // Cancel (the busy bar's button) stops it and changes nothing.
        window_->tasks()->indicatorDelay = 0;
        QVERIFY(window_->tightenKnot().isEmpty());
        QPushButton* cancel = nullptr;
        for (QPushButton* b : window_->statusBar()->findChildren<QPushButton*>()) {
            if (b->text() == QStringLiteral("Cancel")) {
                cancel = b;
            }
        }
        QVERIFY(cancel);
        QTRY_VERIFY(cancel->isVisible());
        QTest::mouseClick(cancel, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!window_->tasks()->isRunning(), 10000);
        QCoreApplication::processEvents();
        QVERIFY(window_->document()->scene() == before);
        QCOMPARE(window_->document()->undoStack()->count(), entries + 1); // the undone entry, still to redo

        // Nothing to tighten: an empty scene says so.
        QVERIFY(window_->newSceneFrom(Scene{}));
        QVERIFY(window_->tightenKnot().contains("needs a rope"));
    }

    void statusBarNamesTheKnot() {
        openAndWait(trefoil);
        window_->knotStatus()->wait();
        // The knot module's own summary of the trefoil (whatever its chirality) names it.
        QVERIFY2(window_->knotStatus()->text().contains("3_1"), qPrintable(window_->knotStatus()->text()));
        // Hiding the rope leaves nothing to name.
        window_->outlinerModel()->setData(window_->outlinerModel()->index(0, OutlinerModel::VisibleColumn),
                                          Qt::Unchecked, Qt::CheckStateRole);
        window_->knotStatus()->wait();
        QCOMPARE(window_->knotStatus()->text(), QString());
        // A knot beyond the Rolfsen table is named from the census, as `identify` names it.
        const knot::KnotReadResult read = knot::readKnot(knot::KnotSource::Name, "12n_242");
        QVERIFY(read.code);
        knot::KnotLayoutResult laid = knot::layOutKnot(*read.code);
        QVERIFY(laid.scene);
        QVERIFY(window_->newSceneFrom(std::move(*laid.scene)));
        window_->knotStatus()->wait();
        QVERIFY2(window_->knotStatus()->text().startsWith("12n_242"),
                 qPrintable(window_->knotStatus()->text()));
    }

    // View > Show layers tints the planar map's regions by their number of layers: at a crossing of the
    // trefoil (two layers) the picture takes the two-layer tint, and turning it off restores the view.
    void showLayersTintsRegionsByLayerCount() {
        openAndWait(trefoil);
        Viewport* view = window_->viewport();
        const QImage plain = view->grabFramebuffer();
        window_->showLayersAction()->setChecked(true);
        window_->layerMap()->wait();
        const QImage tinted = view->grabFramebuffer();
        keep(view, "show-layers");
        QVERIFY(tinted != plain);
        const double dpr = view->devicePixelRatio();
        for (const test::Crossing& c : test::crossings(window_->document()->scene())) {
            const QPointF p = view->camera().project(Vec3(c.point.x(), c.point.y(), 0)) * dpr;
            const QColor before = test::meanColor(plain, int(p.x()), int(p.y()), 2);
            const QColor after = test::meanColor(tinted, int(p.x()), int(p.y()), 2);
            // The two-layer tint is orange: red up, blue down compared with the bare rope.
            QVERIFY2(after.red() > before.red() + 40 && after.blue() < before.blue(),
                     qPrintable(QString("%1 -> %2").arg(before.name(), after.name())));
        }
        window_->showLayersAction()->setChecked(false);
        QCOMPARE(view->grabFramebuffer(), plain);
    }

    void f1ListsEveryShortcutAndAboutSaysWhatItIs() {
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        QTest::keyClick(window_->viewport(), Qt::Key_F1);
        auto* dialog = window_->findChild<ShortcutsDialog*>("shortcutsDialog");
        QVERIFY(dialog);
        QTRY_VERIFY(dialog->isVisible());
        QStringList listed;
        for (int row = 0; row < dialog->table()->rowCount(); ++row) {
            listed << dialog->table()->item(row, 0)->text() + " = " + dialog->table()->item(row, 1)->text();
        }
        const QString all = listed.join('\n');
        // Every action of the window that has a key is in the table with it.
        int withKeys = 0;
        for (QAction* action : window_->findChildren<QAction*>()) {
            if (action->shortcut().isEmpty() || !action->isVisible()) {
                continue;
            }
            ++withKeys;
            const QString key = action->shortcut().toString(QKeySequence::NativeText);
            const QString name = QString(action->text()).remove('&').remove(QStringLiteral("…"));
            QVERIFY2(all.contains(key + " = ") && all.contains(name),
                     qPrintable(key + " " + name + "\n" + all));
        }
        QVERIFY(withKeys >= 15);
        for (const char* line :
             {"Ctrl+Shift+S = File ▸ Save As", "F1 = Help ▸ Keyboard Shortcuts", "S = Tools ▸ Swap",
              "D = Tools ▸ Drag", "Ctrl+E = File ▸ Export Diagram", "Shift+Drag = ", "Esc = "}) {
            QVERIFY2(all.contains(QString::fromUtf8(line)), line);
        }
        dialog->close();

        QAction* about = nullptr;
        for (QAction* action : window_->findChildren<QAction*>()) {
            if (action->text() == "&About Overunder") {
                about = action;
            }
        }
        QVERIFY(about);
        about->trigger();
        auto* box = window_->findChild<QMessageBox*>("aboutBox");
        QVERIFY(box);
        QVERIFY(box->text().contains("Overunder 0.1.0"));
        QVERIFY(box->text().contains(qVersion()));
        box->close();
    }

    void toolbarButtonsSayTheirKeysAndKeepTheirWidth() {
        openAndWait(trefoil);
        auto* toolbar = window_->findChild<QToolBar*>("mainToolbar");
        QVERIFY(toolbar);
        QStringList tips;
        for (QAction* action : toolbar->actions()) {
            tips << action->toolTip();
        }
        for (const char* tip :
             {"Swap (S): ", "Drag (D): ", "Draw rope (R): ", "Fit (F)", "Top (T)", "Save (Ctrl+S)"}) {
            QVERIFY2(tips.join('\n').contains(tip), qPrintable(tip + QString("\n") + tips.join('\n')));
        }
        // The tool keys work with the focus in the outliner too.
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        window_->outliner()->setFocus();
        QTest::keyClick(window_->outliner(), Qt::Key_D);
        QVERIFY(window_->statusToolText().startsWith("Drag"));
        QTest::keyClick(window_->outliner(), Qt::Key_S);
        QVERIFY(window_->statusToolText().startsWith("Swap"));
        // Undo's button keeps its text; what it undoes is in its tooltip.
        QAction* undo = window_->findChild<QAction*>("toolbarUndo");
        QVERIFY(undo);
        QVERIFY(!undo->isEnabled());
        QWidget* button = toolbar->widgetForAction(undo);
        const int width = button->width();
        window_->document()->undoStack()->push(
            renameCommand(window_->document(), 0, "A rather long name for a rope"));
        QVERIFY(undo->isEnabled());
        QCOMPARE(undo->text(), QString("Undo"));
        QVERIFY2(undo->toolTip().contains("A rather long name"), qPrintable(undo->toolTip()));
        QCOMPARE(button->width(), width);
        undo->trigger();
        QVERIFY(!window_->document()->undoStack()->canUndo());
    }

    void exportDiagramWritesWhatTheCliWrites() {
        // File > Export Diagram of the scene as it is: every format byte for byte as `overunder-cli export`
        // writes it from the same file (pictures with the numbers and arrows), and the tidy layout too.
        openAndWait(trefoil);
        QTemporaryDir dir;
        QCOMPARE(window_->defaultExportPath("svg"), QFileInfo(trefoil).absolutePath() + "/trefoil.svg");
        for (const std::string& format : ExportDiagramDialog::formats()) {
            for (const bool tidy : {false, true}) {
                const QString name = QString::fromStdString(format) + (tidy ? "-tidy" : "");
                DiagramExport choice;
                choice.format = format;
                choice.path = dir.filePath("app-" + name);
                choice.options.layout =
                    tidy ? exporters::DiagramLayout::Tidy : exporters::DiagramLayout::Rope;
                const bool picture =
                    format == "svg" || format == "tikz" || format == "pdf" || format == "png";
                choice.options.crossingNumbers = choice.options.orientationArrows = picture;
                QCOMPARE(window_->exportDiagram(choice), QString());
                QStringList args{"export",   trefoil,
                                 "--format", QString::fromStdString(format),
                                 "-o",       dir.filePath("cli-" + name)};
                if (picture) {
                    args << "--numbers"
                         << "--arrows";
                }
                if (tidy) {
                    args << "--layout"
                         << "tidy";
                }
                QProcess cli;
                cli.start(QStringLiteral(OVERUNDER_CLI), args);
                QVERIFY(cli.waitForFinished(60000));
                QCOMPARE(cli.exitCode(), 0);
                QFile app(choice.path), ref(dir.filePath("cli-" + name));
                QVERIFY(app.open(QIODevice::ReadOnly) && ref.open(QIODevice::ReadOnly));
                const QByteArray a = app.readAll(), r = ref.readAll();
                QVERIFY2(a.size() >= 5, qPrintable(name)); // "4 6 2" and a newline, the least
                if (format == "png") {
                    // The same picture; the numbers' glyphs may be rasterised a little differently on the
                    // app's platform than on the CLI's offscreen one.
                    const QImage ia = QImage::fromData(a).convertToFormat(QImage::Format_RGB32),
                                 ir = QImage::fromData(r).convertToFormat(QImage::Format_RGB32);
                    QCOMPARE(ia.size(), ir.size());
                    qint64 differ = 0;
                    for (int y = 0; y < ia.height(); ++y) {
                        for (int x = 0; x < ia.width(); ++x) {
                            differ += ia.pixel(x, y) != ir.pixel(x, y);
                        }
                    }
                    QVERIFY2(differ < ia.width() * ia.height() / 100,
                             qPrintable(QString("%1: %2 pixels differ").arg(name).arg(differ)));
                } else if (format == "pdf") {
                    QVERIFY(a.startsWith("%PDF") && std::abs(a.size() - r.size()) < 200); // dates differ
                } else {
                    QVERIFY2(a == r, qPrintable(name + ":\n" + a.left(300) + "\n---\n" + r.left(300)));
                }
            }
        }
        // A failure changes nothing and says why.
        DiagramExport bad;
        bad.format = "pd";
        bad.path = dir.filePath("no-such-folder/x.txt");
        QVERIFY(!window_->exportDiagram(bad).isEmpty());
        QVERIFY(!QFileInfo::exists(bad.path));

        // The dialog: the scene's name, the suffix following the format, options the format cannot hold
        // greyed out.
        ExportDiagramDialog dialog(window_->defaultExportPath("svg"));
        QVERIFY(dialog.fileField()->path().endsWith("/trefoil.svg"));
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("pd"));
        QVERIFY(dialog.fileField()->path().endsWith("/trefoil.pd"));
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("gauss"));
        QVERIFY(dialog.fileField()->path().endsWith("/trefoil.gauss"));
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("dt"));
        QVERIFY(dialog.fileField()->path().endsWith("/trefoil.dt"));
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("pd"));
        QVERIFY(!dialog.findChild<QCheckBox*>()->isEnabled());
        QCOMPARE(dialog.choice().format, std::string("pd"));
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("tikz"));
        QVERIFY(dialog.fileField()->path().endsWith("/trefoil.tikz"));
        QVERIFY(dialog.findChild<QCheckBox*>()->isEnabled());
    }

    void exportStepsIsGreyedWithoutStepsAndTakesItsLayout() {
        QAction* exportSteps = nullptr;
        for (QAction* action : window_->findChildren<QAction*>()) {
            if (action->text() == "Export S&teps…") {
                exportSteps = action;
            }
        }
        QVERIFY(exportSteps);
        openAndWait(trefoil);
        QVERIFY(!exportSteps->isEnabled());
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/overhand-steps.ovu"));
        QVERIFY(exportSteps->isEnabled());
        ExportStepsDialog dialog(window_->defaultExportPath("pdf", "-sheet"));
        QVERIFY(dialog.fileField()->path().endsWith("/overhand-steps-sheet.pdf"));
        QTemporaryDir dir;
        auto pages = [](const QString& file) {
            QFile f(file);
            return f.open(QIODevice::ReadOnly) ? int(f.readAll().count("/Type /Page\n")) : -1;
        };
        StepsExport choice = dialog.choice();
        QCOMPARE(choice.options.style, exporters::DrawingStyle::Band);
        choice.path = dir.filePath("automatic.pdf");
        QCOMPARE(window_->exportSteps(choice), QString());
        QCOMPARE(pages(dir.filePath("automatic.pdf")), 1); // the eight steps fit on one page
        choice.path = dir.filePath("one-per-page.pdf");
        choice.options.columns = 1;
        choice.options.rows = 1;
        QCOMPARE(window_->exportSteps(choice), QString());
        choice.path = dir.filePath("grid.pdf");
        choice.options.columns = 2;
        choice.options.rows = 2;
        QCOMPARE(window_->exportSteps(choice), QString());
        const int single = pages(dir.filePath("one-per-page.pdf")), grid = pages(dir.filePath("grid.pdf"));
        QVERIFY2(single == 8 && grid == 2, qPrintable(QString("%1 and %2 pages").arg(single).arg(grid)));
        // Every registered format is offered; the GIF and the HTML page are written through the same path.
        QCOMPARE(dialog.formatBox()->count(), int(exporters::stepsExporterNames().size()));
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("gif"));
        QVERIFY(dialog.fileField()->path().endsWith("/overhand-steps-sheet.gif"));
        QVERIFY(dialog.styleBox()->isEnabled());
        StepsExport gif = dialog.choice();
        QCOMPARE(gif.format, std::string("gif"));
        gif.path = dir.filePath("tying.gif");
        gif.options.framesBetweenSteps = 5;
        gif.options.imageWidth = 300;
        QCOMPARE(window_->exportSteps(gif), QString());
        QCOMPARE(QImageReader(gif.path, "gif").imageCount(), 8 + 7 * 5);
        dialog.formatBox()->setCurrentIndex(dialog.formatBox()->findData("html"));
        QVERIFY(dialog.fileField()->path().endsWith("/overhand-steps-sheet.html"));
        QVERIFY(!dialog.styleBox()->isEnabled()); // the page shows the rope in 3D
        StepsExport html = dialog.choice();
        html.path = dir.filePath("tying.html");
        QCOMPARE(window_->exportSteps(html), QString());
        QVERIFY(QFileInfo(html.path).size() > 500000); // three.js inlined
        // The last step's edits undone: no steps, greyed again.
        window_->document()->reset(test::loadExample("trefoil.ovu"), {});
        QVERIFY(!exportSteps->isEnabled());
    }

    void anExportAsksBeforeReplacingAFile() {
        // Export Diagram overwrote without asking. Every export asks when a file it writes exists: declined,
        // the old file is as it was and nothing is written; accepted, it is replaced.
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/overhand-steps.ovu"));
        QTemporaryDir dir;
        const QByteArray old = "the user's own file\n";
        const auto writeOld = [&](const QString& file) {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write(old) == old.size());
        };
        const auto contents = [](const QString& file) {
            QFile f(file);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        QStringList asked;
        QMessageBox::StandardButton answer = QMessageBox::No;
        window_->setReplaceHandler([&](const QString& question) {
            asked << question;
            return answer;
        });
        DiagramExport diagram;
        diagram.format = "pd";
        diagram.path = dir.filePath("knot.pd");
        QCOMPARE(window_->exportDiagram(diagram), QString()); // a new file: no question
        QVERIFY(asked.isEmpty());
        writeOld(diagram.path);
        QVERIFY(!window_->exportDiagram(diagram).isEmpty());
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked.front().contains("knot.pd"), qPrintable(asked.front()));
        QCOMPARE(contents(diagram.path), old);

        // The step pictures: one of the numbered files exists, the question names it, none is written.
        StepsExport pictures;
        pictures.format = "png";
        pictures.path = dir.filePath("st.png");
        writeOld(dir.filePath("st-02.png"));
        asked.clear();
        QVERIFY(!window_->exportSteps(pictures).isEmpty());
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked.front().contains("st-02.png"), qPrintable(asked.front()));
        QCOMPARE(contents(dir.filePath("st-02.png")), old);
        QVERIFY(!QFileInfo::exists(dir.filePath("st-01.png")));
        for (const char* format : {"pdf", "gif", "html"}) {
            StepsExport sheet;
            sheet.format = format;
            sheet.options.framesBetweenSteps = 5;
            sheet.options.imageWidth = 200;
            sheet.path = dir.filePath(QStringLiteral("sheet.") + format);
            writeOld(sheet.path);
            asked.clear();
            QVERIFY(!window_->exportSteps(sheet).isEmpty());
            QCOMPARE(asked.size(), 1);
            QCOMPARE(contents(sheet.path), old);
        }

        answer = QMessageBox::Yes;
        QCOMPARE(window_->exportDiagram(diagram), QString());
        QVERIFY(contents(diagram.path).startsWith("PD"));
        QCOMPARE(window_->exportSteps(pictures), QString());
        QVERIFY(contents(dir.filePath("st-02.png")).startsWith("\x89PNG"));
    }

    void theStepSelectionBelongsToTheDocument() {
        // Open the clove hitch, select step 3, open the bowline: step 3 stayed highlighted and Replace wrote
        // the finished bowline over the bowline's step 3 (issue 33).
        StepsDock* steps = window_->stepsDock();
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/clove-hitch-steps.ovu"));
        steps->selectStep(2);
        QCOMPARE(steps->selectedStep(), 2);
        QCOMPARE(steps->shownStep(), 2);
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/bowline-steps.ovu"));
        QCOMPARE(steps->selectedStep(), -1);
        QCOMPARE(steps->shownStep(), -1);
        auto* list = steps->findChild<QListWidget*>();
        QVERIFY(list && list->selectedItems().isEmpty());
        int greyed = 0;
        for (QToolButton* b : steps->findChildren<QToolButton*>()) {
            if (b->text() == "Replace" || b->text() == "Delete") {
                QVERIFY2(!b->isEnabled(), qPrintable(b->text()));
                ++greyed;
            }
        }
        QCOMPARE(greyed, 2);
        const std::vector<TyingStep> before = window_->document()->scene().steps;
        const int entries = window_->document()->undoStack()->count();
        steps->replaceSelected();
        steps->deleteSelected();
        QVERIFY(window_->document()->scene().steps == before);
        QCOMPARE(window_->document()->undoStack()->count(), entries);
        // A new document has none either; a step picked in it is its own and is replaced.
        steps->selectStep(1);
        QCOMPARE(steps->selectedStep(), 1);
        window_->newScene();
        QCOMPARE(steps->selectedStep(), -1);
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/bowline-steps.ovu"));
        steps->selectStep(2);
        window_->document()->undoStack()->push(renameCommand(window_->document(), 0, "Changed"));
        steps->replaceSelected();
        QVERIFY(window_->document()->scene().steps[2].objects == window_->document()->scene().objects);
        QVERIFY(window_->document()->scene().steps[3].objects == before[3].objects);
    }

    void theWindowComesBackAsItWasLeft() {
        window_->resize(1000, 700);
        auto* outliner = window_->findChild<QDockWidget*>("outlinerDock");
        QVERIFY(outliner);
        outliner->hide();
        QVERIFY(window_->close());
        window_ = std::make_unique<MainWindow>();
        window_->setErrorDialogsEnabled(false);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QCOMPARE(window_->size(), QSize(1000, 700));
        QVERIFY(!window_->findChild<QDockWidget*>("outlinerDock")->isVisible());
        QVERIFY(window_->findChild<QDockWidget*>("propertiesDock")->isVisible());
    }

    void showLayersHasALegend() {
        openAndWait(QStringLiteral(OVERUNDER_EXAMPLES_DIR "/napkin.ovu"));
        QCOMPARE(window_->layerLegendText(), QString());
        window_->showLayersAction()->setChecked(true);
        window_->layerMap()->wait();
        const QString legend = window_->layerLegendText();
        QVERIFY2(legend.contains("1 layer<") && legend.contains("4 layers") && !legend.contains("5 layers"),
                 qPrintable(legend));
        window_->showLayersAction()->setChecked(false);
        QCOMPARE(window_->layerLegendText(), QString());
    }

    void outlinerRenameGoesThroughTheUndoStack() {
        openAndWait(trefoil);
        OutlinerModel* model = window_->outlinerModel();
        QUndoStack* stack = window_->document()->undoStack();
        const std::string before = window_->document()->scene().objects[0].name;
        QVERIFY(
            model->setData(model->index(0, OutlinerModel::NameColumn), "Left-hand trefoil", Qt::EditRole));
        QCOMPARE(stack->count(), 1);
        QCOMPARE(window_->document()->scene().objects[0].name, std::string("Left-hand trefoil"));
        QCOMPARE(model->data(model->index(0, OutlinerModel::NameColumn), Qt::DisplayRole).toString(),
                 QString("Left-hand trefoil"));
        QVERIFY(window_->isWindowModified());
        stack->undo();
        QCOMPARE(window_->document()->scene().objects[0].name, before);
        QVERIFY(!window_->isWindowModified());
        stack->redo();
        QCOMPARE(window_->document()->scene().objects[0].name, std::string("Left-hand trefoil"));
        // An empty name is refused and pushes nothing.
        QVERIFY(!model->setData(model->index(0, OutlinerModel::NameColumn), "  ", Qt::EditRole));
        QCOMPARE(stack->count(), 1);
    }

    void outlinerHideGoesThroughTheUndoStackAndTheViewFollows() {
        openAndWait(trefoil);
        OutlinerModel* model = window_->outlinerModel();
        QUndoStack* stack = window_->document()->undoStack();
        const QImage shown = window_->viewport()->grabFramebuffer();
        QVERIFY(
            model->setData(model->index(0, OutlinerModel::VisibleColumn), Qt::Unchecked, Qt::CheckStateRole));
        QCOMPARE(stack->count(), 1);
        QVERIFY(!window_->document()->scene().objects[0].visible);
        QCOMPARE(model->data(model->index(0, OutlinerModel::VisibleColumn), Qt::CheckStateRole).toInt(),
                 int(Qt::Unchecked));
        const QImage hidden = window_->viewport()->grabFramebuffer();
        QVERIFY(shown != hidden);
        stack->undo();
        QVERIFY(window_->document()->scene().objects[0].visible);
        QCOMPARE(window_->viewport()->grabFramebuffer(), shown);
        // Deactivating is one more command.
        QVERIFY(
            model->setData(model->index(0, OutlinerModel::ActiveColumn), Qt::Unchecked, Qt::CheckStateRole));
        QVERIFY(!window_->document()->scene().objects[0].active);
        QCOMPARE(stack->count(), 1); // the undone hide was replaced
    }

    void propertiesRadiusEditsMergeIntoOneEntry() {
        openAndWait(trefoil);
        const Scene before = window_->document()->scene().clone();
        QUndoStack* stack = window_->document()->undoStack();
        for (double r : {0.55, 0.6, 0.65}) {
            stack->push(radiusCommand(window_->document(), 0, r));
        }
        QCOMPARE(stack->count(), 1);
        QCOMPARE(window_->document()->scene().objects[0].rope().radius, 0.65);
        stack->undo();
        QVERIFY(window_->document()->scene() == before);
    }

    void badFileShowsTheLoadersMessageAndKeepsTheScene() {
        openAndWait(trefoil);
        window_->outlinerModel()->setData(window_->outlinerModel()->index(0, 0), "Edited", Qt::EditRole);
        const Scene before = window_->document()->scene().clone();
        const int commands = window_->document()->undoStack()->count();

        QTemporaryDir dir;
        const QString bad = dir.filePath("broken.ovu");
        QVERIFY(test::writeTextFile(bad, R"({"format": "overunder-scene", "version": 1, "objects": [
            {"kind": "rope", "id": "r", "radius": -1, "points": [[0, 0, 0], [1, 0, 0]]}]})"));
        const std::string expected = loadScene(bad.toStdString()).error;
        QVERIFY(!expected.empty());

        QSignalSpy errors(window_.get(), &MainWindow::errorShown);
        openAndWait(bad);
        QCOMPARE(errors.count(), 1);
        QCOMPARE(errors.first().first().toString(), QString::fromStdString(expected));
        QVERIFY(window_->lastError().contains("broken.ovu"));
        QVERIFY(window_->document()->scene() == before);
        QCOMPARE(window_->document()->undoStack()->count(), commands);
        QVERIFY(window_->document()->filePath().endsWith("trefoil.ovu"));

        // A file that does not exist: the same.
        openAndWait(dir.filePath("missing.ovu"));
        QCOMPARE(errors.count(), 2);
        QVERIFY(window_->document()->scene() == before);
    }

    void saveAsAddsTheSceneSuffix() {
        // Issue 34, item 6: File ▸ Save As with a name typed without ".ovu" writes NAME.ovu, which File ▸
        // Open lists (it wrote NAME, which the *.ovu filter hides).
        openAndWait(trefoil);
        QTemporaryDir dir;
        QAction* saveAs = nullptr;
        for (QAction* a : window_->findChildren<QAction*>()) {
            if (a->text() == QStringLiteral("Save &As…")) {
                saveAs = a;
            }
        }
        QVERIFY(saveAs);
        bool typed = false;
        QTimer poll;
        connect(&poll, &QTimer::timeout, this, [&] {
            if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                poll.stop();
                dialog->selectFile(dir.filePath("typed"));
                static_cast<QDialog*>(dialog)->accept(); // QFileDialog::accept, which adds the suffix
                typed = true;
            }
        });
        poll.start(20);
        saveAs->trigger();
        QVERIFY(typed);
        QVERIFY(QFile::exists(dir.filePath("typed.ovu")));
        QVERIFY(!QFile::exists(dir.filePath("typed")));
        QVERIFY(window_->document()->filePath().endsWith("typed.ovu"));
    }

    void errorDialogsShowTheFileAsText() {
        // Issue 34, item 12: a message quoting the file is shown as plain text (an <h1> in a colour value was
        // drawn as a heading, and the message lost the value).
        QTemporaryDir dir;
        const QString bad = dir.filePath("markup.ovu");
        QVERIFY(test::writeTextFile(bad, R"({"format": "overunder-scene", "version": 1, "objects": [
            {"kind": "rope", "id": "r", "color": "<h1>big</h1>", "radius": 1, "points": [[0, 0, 1], [1, 0, 1]]}]})"));
        window_->setErrorDialogsEnabled(true);
        openAndWait(bad);
        window_->setErrorDialogsEnabled(false);
        const auto boxes = window_->findChildren<QMessageBox*>();
        QCOMPARE(boxes.size(), qsizetype(1));
        QCOMPARE(boxes.front()->textFormat(), Qt::PlainText);
        QVERIFY2(boxes.front()->text().contains("<h1>big</h1>"), qPrintable(boxes.front()->text()));
        boxes.front()->close();
    }

    void viewDrawsTheScene() {
        openAndWait(trefoil);
        const QImage frame = window_->viewport()->grabFramebuffer();
        QVERIFY(!frame.isNull());
        QCOMPARE(frame.size(), window_->viewport()->size() * window_->viewport()->devicePixelRatio());
        // The rope's blue is somewhere in the frame (not just ground).
        int blue = 0;
        for (int y = 0; y < frame.height(); y += 3) {
            for (int x = 0; x < frame.width(); x += 3) {
                const QColor c = frame.pixelColor(x, y);
                blue += (c.blue() > c.red() + 40) ? 1 : 0;
            }
        }
        QVERIFY2(blue > 500, qPrintable(QString("%1 blue samples").arg(blue)));
    }

    void savesThroughTheFormatAndReopens() {
        openAndWait(trefoil);
        window_->outlinerModel()->setData(window_->outlinerModel()->index(0, 0), "Saved", Qt::EditRole);
        QTemporaryDir dir;
        const QString path = dir.filePath("saved.ovu");
        QVERIFY(window_->saveAs(path));
        QVERIFY(!window_->isWindowModified());
        const Scene saved = window_->document()->scene().clone();
        openAndWait(path);
        QVERIFY(window_->document()->scene() == saved);
    }

    void drawRopeOverAndUnderByMouse() {
        showScene(twoRopes());
        window_->setTool(window_->drawRopeTool());
        window_->drawRopeTool()->setRadius(0.5);
        QWidget* view = window_->viewport();
        QUndoStack* stack = window_->document()->undoStack();
        const Scene before = window_->document()->scene().clone();

        // A vertical stroke across both ropes at x = -2, passing over; laid at once, then settled off the
        // interface thread into the same undo entry, physically whole.
        leftDrag(view, line(screenOf({-2, -2, 0}), screenOf({-2, 5, 0})));
        QCOMPARE(stack->count(), 1);
        QCOMPARE(window_->document()->scene().objects.size(), std::size_t(3));
        window_->tasks()->wait();
        QCoreApplication::processEvents();
        keep(window_->viewport(), "draw-over");
        QCOMPARE(stack->count(), 1);
        QVERIFY(check::checkScene(window_->document()->scene()).whole());
        const Scene& over = window_->document()->scene();
        QCOMPARE(over.objects.size(), std::size_t(3));
        // The entry keeps the drawn rope and, before and after, only the ropes its settle moved (it kept
        // every object of both scenes).
        const auto* drawnEntry = dynamic_cast<const ReplaceScene*>(stack->command(0));
        QVERIFY(drawnEntry);
        std::size_t moved = 0;
        for (std::size_t i = 0; i < 2; ++i) {
            moved += over.objects[i] == before.objects[i] ? 0 : 1;
        }
        QCOMPARE(drawnEntry->heldObjects(), 1 + 2 * moved);
        stack->undo();
        QVERIFY(window_->document()->scene() == before);
        stack->redo();
        QCOMPARE(window_->document()->scene().objects.size(), std::size_t(3));
        const Rope& drawn = over.objects[2].rope();
        QVERIFY(!drawn.closed);
        // Spheres half a radius apart, and no segment longer than the radius where it climbs over the
        // others: saved and opened again, the rope is read as it was drawn, not resampled (which moved its
        // pins).
        for (std::size_t i = 0; i + 1 < drawn.points.size(); ++i) {
            QVERIFY((drawn.points[i + 1] - drawn.points[i]).head<2>().norm() <= 0.25 + 1e-6);
            QVERIFY((drawn.points[i + 1] - drawn.points[i]).norm() <= 0.5);
        }
        {
            QTemporaryDir dir;
            QVERIFY(window_->saveAs(dir.filePath("drawn.ovu")));
            const SceneLoadResult back = loadScene(dir.filePath("drawn.ovu").toStdString());
            QVERIFY(back.ok());
            QVERIFY2(back.warnings.empty(), back.warnings.empty() ? "" : back.warnings.front().c_str());
            QCOMPARE(back.scene->objects[2].rope().points.size(), drawn.points.size());
        }
        for (int other : {0, 1}) {
            const auto cs = crossingsBetween(over, 2, other);
            QCOMPARE(int(cs.size()), 1);
            QCOMPARE(cs[0].over.object, 2);
            QVERIFY(cs[0].over.z - cs[0].under.z > 1.5 * 0.5);
        }
        // Undo restores the scene exactly.
        stack->undo();
        QVERIFY(window_->document()->scene() == before);

        // With Shift: under, and the crossed ropes are lifted.
        leftDrag(view, line(screenOf({2, -2, 0}), screenOf({2, 5, 0})), Qt::ShiftModifier);
        window_->tasks()->wait();
        QCoreApplication::processEvents();
        keep(window_->viewport(), "draw-under");
        QCOMPARE(stack->count(), 1);
        QVERIFY(check::checkScene(window_->document()->scene()).whole());
        const Scene& under = window_->document()->scene();
        QCOMPARE(under.objects.size(), std::size_t(3));
        for (int other : {0, 1}) {
            const auto cs = crossingsBetween(under, 2, other);
            QCOMPARE(int(cs.size()), 1);
            QCOMPARE(cs[0].under.object, 2);
            QVERIFY(cs[0].over.z - cs[0].under.z > 1.5 * 0.5);
        }
        stack->undo();
        QVERIFY(window_->document()->scene() == before);
    }

    void drawRopeClosesALoopEndingNearItsStart() {
        showScene(twoRopes());
        window_->setTool(window_->drawRopeTool());
        std::vector<QPointF> circle;
        for (int i = 0; i <= 40; ++i) {
            const double a = 2.0 * M_PI * i / 40.0 * 0.97;
            circle.push_back(screenOf({3.0 * std::cos(a), 1.5 + 3.0 * std::sin(a), 0}));
        }
        leftDrag(window_->viewport(), circle);
        QCOMPARE(window_->document()->scene().objects.size(), std::size_t(3));
        QVERIFY(window_->document()->scene().objects[2].rope().closed);
    }

    void aFailedSaveSaysSoAndKeepsTheSceneUnsaved() {
        // A device (/dev/full: refused, as every target that is not a regular file) or a folder that does
        // not exist: the message names the file, the document stays modified, the old file is as it was.
        QTemporaryDir dir;
        const QString file = dir.filePath("mine.ovu");
        QVERIFY(QFile::copy(trefoil, file));
        openAndWait(file);
        window_->document()->undoStack()->push(renameCommand(window_->document(), 0, "Changed"));
        QFile original(file);
        QVERIFY(original.open(QIODevice::ReadOnly));
        const QByteArray before = original.readAll();
        original.close();
        for (const QString& target : {QStringLiteral("/dev/full"), dir.filePath("no/such/folder.ovu")}) {
            QVERIFY(!window_->saveAs(target));
            QVERIFY2(window_->lastError().contains(target), qPrintable(window_->lastError()));
            QVERIFY(window_->document()->isModified());
            QVERIFY(window_->isWindowModified());
        }
        QCOMPARE(window_->document()->filePath(), QFileInfo(file).absoluteFilePath());
        QVERIFY(original.open(QIODevice::ReadOnly));
        QCOMPARE(original.readAll(), before);
    }

    /// A second window of this process, as a test makes one beside window_.
    static std::unique_ptr<MainWindow> anotherWindow() {
        auto w = std::make_unique<MainWindow>();
        w->setErrorDialogsEnabled(false);
        w->setUnsavedChangesHandler([] { return QMessageBox::Discard; });
        return w;
    }

    void autosaveKeepsWhatACrashWouldLose() {
        // The window is destroyed without closing, as a kill leaves it: its autosave is found by the next.
        window_->autosave()->discard();
        window_->autosave()->setInterval(50);
        openAndWait(trefoil);
        QVERIFY(window_->offerRecovery() == false); // nothing to recover
        window_->document()->undoStack()->push(renameCommand(window_->document(), 0, "Knot to keep"));
        const Scene edited = window_->document()->scene().clone();
        const QString recovery = window_->autosave()->recoveryFile();
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(recovery), 5000);
        window_->autosave()->saveNow();
        {
            const SceneLoadResult kept = loadScene(recovery.toStdString());
            QVERIFY(kept.ok() && *kept.scene == edited);
        }
        {
            // A second window while this one lives: its work is not offered (two windows shared one
            // recovery file, and the second offered the first one's work while it was still open).
            const auto second = anotherWindow();
            bool asked = false;
            second->setRecoveryHandler([&](const QString&) {
                asked = true;
                return QMessageBox::No;
            });
            QVERIFY(!second->offerRecovery());
            QVERIFY(!asked);
            QVERIFY(second->autosave()->recoveryFile() != recovery);
        }
        QVERIFY(QFileInfo::exists(recovery));
        window_.reset(); // no close event: what a crash does
        QVERIFY(QFileInfo::exists(recovery));

        init();
        QString asked;
        window_->setRecoveryHandler([&](const QString& question) {
            asked = question;
            return QMessageBox::Yes;
        });
        QVERIFY(window_->offerRecovery());
        QVERIFY2(asked.contains("trefoil.ovu"), qPrintable(asked));
        QVERIFY(window_->document()->scene() == edited);
        QVERIFY(window_->document()->isModified()); // recovered, not saved
        QVERIFY(window_->windowTitle().startsWith("trefoil.ovu"));
        QCOMPARE(window_->document()->filePath(), QFileInfo(trefoil).absoluteFilePath());
        // Offered once: the window that took it keeps it in its own recovery file; no other is offered it.
        QVERIFY(!QFileInfo::exists(recovery));
        const QString mine = window_->autosave()->recoveryFile();
        QVERIFY(QFileInfo::exists(mine));
        QVERIFY(!anotherWindow()->offerRecovery());
        // Saving it keeps it and leaves nothing to recover.
        QTemporaryDir dir;
        QVERIFY(window_->saveAs(dir.filePath("kept.ovu")));
        QVERIFY(!window_->document()->isModified());
        QVERIFY(!QFileInfo::exists(mine));

        // Declined, a gone window's file is gone too.
        QString orphan;
        {
            const auto gone = anotherWindow();
            gone->autosave()->setInterval(50);
            gone->openFile(trefoil);
            gone->tasks()->wait();
            gone->document()->undoStack()->push(renameCommand(gone->document(), 0, "Again"));
            orphan = gone->autosave()->recoveryFile();
            QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(orphan), 5000);
        }
        QVERIFY(QFileInfo::exists(orphan));
        window_->setRecoveryHandler([](const QString&) { return QMessageBox::No; });
        QVERIFY(!window_->offerRecovery());
        QVERIFY(!QFileInfo::exists(orphan));
        // A clean exit leaves none either.
        window_->autosave()->setInterval(50);
        window_->document()->undoStack()->push(renameCommand(window_->document(), 0, "Once more"));
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(mine), 5000);
        QVERIFY(window_->close());
        QVERIFY(!QFileInfo::exists(mine));
    }

    void aDragKeepsTheSelectionAndItsEntryHoldsOnlyTheDraggedRope() {
        // The change model: an edit replaces only the objects it changed, so the outliner keeps its
        // selection and the Properties their object, and the undo entry holds the dragged rope alone.
        Scene scene = twoRopes(6.0);
        scene.objects[1] = straightRope("b", {-6, 30}, {6, 30}, 0.5, "#c0392b"); // far away: untouched
        showScene(std::move(scene));
        window_->viewport()->viewFit();
        QCoreApplication::processEvents();
        window_->outliner()->setCurrentIndex(window_->outlinerModel()->index(0, OutlinerModel::NameColumn));
        auto selected = [this] {
            const QModelIndexList rows =
                window_->outliner()->selectionModel()->selectedRows(OutlinerModel::NameColumn);
            return rows.size() == 1 ? rows.first().row() : -1;
        };
        QCOMPARE(selected(), 0);
        const Scene before = window_->document()->scene().clone();
        window_->setTool(window_->dragTool());
        leftDrag(window_->viewport(), line(screenOf({0, 0, 0.5}), screenOf({0, 4, 0}), 30));
        window_->tasks()->wait();
        QCoreApplication::processEvents();
        QUndoStack* stack = window_->document()->undoStack();
        QCOMPARE(stack->count(), 1);
        QVERIFY(!(window_->document()->scene().objects[0] == before.objects[0])); // dragged
        QVERIFY(window_->document()->scene().objects[1] == before.objects[1]);    // left alone
        QCOMPARE(selected(), 0);
        const auto* entry = dynamic_cast<const ReplaceScene*>(stack->command(0));
        QVERIFY(entry);
        QCOMPARE(entry->heldObjects(), std::size_t(2)); // rope a before and after, nothing of b
        QVERIFY(entry->bytes() < 2 * objectBytes(before.objects[0]) + 4096);
        // Undo and redo restore the scene bit for bit, and the selection stays.
        const Scene dragged = window_->document()->scene().clone();
        stack->undo();
        QVERIFY(window_->document()->scene() == before);
        QCOMPARE(selected(), 0);
        stack->redo();
        QVERIFY(window_->document()->scene() == dragged);
        QCOMPARE(selected(), 0);
        // A rope drawn adds an object: that entry keeps both scenes' objects, and undo still restores.
        window_->setTool(window_->drawRopeTool());
        leftDrag(window_->viewport(), line(screenOf({-5, 15, 0}), screenOf({5, 15, 0})));
        window_->tasks()->wait();
        QCoreApplication::processEvents();
        QCOMPARE(window_->document()->scene().objects.size(), std::size_t(3));
        QCOMPARE(selected(), 0); // kept through an edit that adds an object
        stack->undo();
        QVERIFY(window_->document()->scene() == dragged);
        QCOMPARE(selected(), 0);
        // Opening another scene selects nothing of it.
        openAndWait(trefoil);
        QCOMPARE(selected(), -1);
    }

    void dragOverUnderAndEscapeByMouse() {
        // Long ropes, so that pulling the middle of one across the other leaves its ends behind.
        showScene(twoRopes(15.0));
        window_->setTool(window_->dragTool());
        QWidget* view = window_->viewport();
        QUndoStack* stack = window_->document()->undoStack();
        const Scene before = window_->document()->scene().clone();
        const std::vector<QPointF> path = line(screenOf({0, 0, 0.5}), screenOf({0, 6, 0}), 40);

        // Pull rope a's middle across rope b: one undo entry, a passes over b.
        leftDrag(view, path);
        window_->tasks()->wait(); // the release settles off the UI thread
        keep(window_->viewport(), "drag-over");
        QCOMPARE(stack->count(), 1);
        auto cs = crossingsBetween(window_->document()->scene(), 0, 1);
        QVERIFY(!cs.empty());
        for (const auto& c : cs) {
            QCOMPARE(c.over.object, 0);
            QVERIFY(c.over.z - c.under.z > 0.5);
        }
        stack->undo();
        QVERIFY(window_->document()->scene() == before);

        // With Shift held: a passes under b.
        leftDrag(view, path, Qt::ShiftModifier);
        window_->tasks()->wait();
        keep(window_->viewport(), "drag-under");
        QCOMPARE(stack->count(), 1);
        cs = crossingsBetween(window_->document()->scene(), 0, 1);
        QVERIFY(!cs.empty());
        for (const auto& c : cs) {
            QCOMPARE(c.over.object, 1);
            QVERIFY(c.over.z - c.under.z > 0.5);
        }
        stack->undo();
        QVERIFY(window_->document()->scene() == before);

        // A live drag is a preview in the view: the document stays as it was until the drag is let go (the
        // drag changed the document at every move, outside the undo stack). Escape ends the preview and
        // leaves the undo stack as it was (the drag under, undone, still to redo).
        QCOMPARE(stack->count(), 1);
        sendMouse(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
        for (std::size_t i = 1; i < path.size(); ++i) {
            sendMouse(view, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton);
        }
        QVERIFY(window_->document()->scene() == before);
        QVERIFY(!(window_->viewport()->shownScene().objects == before.objects));
        QTest::keyClick(view, Qt::Key_Escape);
        QVERIFY(window_->document()->scene() == before);
        QVERIFY(window_->viewport()->shownScene().objects == before.objects);
        QCOMPARE(stack->count(), 1);
        QCOMPARE(stack->index(), 0);
        QVERIFY(!window_->isWindowModified());
        sendMouse(view, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton);
        QVERIFY(window_->document()->scene() == before);

        // Drag, undo, start another drag and cancel it: the undo stack is as it was, and Redo brings the
        // first drag back (the cancelled drag's first move cleared it).
        leftDrag(view, path);
        window_->tasks()->wait();
        const Scene dragged = window_->document()->scene().clone();
        stack->undo();
        QCOMPARE(stack->count(), 1);
        QVERIFY(stack->canRedo());
        sendMouse(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
        for (std::size_t i = 1; i < path.size(); ++i) {
            sendMouse(view, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton);
        }
        QVERIFY(!(window_->viewport()->shownScene().objects == before.objects));
        QTest::keyClick(view, Qt::Key_Escape);
        sendMouse(view, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton);
        QVERIFY(window_->document()->scene() == before);
        QCOMPARE(stack->count(), 1);
        QCOMPARE(stack->index(), 0);
        QVERIFY(stack->canRedo());
        stack->redo();
        QVERIFY(window_->document()->scene() == dragged);
    }

    void aLongRopeDraggedKeepsUpAndEndsWhereLetGo() {
        // A rope of 2,401 spheres (the figure-eight loop, tied) pulled by its end: its moves take longer
        // than a frame, so they run on a thread of their own while the view draws the last. The document
        // stays as it was while the drag goes, the view shows it going, and the release makes one undo entry
        // with the end where the mouse let go (every move the worker made is kept). Escape in the middle of
        // another such drag leaves the scene and the undo stack as they were.
        const Scene rope = test::loadExample("figure-eight-loop-steps.ovu");
        showScene(rope.clone());
        window_->viewport()->viewFit();
        QCoreApplication::processEvents();
        window_->setTool(window_->dragTool());
        QWidget* view = window_->viewport();
        QUndoStack* stack = window_->document()->undoStack();
        const Scene before = window_->document()->scene().clone();
        const Rope& r = before.objects[0].rope();
        const Vec3 end = r.points.back();
        // Moves of seven radii, as a fast hand makes them: each takes tens of steps of the whole rope.
        const Vec3 to = end + Vec3(24.0 * r.radius, 18.0 * r.radius, 0.0);
        const std::vector<QPointF> path = line(screenOf(end), screenOf(to), 4);
        sendMouse(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
        for (std::size_t i = 1; i < path.size(); ++i) {
            sendMouse(view, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton);
            QCoreApplication::processEvents();
        }
        QTRY_VERIFY(!(window_->viewport()->shownScene().objects == before.objects));
        QVERIFY(window_->document()->scene() == before);
        sendMouse(view, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton);
        window_->tasks()->wait();
        QCOMPARE(stack->count(), 1);
        const Vec3 last = window_->document()->scene().objects[0].rope().points.back();
        QVERIFY2((last.head<2>() - to.head<2>()).norm() < 2.0 * r.radius,
                 qPrintable(QStringLiteral("the end is %1 from where it was let go")
                                .arg((last.head<2>() - to.head<2>()).norm())));
        stack->undo();
        QVERIFY(window_->document()->scene() == before);

        sendMouse(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
        for (std::size_t i = 1; i < path.size(); ++i) {
            sendMouse(view, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton);
            QCoreApplication::processEvents();
        }
        QTest::keyClick(view, Qt::Key_Escape);
        QCoreApplication::processEvents();
        QVERIFY(window_->document()->scene() == before);
        QVERIFY(window_->viewport()->shownScene().objects == before.objects);
        sendMouse(view, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton);
        QVERIFY(window_->document()->scene() == before);
        QCOMPARE(stack->index(), 0);
        QVERIFY(stack->canRedo());

        // A press that comes without the release of the drag before (the window system lost it) starts a
        // drag of its own: the one before stops, and the release of the new one is one entry.
        sendMouse(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
        for (std::size_t i = 1; i < path.size(); ++i) {
            sendMouse(view, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton);
        }
        sendMouse(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton, Qt::LeftButton);
        for (std::size_t i = 1; i < path.size(); ++i) {
            sendMouse(view, QEvent::MouseMove, path[i], Qt::NoButton, Qt::LeftButton);
            QCoreApplication::processEvents();
        }
        sendMouse(view, QEvent::MouseButtonRelease, path.back(), Qt::LeftButton, Qt::NoButton);
        window_->tasks()->wait();
        QCOMPARE(stack->index(), 1);
        QVERIFY(!(window_->document()->scene() == before));
    }

    void tyingAnOverhandByMouseRecordsTheSteps() {
        // A teacher ties the overhand knot in the app: the straight rope of the example's first step, its
        // working end dragged by the mouse through the example's six moves (the fifth with Shift, under), a
        // step recorded after each drag. The steps end in the trefoil; the scene is left as tied.
        const Scene example = test::loadExample("overhand-steps.ovu");
        Scene start;
        start.objects = example.steps.front().objects;
        showScene(std::move(start));
        window_->setTool(window_->dragTool());
        window_->stepsDock()->setAutoRecord(true);
        struct Move {
            Vec2 to;
            bool under;
        };
        const std::vector<Move> moves = {{{-20, 7}, false},      {{-11.6, 7}, false},  {{-11.6, -4.2}, false},
                                         {{-15.8, -4.2}, false}, {{-15.8, 2.8}, true}, {{-15.8, 9.8}, false}};
        for (const Move& m : moves) {
            const Vec3 end = window_->document()->scene().objects[0].rope().points.front();
            leftDrag(window_->viewport(), line(screenOf(end), screenOf({m.to.x(), m.to.y(), 0.0}), 80),
                     m.under ? Qt::ShiftModifier : Qt::NoModifier);
            window_->tasks()->wait(); // each release settles off the UI thread, then records its step
        }
        keep(window_->viewport(), "tied-overhand");
        const Scene& tied = window_->document()->scene();
        QCOMPARE(tied.steps.size(), moves.size());
        // One undo entry per drag (its settle folded in) and one per recorded step.
        QCOMPARE(window_->document()->undoStack()->count(), int(2 * moves.size()));
        Scene last;
        last.objects = tied.steps.back().objects;
        QVERIFY(last.objects == tied.objects);
        const knot::KnotIdentification id = knot::identify(last);
        QVERIFY2(id.knot == "3_1" || id.knot == "3_1*", id.knot.c_str());
    }

    void noMultisamplingOnASoftwareRenderer() {
        // The view multisamples (4x) on a GPU but not on a software renderer, where every sample is filled
        // on the CPU; the renderer is the one the view's own context reports.
        Viewport* view = window_->viewport();
        view->makeCurrent();
        const auto* name =
            reinterpret_cast<const char*>(view->context()->functions()->glGetString(GL_RENDERER));
        const QString renderer = QString::fromLatin1(name != nullptr ? name : "");
        view->doneCurrent();
        const bool software = Viewport::isSoftwareRenderer(renderer);
        QVERIFY(Viewport::isSoftwareRenderer(QStringLiteral("llvmpipe (LLVM 15.0.6, 256 bits)")));
        QVERIFY(!Viewport::isSoftwareRenderer(QStringLiteral("NVIDIA GeForce RTX 3060/PCIe/SSE2")));
        // OVERUNDER_SAMPLES=N, when the user sets it, wins over the renderer (clamped to 0..16).
        bool forced = false;
        const int wanted = qEnvironmentVariableIntValue("OVERUNDER_SAMPLES", &forced);
        QCOMPARE(Viewport::viewSamples(), forced ? std::clamp(wanted, 0, 16) : (software ? 0 : 4));
        if (!forced && software) {
            QVERIFY2(view->format().samples() <= 0, qPrintable(QString::number(view->format().samples())));
        }
    }

    void altClickPinsAPointAndTheViewShowsIt() {
        // Alt-click with the Drag tool holds the point under the cursor (one undo entry), drawn with a dark
        // head; Alt-click again lets it go; undo brings the pin back.
        showScene(twoRopes());
        window_->setTool(window_->dragTool());
        Viewport* view = window_->viewport();
        QUndoStack* stack = window_->document()->undoStack();
        const Vec3 sphere = window_->document()->scene().objects[0].rope().points[10];
        const QPointF at = screenOf(sphere + Vec3(0, 0, 0.5));
        const double dpr = view->devicePixelRatio();
        auto darkness = [&] {
            const QColor c =
                test::meanColor(view->grabFramebuffer(), int(at.x() * dpr), int(at.y() * dpr), 1);
            return c.lightness();
        };
        const int bare = darkness();
        auto altClick = [&] {
            sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::AltModifier);
            sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, Qt::AltModifier);
            QCoreApplication::processEvents();
        };
        altClick();
        const auto& pinned = window_->document()->scene().objects[0].pinned;
        QCOMPARE(pinned.size(), std::size_t(1));
        QVERIFY2(std::abs(pinned[0] - 10) <= 2, qPrintable(QString::number(pinned[0])));
        QCOMPARE(stack->count(), 1);
        const int held = darkness();
        QVERIFY2(held < bare - 40, qPrintable(QStringLiteral("%1 -> %2").arg(bare).arg(held)));
        altClick();
        QVERIFY(window_->document()->scene().objects[0].pinned.empty());
        QCOMPARE(stack->count(), 2);
        stack->undo();
        QCOMPARE(window_->document()->scene().objects[0].pinned.size(), std::size_t(1));
        // Alt-click on empty ground does nothing.
        const QPointF ground = screenOf(Vec3(0, -4, 0));
        sendMouse(view, QEvent::MouseButtonPress, ground, Qt::LeftButton, Qt::LeftButton, Qt::AltModifier);
        sendMouse(view, QEvent::MouseButtonRelease, ground, Qt::LeftButton, Qt::NoButton, Qt::AltModifier);
        QCOMPARE(stack->index(), 1);
        // Edit > Pin or Let Go (P) acts on what the mouse points at, whatever the tool.
        window_->setTool(window_->swapTool());
        const Vec3 other = window_->document()->scene().objects[1].rope().points[5];
        sendMouse(view, QEvent::MouseMove, screenOf(other + Vec3(0, 0, 0.5)), Qt::NoButton, Qt::NoButton);
        window_->pinAction()->trigger();
        QCOMPARE(window_->document()->scene().objects[1].pinned.size(), std::size_t(1));
        QCOMPARE(window_->pinAction()->shortcut(), QKeySequence(Qt::Key_P));
        sendMouse(view, QEvent::MouseMove, ground, Qt::NoButton, Qt::NoButton);
        window_->pinAction()->trigger(); // nothing under the cursor: nothing changes
        QCOMPARE(window_->document()->scene().objects[1].pinned.size(), std::size_t(1));
        QCOMPARE(window_->document()->scene().objects[0].pinned.size(), std::size_t(1));
    }

    void shiftSwitchesTheDragModeInTheStatusBar() {
        QVERIFY(window_->statusModeText().contains("over"));
        QTest::keyPress(window_->viewport(), Qt::Key_Shift);
        QVERIFY(window_->statusModeText().contains("under"));
        QTest::keyRelease(window_->viewport(), Qt::Key_Shift);
        QVERIFY(window_->statusModeText().contains("over"));
    }

    void statusBarCountsLayersUnderTheCursor() {
        showScene(twoRopes());
        window_->setTool(window_->drawRopeTool());
        // Lay a rope over both, then hover its crossing with rope a: two layers there, one beside it.
        leftDrag(window_->viewport(), line(screenOf({-2, -2, 0}), screenOf({-2, 5, 0})));
        window_->layerIndex()->wait(); // the planar map, made off the UI thread after the edit
        sendMouse(window_->viewport(), QEvent::MouseMove, screenOf({-2, 0, 0.5}), Qt::NoButton, Qt::NoButton);
        QCOMPARE(window_->statusLayersText(), QString("Layers: 2"));
        sendMouse(window_->viewport(), QEvent::MouseMove, screenOf({4, 0, 0.5}), Qt::NoButton, Qt::NoButton);
        QCOMPARE(window_->statusLayersText(), QString("Layers: 1"));
        sendMouse(window_->viewport(), QEvent::MouseMove, screenOf({4, 1.5, 0}), Qt::NoButton, Qt::NoButton);
        QCOMPARE(window_->statusLayersText(), QString("Layers: 0"));
    }

    void statusBarCountsTheLayersTheCliCounts() {
        // Hovering each region of the napkin and the tie, the status bar says as many layers as
        // `overunder-cli layers` lists for that region (the napkin's centre was 3 in the app and 4 by the
        // CLI).
        for (const char* name : {"napkin.ovu", "tie.ovu"}) {
            const QString file = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/") + name;
            QProcess cli;
            cli.start(QStringLiteral(OVERUNDER_CLI), {"layers", file, "--json"});
            QVERIFY(cli.waitForFinished(60000));
            QCOMPARE(cli.exitCode(), 0);
            const QJsonArray regions =
                QJsonDocument::fromJson(cli.readAllStandardOutput()).object()["regions"].toArray();
            QVERIFY(regions.size() >= 2);
            openAndWait(file);
            window_->layerIndex()->wait();
            int checked = 0;
            for (const QJsonValue& r : regions) {
                const QJsonArray sample = r.toObject()["sample"].toArray();
                const int layers = int(r.toObject()["layers"].toArray().size());
                sendMouse(window_->viewport(), QEvent::MouseMove,
                          screenOf({sample[0].toDouble(), sample[1].toDouble(), 0.0}), Qt::NoButton,
                          Qt::NoButton);
                QCOMPARE(window_->statusLayersText(), QStringLiteral("Layers: %1").arg(layers));
                ++checked;
            }
            QCOMPARE(checked, int(regions.size()));
        }
    }

    void deleteRemovesTheSelectionUndoably() {
        showScene(twoRopes());
        const Scene before = window_->document()->scene().clone();
        window_->outliner()->selectionModel()->select(
            window_->outlinerModel()->index(0, 0), QItemSelectionModel::Select | QItemSelectionModel::Rows);
        // Edit > Delete, by its shortcut.
        QAction* deleteAction = nullptr;
        for (QAction* action : window_->findChildren<QAction*>()) {
            if (action->shortcut() == QKeySequence(QKeySequence::Delete)) {
                deleteAction = action;
            }
        }
        QVERIFY(deleteAction != nullptr);
        deleteAction->trigger();
        QCOMPARE(window_->document()->scene().objects.size(), std::size_t(1));
        QCOMPARE(window_->document()->scene().objects[0].id, std::string("b"));
        window_->document()->undoStack()->undo();
        QVERIFY(window_->document()->scene() == before);
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"

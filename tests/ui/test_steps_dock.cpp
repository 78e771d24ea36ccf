// The Steps dock: every step edit through the undo stack, auto-recording, selection preview and replay.

#include "Document.h"
#include "StepsDock.h"
#include "io/SceneFormat.h"

#include <QCheckBox>
#include <QListWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

using namespace ou;
using namespace ou::ui;

namespace {

Scene example(const char* name) {
    auto result = loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / name);
    if (!result.ok()) {
        qFatal("%s", result.error.c_str());
    }
    return std::move(*result.scene);
}

/// Move every point of the first object by (dx, 0, 0) through an undoable scene edit, as a drag would.
class Shift : public QUndoCommand {
public:
    Shift(Document* d, double dx) : QUndoCommand("shift"), d_(d), dx_(dx) {}
    void redo() override { apply(dx_); }
    void undo() override { apply(-dx_); }

private:
    void apply(double dx) {
        for (Vec3& p : d_->objectForCommand(0).points()) {
            p.x() += dx;
        }
        d_->objectChangedByCommand(0, true);
    }
    Document* d_;
    double dx_;
};

} // namespace

class TestStepsDock : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void addRenameMoveDeleteUndoRedo() {
        Document document;
        document.reset(example("trefoil.ovu"), {});
        StepsDock dock(&document);
        auto* list = dock.findChild<QListWidget*>();
        QVERIFY(list);

        dock.addStep();
        QCOMPARE(document.scene().steps.size(), std::size_t(1));
        QVERIFY(document.scene().steps[0].objects == document.scene().objects);
        QCOMPARE(list->count(), 1);

        document.undoStack()->push(new Shift(&document, 2.0));
        dock.addStep();
        QCOMPARE(document.scene().steps.size(), std::size_t(2));
        QCOMPARE(document.scene().steps[1].objects[0].rope().points[0].x(),
                 document.scene().objects[0].rope().points[0].x());

        // Rename by editing the item, as a double-click and typing would.
        list->item(0)->setText("Make a loop");
        QCOMPARE(document.scene().steps[0].caption, std::string("Make a loop"));
        QCOMPARE(document.undoStack()->undoText(), QString("Caption step 1"));

        // Move the second step up.
        list->setCurrentRow(1);
        dock.moveSelected(-1);
        QCOMPARE(document.scene().steps[1].caption, std::string("Make a loop"));
        document.undoStack()->undo();
        QCOMPARE(document.scene().steps[0].caption, std::string("Make a loop"));
        document.undoStack()->redo();

        // Replace step 2 (the first-captured one, now second) by the current scene.
        const Scene before = document.scene().clone();
        list->setCurrentRow(1);
        dock.replaceSelected();
        QVERIFY(document.scene().steps[1].objects == document.scene().objects);
        QCOMPARE(document.scene().steps[1].caption, std::string("Make a loop"));
        document.undoStack()->undo();
        QVERIFY(document.scene() == before);

        // Delete and undo restores exactly.
        list->setCurrentRow(0);
        dock.deleteSelected();
        QCOMPARE(document.scene().steps.size(), std::size_t(1));
        const Scene deleted = document.scene().clone();
        document.undoStack()->undo();
        QVERIFY(document.scene() == before);

        // Undo everything back to the loaded scene: no steps.
        while (document.undoStack()->canUndo()) {
            document.undoStack()->undo();
        }
        QVERIFY(document.scene().steps.empty());
        QCOMPARE(list->count(), 0);
        document.undoStack()->redo();
        while (document.undoStack()->canRedo()) {
            document.undoStack()->redo();
        }
        QVERIFY(document.scene() == deleted);
    }

    void autoRecordAfterOperations() {
        Document document;
        document.reset(example("hopf-link.ovu"), {});
        StepsDock dock(&document);
        dock.operationFinished("Swap");
        QVERIFY(document.scene().steps.empty()); // off by default
        dock.setAutoRecord(true);
        dock.operationFinished("Swap");
        dock.operationFinished("Drag");
        QCOMPARE(document.scene().steps.size(), std::size_t(2));
        QCOMPARE(document.scene().steps[1].caption, std::string("Drag"));
        QVERIFY(document.undoStack()->canUndo());
    }

    void selectingAStepPreviewsIt() {
        Document document;
        document.reset(example("trefoil.ovu"), {});
        StepsDock dock(&document);
        dock.addStep();
        document.undoStack()->push(new Shift(&document, 5.0));
        QSignalSpy preview(&dock, &StepsDock::previewRequested);
        QSignalSpy cleared(&dock, &StepsDock::previewCleared);
        auto* list = dock.findChild<QListWidget*>();
        list->clearSelection();
        list->setCurrentRow(0);
        QVERIFY(!preview.isEmpty());
        const auto objects = preview.last().at(0).value<std::vector<SceneObject>>();
        QVERIFY(objects == document.scene().steps[0].objects);
        // The scene itself is not changed by looking at a step.
        QVERIFY(!(document.scene().objects == document.scene().steps[0].objects));
        const int clearedBefore = cleared.count();
        list->clearSelection();
        QCOMPARE(cleared.count(), clearedBefore + 1);
    }

    void replayInterpolatesToTheLastStep() {
        Document document;
        document.reset(example("trefoil.ovu"), {});
        StepsDock dock(&document);
        dock.addStep();
        document.undoStack()->push(new Shift(&document, 6.0));
        dock.addStep();
        QSignalSpy preview(&dock, &StepsDock::previewRequested);
        const double x0 = document.scene().steps[0].objects[0].rope().points[0].x();
        dock.setPosition(0.5);
        const auto half = preview.last().at(0).value<std::vector<SceneObject>>();
        QVERIFY(std::abs(half[0].rope().points[0].x() - (x0 + 3.0)) < 1e-9);
        dock.setPosition(0.0);
        dock.play();
        QVERIFY(dock.isPlaying());
        QTRY_VERIFY_WITH_TIMEOUT(!dock.isPlaying(), 10000);
        QCOMPARE(dock.position(), 1.0);
        const auto last = preview.last().at(0).value<std::vector<SceneObject>>();
        QVERIFY(last == document.scene().steps[1].objects);
        // Many frames were shown on the way, each between the two steps.
        QVERIFY(preview.count() > 10);
    }

    void stepsAreSavedWithTheScene() {
        Document document;
        document.reset(example("hopf-link.ovu"), {});
        StepsDock dock(&document);
        dock.addStep();
        dock.findChild<QListWidget*>()->item(0)->setText("Two rings");
        QTemporaryDir dir;
        const QString file = dir.filePath("rings.ovu");
        QCOMPARE(document.saveAs(file), QString());
        const auto back = loadScene(file.toStdString());
        QVERIFY(back.ok());
        QVERIFY(*back.scene == document.scene());
        QCOMPARE(back.scene->steps[0].caption, std::string("Two rings"));
    }
};

QTEST_MAIN(TestStepsDock)
#include "test_steps_dock.moc"

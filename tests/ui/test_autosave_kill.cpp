// Nothing lost when the app is killed: a process runs the app's main window on a scene, edits it and waits
// for its autosave; while it runs, a window of another process is never offered its work; the test kills it
// with SIGKILL (no close, no destructors, no flush), then a new window in the same data folder, as the next
// start of the app, offers the edit back, once, to one window.

#include "Autosave.h"
#include "MainWindow.h"
#include "ObjectCommands.h"
#include "Viewport.h"
#include "io/SceneFormat.h"

#include <QApplication>
#include <QFileInfo>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdio>
#include <cstring>

using namespace ou;
using namespace ou::ui;

namespace {

const QString trefoil = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/trefoil.ovu");
const char* const childFlag = "--edit-and-wait-to-be-killed";
const char* const editedName = "Knot the kill must not lose";

/// Both processes: the app's names and the user's folders of Qt's test mode, under one temporary home.
void prepareApplication() {
    QApplication::setApplicationName("Overunder");
    QApplication::setOrganizationName("Overunder");
    QStandardPaths::setTestModeEnabled(true);
}

/// The process that is killed: the window as the app makes it, the trefoil opened and renamed (an unsaved
/// change), its autosave every 100 ms; it prints "saved PATH" once its recovery file PATH is written, then
/// runs on.
int runChild() {
    MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.show();
    window.autosave()->discard();
    window.autosave()->setInterval(100);
    window.openFile(trefoil);
    window.tasks()->wait();
    window.document()->undoStack()->push(renameCommand(window.document(), 0, editedName));
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (QFileInfo::exists(window.autosave()->recoveryFile())) {
            std::printf("saved %s\n", qPrintable(window.autosave()->recoveryFile()));
            std::fflush(stdout);
            poll.stop();
        }
    });
    poll.start(20);
    return QApplication::exec();
}

} // namespace

class TestAutosaveKill : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(home_.isValid());
        // The child inherits the environment: the same (temporary) data folder for both processes.
        qputenv("HOME", home_.path().toUtf8());
        qputenv("XDG_DATA_HOME", home_.filePath("share").toUtf8());
        qputenv("XDG_CACHE_HOME", home_.filePath("cache").toUtf8());
        qputenv("XDG_CONFIG_HOME", home_.filePath("config").toUtf8());
    }

    void aKilledSessionIsOfferedBack() {
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), {QString::fromLatin1(childFlag)});
        QVERIFY(child.waitForStarted(10000));
        QByteArray said;
        QTRY_VERIFY_WITH_TIMEOUT((said += child.readAllStandardOutput()).contains('\n'), 60000);
        QVERIFY2(said.startsWith("saved "), said.constData());
        const QString recovery = QString::fromLocal8Bit(said.mid(6).trimmed());
        QVERIFY2(QFileInfo::exists(recovery), qPrintable(recovery));

        // Another window while the first runs: two windows shared one recovery file, and the second offered
        // to restore the first one's work ("did not close properly") while it was still open.
        {
            MainWindow other;
            other.setErrorDialogsEnabled(false);
            other.setUnsavedChangesHandler([] { return QMessageBox::Discard; });
            bool asked = false;
            other.setRecoveryHandler([&](const QString&) {
                asked = true;
                return QMessageBox::No;
            });
            QVERIFY(!other.offerRecovery());
            QVERIFY(!asked);
            QVERIFY(other.autosave()->recoveryFile() != recovery);
        }
        QVERIFY(QFileInfo::exists(recovery)); // still the live window's

        child.kill(); // SIGKILL
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        // The next start: the recovery file is there, whole, and is offered with the file it came from.
        MainWindow window;
        window.setErrorDialogsEnabled(false);
        window.setUnsavedChangesHandler([] { return QMessageBox::Discard; });
        QVERIFY2(QFileInfo::exists(recovery), qPrintable(recovery));
        QVERIFY(loadScene(recovery.toStdString()).ok());
        QString asked;
        window.setRecoveryHandler([&](const QString& question) {
            asked = question;
            return QMessageBox::Yes;
        });
        QVERIFY(window.offerRecovery());
        QVERIFY2(asked.contains("trefoil.ovu"), qPrintable(asked));
        QCOMPARE(window.document()->scene().objects.at(0).name, std::string(editedName));
        QVERIFY(window.document()->isModified()); // recovered, not yet saved
        QCOMPARE(window.document()->filePath(), QFileInfo(trefoil).absoluteFilePath());
        // The scene is otherwise the trefoil as it was.
        Scene original = std::move(*loadScene(trefoil.toStdString()).scene);
        original.objects[0].name = editedName;
        QVERIFY(window.document()->scene() == original);
        // Taken by this window: its own recovery file keeps the work now, and the killed one's is gone, so
        // no other window is offered it again.
        QVERIFY(!QFileInfo::exists(recovery));
        QVERIFY(QFileInfo::exists(window.autosave()->recoveryFile()));
        {
            MainWindow third;
            third.setErrorDialogsEnabled(false);
            third.setUnsavedChangesHandler([] { return QMessageBox::Discard; });
            third.setRecoveryHandler([](const QString&) { return QMessageBox::Yes; });
            QVERIFY(!third.offerRecovery());
        }
        window.autosave()->discard();
    }

private:
    QTemporaryDir home_;
};

int main(int argc, char* argv[]) {
    const bool child = argc > 1 && std::strcmp(argv[1], childFlag) == 0;
    QSurfaceFormat::setDefaultFormat(Viewport::windowFormat());
    QApplication app(argc, argv);
    prepareApplication();
    if (child) {
        return runChild();
    }
    TestAutosaveKill test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_autosave_kill.moc"

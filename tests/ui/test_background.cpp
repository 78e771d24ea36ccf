// Long work runs off the UI thread: the busy indicator shows only after the delay, the event loop keeps
// running meanwhile, and a cancelled task's result is dropped.

#include "BackgroundTask.h"

#include <QSignalSpy>
#include <QThread>
#include <QtTest>

using namespace ou::ui;

class TestBackground : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void quickWorkShowsNoIndicator() {
        BackgroundTask task;
        QSignalSpy busy(&task, &BackgroundTask::busyChanged);
        bool done = false;
        QVERIFY(task.run(
            "quick", [](const std::atomic<bool>&) {}, [&] { done = true; }));
        QTRY_VERIFY(done);
        QCOMPARE(busy.count(), 0);
        QVERIFY(!task.isRunning());
    }

    void longWorkShowsTheIndicatorAndTheUiStaysLive() {
        BackgroundTask task;
        QSignalSpy busy(&task, &BackgroundTask::busyChanged);
        std::atomic<bool> release{false};
        bool done = false;
        QVERIFY(task.run(
            "long",
            [&](const std::atomic<bool>&) {
                while (!release.load()) {
                    QThread::msleep(5);
                }
            },
            [&] { done = true; }));
        // Only one task at a time.
        QVERIFY(!task.run(
            "second", [](const std::atomic<bool>&) {}, [] {}));
        // The UI thread's event loop runs while the work goes on: a timer fires.
        bool ticked = false;
        QTimer::singleShot(20, [&] { ticked = true; });
        QTRY_VERIFY(ticked);
        QTRY_COMPARE(busy.count(), 1);
        QCOMPARE(busy.first().first().toBool(), true);
        QCOMPARE(busy.first().at(1).toString(), QString("long"));
        release = true;
        QTRY_VERIFY(done);
        QCOMPARE(busy.count(), 2);
        QCOMPARE(busy.last().first().toBool(), false);
    }

    void cancelledWorkStopsAndItsResultIsDropped() {
        BackgroundTask task;
        QSignalSpy finished(&task, &BackgroundTask::finished);
        bool done = false;
        std::atomic<bool> sawCancel{false};
        QVERIFY(task.run(
            "cancellable",
            [&](const std::atomic<bool>& cancel) {
                while (!cancel.load()) {
                    QThread::msleep(2);
                }
                sawCancel = true;
            },
            [&] { done = true; }));
        task.cancel();
        task.wait();
        QVERIFY(sawCancel);
        QVERIFY(!done);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.first().first().toBool(), true);
        QVERIFY(!task.isRunning());
    }
};

QTEST_MAIN(TestBackground)
#include "test_background.moc"

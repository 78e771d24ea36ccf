#pragma once

// Runs long work (a swap search, loading a large file) off the UI thread. The busy indicator appears only
// when the work takes longer than `indicatorDelay`; cancel() asks the work to stop and drops its result.

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

class QThread;
class QTimer;

namespace ou::ui {

class BackgroundTask : public QObject {
    Q_OBJECT
public:
    explicit BackgroundTask(QObject* parent = nullptr);
    ~BackgroundTask() override;

    /// Run `work` on a worker thread, then `done` on this object's thread, unless cancelled. Only one task
    /// runs at a time: returns false (and runs nothing) while another is under way.
    bool run(const QString& label, std::function<void(const std::atomic<bool>& cancel)> work,
             std::function<void()> done);
    bool isRunning() const { return thread_ != nullptr; }
    /// Ask the work to stop; its result is dropped.
    void cancel();
    /// Block until the running work has finished (tests, closing the window).
    void wait();

    /// How long work runs before the busy indicator shows, in milliseconds. Half a second: a swap or a
    /// settle is done sooner, and showing the indicator redraws the window, which on a software renderer
    /// costs a whole frame of the view (about 70 ms at 1400×900 on llvmpipe) and held back the result (at
    /// 100 ms it showed during every swap, issue 32).
    int indicatorDelay = 500;

Q_SIGNALS:
    /// Show (true) or hide the busy indicator with a label.
    void busyChanged(bool busy, const QString& label);
    void finished(bool cancelled);

private:
    QThread* thread_ = nullptr;
    QTimer* timer_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancel_;
    QString label_;
    bool shown_ = false;
};

} // namespace ou::ui

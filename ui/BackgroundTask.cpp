#include "BackgroundTask.h"

#include <QCoreApplication>
#include <QThread>
#include <QTimer>

namespace ou::ui {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
    timer_->setSingleShot(true);
    connect(timer_, &QTimer::timeout, this, [this] {
        if (thread_ != nullptr) {
            shown_ = true;
            Q_EMIT busyChanged(true, label_);
        }
    });
}

BackgroundTask::~BackgroundTask() {
    cancel();
    wait();
}

bool BackgroundTask::run(const QString& label, std::function<void(const std::atomic<bool>&)> work,
                         std::function<void()> done) {
    if (thread_ != nullptr) {
        return false;
    }
    label_ = label;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    auto cancel = cancel_;
    thread_ = QThread::create([work = std::move(work), cancel] { work(*cancel); });
    connect(thread_, &QThread::finished, this, [this, cancel, done = std::move(done)] {
        thread_->deleteLater();
        thread_ = nullptr;
        timer_->stop();
        if (shown_) {
            shown_ = false;
            Q_EMIT busyChanged(false, {});
        }
        const bool cancelled = cancel->load();
        if (!cancelled && done) {
            done();
        }
        Q_EMIT finished(cancelled);
    });
    timer_->start(indicatorDelay);
    thread_->start();
    return true;
}

void BackgroundTask::cancel() {
    if (cancel_) {
        cancel_->store(true);
    }
}

void BackgroundTask::wait() {
    if (thread_ != nullptr) {
        thread_->wait();
        // Deliver the queued "finished" now, so that the state is settled when this returns.
        QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
    }
}

} // namespace ou::ui

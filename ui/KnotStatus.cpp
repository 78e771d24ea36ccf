#include "KnotStatus.h"

#include "knot/Identify.h"

#include <QCoreApplication>
#include <QThread>
#include <memory>

namespace ou::ui {

KnotStatus::KnotStatus(Document* document, QObject* parent) : QObject(parent), document_(document) {
    delay_.setSingleShot(true);
    delay_.setInterval(250);
    connect(&delay_, &QTimer::timeout, this, &KnotStatus::start);
    connect(document_, &Document::structureChanged, &delay_, qOverload<>(&QTimer::start));
    connect(document_, &Document::objectChanged, this, [this](int, bool geometry) {
        if (geometry) {
            delay_.start();
        }
    });
}

KnotStatus::~KnotStatus() {
    if (worker_ != nullptr) {
        worker_->wait();
    }
}

void KnotStatus::start() {
    if (worker_ != nullptr) {
        again_ = true; // identify the newer scene once this run ends
        return;
    }
    auto scene = std::make_shared<Scene>(document_->scene().clone());
    auto summary = std::make_shared<std::string>();
    worker_ = QThread::create([scene, summary] {
        knot::IdentifyOptions options;
        options.useCensus = false; // the live status bar stays quick; the census is for `identify` proper
        try {
            const bool hasRope = std::any_of(scene->objects.begin(), scene->objects.end(),
                                             [](const SceneObject& o) { return o.isRope() && o.visible; });
            *summary = hasRope ? knot::identify(*scene, options).summary() : std::string();
        } catch (const std::exception& e) {
            *summary = std::string("knot: ") + e.what();
        }
    });
    connect(worker_, &QThread::finished, this, [this, summary] {
        worker_->deleteLater();
        worker_ = nullptr;
        if (again_) {
            again_ = false;
            start();
            return;
        }
        text_ = QString::fromStdString(*summary);
        Q_EMIT textChanged(text_);
    });
    worker_->start();
}

void KnotStatus::wait() {
    while (worker_ != nullptr || delay_.isActive()) {
        if (delay_.isActive()) {
            delay_.stop();
            start();
        }
        if (worker_ != nullptr) {
            worker_->wait();
        }
        QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
    }
}

} // namespace ou::ui

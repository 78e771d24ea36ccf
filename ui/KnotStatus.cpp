#include "KnotStatus.h"

#include "knot/Identify.h"

#include <algorithm>
#include <memory>

namespace ou::ui {

namespace {

/// The knot's summary for the status bar, or nothing when no rope is shown.
std::string identifyForStatus(const Scene& scene) {
    // With the census: its index (made once into the user's cache folder) makes a lookup of an 11-14
    // crossing knot about as quick as the table's (BM_Identify_Live), and the first lookup of a process,
    // which reads the index, runs here on the worker thread, not in the interface's.
    const knot::IdentifyOptions options;
    try {
        const bool hasRope = std::any_of(scene.objects.begin(), scene.objects.end(),
                                         [](const SceneObject& o) { return o.isRope() && o.visible; });
        return hasRope ? knot::identify(scene, options).summary() : std::string();
    } catch (const std::exception& e) {
        return std::string("knot: ") + e.what();
    }
}

} // namespace

KnotStatus::KnotStatus(Document* document, QObject* parent)
    : QObject(parent), document_(document), worker_([this] { return prepareRun(); }, 250) {
    connect(document_, &Document::structureChanged, &worker_, &LatestWorker::request);
    connect(document_, &Document::objectChanged, this, [this](int, bool geometry) {
        if (geometry) {
            worker_.request();
        }
    });
}

void KnotStatus::showObjects(const std::optional<std::vector<SceneObject>>& objects, const QString& label) {
    if (objects) {
        Scene shown;
        shown.objects = *objects;
        shown_ = std::move(shown);
    } else if (!shown_) {
        return;
    } else {
        shown_.reset();
    }
    label_ = objects ? label : QString();
    worker_.start();
}

LatestWorker::Run KnotStatus::prepareRun() {
    auto scene = std::make_shared<Scene>(shown_ ? shown_->clone() : document_->scene().clone());
    auto summary = std::make_shared<std::string>();
    return {[scene, summary] { *summary = identifyForStatus(*scene); },
            [this, summary, label = label_] {
                const QString name = QString::fromStdString(*summary);
                text_ = label.isEmpty() || name.isEmpty() ? name : tr("%1: %2").arg(label, name);
                Q_EMIT textChanged(text_);
            }};
}

KnotStatus::~KnotStatus() = default;

void KnotStatus::wait() {
    worker_.wait();
}

} // namespace ou::ui

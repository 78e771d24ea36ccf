#include "LayerMap.h"

#include "layers/ApparentLayers.h"

#include <QCoreApplication>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <memory>

namespace ou::ui {

QColor layerTint(int layers) {
    static const QColor tints[] = {QColor(0, 0, 0, 0),        QColor(255, 236, 150, 150),
                                   QColor(255, 170, 60, 170), QColor(230, 80, 50, 180),
                                   QColor(160, 40, 140, 190), QColor(70, 30, 140, 200)};
    return tints[std::clamp(layers, 0, int(std::size(tints)) - 1)];
}

LayerMapPicture renderLayerMap(const Scene& scene, int size) {
    LayerMapPicture picture;
    Bounds bounds = scene.bounds();
    if (bounds.empty()) {
        return picture;
    }
    const layers::ApparentLayers layers(scene);
    const double pad = 0.02 * std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
    const double x0 = bounds.min.x() - pad, y0 = bounds.min.y() - pad;
    const double w = bounds.max.x() + pad - x0, h = bounds.max.y() + pad - y0;
    const double step = std::max(w, h) / size;
    const int columns = std::max(1, int(std::ceil(w / step))), rows = std::max(1, int(std::ceil(h / step)));
    std::vector<int> region(std::size_t(columns) * std::size_t(rows));
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i) {
            region[std::size_t(j) * std::size_t(columns) + std::size_t(i)] =
                layers.regionAt(x0 + (i + 0.5) * step, y0 + (j + 0.5) * step);
        }
    }
    picture.image = QImage(columns, rows, QImage::Format_RGBA8888_Premultiplied);
    picture.area = QRectF(x0, y0, columns * step, rows * step);
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < columns; ++i) {
            const int r = region[std::size_t(j) * std::size_t(columns) + std::size_t(i)];
            const int count = r < 0 ? 0 : int(layers.regions()[std::size_t(r)].layers.size());
            picture.maxLayers = std::max(picture.maxLayers, count);
            QColor c = layerTint(count);
            // Region boundaries: where the neighbour to the right or below lies in another region.
            const bool edge =
                (i + 1 < columns &&
                 region[std::size_t(j) * std::size_t(columns) + std::size_t(i + 1)] != r) ||
                (j + 1 < rows && region[std::size_t(j + 1) * std::size_t(columns) + std::size_t(i)] != r);
            if (edge) {
                c = QColor(40, 30, 30, 220);
            }
            picture.image.setPixelColor(i, j, c);
        }
    }
    return picture;
}

LayerMapOverlay::LayerMapOverlay(Document* document, QObject* parent) : QObject(parent), document_(document) {
    qRegisterMetaType<LayerMapPicture>();
    delay_.setSingleShot(true);
    delay_.setInterval(200);
    connect(&delay_, &QTimer::timeout, this, &LayerMapOverlay::start);
    auto changed = [this] {
        if (enabled_) {
            delay_.start();
        }
    };
    connect(document_, &Document::structureChanged, this, changed);
    connect(document_, &Document::objectChanged, this, changed);
}

LayerMapOverlay::~LayerMapOverlay() {
    if (worker_ != nullptr) {
        worker_->wait();
    }
}

void LayerMapOverlay::setEnabled(bool enabled) {
    enabled_ = enabled;
    if (enabled_) {
        start();
    } else {
        delay_.stop();
        Q_EMIT pictureReady({});
    }
}

void LayerMapOverlay::start() {
    if (!enabled_) {
        return;
    }
    if (worker_ != nullptr) {
        again_ = true;
        return;
    }
    auto scene = std::make_shared<Scene>(document_->scene().clone());
    auto picture = std::make_shared<LayerMapPicture>();
    worker_ = QThread::create([scene, picture] {
        try {
            *picture = renderLayerMap(*scene);
        } catch (const std::exception&) {
            *picture = {};
        }
    });
    connect(worker_, &QThread::finished, this, [this, picture] {
        worker_->deleteLater();
        worker_ = nullptr;
        if (again_) {
            again_ = false;
            start();
            return;
        }
        if (enabled_) {
            Q_EMIT pictureReady(*picture);
        }
    });
    worker_->start();
}

void LayerMapOverlay::wait() {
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

#include "LayerMap.h"

#include "layers/ApparentLayers.h"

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

LayerMapOverlay::LayerMapOverlay(Document* document, QObject* parent)
    : QObject(parent), document_(document), worker_([this] { return prepareRun(); }, 200) {
    qRegisterMetaType<LayerMapPicture>();
    auto changed = [this] {
        if (enabled_) {
            worker_.request();
        }
    };
    connect(document_, &Document::structureChanged, this, changed);
    connect(document_, &Document::objectChanged, this, changed);
}

LayerMapOverlay::~LayerMapOverlay() = default;

void LayerMapOverlay::setEnabled(bool enabled) {
    enabled_ = enabled;
    if (enabled_) {
        worker_.start();
    } else {
        worker_.cancelPending();
        Q_EMIT pictureReady({});
    }
}

LatestWorker::Run LayerMapOverlay::prepareRun() {
    auto scene = std::make_shared<Scene>(document_->scene().clone());
    auto picture = std::make_shared<LayerMapPicture>();
    return {[scene, picture] {
                try {
                    *picture = renderLayerMap(*scene);
                } catch (const std::exception&) {
                    *picture = {};
                }
            },
            [this, picture] {
                if (enabled_) {
                    Q_EMIT pictureReady(*picture);
                }
            }};
}

void LayerMapOverlay::wait() {
    worker_.wait();
}

LayerIndex::LayerIndex(Document* document, QObject* parent)
    : QObject(parent), document_(document), worker_([this] { return prepareRun(); }, 100) {
    connect(document_, &Document::structureChanged, &worker_, &LatestWorker::request);
    connect(document_, &Document::objectChanged, &worker_, &LatestWorker::request);
    worker_.start();
}

LayerIndex::~LayerIndex() = default;

int LayerIndex::layersAt(double x, double y) const {
    if (!layers_) {
        return 0;
    }
    const int region = layers_->regionAt(x, y);
    return region < 0 ? 0 : int(layers_->regions()[std::size_t(region)].layers.size());
}

void LayerIndex::wait() {
    worker_.start();
    worker_.wait();
}

LatestWorker::Run LayerIndex::prepareRun() {
    auto scene = std::make_shared<Scene>(document_->scene().clone());
    auto made = std::make_shared<std::shared_ptr<const layers::ApparentLayers>>();
    return {[scene, made] {
                try {
                    *made = std::make_shared<const layers::ApparentLayers>(*scene);
                } catch (const std::exception&) {
                    *made = nullptr;
                }
            },
            [this, made] {
                layers_ = *made;
                Q_EMIT ready();
            }};
}

} // namespace ou::ui

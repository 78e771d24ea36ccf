#pragma once

// View > Show layers: the planar map of core/layers drawn as a picture, each region tinted by its number of
// layers (as the paper's Figure 7), with the region boundaries dark. Computed off the UI thread.

#include "Document.h"
#include "LatestWorker.h"

#include <QImage>
#include <QObject>
#include <QRectF>
#include <memory>

namespace ou::layers {
class ApparentLayers;
}

namespace ou::ui {

struct LayerMapPicture {
    /// Premultiplied RGBA; transparent where no layer covers the ground. Row 0 is at area.top() (smallest y).
    QImage image;
    /// The ground area the picture covers, in scene units (x, y).
    QRectF area;
    /// Largest number of layers in a region.
    int maxLayers = 0;
};

/// The tint for a region with `layers` layers (0: none).
QColor layerTint(int layers);

/// The layer map of the scene, `size` pixels on its longer side.
LayerMapPicture renderLayerMap(const Scene& scene, int size = 512);

/// Keeps the layer map of the document up to date while enabled.
class LayerMapOverlay : public QObject {
    Q_OBJECT
public:
    explicit LayerMapOverlay(Document* document, QObject* parent = nullptr);
    ~LayerMapOverlay() override;
    void setEnabled(bool enabled);
    bool isEnabled() const { return enabled_; }
    /// Wait for a running computation and deliver it (tests).
    void wait();

Q_SIGNALS:
    void pictureReady(const LayerMapPicture& picture);

private:
    LatestWorker::Run prepareRun();

    Document* document_;
    bool enabled_ = false;
    LatestWorker worker_;
};

/// The status bar's layer count under the cursor: the regions of the planar map that `overunder-cli layers`
/// prints, made off the UI thread after each edit, so that the app and the CLI count the same layers (the
/// hover count picked the meshes under the cursor, and gave the napkin 3 layers where the map has 4).
class LayerIndex : public QObject {
    Q_OBJECT
public:
    explicit LayerIndex(Document* document, QObject* parent = nullptr);
    ~LayerIndex() override;
    /// The layers of the region at the ground point (x, y) in the newest map made; 0 outside every region
    /// or before the first map.
    int layersAt(double x, double y) const;
    /// Make the map of the scene as it is now and wait for it (tests).
    void wait();

Q_SIGNALS:
    /// A new map is in: counts may have changed under a still cursor.
    void ready();

private:
    LatestWorker::Run prepareRun();

    Document* document_;
    LatestWorker worker_;
    std::shared_ptr<const layers::ApparentLayers> layers_;
};

} // namespace ou::ui

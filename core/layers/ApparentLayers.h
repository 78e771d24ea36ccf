#pragma once

// Apparent layers (paper section 4.1.1; DESIGN.md "Apparent layers"): the planar map of projected rope
// outlines, cloth boundaries and fold lines; its regions; the layers in each region, top first; what each
// layer does at each boundary edge of its region; and the list graph.
//
// The structure is computed from a scene when an operation needs it and thrown away afterwards; nothing of it
// is stored in the scene. Only active objects take part.

#include "layers/PlanarMap.h"
#include "model/Scene.h"

#include <memory>
#include <utility>
#include <vector>

namespace ou::layers {

struct LayerOptions {
    /// Segments of the half circle that closes each end of an open rope's outline.
    int capSegments = 8;
    /// Map faces smaller than this fraction of the squared scene size are slivers of rounding and are
    /// dropped.
    double minRelativeArea = 1e-12;
};

/// One layer of a region: a connected run of spheres of a rope, or a connected part of one sheet of a cloth.
struct Layer {
    /// Index of the object in `Scene::objects`.
    int object = -1;
    /// Cloth: the sheet (piece between folds) of the object this part belongs to; rope: -1.
    int sheet = -1;
    /// Sphere indices (rope) or face indices (cloth) whose projection meets the region, ascending.
    std::vector<int> fractions;
    /// Rope: the segments (sphere i to i + 1) whose tube covers the region, ascending. Cloth: empty.
    std::vector<int> segments;
    /// z of the object's centre line or mid-surface above the region's sample point, in scene units. Larger
    /// is on top.
    double depth = 0.0;
};

/// What a layer does at one boundary edge of its region.
enum class LayerCrossing {
    Continues, ///< into `layer` of the neighbouring region
    Folds,     ///< into `layer` of this region (cloth only)
    Ends,      ///< the object's boundary or outline runs along the edge
};

struct LayerBoundary {
    LayerCrossing kind = LayerCrossing::Ends;
    /// Continues: layer index in the neighbour; Folds: layer index in this region; Ends: -1.
    int layer = -1;
};

/// One edge of the planar map on the boundary of a region.
struct RegionEdge {
    /// Index into `PlanarMap::edges`.
    int mapEdge = -1;
    /// The region on the other side, or -1 where nothing covers it.
    int neighbour = -1;
    /// Endpoints, in scene units.
    Point2 a;
    Point2 b;
    /// One entry per layer of the region, in the region's layer order.
    std::vector<LayerBoundary> layers;
};

/// A region: a face of the planar map covered by at least one layer.
struct Region {
    int id = -1;
    /// Index into `PlanarMap::faces`.
    int mapFace = -1;
    /// Area, in square scene units.
    double area = 0.0;
    /// A point well inside the region.
    Point2 sample = Point2::Zero();
    /// Outer ring first (counterclockwise), then holes; for drawing and point tests.
    std::vector<std::vector<Point2>> rings;
    /// Top first (decreasing depth).
    std::vector<Layer> layers;
    std::vector<RegionEdge> edges;
};

struct LayerTiming {
    /// Projection and the planar map, in milliseconds.
    double planarMapMs = 0.0;
    /// Regions, layers, boundary classification, list graph and point index, in milliseconds.
    double listGraphMs = 0.0;
};

/// The apparent layer structure of a scene. Heavy: not copyable.
class ApparentLayers {
public:
    explicit ApparentLayers(const Scene& scene, const LayerOptions& options = {});
    ~ApparentLayers();
    ApparentLayers(const ApparentLayers&) = delete;
    ApparentLayers& operator=(const ApparentLayers&) = delete;
    ApparentLayers(ApparentLayers&&) noexcept;
    ApparentLayers& operator=(ApparentLayers&&) noexcept;

    /// Recompute for a changed scene (same options).
    void rebuild(const Scene& scene);

    const std::vector<Region>& regions() const;
    const PlanarMap& planarMap() const;
    /// The region at a ground-plane point, or -1 where no layer covers it. Fast once built.
    int regionAt(double x, double y) const;
    /// The list graph: pairs (a < b) of regions with two or more layers each, sharing a boundary edge across
    /// which at least one layer continues. Sorted.
    const std::vector<std::pair<int, int>>& listGraph() const;
    /// The regions of the list graph connected to `region` (itself included when it has two or more layers),
    /// ascending.
    std::vector<int> listGraphComponent(int region) const;
    /// Total number of layers over all regions.
    int layerCount() const;
    LayerTiming timing() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One-off computation.
ApparentLayers computeApparentLayers(const Scene& scene, const LayerOptions& options = {});

} // namespace ou::layers

// The list graph: which layers continue from a region into its neighbours (section 4.1.1).

#include "layers/LayersImpl.h"
#include "model/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <span>

namespace ou::layers {

namespace {

int sharedCount(const std::vector<int>& a, const std::vector<int>& b) {
    int count = 0;
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i] < b[j]) {
            ++i;
        } else if (b[j] < a[i]) {
            ++j;
        } else {
            ++count;
            ++i;
            ++j;
        }
    }
    return count;
}

} // namespace

LayerBoundary ApparentLayers::Impl::classifyLocally(const std::vector<Layer>& here,
                                                    const std::vector<Layer>& there, std::size_t k,
                                                    const std::vector<int>& on) const {
    const Layer& lap = here[k];
    const int rope = ropeOfObject[lap.object];
    if (rope >= 0) {
        const int segs = ropes[rope].segments;
        const bool closed = ropes[rope].closed;
        for (std::size_t j = 0; j < there.size(); ++j) {
            if (there[j].object != lap.object) {
                continue;
            }
            for (int a : lap.segments) {
                for (int b : there[j].segments) {
                    const int d = std::abs(a - b);
                    if (d <= 1 || (closed && d == segs - 1)) {
                        return {LayerCrossing::Continues, int(j)};
                    }
                }
            }
        }
        return {};
    }
    const ClothData& cl = cloths[clothOfObject[lap.object]];
    const auto touches = [&](const std::vector<int>& a, const std::vector<int>& b) {
        for (int f : a) {
            for (int g : b) {
                if (f == g) {
                    return true;
                }
                for (int u : cl.faces[f]) {
                    for (int v : cl.faces[g]) {
                        if (u == v) {
                            return true;
                        }
                    }
                }
            }
        }
        return false;
    };
    for (std::size_t j = 0; j < there.size(); ++j) {
        if (there[j].object == lap.object && there[j].sheet == lap.sheet &&
            touches(lap.fractions, there[j].fractions)) {
            return {LayerCrossing::Continues, int(j)};
        }
    }
    for (int id : on) {
        const SegmentOwner& o = owners[id];
        if (o.object != lap.object || o.other < 0 ||
            std::find(lap.fractions.begin(), lap.fractions.end(), o.index) == lap.fractions.end()) {
            continue;
        }
        for (std::size_t i = 0; i < here.size(); ++i) {
            if (i != k && here[i].object == lap.object &&
                std::find(here[i].fractions.begin(), here[i].fractions.end(), o.other) !=
                    here[i].fractions.end()) {
                return {LayerCrossing::Folds, int(i)};
            }
        }
    }
    return {};
}

std::vector<int> ApparentLayers::Impl::segmentsThrough(const Point2& m) const {
    std::vector<int> on;
    segmentTree.query(boxOf(m, m), [&](int id) {
        if (distanceToSegment(m, segments[id].a, segments[id].b) <= tolerance) {
            on.push_back(id);
        }
    });
    std::sort(on.begin(), on.end());
    on.erase(std::unique(on.begin(), on.end()), on.end());
    return on;
}

int ApparentLayers::Impl::mostSharedLayer(const Layer& layer, const std::vector<Layer>& theirs) const {
    const bool isRope = ropeOfObject[layer.object] >= 0;
    int best = -1, bestShared = 0;
    for (std::size_t lk = 0; lk < theirs.size(); ++lk) {
        const Layer& other = theirs[lk];
        if (other.object != layer.object || other.sheet != layer.sheet) {
            continue;
        }
        // A rope's runs on the two sides share the segments that straddle the edge, or at least a sphere
        // where the edge passes through a sphere's centre.
        const int shared = isRope ? 2 * sharedCount(layer.segments, other.segments) +
                                        sharedCount(layer.fractions, other.fractions)
                                  : sharedCount(layer.fractions, other.fractions);
        if (shared > bestShared) {
            bestShared = shared;
            best = int(lk);
        }
    }
    return best;
}

int ApparentLayers::Impl::layerMeetingOnEdge(const Layer& layer, const std::vector<Layer>& theirs,
                                             const PlanarMap::Edge& edge) const {
    const Point2 m = 0.5 * (edge.a + edge.b);
    const ClothData& cl = cloths[clothOfObject[layer.object]];
    std::set<int> vertices;
    for (int f : layer.fractions) {
        for (int v : cl.faces[f]) {
            if ((cl.xy[v] - m).norm() < 1e-6 * (edge.b - edge.a).norm() + tolerance ||
                distanceToSegment(cl.xy[v], edge.a, edge.b) <= tolerance) {
                vertices.insert(v);
            }
        }
    }
    int best = -1;
    for (std::size_t lk = 0; lk < theirs.size() && best < 0; ++lk) {
        const Layer& other = theirs[lk];
        if (other.object != layer.object || other.sheet != layer.sheet) {
            continue;
        }
        for (int f : other.fractions) {
            for (int v : cl.faces[f]) {
                if (vertices.contains(v)) {
                    best = int(lk);
                }
            }
        }
    }
    return best;
}

LayerBoundary ApparentLayers::Impl::classifyByOwners(const Region& region, std::size_t li, int there,
                                                     const std::vector<int>& on,
                                                     const PlanarMap::Edge& edge) const {
    const Layer& layer = region.layers[li];
    bool ends = false;
    int foldsInto = -1;
    const bool isRope = ropeOfObject[layer.object] >= 0;
    for (int id : on) {
        const SegmentOwner& o = owners[id];
        if (o.object != layer.object) {
            continue;
        }
        if (isRope) {
            ends = ends || std::binary_search(layer.segments.begin(), layer.segments.end(), o.index);
        } else if (std::binary_search(layer.fractions.begin(), layer.fractions.end(), o.index)) {
            if (o.other < 0) {
                ends = true;
            } else {
                for (std::size_t lj = 0; lj < region.layers.size(); ++lj) {
                    const Layer& other = region.layers[lj];
                    if (lj != li && other.object == layer.object &&
                        std::binary_search(other.fractions.begin(), other.fractions.end(), o.other)) {
                        foldsInto = int(lj);
                    }
                }
                if (foldsInto < 0) {
                    ends = true;
                }
            }
        }
    }
    if (foldsInto >= 0) {
        return {LayerCrossing::Folds, foldsInto};
    }
    if (ends || there < 0) {
        return {};
    }
    int best = mostSharedLayer(layer, regions[there].layers);
    if (best < 0 && !isRope) {
        // A mesh edge along the boundary: the parts share vertices there, not faces.
        best = layerMeetingOnEdge(layer, regions[there].layers, edge);
    }
    if (best >= 0) {
        return {LayerCrossing::Continues, best};
    }
    return {};
}

void ApparentLayers::Impl::classifyEdges() {
    for (std::size_t e = 0; e < map.edges.size(); ++e) {
        const PlanarMap::Edge& edge = map.edges[e];
        if (edge.faceLeft == edge.faceRight) {
            continue;
        }
        const Point2 m = 0.5 * (edge.a + edge.b);
        const std::vector<int> on = segmentsThrough(m);
        const double length = (edge.b - edge.a).norm();
        const bool usable = length > 10 * tolerance;
        std::vector<Layer> lapsLeft, lapsRight;
        if (usable) {
            const Point2 normal = perp((edge.b - edge.a) / length);
            const double eps = std::min(100 * tolerance, 0.1 * length);
            lapsLeft = layersAt(m + eps * normal, nullptr);
            lapsRight = layersAt(m - eps * normal, nullptr);
        }
        for (int side = 0; side < 2; ++side) {
            const int here = regionOfFace[side == 0 ? edge.faceLeft : edge.faceRight];
            const int there = regionOfFace[side == 0 ? edge.faceRight : edge.faceLeft];
            if (here < 0) {
                continue;
            }
            Region& region = regions[here];
            RegionEdge re;
            re.mapEdge = int(e);
            re.neighbour = there;
            re.a = edge.a;
            re.b = edge.b;
            // Decide locally, just beside the edge on either side: the laps there, ranked by depth, are the
            // layers of the two regions (layers keep their depth order throughout a region).
            const std::vector<Layer>& lapsHere = side == 0 ? lapsLeft : lapsRight;
            const std::vector<Layer>& lapsThere = side == 0 ? lapsRight : lapsLeft;
            const bool local =
                usable && lapsHere.size() == region.layers.size() &&
                (there < 0 ? lapsThere.empty() : lapsThere.size() == regions[there].layers.size());
            if (local) {
                for (std::size_t li = 0; li < lapsHere.size(); ++li) {
                    re.layers.push_back(classifyLocally(lapsHere, lapsThere, li, on));
                }
            } else {
                for (std::size_t li = 0; li < region.layers.size(); ++li) {
                    re.layers.push_back(classifyByOwners(region, li, there, on, edge));
                }
            }
            region.edges.push_back(std::move(re));
        }
    }
}

} // namespace ou::layers

#pragma once

// The layer order an operation means, for the simulation to resolve contacts towards (physics::ContactOrder):
// after a swap the new order of the searched regions (section 4.1's "the simulation settles the new order"),
// during a drag the order the scene had, the dragged object passing over or under what it newly meets.

#include "layers/ApparentLayers.h"
#include "model/Scene.h"
#include "physics/Simulator.h"

#include <map>
#include <memory>
#include <vector>

namespace ou::swap {

/// A layer order for the simulation to resolve contacts towards: in every region of two or more layers of a
/// scene's apparent layers, the rank of each layer, from new orders where an operation changes them (a
/// swap's searched regions) and as they are elsewhere.
///
/// Between two cloth faces it asks at the point where they meet: in the scene before the swap, the faces over
/// that point, highest first, are the region's layers there, and each of the two faces is the one of them at
/// its own depth (a face just beside the point by its plane). That holds where one sheet lies in one region
/// twice (a spiral's overlap is one band in which the lower lap of one turn is the upper lap of the next:
/// both are the same two layers of the region). Otherwise, and for rope spheres, two fractions that a region
/// holds in different layers are ordered as those layers; two that no region holds both (the settle brings
/// together what did not overlap) are ordered as the pieces they belong to, a piece being a layer together
/// with the layers it continues into across region boundaries.
class LayerOrder final : public physics::ContactOrder {
public:
    /// `before` and `apparent` (its apparent layers) must outlive the order. `newOrders`: region id -> its
    /// layers top first (original numbers), for the regions whose order changes.
    LayerOrder(const Scene& before, const layers::ApparentLayers& apparent,
               const std::map<int, std::vector<int>>& newOrders = {});
    ~LayerOrder() override;
    LayerOrder(const LayerOrder&) = delete;
    LayerOrder& operator=(const LayerOrder&) = delete;

    int above(const Vec2& at, int objectA, int a, int objectB, int b) const override;

private:
    class Order;
    std::unique_ptr<Order> order_;
};

} // namespace ou::swap

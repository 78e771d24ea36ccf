#pragma once

// Broad phase of the collision projection: a spatial hash over axis-aligned boxes. The cost is linear in the
// number of boxes (for boxes no larger than a few cells), and the pairs come out in an order that depends
// only on the boxes, never on addresses.

#include "model/Scene.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace ou::physics {

struct Box {
    Vec3 min;
    Vec3 max;
    bool overlaps(const Box& o) const {
        return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() && o.min.y() <= max.y() &&
               min.z() <= o.max.z() && o.min.z() <= max.z();
    }
};

class SpatialHash {
public:
    /// Hash the boxes into cells of about `cellSize` (grown if boxes are much larger, so that a box covers
    /// few cells).
    void build(const std::vector<Box>& boxes, double cellSize);

    /// Every pair (a, b), a < b, of overlapping boxes, each once, for which `accept(a, b)` holds.
    /// Appended to `pairs`.
    template <class Accept>
    void overlappingPairs(std::vector<std::pair<int, int>>& pairs, Accept accept) const;

private:
    struct Entry {
        std::int64_t x, y, z;
        int item;
    };
    struct CellRange {
        std::int64_t x0, y0, z0, x1, y1, z1;
    };
    std::vector<Box> boxes_;
    std::vector<CellRange> ranges_;
    std::vector<Entry> entries_;       // sorted by bucket, then by insertion order
    std::vector<std::uint32_t> start_; // bucket -> first entry; size buckets + 1
};

template <class Accept>
void SpatialHash::overlappingPairs(std::vector<std::pair<int, int>>& pairs, Accept accept) const {
    const std::size_t buckets = start_.empty() ? 0 : start_.size() - 1;
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::uint32_t begin = start_[b], end = start_[b + 1];
        for (std::uint32_t i = begin; i < end; ++i) {
            const Entry& ei = entries_[i];
            for (std::uint32_t j = i + 1; j < end; ++j) {
                const Entry& ej = entries_[j];
                if (ei.x != ej.x || ei.y != ej.y || ei.z != ej.z || ei.item == ej.item) {
                    continue;
                }
                // Report the pair only in the first cell the two ranges share.
                const CellRange& ra = ranges_[ei.item];
                const CellRange& rb = ranges_[ej.item];
                if (ei.x != std::max(ra.x0, rb.x0) || ei.y != std::max(ra.y0, rb.y0) ||
                    ei.z != std::max(ra.z0, rb.z0)) {
                    continue;
                }
                const int a = std::min(ei.item, ej.item), c = std::max(ei.item, ej.item);
                if (!boxes_[a].overlaps(boxes_[c]) || !accept(a, c)) {
                    continue;
                }
                pairs.emplace_back(a, c);
            }
        }
    }
}

} // namespace ou::physics

#pragma once

// Broad phase of the collision projection: a spatial hash over axis-aligned boxes. The cost is linear in the
// number of boxes (for boxes no larger than a few cells), and pairs come out in an order that depends only on
// the boxes, never on addresses.

#include "model/Scene.h"

#include <algorithm>
#include <cstdint>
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
    /// Hash the boxes into cubic cells no smaller than `cellSize` and than the average box (grown further
    /// when some boxes are much larger, so that a box covers few cells).
    void build(const std::vector<Box>& boxes, double cellSize);

    /// Calls `f(a, b)` once for every pair a < b of overlapping boxes.
    template <class F>
    void selfPairs(F f) const;

    /// Calls `f(item)` once for every box that overlaps `box`.
    template <class F>
    void query(const Box& box, F f) const;

    bool empty() const { return boxes_.empty(); }

private:
    struct CellRange {
        std::int64_t x0, y0, z0, x1, y1, z1;
    };
    struct Entry {
        std::int64_t x, y, z;
        int item;
    };
    CellRange rangeOf(const Box& box) const;
    std::uint32_t bucketOf(std::int64_t x, std::int64_t y, std::int64_t z) const;

    double inverseCell_ = 1.0;
    std::uint64_t mask_ = 0;
    std::vector<Box> boxes_;
    std::vector<CellRange> ranges_;
    std::vector<Entry> entries_;       // by bucket, then in insertion order
    std::vector<std::uint32_t> start_; // bucket -> first entry; one more than the buckets
};

template <class F>
void SpatialHash::selfPairs(F f) const {
    const std::size_t buckets = start_.empty() ? 0 : start_.size() - 1;
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::uint32_t begin = start_[b], end = start_[b + 1];
        for (std::uint32_t i = begin; i < end; ++i) {
            const Entry& ei = entries_[i];
            const CellRange& ra = ranges_[ei.item];
            for (std::uint32_t j = i + 1; j < end; ++j) {
                const Entry& ej = entries_[j];
                if (ei.x != ej.x || ei.y != ej.y || ei.z != ej.z) {
                    continue;
                }
                // Report the pair only in the first cell the two ranges share.
                const CellRange& rb = ranges_[ej.item];
                if (ei.x != std::max(ra.x0, rb.x0) || ei.y != std::max(ra.y0, rb.y0) ||
                    ei.z != std::max(ra.z0, rb.z0)) {
                    continue;
                }
                const int a = std::min(ei.item, ej.item), c = std::max(ei.item, ej.item);
                if (boxes_[a].overlaps(boxes_[c])) {
                    f(a, c);
                }
            }
        }
    }
}

template <class F>
void SpatialHash::query(const Box& box, F f) const {
    if (boxes_.empty()) {
        return;
    }
    const CellRange q = rangeOf(box);
    for (std::int64_t x = q.x0; x <= q.x1; ++x) {
        for (std::int64_t y = q.y0; y <= q.y1; ++y) {
            for (std::int64_t z = q.z0; z <= q.z1; ++z) {
                const std::uint32_t b = bucketOf(x, y, z);
                for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
                    const Entry& e = entries_[i];
                    if (e.x != x || e.y != y || e.z != z) {
                        continue;
                    }
                    const CellRange& r = ranges_[e.item];
                    if (x != std::max(q.x0, r.x0) || y != std::max(q.y0, r.y0) || z != std::max(q.z0, r.z0)) {
                        continue;
                    }
                    if (box.overlaps(boxes_[e.item])) {
                        f(e.item);
                    }
                }
            }
        }
    }
}

} // namespace ou::physics

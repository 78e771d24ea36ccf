#include "physics/BroadPhase.h"

#include <algorithm>
#include <cmath>

namespace ou::physics {
namespace {

std::uint64_t cellHash(std::int64_t x, std::int64_t y, std::int64_t z) {
    auto h = static_cast<std::uint64_t>(x) * 0x9E3779B185EBCA87ull;
    h ^= static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h ^ (h >> 29);
}

// Cell coordinates stay in a range where the arithmetic cannot overflow, whatever the input.
std::int64_t cellOf(double v, double inverseCell) {
    const double c = std::floor(v * inverseCell);
    return static_cast<std::int64_t>(std::clamp(c, -1e15, 1e15));
}

} // namespace

void SpatialHash::build(const std::vector<Box>& boxes, double cellSize) {
    boxes_ = boxes;
    ranges_.resize(boxes.size());
    entries_.clear();
    start_.clear();
    if (boxes.empty()) {
        return;
    }
    // A box should cover at most a few cells per axis: grow the cells to a quarter of the largest box.
    double largest = 0.0;
    for (const Box& b : boxes) {
        largest = std::max(largest, (b.max - b.min).maxCoeff());
    }
    double cell = std::max(cellSize, largest / 4.0);
    if (!(cell > 0.0) || !std::isfinite(cell)) {
        cell = 1.0;
    }
    const double inv = 1.0 / cell;
    std::size_t count = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        CellRange& r = ranges_[i];
        r = {cellOf(boxes[i].min.x(), inv), cellOf(boxes[i].min.y(), inv), cellOf(boxes[i].min.z(), inv),
             cellOf(boxes[i].max.x(), inv), cellOf(boxes[i].max.y(), inv), cellOf(boxes[i].max.z(), inv)};
        // Bounded by the growth of the cells above, except for boxes with extreme coordinates: clamp.
        r.x1 = std::min(r.x1, r.x0 + 4);
        r.y1 = std::min(r.y1, r.y0 + 4);
        r.z1 = std::min(r.z1, r.z0 + 4);
        count += static_cast<std::size_t>((r.x1 - r.x0 + 1) * (r.y1 - r.y0 + 1) * (r.z1 - r.z0 + 1));
    }
    std::size_t buckets = 1;
    while (buckets < 2 * count) {
        buckets <<= 1;
    }
    const std::uint64_t mask = buckets - 1;
    std::vector<Entry> raw;
    raw.reserve(count);
    std::vector<std::uint32_t> bucketOf;
    bucketOf.reserve(count);
    start_.assign(buckets + 1, 0);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const CellRange& r = ranges_[i];
        for (std::int64_t x = r.x0; x <= r.x1; ++x) {
            for (std::int64_t y = r.y0; y <= r.y1; ++y) {
                for (std::int64_t z = r.z0; z <= r.z1; ++z) {
                    const auto b = static_cast<std::uint32_t>(cellHash(x, y, z) & mask);
                    raw.push_back({x, y, z, static_cast<int>(i)});
                    bucketOf.push_back(b);
                    ++start_[b + 1];
                }
            }
        }
    }
    for (std::size_t b = 0; b < buckets; ++b) {
        start_[b + 1] += start_[b];
    }
    // Stable counting sort by bucket.
    entries_.resize(raw.size());
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < raw.size(); ++k) {
        entries_[next[bucketOf[k]]++] = raw[k];
    }
}

} // namespace ou::physics

#include "model/Polyline.h"

#include <algorithm>
#include <cmath>

namespace ou {

std::vector<double> arcLengths(const std::vector<Vec3>& points, bool closed) {
    std::vector<double> s(points.size() + (closed ? 1 : 0), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i) {
        s[i] = s[i - 1] + (points[i % points.size()] - points[i - 1]).norm();
    }
    return s;
}

std::vector<Vec3> resampleEvenly(const std::vector<Vec3>& points, bool closed, double maxSpacing) {
    if (points.size() < 2 || !(maxSpacing > 0.0)) {
        return points;
    }
    const std::vector<double> s = arcLengths(points, closed);
    const double total = s.back();
    if (!(total > 0.0)) {
        return points;
    }
    auto segments = static_cast<std::size_t>(std::ceil(total / maxSpacing));
    // Chords never exceed the arc spacing, but keep a margin so that rounding cannot push one over the limit.
    if (total / static_cast<double>(segments) > maxSpacing * (1.0 - 1e-9)) {
        ++segments;
    }
    const double spacing = total / static_cast<double>(segments);
    const std::size_t count = closed ? segments : segments + 1;
    std::vector<Vec3> out;
    out.reserve(count);
    std::size_t seg = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const double target = (k + 1 == count && !closed) ? total : spacing * static_cast<double>(k);
        while (seg + 2 < s.size() && s[seg + 1] < target) {
            ++seg;
        }
        const double length = s[seg + 1] - s[seg];
        const double t = length > 0.0 ? std::clamp((target - s[seg]) / length, 0.0, 1.0) : 0.0;
        const Vec3& a = points[seg];
        const Vec3& b = points[(seg + 1) % points.size()];
        out.push_back(a + t * (b - a));
    }
    return out;
}

} // namespace ou

#pragma once

// Test helpers: crossings of rope centrelines computed from the scene (not from pictures), and pixel
// comparisons.

#include "model/Scene.h"

#include <QColor>
#include <QImage>
#include <cmath>
#include <vector>

namespace ou::test {

struct StrandPoint {
    int object = -1;
    /// Along the rope, in spheres (fractional).
    double param = 0.0;
    /// Height of the centre there.
    double z = 0.0;
};

/// A crossing of two rope centrelines in the top view: where, and which strand is over.
struct Crossing {
    Vec2 point;
    StrandPoint over;
    StrandPoint under;
};

inline std::vector<Crossing> crossings(const Scene& scene) {
    struct Segment {
        int object;
        int index;
        Vec3 a, b;
    };
    std::vector<Segment> segments;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        if (!object.isRope() || !object.visible) {
            continue;
        }
        const Rope& rope = object.rope();
        for (std::size_t i = 0; i < rope.segmentCount(); ++i) {
            segments.push_back({int(o), int(i), rope.points[i], rope.points[(i + 1) % rope.points.size()]});
        }
    }
    std::vector<Crossing> result;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        for (std::size_t t = s + 1; t < segments.size(); ++t) {
            const Segment& p = segments[s];
            const Segment& q = segments[t];
            if (p.object == q.object) {
                const int n = int(scene.objects[std::size_t(p.object)].rope().points.size());
                const int d = std::abs(p.index - q.index);
                if (std::min(d, n - d) <= 2) {
                    continue; // neighbours along the rope touch but do not cross
                }
            }
            const Vec2 r = (p.b - p.a).head<2>(), u = (q.b - q.a).head<2>(), w = (q.a - p.a).head<2>();
            const double denom = r.x() * u.y() - r.y() * u.x();
            if (std::abs(denom) < 1e-12) {
                continue;
            }
            const double sp = (w.x() * u.y() - w.y() * u.x()) / denom;
            const double sq = (w.x() * r.y() - w.y() * r.x()) / denom;
            if (sp < 0.0 || sp >= 1.0 || sq < 0.0 || sq >= 1.0) {
                continue;
            }
            StrandPoint a{p.object, p.index + sp, p.a.z() + sp * (p.b.z() - p.a.z())};
            StrandPoint b{q.object, q.index + sq, q.a.z() + sq * (q.b.z() - q.a.z())};
            const Vec2 point = p.a.head<2>() + sp * r;
            result.push_back(a.z >= b.z ? Crossing{point, a, b} : Crossing{point, b, a});
        }
    }
    return result;
}

inline double colorDistance(QColor a, QColor b) {
    return std::sqrt(std::pow(a.redF() - b.redF(), 2) + std::pow(a.greenF() - b.greenF(), 2) +
                     std::pow(a.blueF() - b.blueF(), 2));
}

/// The mean colour of a small square of pixels around (x, y).
inline QColor meanColor(const QImage& image, int x, int y, int half = 1) {
    double r = 0, g = 0, b = 0;
    int n = 0;
    for (int dy = -half; dy <= half; ++dy) {
        for (int dx = -half; dx <= half; ++dx) {
            if (!image.valid(x + dx, y + dy)) {
                continue;
            }
            const QColor c = image.pixelColor(x + dx, y + dy);
            r += c.redF();
            g += c.greenF();
            b += c.blueF();
            ++n;
        }
    }
    return n == 0 ? QColor() : QColor::fromRgbF(float(r / n), float(g / n), float(b / n));
}

} // namespace ou::test

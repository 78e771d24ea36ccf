#include "model/Picking.h"

#include "model/Fixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ou {

namespace {

/// Nearest parameter along the ray where it enters the capsule (a, b, r), if it does. `s` is where along
/// the segment (0..1) the hit lies.
std::optional<double> rayCapsule(const Ray& ray, const Vec3& a, const Vec3& b, double r, double& s) {
    // Closest approach between the ray and the segment, then step back to the surface.
    const Vec3 u = ray.direction, v = b - a, w = ray.origin - a;
    const double aa = 1.0, bb = u.dot(v), cc = v.dot(v), dd = u.dot(w), ee = v.dot(w);
    const double denom = aa * cc - bb * bb;
    double sc = 0.0, tc = 0.0;
    if (cc < 1e-18) {
        tc = -dd;
        sc = 0.0;
    } else {
        sc = denom > 1e-12 ? std::clamp((aa * ee - bb * dd) / denom, 0.0, 1.0) : 0.0;
        tc = sc * bb - dd;
        // Re-project the ray point on the segment for a clamped segment parameter.
        sc = std::clamp((ray.at(tc) - a).dot(v) / cc, 0.0, 1.0);
    }
    const Vec3 c = a + sc * v;
    // Ray-sphere at the closest segment point: an exact hit for the sphere, close enough for the capsule.
    const Vec3 oc = ray.origin - c;
    const double half = oc.dot(u);
    const double disc = half * half - (oc.squaredNorm() - r * r);
    if (disc < 0.0) {
        return std::nullopt;
    }
    const double t = -half - std::sqrt(disc);
    s = sc;
    return t >= 0.0 ? std::optional<double>(t) : std::optional<double>(std::max(0.0, -half));
}

std::optional<double> rayTriangle(const Ray& ray, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) {
        return std::nullopt;
    }
    const double inv = 1.0 / det;
    const Vec3 s = ray.origin - p0;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) {
        return std::nullopt;
    }
    const Vec3 q = s.cross(e1);
    const double v = ray.direction.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) {
        return std::nullopt;
    }
    const double t = e2.dot(q) * inv;
    return t >= 0.0 ? std::optional<double>(t) : std::nullopt;
}

bool rayHitsBounds(const Ray& ray, const Bounds& b) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        const double d = ray.direction[k];
        if (std::abs(d) < 1e-15) {
            if (ray.origin[k] < b.min[k] || ray.origin[k] > b.max[k]) {
                return false;
            }
            continue;
        }
        double a = (b.min[k] - ray.origin[k]) / d, c = (b.max[k] - ray.origin[k]) / d;
        if (a > c) {
            std::swap(a, c);
        }
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
        if (t0 > t1) {
            return false;
        }
    }
    return true;
}

/// All hits of the ray on one object: for a rope, one per segment crossed; for a cloth one per face.
std::vector<PickHit> objectHits(const SceneObject& object, int index, const Ray& ray) {
    std::vector<PickHit> hits;
    if (!rayHitsBounds(ray, objectBounds(object))) {
        return hits;
    }
    if (object.isFixed()) {
        // A fixture by the capsules along its axis (a post's from its foot to its top): one hit, the
        // nearest, on its point 0.
        const Fixture& fixture = object.fixture();
        const std::vector<Vec3> axis = fixtureAxis(fixture, fixture.tubeRadius());
        std::optional<double> nearest;
        for (std::size_t i = 0; i < axis.size(); ++i) {
            const bool wraps = fixture.kind == FixtureKind::Ring;
            if (i + 1 == axis.size() && !wraps) {
                break;
            }
            double s = 0.0;
            if (auto t = rayCapsule(ray, axis[i], axis[(i + 1) % axis.size()], fixture.tubeRadius(), s);
                t && (!nearest || *t < *nearest)) {
                nearest = t;
            }
        }
        if (nearest) {
            hits.push_back(PickHit{index, 0, *nearest, 0.0, ray.at(*nearest)});
        }
        return hits;
    }
    if (object.isRope()) {
        const Rope& rope = object.rope();
        const std::size_t n = rope.points.size();
        const std::size_t segments = std::max<std::size_t>(rope.segmentCount(), n == 1 ? 1 : 0);
        for (std::size_t i = 0; i < segments; ++i) {
            const Vec3& a = rope.points[i];
            const Vec3& b = rope.points[(i + 1) % n];
            double s = 0.0;
            if (auto t = rayCapsule(ray, a, b, rope.radius, s)) {
                const double param = double(i) + s;
                const auto sphere = static_cast<std::size_t>(std::lround(param)) % n;
                hits.push_back(PickHit{index, int(sphere), *t, param, ray.at(*t)});
            }
        }
    } else {
        const Cloth& cloth = object.cloth();
        for (std::size_t f = 0; f < cloth.faces.size(); ++f) {
            const Face& face = cloth.faces[f];
            if (auto t =
                    rayTriangle(ray, cloth.vertices[std::size_t(face[0])],
                                cloth.vertices[std::size_t(face[1])], cloth.vertices[std::size_t(face[2])])) {
                hits.push_back(PickHit{index, int(f), *t, -1.0, ray.at(*t)});
            }
        }
    }
    std::sort(hits.begin(), hits.end(), [](const PickHit& a, const PickHit& b) { return a.t < b.t; });
    return hits;
}

} // namespace

std::vector<PickHit> pickAll(const Scene& scene, const Ray& ray) {
    std::vector<PickHit> result;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!scene.objects[i].visible) {
            continue;
        }
        std::vector<PickHit> hits = objectHits(scene.objects[i], int(i), ray);
        if (!hits.empty()) {
            result.push_back(hits.front());
        }
    }
    std::sort(result.begin(), result.end(), [](const PickHit& a, const PickHit& b) { return a.t < b.t; });
    return result;
}

std::optional<PickHit> pick(const Scene& scene, const Ray& ray) {
    std::vector<PickHit> hits = pickAll(scene, ray);
    if (hits.empty()) {
        return std::nullopt;
    }
    return hits.front();
}

bool isBoundaryFace(const Cloth& cloth, int face) {
    std::map<std::pair<int, int>, int> use;
    for (const Face& f : cloth.faces) {
        for (int k = 0; k < 3; ++k) {
            const int a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
            ++use[{std::min(a, b), std::max(a, b)}];
        }
    }
    const Face& f = cloth.faces[std::size_t(face)];
    for (int k = 0; k < 3; ++k) {
        const int a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
        if (use[{std::min(a, b), std::max(a, b)}] == 1) {
            return true;
        }
    }
    return false;
}

} // namespace ou

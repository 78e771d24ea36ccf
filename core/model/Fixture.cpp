#include "model/Fixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ou {

namespace {

FixtureDistance postDistance(const Fixture& f, const Vec3& p) {
    const Vec3 q = p - f.points[0];
    const Vec2 radial = q.head<2>();
    const double rho = radial.norm();
    const Vec2 out = rho > 1e-12 ? Vec2(radial / rho) : Vec2(1.0, 0.0);
    const double side = rho - f.radius;  // > 0 outside the cylinder's side
    const double top = q.z() - f.height; // > 0 above its top
    FixtureDistance d;
    if (side <= 0.0 && top <= 0.0) {
        // Inside: out through the nearer of the side and the top.
        if (-side < -top) {
            d.distance = side;
            d.normal = Vec3(out.x(), out.y(), 0.0);
        } else {
            d.distance = top;
            d.normal = Vec3::UnitZ();
        }
        return d;
    }
    const double dx = std::max(side, 0.0), dz = std::max(top, 0.0);
    d.distance = std::hypot(dx, dz);
    d.normal = Vec3(out.x() * dx, out.y() * dx, dz) / d.distance;
    return d;
}

FixtureDistance rodDistance(const Fixture& f, const Vec3& p) {
    const Vec3& a = f.points[0];
    const Vec3 ab = f.points[1] - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    const Vec3 away = p - (a + t * ab);
    const double r = away.norm();
    FixtureDistance d;
    d.distance = r - f.radius;
    if (r > 1e-12) {
        d.normal = away / r;
    } else {
        // On the axis: out along any direction square to it.
        d.normal = ringPlane(ab.normalized()).first;
    }
    return d;
}

FixtureDistance ringDistance(const Fixture& f, const Vec3& p) {
    const Vec3 n = f.normal.normalized();
    const Vec3 q = p - f.points[0];
    const Vec3 inPlane = q - q.dot(n) * n;
    const double rho = inPlane.norm();
    const Vec3 towards = rho > 1e-12 ? Vec3(inPlane / rho) : ringPlane(n).first;
    const Vec3 away = p - (f.points[0] + f.radius * towards);
    const double r = away.norm();
    FixtureDistance d;
    d.distance = r - f.tube;
    d.normal = r > 1e-12 ? Vec3(away / r) : n;
    return d;
}

} // namespace

std::pair<Vec3, Vec3> ringPlane(const Vec3& normal) {
    const Vec3 n = normal.normalized();
    // The axis least along the normal, made square to it.
    const Vec3 seed = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 u = (seed - seed.dot(n) * n).normalized();
    return {u, n.cross(u)};
}

FixtureDistance fixtureDistance(const Fixture& fixture, const Vec3& p) {
    const std::size_t needed = fixture.kind == FixtureKind::Rod ? 2 : 1;
    if (fixture.points.size() < needed) {
        return {std::numeric_limits<double>::infinity(), Vec3::UnitZ()};
    }
    switch (fixture.kind) {
    case FixtureKind::Post:
        return postDistance(fixture, p);
    case FixtureKind::Rod:
        return rodDistance(fixture, p);
    case FixtureKind::Ring:
        return ringDistance(fixture, p);
    }
    return {std::numeric_limits<double>::infinity(), Vec3::UnitZ()};
}

std::optional<double> restHeightOver(const Fixture& fixture, const Vec2& xy, double reach) {
    SceneObject object;
    object.shape = fixture;
    const Bounds box = objectBounds(object);
    if (!(reach > 0.0) || box.empty() || (xy.array() < box.min.head<2>().array() - reach).any() ||
        (xy.array() > box.max.head<2>().array() + reach).any()) {
        return std::nullopt;
    }
    // Down the vertical line from above the fixture, in steps a fifth of `reach` (nothing thinner than twice
    // `reach` is missed: a fixture's tube is no thinner than that where a sphere is to rest on it), to the
    // first height within `reach`; then halved down to a thousandth of `reach`.
    const auto blocked = [&](double z) {
        return fixtureDistance(fixture, Vec3(xy.x(), xy.y(), z)).distance < reach;
    };
    const double step = 0.2 * reach;
    double free = box.max.z() + reach;
    for (double z = free - step; z >= box.min.z() - reach; z -= step) {
        if (blocked(z)) {
            double hit = z;
            while (free - hit > 1e-3 * reach) {
                const double mid = 0.5 * (free + hit);
                (blocked(mid) ? hit : free) = mid;
            }
            return free;
        }
        free = z;
    }
    return std::nullopt;
}

std::vector<Vec3> fixtureAxis(const Fixture& fixture, double spacing) {
    std::vector<Vec3> axis;
    const std::size_t needed = fixture.kind == FixtureKind::Rod ? 2 : 1;
    if (fixture.points.size() < needed || !(spacing > 0.0)) {
        return axis;
    }
    const auto segment = [&](const Vec3& a, const Vec3& b) {
        const int pieces = std::clamp(int(std::ceil((b - a).norm() / spacing)), 1, 100000);
        for (int i = 0; i <= pieces; ++i) {
            axis.push_back(a + (b - a) * (double(i) / pieces));
        }
    };
    switch (fixture.kind) {
    case FixtureKind::Post:
        segment(fixture.points[0], fixture.points[0] + Vec3(0, 0, fixture.height));
        break;
    case FixtureKind::Rod:
        segment(fixture.points[0], fixture.points[1]);
        break;
    case FixtureKind::Ring: {
        const auto [u, v] = ringPlane(fixture.normal);
        const double circumference = 2.0 * std::numbers::pi * fixture.radius;
        const int pieces = std::clamp(int(std::ceil(circumference / spacing)), 12, 100000);
        for (int i = 0; i < pieces; ++i) {
            const double a = 2.0 * std::numbers::pi * i / pieces;
            axis.push_back(fixture.points[0] + fixture.radius * (std::cos(a) * u + std::sin(a) * v));
        }
        break;
    }
    }
    return axis;
}

Rope fixtureAsRope(const Fixture& fixture) {
    Rope rope;
    if (fixture.kind == FixtureKind::Post) {
        return rope;
    }
    rope.radius = fixture.tubeRadius();
    rope.closed = fixture.kind == FixtureKind::Ring;
    rope.points = fixtureAxis(fixture, 0.5 * rope.radius);
    if (!rope.points.empty()) {
        rope.spacing = rope.length() / double(std::max<std::size_t>(1, rope.segmentCount()));
    }
    return rope;
}

} // namespace ou

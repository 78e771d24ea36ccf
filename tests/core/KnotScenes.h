#pragma once

// Test ropes for the knot tests: knots and links sampled from 3D curves, z lifted where a strand is over.

#include "model/Scene.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace ou::test {

inline constexpr double pi = std::numbers::pi;

/// A rope through `count` samples of curve(t), t in [t0, t1) (closed) or [t0, t1] (open).
inline SceneObject ropeFromCurve(const std::string& id, const std::function<Vec3(double)>& curve, double t0,
                                 double t1, int count, bool closed, const std::string& color = "#2980b9") {
    SceneObject o;
    o.id = id;
    o.name = id;
    o.color = color;
    Rope rope;
    rope.radius = 0.1;
    rope.closed = closed;
    for (int i = 0; i < count; ++i) {
        const double t = t0 + (t1 - t0) * double(i) / double(closed ? count : count - 1);
        rope.points.push_back(curve(t));
    }
    o.shape = rope;
    return o;
}

/// The (2, q) torus knot on the torus of radii 2 and 1; right-handed (all crossings positive) unless
/// `leftHanded`. Hand check for q = 3 and z = −sin 3t: the strands at t = π/6 and 7π/6 meet above the same
/// point; at 7π/6 z is higher (over) and the velocity is 3 e_r + 4 e_θ, at π/6 it is −3 e_r + 4 e_θ (under),
/// and over × under = 3·4 − 4·(−3) > 0: a positive crossing.
inline Vec3 torusKnot(double t, int q, bool leftHanded) {
    const double r = 2.0 + std::cos(q * t);
    const double z = leftHanded ? std::sin(q * t) : -std::sin(q * t);
    return {r * std::cos(2.0 * t), r * std::sin(2.0 * t), 0.3 + 0.2 * z};
}

inline Scene torusKnotScene(int q, bool leftHanded, int samples = 240) {
    Scene s;
    s.objects.push_back(ropeFromCurve(
        "knot", [=](double t) { return torusKnot(t, q, leftHanded); }, 0.0, 2.0 * pi, samples, true));
    return s;
}

/// An overhand knot: the trefoil opened at one lobe, turned so that the lobe points along `up` (+y), tails
/// running straight out of the picture from both ends, shifted by `dx`.
inline SceneObject overhandRope(const std::string& id, bool leftHanded, double dx, const std::string& color) {
    const double cut = 0.2;
    SceneObject o = ropeFromCurve(
        id,
        [=](double t) {
            const Vec3 p = torusKnot(t, 3, leftHanded);
            return Vec3(-p.y() + dx, p.x(), p.z()); // the lobe at t = 0 turned to point up
        },
        cut, 2.0 * pi - cut, 220, false, color);
    auto& pts = o.rope().points;
    const Vec3 first = pts.front(), last = pts.back();
    std::vector<Vec3> tailStart, tailEnd;
    for (int k = 40; k >= 1; --k) {
        tailStart.push_back(first + Vec3(0.0, 0.1 * k, 0.0));
    }
    for (int k = 1; k <= 40; ++k) {
        tailEnd.push_back(last + Vec3(0.0, 0.1 * k, 0.0));
    }
    pts.insert(pts.begin(), tailStart.begin(), tailStart.end());
    pts.insert(pts.end(), tailEnd.begin(), tailEnd.end());
    return o;
}

/// Two circles of radius 2 whose centres are 2 apart; the first is over at the top crossing.
inline Scene hopfScene() {
    Scene s;
    s.objects.push_back(ropeFromCurve(
        "a",
        [](double t) { return Vec3(-1.0 + 2.0 * std::cos(t), 2.0 * std::sin(t), 0.3 + 0.1 * std::sin(t)); },
        0.0, 2.0 * pi, 120, true));
    s.objects.push_back(ropeFromCurve(
        "b",
        [](double t) { return Vec3(1.0 + 2.0 * std::cos(t), 2.0 * std::sin(t), 0.3 - 0.1 * std::sin(t)); },
        0.0, 2.0 * pi, 120, true, "#c0392b"));
    return s;
}

/// The Borromean rings as three perpendicular ellipses, turned so that no ellipse is seen edge-on.
inline Scene borromeanScene() {
    const Eigen::Matrix3d turn =
        (Eigen::AngleAxisd(0.3, Vec3::UnitX()) * Eigen::AngleAxisd(0.2, Vec3::UnitY()) *
         Eigen::AngleAxisd(0.1, Vec3::UnitZ()))
            .toRotationMatrix();
    Scene s;
    const std::function<Vec3(double)> ellipses[3] = {
        [](double t) { return Vec3(2.0 * std::cos(t), std::sin(t), 0.0); },
        [](double t) { return Vec3(0.0, 2.0 * std::cos(t), std::sin(t)); },
        [](double t) { return Vec3(std::sin(t), 0.0, 2.0 * std::cos(t)); }};
    for (int k = 0; k < 3; ++k) {
        s.objects.push_back(ropeFromCurve(
            "ring-" + std::to_string(k + 1), [&, k](double t) { return Vec3(turn * ellipses[k](t)); }, 0.0,
            2.0 * pi, 200, true, Scene::paletteColor(std::size_t(k))));
    }
    return s;
}

/// A Lissajous knot: x = cos(nx t + px), y = cos(ny t + py), z = cos(nz t + pz).
inline Scene lissajousScene(int nx, int ny, int nz, double px, double py, double pz) {
    Scene s;
    s.objects.push_back(ropeFromCurve(
        "knot",
        [=](double t) {
            return Vec3(3.0 * std::cos(nx * t + px), 3.0 * std::cos(ny * t + py),
                        1.0 + 0.5 * std::cos(nz * t + pz));
        },
        0.0, 2.0 * pi, 1200, true));
    return s;
}

} // namespace ou::test

namespace ou::test {

/// The closure of a braid as ropes lying around a circle: strand position p at radius 3 + p, generator i > 0
/// (σ_i) a positive crossing where the strands in positions i − 1 and i (from 0) swap, the one moving
/// outwards passing over; −i its inverse. One closed rope per component.
inline Scene closedBraidScene(int strands, const std::vector<int>& word) {
    Scene scene;
    const int m = std::max<int>(1, int(word.size()));
    const int perSlot = 24;
    std::vector<bool> used(strands, false);
    // Where the strand entering the braid at position p leaves it.
    std::vector<int> perm(strands);
    for (int p = 0; p < strands; ++p) {
        int q = p;
        for (int g : word) {
            const int a = std::abs(g) - 1;
            q = q == a ? a + 1 : q == a + 1 ? a : q;
        }
        perm[p] = q;
    }
    for (int p0 = 0; p0 < strands; ++p0) {
        if (used[p0]) {
            continue;
        }
        SceneObject o;
        o.id = "strand-" + std::to_string(scene.objects.size() + 1);
        o.color = Scene::paletteColor(scene.objects.size());
        Rope rope;
        rope.radius = 0.1;
        rope.closed = true;
        for (int p = p0; !used[p]; p = perm[p]) {
            used[p] = true;
            int q = p;
            for (int k = 0; k < m; ++k) {
                const int g = word.empty() ? 0 : word[k];
                const int a = std::abs(g) - 1;
                const bool moves = g != 0 && (q == a || q == a + 1);
                const int to = !moves ? q : q == a ? a + 1 : a;
                const bool outward = to > q;
                const bool over = moves && (g > 0) == outward;
                for (int j = 0; j < perSlot; ++j) {
                    const double u = double(j) / perSlot;
                    const double theta = 2.0 * pi * (k + u) / m;
                    const double blend = 0.5 - 0.5 * std::cos(pi * u);
                    const double r = 3.0 + q + (to - q) * blend;
                    const double lift = moves ? (over ? 0.2 : -0.2) * std::sin(pi * u) : 0.0;
                    rope.points.push_back({r * std::cos(theta), r * std::sin(theta), 0.3 + lift});
                }
                q = to;
            }
        }
        o.shape = rope;
        scene.objects.push_back(std::move(o));
    }
    return scene;
}

} // namespace ou::test

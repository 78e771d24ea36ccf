#pragma once

// Paths for leading a rope's end along a knot diagram (tests of drag/Lead and of the app's Lead tool): the
// diagram `new` lays out for a knot, opened at its rightmost point, and the crossings an alternating diagram
// makes along it. Computed here, from the layout, never taken from the tying library.

#include "TestScenes.h"
#include "knot/KnotLayout.h"
#include "model/Polyline.h"

#include <QtGlobal>
#include <algorithm>
#include <set>
#include <vector>

namespace ou::test {

/// Where a path crosses itself: the segments (i < j, their first points), where along each (0 to 1), and how
/// far along the path from its first point that is.
struct SelfCrossing {
    std::size_t first, second;
    double s, t;
    double arcFirst, arcSecond;
};

inline std::vector<SelfCrossing> selfCrossings(const std::vector<Vec2>& path) {
    std::vector<double> arc(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i) {
        arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
    }
    std::vector<SelfCrossing> out;
    for (std::size_t a = 0; a + 1 < path.size(); ++a) {
        for (std::size_t b = a + 2; b + 1 < path.size(); ++b) {
            const Vec2 r = path[a + 1] - path[a], u = path[b + 1] - path[b], w = path[b] - path[a];
            const double den = cross2(r, u);
            if (std::abs(den) < 1e-15) {
                continue;
            }
            const double s = cross2(w, u) / den, t = cross2(w, r) / den;
            if (s >= 0 && s < 1 && t >= 0 && t < 1) {
                out.push_back({a, b, s, t, arc[a] + s * r.norm(), arc[b] + t * u.norm()});
            }
        }
    }
    return out;
}

/// The crossings a path makes with itself (leaving from its first point), in the order the end reaches them
/// (each crossing's second passage): where along the path that is, and whether an alternating diagram passes
/// under there (the passages along the path alternate over, under, over, ...).
struct PathCrossing {
    double arc = 0;
    bool under = false;
};

inline std::vector<PathCrossing> alternatingCrossings(const std::vector<Vec2>& path) {
    std::vector<double> passages, second;
    for (const SelfCrossing& c : selfCrossings(path)) {
        passages.push_back(c.arcFirst);
        passages.push_back(c.arcSecond);
        second.push_back(c.arcSecond);
    }
    std::sort(passages.begin(), passages.end());
    std::sort(second.begin(), second.end());
    std::vector<PathCrossing> out;
    for (const double s : second) {
        const auto at = std::lower_bound(passages.begin(), passages.end(), s) - passages.begin();
        out.push_back({s, at % 2 == 1});
    }
    return out;
}

/// The numbers (from 1) of the crossings of `crossings` that pass under.
inline std::set<int> underNumbers(const std::vector<PathCrossing>& crossings) {
    std::set<int> under;
    for (std::size_t k = 0; k < crossings.size(); ++k) {
        if (crossings[k].under) {
            under.insert(int(k) + 1);
        }
    }
    return under;
}

/// A scene with one straight rope (id "rope", its last sphere the end to lead) and the path that leads its
/// end along the diagram `new` draws for `name`, drawn out twice as large: from the rightmost point of the
/// diagram, once round, and out again to the right before it closes, so that both ends lie outside. The
/// standing part comes in from the right, below the start, its end turning up into the diagram.
struct LeadPlan {
    Scene scene;
    /// The end's start, then the waypoints.
    std::vector<Vec2> path;
};

inline LeadPlan planAlongDiagram(const std::string& name, double r) {
    const knot::KnotReadResult read = knot::readKnot(knot::KnotSource::Name, name);
    if (!read.code) {
        qFatal("%s", read.error.c_str());
    }
    knot::KnotLayoutOptions options;
    options.radius = r;
    const knot::KnotLayoutResult layout = knot::layOutKnot(*read.code, options);
    if (!layout.scene) {
        qFatal("%s", layout.error.c_str());
    }
    std::vector<Vec2> curve;
    for (const Vec3& p : layout.scene->objects.front().rope().points) {
        curve.emplace_back(2.0 * p.x(), 2.0 * p.y()); // drawn out, so that the lead need not turn as tight
    }
    const auto c = std::size_t(std::max_element(curve.begin(), curve.end(),
                                                [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); }) -
                               curve.begin());
    std::rotate(curve.begin(), curve.begin() + std::ptrdiff_t(c), curve.end());
    if (curve[1].y() < curve[0].y()) {
        std::reverse(curve.begin() + 1, curve.end());
    }
    const double turnRadius = r / 0.45; // the tightest turn the end takes
    const Vec2 start = curve.front();
    const Vec2 end = start + Vec2(1.5 * turnRadius, -1.5 * turnRadius);
    // Round the diagram, stopping short of the start once the curve is well below the standing part.
    std::size_t stop = curve.size() - 1;
    double back = 0;
    while (stop > curve.size() / 2 && (back < 8 * r || curve[stop].y() > end.y() - 3 * r)) {
        back += (curve[stop] - curve[stop - 1]).norm();
        --stop;
    }
    LeadPlan plan;
    plan.path.push_back(end);
    plan.path.insert(plan.path.end(), curve.begin(), curve.begin() + std::ptrdiff_t(stop) + 1);
    const Vec2 last = plan.path.back();
    plan.path.emplace_back(last.x() + 2 * turnRadius, last.y() - turnRadius);
    plan.path.emplace_back(start.x() + 12 * r, last.y() - turnRadius);
    double needed = 12 * r;
    for (std::size_t i = 1; i < plan.path.size(); ++i) {
        needed += (plan.path[i] - plan.path[i - 1]).norm();
    }
    const Vec2 far = end + Vec2(needed + 20 * r, 0);
    plan.scene.objects.push_back(ropeObject(
        "rope", resampleEvenly({Vec3(far.x(), far.y(), r), Vec3(end.x(), end.y(), r)}, false, 0.5 * r), r));
    return plan;
}

} // namespace ou::test

#include "physics/Tighten.h"
#include "physics/TightenParts.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ou::physics {

using detail::pullTogether;
using detail::secondsSince;
using detail::touchingSpheres;
using Clock = std::chrono::steady_clock;

namespace {

/// How many spheres are cut from the front and the back of each rope: its free tails, down to `margin` r
/// beyond the last sphere that touches anything (another part of a rope, or a fixture). A tail that holds a
/// pulled or held point is kept, as are closed ropes and what would leave fewer than 8 spheres.
std::vector<std::pair<int, int>> freeTails(const std::vector<Rope>& ropes,
                                           const std::vector<Fixture>& fixtures,
                                           const TightenOptions& options, double margin) {
    std::vector<std::pair<int, int>> cut(ropes.size(), {0, 0});
    // Near a fixture counts as touching (within 6 r of it): the rope may come to wrap it.
    const std::vector<std::vector<bool>> touching =
        touchingSpheres(ropes, fixtures, (1.1 + margin) * (ropes.empty() ? 0.5 : ropes[0].radius));
    for (std::size_t k = 0; k < ropes.size(); ++k) {
        const Rope& rope = ropes[k];
        const int n = int(rope.points.size());
        if (rope.closed || n < 8) {
            continue;
        }
        const double spacing = rope.restSpacing();
        const std::vector<bool>& touches = touching[k];
        int lo = 0, hi = n - 1;
        while (lo < n && !touches[lo]) {
            ++lo;
        }
        while (hi > lo && !touches[hi]) {
            --hi;
        }
        if (lo >= n) {
            continue; // touches nothing: nothing to cut to
        }
        const int keep = int(std::ceil(margin * rope.radius / spacing));
        int front = std::max(0, lo - keep), back = std::max(0, n - 1 - hi - keep);
        // What is held or pulled in a tail keeps it.
        const auto inFront = [&](const RopePoint& p) {
            return int(p.rope) == int(k) && p.point > 0 && p.point < front;
        };
        const auto inBack = [&](const RopePoint& p) {
            return int(p.rope) == int(k) && p.point >= n - back && p.point < n - 1;
        };
        for (const auto* list : {&options.pull, &options.held}) {
            if (std::any_of(list->begin(), list->end(), inFront)) {
                front = 0;
            }
            if (std::any_of(list->begin(), list->end(), inBack)) {
                back = 0;
            }
        }
        if (front + back > 0 && n - front - back >= 8) {
            cut[k] = {front, back};
        }
    }
    return cut;
}

/// `options` with the points pulled and held renumbered onto the cut ropes `trimmed` (what names no point is
/// left for pullTogether to refuse), and every open end pulled when `options` pulls none.
TightenOptions onCutRopes(const TightenOptions& options, const std::vector<Rope>& ropes,
                          const std::vector<Rope>& trimmed, const std::vector<std::pair<int, int>>& cut) {
    TightenOptions inner = options;
    for (auto* list : {&inner.pull, &inner.held}) {
        for (RopePoint& p : *list) {
            if (p.rope >= 0 && p.rope < int(ropes.size()) && p.point >= 0 &&
                p.point < int(ropes[p.rope].points.size())) {
                const int n = int(ropes[p.rope].points.size());
                const auto [front, back] = cut[p.rope];
                p.point = p.point == n - 1 ? n - 1 - front - back : std::max(0, p.point - front);
            }
        }
    }
    if (inner.pull.empty()) {
        // Every open end, as pullTogether would pull them, now of the cut ropes.
        for (int k = 0; k < int(trimmed.size()); ++k) {
            if (!trimmed[k].closed) {
                inner.pull.push_back({k, 0});
                inner.pull.push_back({k, int(trimmed[k].points.size()) - 1});
            }
        }
    }
    return inner;
}

/// The cut tails laid out again, straight on from the ends of the pulled ropes along their last segments
/// (along the ground where there are fixtures), and the knot spans moved to the whole ropes' numbering.
void restoreTails(TightenResult& result, const std::vector<Rope>& ropes, const std::vector<Fixture>& fixtures,
                  const std::vector<std::pair<int, int>>& cut) {
    for (std::size_t k = 0; k < ropes.size(); ++k) {
        const auto [front, back] = cut[k];
        if (front + back == 0) {
            continue;
        }
        std::vector<Vec3>& x = result.ropes[k].points;
        const double spacing = ropes[k].restSpacing();
        const double r = ropes[k].radius;
        const auto onward = [&](const Vec3& from, const Vec3& towards, int count) {
            std::vector<Vec3> tail;
            const Vec3 direction = (from - towards).normalized();
            for (int i = 1; i <= count; ++i) {
                Vec3 p = from + double(i) * spacing * direction;
                if (!fixtures.empty()) {
                    p.z() = std::max(p.z(), r); // along the ground round what stands on it
                }
                tail.push_back(p);
            }
            return tail;
        };
        std::vector<Vec3> head = onward(x[0], x[1], front);
        std::reverse(head.begin(), head.end());
        const std::vector<Vec3> end = onward(x[x.size() - 1], x[x.size() - 2], back);
        x.insert(x.begin(), head.begin(), head.end());
        x.insert(x.end(), end.begin(), end.end());
        if (k < result.knotSpans.size() && result.knotSpans[k].first >= 0) {
            result.knotSpans[k].first += front;
            result.knotSpans[k].second += front;
        }
    }
}

/// The pulled ropes on the ground: with fixtures, no sphere below it (not the hair below that the ground's
/// penalty leaves); without, lifted or lowered together so that the lowest touches it, should a tail laid
/// out on its end's slope dip below.
void restOnGround(std::vector<Rope>& ropes, bool fixtures) {
    if (fixtures) {
        for (Rope& rope : ropes) {
            for (Vec3& p : rope.points) {
                p.z() = std::max(p.z(), rope.radius);
            }
        }
        return;
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (const Rope& rope : ropes) {
        for (const Vec3& p : rope.points) {
            lowest = std::min(lowest, p.z() - rope.radius);
        }
    }
    for (Rope& rope : ropes) {
        for (Vec3& p : rope.points) {
            p.z() -= lowest;
        }
    }
}

} // namespace

TightenResult pullTight(const std::vector<Rope>& ropes, const std::vector<Fixture>& fixtures,
                        const TightenOptions& options) {
    // A pulled tail that touches nothing only follows its end: it comes out straight along the line of pull.
    // Drawing it in through the descent costs time in its length (the pull crosses the whole chain of
    // springs; a stevedore's 450-unit rope took 46 s), so each open rope's free tails are cut to 6 r beyond
    // the last sphere that touches anything (another part of a rope, or a fixture), pulled without them, and
    // laid out again straight from the pulled end along its last segment.
    const auto start = Clock::now();
    const std::vector<std::pair<int, int>> cut = freeTails(ropes, fixtures, options, 6.0);
    std::vector<Rope> trimmed = ropes;
    for (std::size_t k = 0; k < ropes.size(); ++k) {
        const auto [front, back] = cut[k];
        if (front + back > 0) {
            trimmed[k].points.assign(ropes[k].points.begin() + front, ropes[k].points.end() - back);
        }
    }
    TightenResult result = pullTogether(trimmed, fixtures, onCutRopes(options, ropes, trimmed, cut));
    if (result.ropes.empty()) {
        return result;
    }
    restoreTails(result, ropes, fixtures, cut);
    restOnGround(result.ropes, !fixtures.empty());
    result.thickness =
        measureThickness(result.ropes[0].points, result.ropes[0].closed, result.ropes[0].radius);
    result.seconds = secondsSince(start);
    return result;
}

} // namespace ou::physics

#include "steps/TyingSteps.h"

#include "model/Polyline.h"

#include <algorithm>
#include <cmath>

namespace ou::steps {

TyingStep capture(const Scene& scene, std::string caption) {
    return TyingStep{std::move(caption), scene.objects};
}

namespace {

const SceneObject* findById(const std::vector<SceneObject>& objects, const std::string& id) {
    const auto it =
        std::find_if(objects.begin(), objects.end(), [&](const SceneObject& o) { return o.id == id; });
    return it == objects.end() ? nullptr : &*it;
}

/// The points of `rope` at `count` even arc-length stations (its own count gives its own points).
std::vector<Vec3> stations(const Rope& rope, std::size_t count) {
    if (count == rope.points.size()) {
        return rope.points;
    }
    if (rope.points.size() < 2) {
        // No length to spread the stations along: all at the one point (or the origin for an empty rope).
        return std::vector<Vec3>(count, rope.points.empty() ? Vec3::Zero() : rope.points.front());
    }
    const std::vector<double> s = arcLengths(rope.points, rope.closed);
    const double total = s.back();
    std::vector<Vec3> out;
    out.reserve(count);
    const std::size_t intervals = rope.closed ? count : count - 1;
    std::size_t seg = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const double target = intervals == 0 ? 0.0 : total * double(k) / double(intervals);
        while (seg + 2 < s.size() && s[seg + 1] < target) {
            ++seg;
        }
        const double length = s[seg + 1] - s[seg];
        const double u = length > 0.0 ? std::clamp((target - s[seg]) / length, 0.0, 1.0) : 0.0;
        out.push_back(rope.points[seg] +
                      u * (rope.points[(seg + 1) % rope.points.size()] - rope.points[seg]));
    }
    return out;
}

double ease(double t) {
    return t * t * (3.0 - 2.0 * t);
}

/// How far a rope slid along its own line between two steps, in spheres, as a rope does whose end is led on
/// (drag/Lead): m > 0 when sphere i of `b` lies where sphere i + m of `a` lay (the last end led), m < 0 when
/// sphere i lies where sphere i + m lay (the first end led), for the part of the rope both steps share,
/// within half a radius (the settle after a lead moves a rope a little). 0 when it did not slide so.
int slideBetween(const Rope& a, const Rope& b) {
    const std::size_t n = a.points.size();
    if (a.closed || b.closed || n != b.points.size() || n < 8) {
        return 0;
    }
    const double tolerance = 0.5 * std::min(a.radius, b.radius);
    // Nine in ten of the shared spheres (sampled) where the slide puts them: the settle after a lead may move
    // a strand it passed over or under by more than that.
    const auto fits = [&](std::size_t m, bool last) {
        const std::size_t stride = std::max<std::size_t>(1, (n - m) / 256);
        const std::size_t samples = (n - m + stride - 1) / stride, allowed = samples / 10;
        std::size_t off = 0;
        for (std::size_t i = 0; i + m < n; i += stride) {
            const Vec3& moved = last ? b.points[i] : b.points[i + m];
            const Vec3& was = last ? a.points[i + m] : a.points[i];
            if ((moved - was).norm() > tolerance && ++off > allowed) {
                return false;
            }
        }
        return true;
    };
    if (fits(0, true)) {
        return 0; // it did not slide (or moved too little to tell)
    }
    for (std::size_t m = 1; m + n / 4 < n; ++m) {
        if (fits(m, true)) {
            return int(m);
        }
        if (fits(m, false)) {
            return -int(m);
        }
    }
    return 0;
}

/// The rope between two steps at eased time `w` when it slid `m` spheres along its own line (slideBetween):
/// every sphere moves along the line the rope lies on, the old line and then the new end's trail, as it was
/// led; what the settle after the lead moved is blended in on the way.
std::vector<Vec3> slid(const Rope& a, const Rope& b, int m, double w) {
    const std::size_t n = a.points.size(), k = std::size_t(std::abs(m));
    // The line the rope moved along, from its first point, and where sphere i of `a` and of `b` lie on it.
    std::vector<Vec3> line;
    std::size_t startA = 0, startB = 0;
    if (m > 0) {
        line = a.points;
        line.insert(line.end(), b.points.end() - std::ptrdiff_t(k), b.points.end());
        startB = k;
    } else {
        line.assign(b.points.begin(), b.points.begin() + std::ptrdiff_t(k));
        line.insert(line.end(), a.points.begin(), a.points.end());
        startA = k;
    }
    std::vector<Vec3> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double u = (1.0 - w) * double(startA + i) + w * double(startB + i);
        const std::size_t j = std::min(std::size_t(u), line.size() - 2);
        const double f = std::clamp(u - double(j), 0.0, 1.0);
        const Vec3 on = line[j] + f * (line[j + 1] - line[j]);
        // Where the line puts the sphere at the end, against where step b has it.
        out[i] = on + w * (b.points[i] - line[startB + i]);
    }
    return out;
}

} // namespace

std::vector<SceneObject> interpolate(const TyingStep& from, const TyingStep& to, double t) {
    t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
    if (t <= 0.0) {
        return from.objects;
    }
    if (t >= 1.0) {
        return to.objects;
    }
    const double w = ease(t);
    std::vector<SceneObject> result;
    for (const SceneObject& target : to.objects) {
        const SceneObject* source = findById(from.objects, target.id);
        if (!source || source->kind() != target.kind()) {
            if (t >= 0.5) {
                result.push_back(target);
            }
            continue;
        }
        SceneObject mixed = target;
        if (target.isRope()) {
            Rope& r = mixed.rope();
            if (const int m = slideBetween(source->rope(), target.rope()); m != 0) {
                r.points = slid(source->rope(), target.rope(), m, w);
                result.push_back(std::move(mixed));
                continue;
            }
            const std::vector<Vec3> a = stations(source->rope(), target.rope().points.size());
            for (std::size_t i = 0; i < r.points.size(); ++i) {
                r.points[i] = (1.0 - w) * a[i] + w * target.rope().points[i];
            }
            r.radius = (1.0 - w) * source->rope().radius + w * target.rope().radius;
        } else if (target.isFixed()) {
            // A fixture moved as a whole between the steps glides there; its sizes change half way.
            Fixture& f = mixed.fixture();
            if (source->fixture().kind == f.kind && source->fixture().points.size() == f.points.size()) {
                for (std::size_t i = 0; i < f.points.size(); ++i) {
                    f.points[i] = (1.0 - w) * source->fixture().points[i] + w * target.fixture().points[i];
                }
            }
            if (t < 0.5) {
                mixed.fixture() = source->fixture();
                mixed.fixture().points = f.points;
            }
        } else if (source->cloth().vertices.size() == target.cloth().vertices.size() &&
                   source->cloth().faces == target.cloth().faces) {
            Cloth& c = mixed.cloth();
            for (std::size_t i = 0; i < c.vertices.size(); ++i) {
                c.vertices[i] = (1.0 - w) * source->cloth().vertices[i] + w * target.cloth().vertices[i];
            }
        } else if (t < 0.5) {
            mixed = *source;
        }
        result.push_back(std::move(mixed));
    }
    // Objects that leave: kept for the first half.
    if (t < 0.5) {
        for (const SceneObject& source : from.objects) {
            if (!findById(to.objects, source.id)) {
                result.push_back(source);
            }
        }
    }
    return result;
}

std::vector<MotionArrow> motionArrows(const TyingStep& from, const TyingStep& to, double minDistance) {
    std::vector<MotionArrow> arrows;
    for (const SceneObject& target : to.objects) {
        const SceneObject* source = findById(from.objects, target.id);
        if (!source || source->kind() != target.kind() || target.isFixed()) {
            continue; // arrows show where the rope goes, not the fixtures it goes round
        }
        std::vector<Vec3> before;
        if (target.isRope()) {
            before = stations(source->rope(), target.rope().points.size());
        } else if (source->cloth().vertices.size() == target.cloth().vertices.size()) {
            before = source->cloth().vertices;
        } else {
            continue;
        }
        const std::vector<Vec3>& after = target.points();
        MotionArrow arrow;
        arrow.objectId = target.id;
        // How far each point comes from where the object was: for a rope, from the rope as it lay (a rope
        // pulled by its end slides along its own length, its tail as far as the end, but only the end goes
        // somewhere new); for a cloth, from the vertex's own old place.
        auto away = [&](std::size_t i) {
            const Vec2 p = after[i].head<2>();
            return target.isRope() ? distanceToPolyline(p, source->rope().points, source->rope().closed)
                                   : (p - before[i].head<2>()).norm();
        };
        std::size_t followed = 0;
        double farthest = -1.0;
        const bool openRope = target.isRope() && !target.rope().closed && after.size() >= 2;
        if (openRope) {
            for (const std::size_t end : {std::size_t(0), after.size() - 1}) {
                const double a = away(end);
                if (a > farthest) {
                    farthest = a;
                    followed = end;
                }
            }
        }
        if (!(farthest > minDistance)) {
            farthest = -1.0;
            for (std::size_t i = 0; i < after.size(); ++i) {
                const double a = away(i);
                if (a > farthest) {
                    farthest = a;
                    followed = i;
                }
            }
        }
        if (!(farthest > minDistance)) {
            continue;
        }
        arrow.start = before[followed].head<2>();
        arrow.end = after[followed].head<2>();
        arrow.distance = (arrow.end - arrow.start).norm();
        arrow.path = {arrow.start};
        if (openRope && (followed == 0 || followed + 1 == after.size())) {
            // The working end: along the rope as it now lies, from the point nearest the end's old place.
            std::size_t nearest = followed;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < after.size(); ++i) {
                const double d = (after[i].head<2>() - arrow.start).norm();
                if (d < best) {
                    best = d;
                    nearest = i;
                }
            }
            const double radius = target.rope().radius;
            if (best < 6.0 * radius) { // the rope drawn in after its end cuts corners off its path
                const int stepDir = followed > nearest ? 1 : -1;
                for (std::ptrdiff_t i = std::ptrdiff_t(nearest); i != std::ptrdiff_t(followed);
                     i += stepDir) {
                    const Vec2 p = after[std::size_t(i)].head<2>();
                    if ((p - arrow.path.back()).norm() >= radius) {
                        arrow.path.push_back(p);
                    }
                }
            }
        }
        arrow.path.push_back(arrow.end);
        arrows.push_back(std::move(arrow));
    }
    return arrows;
}

std::vector<WorkingPart> workingParts(const std::vector<TyingStep>& steps) {
    // Each open rope followed at even stations along its length, from one step to the next.
    constexpr std::size_t stationCount = 65;
    std::vector<std::string> ids;
    std::vector<std::vector<double>> travel; // per rope, per station: how far it went in all
    for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        for (const SceneObject& target : steps[k + 1].objects) {
            const SceneObject* source = findById(steps[k].objects, target.id);
            if (!target.isRope() || target.rope().closed || !source || !source->isRope() ||
                source->rope().points.size() < 2) {
                continue;
            }
            const auto at = std::find(ids.begin(), ids.end(), target.id);
            const std::size_t r = std::size_t(at - ids.begin());
            if (at == ids.end()) {
                ids.push_back(target.id);
                travel.emplace_back(stationCount, 0.0);
            }
            const std::vector<Vec3> after = stations(target.rope(), stationCount);
            for (std::size_t j = 0; j < stationCount; ++j) {
                travel[r][j] += distanceToPolyline(Vec2(after[j].head<2>()), source->rope().points, false);
            }
        }
    }
    std::vector<WorkingPart> parts;
    for (std::size_t r = 0; r < ids.size(); ++r) {
        const std::vector<double>& t = travel[r];
        const bool last = t.back() > t.front();
        const double end = std::max(t.front(), t.back());
        const double radius = [&] {
            for (const TyingStep& step : steps) {
                for (const SceneObject& o : step.objects) {
                    if (o.id == ids[r] && o.isRope()) {
                        return o.rope().radius;
                    }
                }
            }
            return 0.0;
        }();
        if (!(end > radius)) {
            continue; // the ends stayed where the rope was: nothing works
        }
        std::size_t reach = 0; // stations from the working end that went at least a fifth as far
        while (reach + 1 < stationCount && t[last ? stationCount - 2 - reach : reach + 1] >= end / 5.0) {
            ++reach;
        }
        const double fraction = std::clamp(double(reach) / double(stationCount - 1), 0.25, 0.7);
        parts.push_back({ids[r], last, fraction});
    }
    return parts;
}

} // namespace ou::steps

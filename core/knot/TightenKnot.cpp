#include "knot/TightenKnot.h"

#include "check/SceneCheck.h"
#include "knot/Identify.h"
#include "model/Fixture.h"

#include <algorithm>
#include <charconv>

namespace ou::knot {
namespace {

/// What identifies the knot or link of the ropes and fixtures of a scene: its name and invariants, and the
/// turns round each fixture.
std::string knotOf(const Scene& scene, std::string* name) {
    const KnotIdentification id = identify(scene);
    if (name) {
        *name = id.knot;
    }
    std::string turns;
    for (const FixtureLinking& l : id.fixtureLinking) {
        turns += l.fixture + ":" + std::to_string(std::abs(l.value)) + " ";
    }
    return id.knot + "|" + id.jones + "|" + id.homfly + "|" + std::to_string(id.components) + "|" + turns;
}

/// The rope and sphere that a pulled point names among the ropes tightened (`objectIds`, `ropes`), in
/// `resolved`; or why it names none.
std::string resolvePullPoint(const PullPoint& p, const std::vector<std::string>& objectIds,
                             const std::vector<Rope>& ropes, physics::RopePoint& resolved) {
    int rope = 0;
    if (!p.rope.empty()) {
        const auto it = std::find(objectIds.begin(), objectIds.end(), p.rope);
        if (it == objectIds.end()) {
            return "the pulled point's rope '" + p.rope + "' is not one of the ropes tightened";
        }
        rope = int(it - objectIds.begin());
    } else if (ropes.size() > 1) {
        return "name the rope of each pulled point (ID:first, ID:last, ID:SPHERE) when several ropes "
               "are pulled";
    }
    const int n = int(ropes[rope].points.size());
    int point = -1;
    if (p.point == "first") {
        point = 0;
    } else if (p.point == "last") {
        point = n - 1;
    } else {
        const auto [end, ec] = std::from_chars(p.point.data(), p.point.data() + p.point.size(), point);
        if (ec != std::errc() || end != p.point.data() + p.point.size() || point < 0 || point >= n) {
            return "a pulled point is first, last or a sphere from 0 to " + std::to_string(n - 1) +
                   ", not '" + p.point + "'";
        }
    }
    if (ropes[rope].closed && (p.point == "first" || p.point == "last")) {
        return "'" + objectIds[rope] + "' is closed: it has no ends to pull";
    }
    resolved = {rope, point};
    return {};
}

/// Why the tight ropes (`after`) would not stay round the fixtures of `alone`, or empty. A hitch held only by
/// friction (a cow hitch, linking its ring 0 times) comes off when pulled without it, and identify cannot
/// tell: a rope that lay against a fixture must still.
std::string slideOffError(const Scene& scene, const Scene& after, const Scene& alone,
                          const std::vector<std::size_t>& chosen, const std::vector<std::string>& objectIds) {
    for (const SceneObject& f : alone.objects) {
        if (!f.isFixed()) {
            continue;
        }
        const auto against = [&](const SceneObject& rope) {
            return std::any_of(rope.points().begin(), rope.points().end(), [&](const Vec3& p) {
                return fixtureDistance(f.fixture(), p).distance < 1.5 * rope.rope().radius;
            });
        };
        for (std::size_t k = 0; k < chosen.size(); ++k) {
            if (against(scene.objects[chosen[k]]) && !against(after.objects[chosen[k]])) {
                return "'" + objectIds[k] + "' would slide off '" + f.id +
                       "' (a hitch that only friction holds): pull it by its standing part alone, or not";
            }
        }
    }
    return {};
}

} // namespace

std::vector<std::size_t> ropesToTighten(const Scene& scene, const std::vector<std::string>& objectIds,
                                        std::string& error) {
    std::vector<std::size_t> chosen;
    for (const std::string& id : objectIds) {
        const auto index = scene.indexOf(id);
        if (!index) {
            error = "no object with id '" + id + "' in the scene";
            return {};
        }
        if (!scene.objects[*index].isRope()) {
            error = "Tighten pulls ropes tight: '" + id + "' is not one";
            return {};
        }
        if (std::find(chosen.begin(), chosen.end(), *index) == chosen.end()) {
            chosen.push_back(*index);
        }
    }
    if (objectIds.empty()) {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            if (scene.objects[i].isRope() && scene.objects[i].visible && scene.objects[i].active) {
                chosen.push_back(i);
            }
        }
    }
    if (chosen.empty()) {
        error = "Tighten needs a rope; the scene has none";
    }
    return chosen;
}

TightenKnotResult tightenRope(const Scene& scene, const std::vector<std::string>& objectIds,
                              const TightenKnotOptions& options) {
    TightenKnotResult result;
    const std::vector<std::size_t> chosen = ropesToTighten(scene, objectIds, result.error);
    if (chosen.empty()) {
        return result;
    }
    std::vector<Fixture> fixtures;
    Scene alone; // the ropes tightened and what they lie round, for identify
    for (const SceneObject& o : scene.objects) {
        if (o.isFixed() && o.visible && o.active) {
            fixtures.push_back(o.fixture());
            alone.objects.push_back(o);
        }
    }
    std::vector<Rope> ropes;
    for (const std::size_t i : chosen) {
        result.objectIds.push_back(scene.objects[i].id);
        ropes.push_back(scene.objects[i].rope());
        alone.objects.push_back(scene.objects[i]);
        alone.objects.back().visible = alone.objects.back().active = true;
    }

    // The points pulled and held, by rope and sphere.
    physics::TightenOptions tighten = options.tighten;
    for (const PullPoint& p : options.pull) {
        physics::RopePoint pulled;
        result.error = resolvePullPoint(p, result.objectIds, ropes, pulled);
        if (!result.error.empty()) {
            return result;
        }
        tighten.pull.push_back(pulled);
    }
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        for (const int pin : scene.objects[chosen[k]].pinned) {
            tighten.held.push_back({int(k), pin});
        }
    }

    const std::string before = knotOf(alone, &result.knot);
    result.shrunk = ropes.size() == 1 && ropes[0].closed && fixtures.empty() && tighten.pull.empty();
    physics::TightenResult tight = result.shrunk ? physics::tightenClosed(ropes[0], tighten)
                                                 : physics::pullTight(ropes, fixtures, tighten);
    if (tight.ropes.empty()) {
        result.error = tight.error;
        result.details = std::move(tight);
        return result;
    }
    Scene after = scene.clone();
    Scene shown;
    for (const SceneObject& o : alone.objects) {
        if (o.isFixed()) {
            shown.objects.push_back(o);
        }
    }
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        SceneObject& changed = after.objects[chosen[k]];
        changed.shape = tight.ropes[k];
        if (result.shrunk) {
            changed.pinned.clear(); // resampled: the pins no longer name the same spheres
        }
        shown.objects.push_back(changed);
        shown.objects.back().visible = shown.objects.back().active = true;
    }
    tight.ropes.clear();
    result.details = std::move(tight);
    result.error = slideOffError(scene, after, alone, chosen, result.objectIds);
    if (!result.error.empty()) {
        return result;
    }
    if (knotOf(shown, nullptr) != before) {
        result.error =
            result.shrunk
                ? "the tight rope would not be the same knot (it passed through itself)"
                : "the pulled rope would not be the same knot (an end pulled out through the knot: pull "
                  "the other end, or the knot's own ends and bights)";
        return result;
    }
    if (const check::CheckReport whole = check::checkScene(after); !whole.whole()) {
        result.error = "the tight rope would not be physically whole where it lies (" +
                       whole.problems(after).front() + ")";
        return result;
    }
    result.scene = std::move(after);
    return result;
}

} // namespace ou::knot

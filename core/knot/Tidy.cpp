#include "knot/Tidy.h"

#include "check/SceneCheck.h"
#include "knot/Identify.h"

namespace ou::knot {

TidyResult tidyRope(const Scene& scene, const std::optional<std::string>& objectId,
                    const KnotLayoutOptions& layoutOptions) {
    TidyResult result;
    std::optional<std::size_t> index;
    if (objectId) {
        index = scene.indexOf(*objectId);
        if (!index) {
            result.error = "no object with id '" + *objectId + "' in the scene";
            return result;
        }
    } else {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            if (scene.objects[i].isRope() && scene.objects[i].rope().closed) {
                if (index) {
                    result.error = "the scene has several closed ropes: name the one to tidy";
                    return result;
                }
                index = i;
            }
        }
    }
    if (!index || !scene.objects[*index].isRope() || !scene.objects[*index].rope().closed) {
        result.error =
            "Tidy Knot needs a closed rope" +
            std::string(index ? ": '" + scene.objects[*index].id + "' is not one" : "; the scene has none");
        return result;
    }
    const SceneObject& old = scene.objects[*index];
    Scene alone;
    alone.objects.push_back(old);
    alone.objects.back().visible = alone.objects.back().active = true;
    KnotLayoutOptions options = layoutOptions;
    options.radius = old.rope().radius;
    KnotLayoutResult tidy = tidyKnot(alone, {}, options);
    if (!tidy.scene || tidy.scene->objects.size() != 1) {
        result.error = tidy.scene ? "the rope makes several knots; Tidy Knot draws one"
                                  : "no tidy diagram: " + tidy.error;
        return result;
    }
    // In place of the old rope, centred where it was; what else the rope had (id, colour, flags) stays.
    Vec2 centre = Vec2::Zero();
    for (const Vec3& p : old.points()) {
        centre += p.head<2>();
    }
    centre /= double(old.pointCount());
    Scene after = scene.clone();
    SceneObject& rope = after.objects[*index];
    rope.shape = std::move(tidy.scene->objects.front().shape);
    rope.pinned.clear();
    for (Vec3& p : rope.points()) {
        p.head<2>() += centre;
    }
    if (const check::CheckReport whole = check::checkScene(after); !whole.whole()) {
        result.error = "the tidy knot would not be physically whole where the rope lies (" +
                       whole.problems(after).front() + ")";
        return result;
    }
    // Named after the knot it shows, unless the user gave it a name of their own.
    Scene shown;
    shown.objects.push_back(rope);
    const KnotIdentification id = identify(shown);
    result.knot = id.knot.empty() ? std::string() : id.knot;
    const bool tableName =
        old.name == old.id || old.name.empty() || readKnot(KnotSource::Name, old.name).code.has_value();
    if (tableName && !result.knot.empty()) {
        rope.name = result.knot == "0_1" ? "unknot" : result.knot;
    }
    result.objectId = old.id;
    result.crossings = tidy.crossings;
    result.minimal = tidy.minimal;
    result.scene = std::move(after);
    return result;
}

} // namespace ou::knot

#include "io/PlaceFixture.h"

#include "check/SceneCheck.h"
#include "io/SceneFormat.h"

namespace ou {

PlacedFixture placeFixture(Scene& scene, const Fixture& fixture, const std::optional<std::string>& id,
                           const std::optional<std::string>& name) {
    PlacedFixture result;
    const char* kind = fixtureKindName(fixture.kind);
    SceneObject object;
    object.id = id.value_or(scene.uniqueId(kind));
    if (object.id.empty() || scene.find(object.id)) {
        result.error = "the scene already has an object '" + object.id + "': give it another id";
        return result;
    }
    object.name = name.value_or(object.id);
    object.color = "#9a9a9a";
    object.shape = fixture;
    Scene after = scene.clone();
    after.objects.push_back(std::move(object));
    // What the loader checks, by the loader itself: sizes, a ring's tube inside its radius, the coordinates.
    const SceneLoadResult reread = parseScene(serializeScene(after), "scene");
    if (!reread.ok()) {
        const auto colon = reread.error.find(": ");
        result.error = std::string("the ") + kind + " cannot be placed: " +
                       (colon == std::string::npos ? reread.error : reread.error.substr(colon + 2));
        return result;
    }
    if (const auto problems = check::problemsIntroduced(after, scene); !problems.empty()) {
        result.error =
            std::string("the ") + kind + " would pass through what is there (" + problems.front() + ")";
        result.passesThrough = true;
        return result;
    }
    result.id = after.objects.back().id;
    scene = std::move(after);
    return result;
}

} // namespace ou

#include "SceneHandle.h"

namespace ou::python {

void SceneHandle::replacePoints(std::vector<Vec3>& points, std::vector<Vec3> replacement) {
    if (points.size() == replacement.size()) {
        std::copy(replacement.begin(), replacement.end(), points.begin());
        return;
    }
    if (viewed.count(points.data()) != 0) {
        retired.push_back(std::move(points));
    }
    points = std::move(replacement);
}

void SceneHandle::retire(std::vector<SceneObject>& objects) {
    for (SceneObject& o : objects) {
        if (viewed.count(o.points().data()) != 0) {
            retired.push_back(std::move(o.points()));
        }
    }
}

void SceneHandle::adopt(Scene result) {
    std::vector<SceneObject> gone;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        SceneObject& old = scene.objects[i];
        if (i < result.objects.size() && result.objects[i].id == old.id &&
            result.objects[i].kind() == old.kind()) {
            // The old buffer, with the new values where it can hold them, goes into the result.
            replacePoints(old.points(), std::move(result.objects[i].points()));
            result.objects[i].points() = std::move(old.points());
        } else {
            gone.push_back(std::move(old));
        }
    }
    retire(gone);
    scene = std::move(result);
}

} // namespace ou::python

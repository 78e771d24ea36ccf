#include "model/Scene.h"

#include <algorithm>

namespace ou {

std::size_t Rope::segmentCount() const {
    if (points.size() < 2) {
        return 0;
    }
    return closed ? points.size() : points.size() - 1;
}

double Rope::length() const {
    double total = 0.0;
    const std::size_t n = points.size();
    for (std::size_t i = 0; i < segmentCount(); ++i) {
        total += (points[(i + 1) % n] - points[i]).norm();
    }
    return total;
}

std::size_t SceneObject::fractionCount() const {
    return isRope() ? rope().points.size() : cloth().faces.size();
}

std::size_t SceneObject::pointCount() const {
    return points().size();
}

bool SceneObject::isPinned(int point) const {
    return std::binary_search(pinned.begin(), pinned.end(), point);
}

void SceneObject::setPinned(int point, bool pin) {
    const auto at = std::lower_bound(pinned.begin(), pinned.end(), point);
    const bool is = at != pinned.end() && *at == point;
    if (pin && !is) {
        pinned.insert(at, point);
    } else if (!pin && is) {
        pinned.erase(at);
    }
}

std::vector<Vec3>& SceneObject::points() {
    return isRope() ? rope().points : cloth().vertices;
}

const std::vector<Vec3>& SceneObject::points() const {
    return isRope() ? rope().points : cloth().vertices;
}

Bounds objectBounds(const SceneObject& object) {
    Bounds bounds;
    const double pad = object.halfThickness();
    for (const Vec3& p : object.points()) {
        bounds.add(p - Vec3::Constant(pad));
        bounds.add(p + Vec3::Constant(pad));
    }
    return bounds;
}

Scene Scene::clone() const {
    Scene copy;
    copy.objects = objects;
    copy.steps = steps;
    return copy;
}

std::optional<std::size_t> Scene::indexOf(const std::string& id) const {
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (objects[i].id == id) {
            return i;
        }
    }
    return std::nullopt;
}

SceneObject* Scene::find(const std::string& id) {
    const auto index = indexOf(id);
    return index ? &objects[*index] : nullptr;
}

const SceneObject* Scene::find(const std::string& id) const {
    const auto index = indexOf(id);
    return index ? &objects[*index] : nullptr;
}

Bounds Scene::bounds() const {
    Bounds bounds;
    for (const SceneObject& object : objects) {
        bounds.add(objectBounds(object));
    }
    return bounds;
}

std::string Scene::uniqueId(const std::string& prefix) const {
    for (std::size_t n = 1;; ++n) {
        std::string candidate = prefix + "-" + std::to_string(n);
        if (!indexOf(candidate)) {
            return candidate;
        }
    }
}

std::string Scene::paletteColor(std::size_t n) {
    // A qualitative palette that stays distinct on a light ground and in print.
    static const char* const palette[] = {"#2980b9", "#c0392b", "#27ae60", "#8e44ad",
                                          "#d35400", "#16a085", "#f39c12", "#2c3e50"};
    return palette[n % std::size(palette)];
}

} // namespace ou

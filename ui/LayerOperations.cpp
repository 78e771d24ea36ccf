#include "LayerOperations.h"

#include "RopeSketch.h"

#include <algorithm>
#include <cmath>

namespace ou::ui {

bool layerSwapAvailable() {
    return false;
}

SwapOutcome swapLayersAt(const Scene&, const Vec2&, int, const std::atomic<bool>&) {
    return {std::nullopt, "the layer swap (core/swap) is not part of this build yet"};
}

namespace {

/// Steps along the rope between spheres i and j (the short way round for a closed rope).
std::size_t chainDistance(const Rope& rope, std::size_t i, std::size_t j) {
    const std::size_t d = i > j ? i - j : j - i;
    return rope.closed ? std::min(d, rope.points.size() - d) : d;
}

/// Heights after moving the spheres of rope `index` flagged in `moved`: the moved spheres rest on the
/// ground and on whatever they cross (over), or the spheres they cross rest on them (under). Spheres of the
/// same rope count as obstacles when they are more than a few spheres away along the rope.
void restack(Scene& scene, std::size_t index, const std::vector<bool>& moved, bool under) {
    Rope& rope = scene.objects[index].rope();
    const std::size_t selfGap = 4;
    auto obstacle = [&](std::size_t object, std::size_t k, std::size_t i) {
        return object != index || (!moved[k] && chainDistance(rope, i, k) > selfGap);
    };
    for (std::size_t i = 0; i < rope.points.size(); ++i) {
        if (moved[i]) {
            rope.points[i].z() = rope.radius;
        }
    }
    for (std::size_t i = 0; i < rope.points.size(); ++i) {
        if (!moved[i]) {
            continue;
        }
        Vec3& p = rope.points[i];
        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            SceneObject& other = scene.objects[o];
            if (!other.visible || !other.isRope()) {
                continue;
            }
            Rope& q = other.rope();
            for (std::size_t k = 0; k < q.points.size(); ++k) {
                if (!obstacle(o, k, i)) {
                    continue;
                }
                const double d = std::hypot(p.x() - q.points[k].x(), p.y() - q.points[k].y());
                if (under) {
                    q.points[k].z() =
                        std::max(q.points[k].z(), restingHeight(p.z(), rope.radius, q.radius, d));
                } else {
                    p.z() = std::max(p.z(), restingHeight(q.points[k].z(), q.radius, rope.radius, d));
                }
            }
        }
    }
    std::vector<bool> near(rope.points.size(), false);
    for (std::size_t i = 0; i < rope.points.size(); ++i) {
        for (std::size_t k = 0; k < rope.points.size() && moved[i]; ++k) {
            near[k] = near[k] || chainDistance(rope, i, k) <= 2;
        }
    }
    smoothUpwards(rope.points, rope.closed, 3, under ? std::vector<bool>{} : near);
}

/// Pull the rope by one sphere, as a rope pulled across a table: each following sphere keeps at most its
/// rest distance from the one before it.
class RopeDrag : public DragSession {
public:
    RopeDrag(const Scene& scene, const PickHit& grab, bool intact)
        : rest_(scene.clone()), index_(std::size_t(grab.object)), grab_(std::size_t(grab.fraction)),
          intact_(intact) {
        const Rope& rope = rest_.objects[index_].rope();
        start_ = Vec2(rope.points[grab_].x(), rope.points[grab_].y());
    }

    Scene moveTo(const Vec2& target, bool under) override {
        Scene scene = rest_.clone();
        Rope& rope = scene.objects[index_].rope();
        const std::size_t n = rope.points.size();
        std::vector<bool> moved(n, false);
        const Vec2 delta = target - start_;
        if (intact_) {
            for (Vec3& p : rope.points) {
                p.x() += delta.x();
                p.y() += delta.y();
            }
            std::fill(moved.begin(), moved.end(), true);
        } else {
            rope.points[grab_].x() = target.x();
            rope.points[grab_].y() = target.y();
            moved[grab_] = true;
            const std::size_t reach = rope.closed ? n / 2 : n;
            for (int direction : {1, -1}) {
                std::size_t previous = grab_;
                for (std::size_t step = 1; step < reach; ++step) {
                    const long signedIndex = long(grab_) + direction * long(step);
                    if (!rope.closed && (signedIndex < 0 || signedIndex >= long(n))) {
                        break;
                    }
                    const auto k = std::size_t((signedIndex % long(n) + long(n)) % long(n));
                    const Vec3& restPrev = rest_.objects[index_].rope().points[previous];
                    const Vec3& restHere = rest_.objects[index_].rope().points[k];
                    const double spacing = (restHere - restPrev).head<2>().norm();
                    Vec2 offset = rope.points[k].head<2>() - rope.points[previous].head<2>();
                    if (offset.norm() <= spacing + 1e-12) {
                        break; // the rest of this side stays where it was
                    }
                    offset *= spacing / offset.norm();
                    rope.points[k].head<2>() = rope.points[previous].head<2>() + offset;
                    moved[k] = true;
                    previous = k;
                }
            }
        }
        restack(scene, index_, moved, under);
        return scene;
    }

    std::string description() const override {
        return intact_ ? "moving the rope (kinematic: no simulation in this build yet)"
                       : "pulling the rope (kinematic: no simulation in this build yet)";
    }

private:
    Scene rest_;
    std::size_t index_;
    std::size_t grab_;
    bool intact_;
    Vec2 start_;
};

/// A cloth moves rigidly (intact) or with a smooth falloff around the grabbed face (deformable).
class ClothDrag : public DragSession {
public:
    ClothDrag(const Scene& scene, const PickHit& grab, bool intact)
        : rest_(scene.clone()), index_(std::size_t(grab.object)), intact_(intact),
          start_(grab.point.x(), grab.point.y()) {
        const Bounds b = objectBounds(rest_.objects[index_]);
        falloff_ = 0.35 * std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
    }

    Scene moveTo(const Vec2& target, bool) override {
        Scene scene = rest_.clone();
        const Vec2 delta = target - start_;
        for (Vec3& v : scene.objects[index_].cloth().vertices) {
            double w = 1.0;
            if (!intact_) {
                const double d = (v.head<2>() - start_).norm() / falloff_;
                w = d < 1.0 ? (1.0 - d * d) * (1.0 - d * d) : 0.0;
            }
            v.head<2>() += w * delta;
        }
        return scene;
    }

    std::string description() const override {
        return intact_ ? "moving the cloth (kinematic: no simulation in this build yet)"
                       : "pulling the cloth (kinematic: no simulation in this build yet)";
    }

private:
    Scene rest_;
    std::size_t index_;
    bool intact_;
    Vec2 start_;
    double falloff_ = 1.0;
};

} // namespace

std::unique_ptr<DragSession> beginDrag(const Scene& scene, const PickHit& grab, bool intact) {
    if (grab.object < 0 || std::size_t(grab.object) >= scene.objects.size()) {
        return nullptr;
    }
    const SceneObject& object = scene.objects[std::size_t(grab.object)];
    if (!object.active) {
        return nullptr;
    }
    if (object.isRope()) {
        if (grab.fraction < 0 || std::size_t(grab.fraction) >= object.rope().points.size()) {
            return nullptr;
        }
        return std::make_unique<RopeDrag>(scene, grab, intact);
    }
    return std::make_unique<ClothDrag>(scene, grab, intact);
}

} // namespace ou::ui

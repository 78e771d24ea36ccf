#pragma once

// The scene: ropes (chains of spheres) and cloths (triangle meshes) resting on the ground.
//
// Conventions (DESIGN.md): world is right-handed, z is up, the ground is the plane z = 0, and the default
// view looks straight down, so "on top" means larger z. Lengths are in scene units.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ou {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

/// A chain of spheres of one radius. A rope resting on the ground has z = radius.
struct Rope {
    /// Sphere radius, in scene units (> 0). The rope's thickness for layering is 2 × radius.
    double radius = 0.5;
    /// A closed rope joins its last sphere back to its first.
    bool closed = false;
    /// Sphere centres, in order along the rope.
    std::vector<Vec3> points;
    /// The rest length of each segment: what the rope is made of, which a settled rope's segments (pressed or
    /// pulled a little by what it lies on) no longer show. 0 when not known: the simulation then takes the
    /// median of the segments, and records what it took here.
    double spacing = 0.0;

    /// Number of spheres (a fraction of a rope is one sphere).
    std::size_t sphereCount() const { return points.size(); }
    /// Number of segments between consecutive spheres (including the closing one).
    std::size_t segmentCount() const;
    /// Total centreline length.
    double length() const;

    bool operator==(const Rope&) const = default;
};

using Face = std::array<int, 3>;

/// A single-layer triangle mesh of a given thickness. Its mid-surface rests at z = thickness / 2.
struct Cloth {
    /// Thickness, in scene units (> 0).
    double thickness = 0.05;
    std::vector<Vec3> vertices;
    /// Triangles indexing `vertices` from 0, counterclockwise seen from above when the cloth lies flat face
    /// up.
    std::vector<Face> faces;
    /// When the scene file named a mesh file instead of listing vertices and faces: that name, relative to
    /// the scene file. Saving writes the vertices and faces inline (the scene may have moved them).
    std::string meshSource;

    bool operator==(const Cloth&) const = default;
};

enum class ObjectKind { Rope, Cloth };

/// One object of the scene, with what every object has (id, name, colour, flags) and its shape.
struct SceneObject {
    /// Unique, non-empty id within the scene; ids, not pointers, cross module boundaries.
    std::string id;
    /// Display name (defaults to the id).
    std::string name;
    /// Colour as "#rrggbb".
    std::string color;
    bool visible = true;
    /// An inactive object is ignored by the layer operations.
    bool active = true;
    std::variant<Rope, Cloth> shape;
    /// Points held in place (sphere or vertex indices, increasing): the simulation never moves them, as a
    /// hand holding the standing part to the table. Operations that set positions directly still may.
    std::vector<int> pinned;

    ObjectKind kind() const {
        return std::holds_alternative<Rope>(shape) ? ObjectKind::Rope : ObjectKind::Cloth;
    }
    bool isRope() const { return kind() == ObjectKind::Rope; }
    bool isCloth() const { return kind() == ObjectKind::Cloth; }
    Rope& rope() { return std::get<Rope>(shape); }
    const Rope& rope() const { return std::get<Rope>(shape); }
    Cloth& cloth() { return std::get<Cloth>(shape); }
    const Cloth& cloth() const { return std::get<Cloth>(shape); }

    /// The thickness for layering: a rope's diameter 2r, a cloth's thickness t.
    double thickness() const { return isRope() ? 2.0 * rope().radius : cloth().thickness; }
    /// Half of it: how far a sphere centre or a cloth's mid-surface rests above the ground (r, or t/2).
    double halfThickness() const { return isRope() ? rope().radius : 0.5 * cloth().thickness; }

    /// Number of fractions (spheres of a rope, faces of a cloth).
    std::size_t fractionCount() const;
    /// Number of simulated points (spheres of a rope, vertices of a cloth).
    std::size_t pointCount() const;
    /// The simulated points (sphere centres or vertices).
    std::vector<Vec3>& points();
    const std::vector<Vec3>& points() const;
    bool isPinned(int point) const;
    /// Pin the point or let it go, keeping `pinned` in increasing order.
    void setPinned(int point, bool pinned);

    bool operator==(const SceneObject&) const = default;
};

/// Axis-aligned bounds; empty until something is added.
struct Bounds {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
    bool empty() const { return min.x() > max.x(); }
    void add(const Vec3& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void add(const Bounds& b) {
        if (!b.empty()) {
            add(b.min);
            add(b.max);
        }
    }
};

/// Bounds of an object including its thickness (sphere radius, half the cloth thickness).
Bounds objectBounds(const SceneObject& object);

/// A reference to one fraction: object index in the scene and sphere or face index.
struct FractionRef {
    int object = -1;
    int index = -1;
    auto operator<=>(const FractionRef&) const = default;
};

/// One step of a knot-tying sequence: a caption and the state of every object at that step.
struct TyingStep {
    std::string caption;
    std::vector<SceneObject> objects;

    bool operator==(const TyingStep&) const = default;
};

/// The scene. Heavy: copying is explicit (`clone()`), moving is cheap.
class Scene {
public:
    Scene() = default;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;
    Scene(Scene&&) noexcept = default;
    Scene& operator=(Scene&&) noexcept = default;

    Scene clone() const;

    std::vector<SceneObject> objects;
    /// The tying steps recorded for this scene, in order (may be empty).
    std::vector<TyingStep> steps;

    /// Index of the object with this id, or nullopt.
    std::optional<std::size_t> indexOf(const std::string& id) const;
    SceneObject* find(const std::string& id);
    const SceneObject* find(const std::string& id) const;

    Bounds bounds() const;
    /// An id not used yet, of the form "<prefix>-<n>".
    std::string uniqueId(const std::string& prefix) const;
    /// The palette colour for the n-th object.
    static std::string paletteColor(std::size_t n);

    bool operator==(const Scene& other) const { return objects == other.objects && steps == other.steps; }
};

} // namespace ou

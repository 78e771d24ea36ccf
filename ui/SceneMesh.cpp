#include "SceneMesh.h"

#include "model/Fixture.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace ou::ui {

namespace {

void addVertex(TriangleMesh& mesh, const Vec3& p, const Vec3& n, double param) {
    mesh.vertices.push_back(MeshVertex{{float(p.x()), float(p.y()), float(p.z())},
                                       {float(n.x()), float(n.y()), float(n.z())},
                                       float(param)});
}

void addTriangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

Vec3 anyPerpendicular(const Vec3& t) {
    const Vec3 axis = std::abs(t.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    return t.cross(axis).normalized();
}

/// Rotate v about the unit axis by angle (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
    return v * std::cos(angle) + axis.cross(v) * std::sin(angle) +
           axis * axis.dot(v) * (1.0 - std::cos(angle));
}

} // namespace

std::vector<Vec3> smoothCurve(const std::vector<Vec3>& points, bool closed, int subdivisions) {
    const auto n = static_cast<long>(points.size());
    if (n < 2 || subdivisions < 1) {
        return points;
    }
    auto at = [&](long i) -> Vec3 {
        if (closed) {
            return points[static_cast<std::size_t>(((i % n) + n) % n)];
        }
        // Open ends continue straight, so the curve leaves the end points along the end segments.
        if (i < 0) {
            return 2.0 * points[0] - points[1];
        }
        if (i >= n) {
            return 2.0 * points[std::size_t(n - 1)] - points[std::size_t(n - 2)];
        }
        return points[static_cast<std::size_t>(i)];
    };
    const long segments = closed ? n : n - 1;
    std::vector<Vec3> out;
    out.reserve(std::size_t(segments * subdivisions + 1));
    for (long s = 0; s < segments; ++s) {
        const Vec3 p0 = at(s - 1), p1 = at(s), p2 = at(s + 1), p3 = at(s + 2);
        for (int k = 0; k < subdivisions; ++k) {
            const double t = double(k) / subdivisions, t2 = t * t, t3 = t2 * t;
            out.push_back(0.5 * (2.0 * p1 + (p2 - p0) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                                 (3.0 * p1 - p0 - 3.0 * p2 + p3) * t3));
        }
    }
    if (!closed) {
        out.push_back(points.back());
    }
    return out;
}

namespace {

/// The curve a tube follows, with a frame at each of its points.
struct FramedCurve {
    std::vector<Vec3> points;
    std::vector<Vec3> tangents; ///< unit
    std::vector<Vec3> normals;  ///< unit, perpendicular to the tangents
};

/// Tangents by central differences; a lone sphere gets an arbitrary axis.
std::vector<Vec3> centralTangents(const std::vector<Vec3>& curve, bool closed) {
    const std::size_t m = curve.size();
    std::vector<Vec3> tangents(m, Vec3::UnitX());
    for (std::size_t i = 0; i < m && m > 1; ++i) {
        const std::size_t prev = i > 0 ? i - 1 : (closed ? m - 1 : 0);
        const std::size_t next = i + 1 < m ? i + 1 : (closed ? 0 : m - 1);
        const Vec3 d = curve[next] - curve[prev];
        tangents[i] = d.norm() > 1e-12 ? d.normalized() : (i > 0 ? tangents[i - 1] : Vec3::UnitX());
    }
    return tangents;
}

/// Parallel transport of the normal along the curve; round a closed curve, once more across the seam and the
/// remaining twist spread evenly along it.
std::vector<Vec3> transportedNormals(const std::vector<Vec3>& tangents, bool closed) {
    const std::size_t m = tangents.size();
    std::vector<Vec3> normals(m);
    normals[0] = anyPerpendicular(tangents[0]);
    for (std::size_t i = 1; i < m; ++i) {
        Vec3 n = normals[i - 1] - tangents[i] * tangents[i].dot(normals[i - 1]);
        normals[i] = n.norm() > 1e-9 ? n.normalized() : anyPerpendicular(tangents[i]);
    }
    if (closed && m > 2) {
        Vec3 n = normals[m - 1] - tangents[0] * tangents[0].dot(normals[m - 1]);
        n.normalize();
        const double twist = std::atan2(tangents[0].dot(n.cross(normals[0])), n.dot(normals[0]));
        for (std::size_t i = 0; i < m; ++i) {
            normals[i] = rotate(normals[i], tangents[i], twist * double(i) / double(m));
        }
    }
    return normals;
}

/// The tube's side: a ring of `sides` vertices round each point of the curve, joined ring to ring (the last
/// to the first when closed). A vertex's param is its point's index over `sub`.
void addTubeSide(TriangleMesh& mesh, const FramedCurve& c, bool closed, int sides, double r, int sub) {
    const std::size_t m = c.points.size();
    for (std::size_t i = 0; i < m; ++i) {
        const Vec3 b = c.tangents[i].cross(c.normals[i]);
        for (int k = 0; k < sides; ++k) {
            const double a = 2.0 * std::numbers::pi * k / sides;
            const Vec3 dir = std::cos(a) * c.normals[i] + std::sin(a) * b;
            addVertex(mesh, c.points[i] + r * dir, dir, double(i) / sub);
        }
    }
    const std::size_t rings = closed ? m : m - 1;
    for (std::size_t i = 0; i < rings; ++i) {
        const auto a = std::uint32_t(i * sides), c1 = std::uint32_t(((i + 1) % m) * sides);
        for (int k = 0; k < sides; ++k) {
            const auto k1 = std::uint32_t((k + 1) % sides), k0 = std::uint32_t(k);
            addTriangle(mesh, a + k0, a + k1, c1 + k1);
            addTriangle(mesh, a + k0, c1 + k1, c1 + k0);
        }
    }
}

/// A hemispherical cap on the curve's first point (`last` false) or its last: `capRings` rings shrinking
/// towards a pole beyond the end, faces turned outwards. The vertices' param is the end point's index over
/// `sub`.
void addCap(TriangleMesh& mesh, const FramedCurve& c, bool last, int sides, int capRings, double r, int sub) {
    const std::size_t i = last ? c.points.size() - 1 : 0;
    const double param = double(i) / sub;
    const Vec3 axis = last ? Vec3(c.tangents[i]) : Vec3(-c.tangents[i]);
    const Vec3 b = c.tangents[i].cross(c.normals[i]);
    auto previous = std::uint32_t(i * sides);
    for (int ring = 1; ring <= capRings; ++ring) {
        const double phi = 0.5 * std::numbers::pi * ring / (capRings + 1);
        const auto first = std::uint32_t(mesh.vertices.size());
        for (int k = 0; k < sides; ++k) {
            const double a = 2.0 * std::numbers::pi * k / sides;
            const Vec3 dir =
                std::cos(phi) * (std::cos(a) * c.normals[i] + std::sin(a) * b) + std::sin(phi) * axis;
            addVertex(mesh, c.points[i] + r * dir, dir, param);
        }
        for (int k = 0; k < sides; ++k) {
            const auto k0 = std::uint32_t(k), k1 = std::uint32_t((k + 1) % sides);
            if (last) {
                addTriangle(mesh, previous + k0, previous + k1, first + k1);
                addTriangle(mesh, previous + k0, first + k1, first + k0);
            } else {
                addTriangle(mesh, previous + k0, first + k1, previous + k1);
                addTriangle(mesh, previous + k0, first + k0, first + k1);
            }
        }
        previous = first;
    }
    const auto pole = std::uint32_t(mesh.vertices.size());
    addVertex(mesh, c.points[i] + r * axis, axis, param);
    for (int k = 0; k < sides; ++k) {
        const auto k0 = std::uint32_t(k), k1 = std::uint32_t((k + 1) % sides);
        if (last) {
            addTriangle(mesh, previous + k0, previous + k1, pole);
        } else {
            addTriangle(mesh, previous + k0, pole, previous + k1);
        }
    }
}

} // namespace

TriangleMesh buildRopeMesh(const Rope& rope, const TubeOptions& options) {
    TriangleMesh mesh;
    if (rope.points.empty()) {
        return mesh;
    }
    const double r = rope.radius;
    const int sides = std::max(3, options.sides);
    const bool closed = rope.closed && rope.points.size() >= 3;
    double longest = 0.0;
    for (std::size_t i = 0; i < rope.segmentCount(); ++i) {
        longest = std::max(longest, (rope.points[(i + 1) % rope.points.size()] - rope.points[i]).norm());
    }
    const int sub = std::clamp(int(std::ceil(longest / (options.maxSampleSpacing * r))), 1, 8);
    FramedCurve curve;
    curve.points =
        rope.points.size() >= 2 ? smoothCurve(rope.points, closed, sub) : std::vector<Vec3>{rope.points[0]};
    curve.tangents = centralTangents(curve.points, closed);
    curve.normals = transportedNormals(curve.tangents, closed);
    addTubeSide(mesh, curve, closed, sides, r, sub);
    if (closed) {
        return mesh;
    }
    // Hemispherical caps on the open ends.
    const int capRings = std::max(1, options.capRings);
    addCap(mesh, curve, false, sides, capRings, r, sub);
    addCap(mesh, curve, true, sides, capRings, r, sub);
    return mesh;
}

TriangleMesh buildClothMesh(const Cloth& cloth) {
    TriangleMesh mesh;
    const std::size_t nv = cloth.vertices.size();
    std::vector<Vec3> normals(nv, Vec3::Zero());
    for (const Face& f : cloth.faces) {
        const Vec3 n =
            (cloth.vertices[f[1]] - cloth.vertices[f[0]]).cross(cloth.vertices[f[2]] - cloth.vertices[f[0]]);
        for (int v : f) {
            normals[std::size_t(v)] += n; // area weighted
        }
    }
    for (Vec3& n : normals) {
        n = n.norm() > 1e-15 ? n.normalized() : Vec3::UnitZ();
    }
    const double h = 0.5 * cloth.thickness;
    for (std::size_t i = 0; i < nv; ++i) {
        addVertex(mesh, cloth.vertices[i] + h * normals[i], normals[i], -1.0);
    }
    for (std::size_t i = 0; i < nv; ++i) {
        addVertex(mesh, cloth.vertices[i] - h * normals[i], -normals[i], -1.0);
    }
    const auto bottom = std::uint32_t(nv);
    std::map<std::pair<int, int>, int> edgeUse;
    for (const Face& f : cloth.faces) {
        addTriangle(mesh, std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2]));
        addTriangle(mesh, bottom + std::uint32_t(f[0]), bottom + std::uint32_t(f[2]),
                    bottom + std::uint32_t(f[1]));
        for (int k = 0; k < 3; ++k) {
            const int a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
            ++edgeUse[{std::min(a, b), std::max(a, b)}];
        }
    }
    // The rim: each boundary edge (used by one face) becomes a quad with its own outward normal.
    for (const Face& f : cloth.faces) {
        for (int k = 0; k < 3; ++k) {
            const int a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
            if (edgeUse[{std::min(a, b), std::max(a, b)}] != 1) {
                continue;
            }
            const Vec3 pa = cloth.vertices[std::size_t(a)], pb = cloth.vertices[std::size_t(b)];
            const Vec3 up = (normals[std::size_t(a)] + normals[std::size_t(b)]).normalized();
            Vec3 out = (pb - pa).cross(up);
            out = out.norm() > 1e-15 ? out.normalized() : Vec3::UnitX();
            const auto first = std::uint32_t(mesh.vertices.size());
            addVertex(mesh, pa + h * normals[std::size_t(a)], out, -1.0);
            addVertex(mesh, pb + h * normals[std::size_t(b)], out, -1.0);
            addVertex(mesh, pb - h * normals[std::size_t(b)], out, -1.0);
            addVertex(mesh, pa - h * normals[std::size_t(a)], out, -1.0);
            addTriangle(mesh, first, first + 3, first + 2);
            addTriangle(mesh, first, first + 2, first + 1);
        }
    }
    return mesh;
}

TriangleMesh buildClothOutline(const Cloth& cloth) {
    TriangleMesh mesh;
    std::vector<Vec3> faceNormals;
    for (const Face& f : cloth.faces) {
        faceNormals.push_back(
            (cloth.vertices[f[1]] - cloth.vertices[f[0]]).cross(cloth.vertices[f[2]] - cloth.vertices[f[0]]));
    }
    std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
    for (std::size_t k = 0; k < cloth.faces.size(); ++k) {
        const Face& f = cloth.faces[k];
        for (int e = 0; e < 3; ++e) {
            const int a = f[std::size_t(e)], b = f[std::size_t((e + 1) % 3)];
            edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(int(k));
        }
    }
    const double h = 0.5 * cloth.thickness;
    std::map<int, std::uint32_t> used;
    auto vertex = [&](int v) {
        const auto [it, added] = used.try_emplace(v, std::uint32_t(mesh.vertices.size()));
        if (added) {
            // Straight up: at a fold the vertex normal lies sideways, and the top view is what the lines
            // are for.
            addVertex(mesh, cloth.vertices[std::size_t(v)] + Vec3(0, 0, 1.15 * h), Vec3::UnitZ(), -1.0);
        }
        return it->second;
    };
    for (const auto& [edge, faces] : edgeFaces) {
        const bool border = faces.size() == 1;
        const bool fold =
            faces.size() == 2 &&
            faceNormals[std::size_t(faces[0])].z() * faceNormals[std::size_t(faces[1])].z() < 0.0;
        if (border || fold) {
            mesh.indices.push_back(vertex(edge.first));
            mesh.indices.push_back(vertex(edge.second));
        }
    }
    return mesh;
}

TriangleMesh buildPostMesh(const Fixture& post, int sides) {
    TriangleMesh mesh;
    if (post.points.empty()) {
        return mesh;
    }
    const Vec3 foot = post.points[0];
    const auto add = [&](const Vec3& p, const Vec3& n) {
        mesh.vertices.push_back(
            {{float(p.x()), float(p.y()), float(p.z())}, {float(n.x()), float(n.y()), float(n.z())}, 0.0f});
        return std::uint32_t(mesh.vertices.size() - 1);
    };
    const int n = std::max(8, 2 * sides);
    // The side: a ring at the foot and one at the top, normals out.
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        const Vec3 out(std::cos(a), std::sin(a), 0.0);
        add(foot + post.radius * out, out);
        add(foot + post.radius * out + Vec3(0, 0, post.height), out);
    }
    for (int i = 0; i < n; ++i) {
        const std::uint32_t a = std::uint32_t(2 * i), b = std::uint32_t(2 * ((i + 1) % n));
        mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, b, b + 1, a + 1});
    }
    // The top: a fan round its centre, normal up.
    const std::uint32_t centre = add(foot + Vec3(0, 0, post.height), Vec3::UnitZ());
    const std::uint32_t first = std::uint32_t(mesh.vertices.size());
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        add(foot + Vec3(post.radius * std::cos(a), post.radius * std::sin(a), post.height), Vec3::UnitZ());
    }
    for (int i = 0; i < n; ++i) {
        mesh.indices.insert(mesh.indices.end(),
                            {centre, first + std::uint32_t(i), first + std::uint32_t((i + 1) % n)});
    }
    return mesh;
}

TriangleMesh buildFixtureMesh(const Fixture& fixture, const TubeOptions& options) {
    if (fixture.kind == FixtureKind::Post) {
        return buildPostMesh(fixture, options.sides);
    }
    // A rod is the tube along its segment with round ends, a ring the closed tube round its circle.
    TubeOptions smooth = options;
    smooth.sides = std::max(options.sides, 16);
    TriangleMesh mesh = buildRopeMesh(fixtureAsRope(fixture), smooth);
    for (MeshVertex& v : mesh.vertices) {
        v.param = 0.0f;
    }
    return mesh;
}

TriangleMesh buildObjectMesh(const SceneObject& object, const TubeOptions& options) {
    switch (object.kind()) {
    case ObjectKind::Rope:
        return buildRopeMesh(object.rope(), options);
    case ObjectKind::Cloth:
        return buildClothMesh(object.cloth());
    case ObjectKind::Fixture:
        break;
    }
    return buildFixtureMesh(object.fixture(), options);
}

} // namespace ou::ui

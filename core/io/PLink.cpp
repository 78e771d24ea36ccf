#include "io/PLink.h"

#include "model/Polyline.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace ou::io {

namespace {

/// Where segments ab and cd cross: the parameters along each, or none.
std::optional<std::pair<double, double>> crossing(const Vec2& a, const Vec2& b, const Vec2& c,
                                                  const Vec2& d) {
    const Vec2 r = b - a, s = d - c;
    const double den = cross2(r, s);
    if (std::abs(den) < 1e-12) {
        return std::nullopt;
    }
    const double t = cross2(c - a, s) / den, u = cross2(c - a, r) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) {
        return std::nullopt;
    }
    return std::pair(t, u);
}

} // namespace

LnkReadResult readLnk(std::string_view text, const std::string& name, double radius) {
    LnkReadResult result;
    std::istringstream in{std::string(text)};
    std::string header;
    std::getline(in, header);
    if (header.rfind("% Link Projection", 0) != 0) {
        result.error = name + ": not a PLink projection (its first line is not \"% Link Projection\")";
        return result;
    }
    // The rest is whitespace-separated whole numbers (PLink writes one record a line).
    std::vector<long long> n;
    std::string word;
    while (in >> word) {
        try {
            std::size_t used = 0;
            const long long v = std::stoll(word, &used);
            if (used != word.size()) {
                throw std::invalid_argument(word);
            }
            n.push_back(v);
        } catch (const std::exception&) {
            result.error = name + ": expected a whole number, got \"" + word + "\"";
            return result;
        }
    }
    std::size_t at = 0;
    const auto next = [&](const char* what, long long lo, long long hi) -> std::optional<long long> {
        if (at >= n.size()) {
            result.error = name + ": the projection ends early (expected " + what + ")";
            return std::nullopt;
        }
        const long long v = n[at++];
        if (v < lo || v > hi) {
            result.error = name + ": " + what + " " + std::to_string(v) + " is out of range";
            return std::nullopt;
        }
        return v;
    };
    constexpr long long most = 1'000'000;
    const auto components = next("the number of components", 1, most);
    if (!components) {
        return result;
    }
    std::vector<std::pair<long long, long long>> ends;
    for (long long i = 0; i < *components; ++i) {
        const auto first = next("a component's first vertex", 0, most),
                   last = next("its last vertex", 0, most);
        if (!first || !last) {
            return result;
        }
        ends.emplace_back(*first, *last);
    }
    const auto vertexCount = next("the number of vertices", 2, most);
    if (!vertexCount) {
        return result;
    }
    std::vector<Vec2> vertices;
    for (long long i = 0; i < *vertexCount; ++i) {
        const auto x = next("a vertex's x", -most, most), y = next("a vertex's y", -most, most);
        if (!x || !y) {
            return result;
        }
        vertices.emplace_back(double(*x), -double(*y)); // PLink's y runs down the screen
    }
    const long long lastVertex = *vertexCount - 1;
    const auto edgeCount = next("the number of edges", 1, most);
    if (!edgeCount) {
        return result;
    }
    std::vector<std::pair<int, int>> edges;
    std::map<int, int> leaving; // vertex -> the edge that starts there
    for (long long i = 0; i < *edgeCount; ++i) {
        const auto a = next("an edge's start vertex", 0, lastVertex),
                   b = next("an edge's end vertex", 0, lastVertex);
        if (!a || !b) {
            return result;
        }
        if (*a == *b || leaving.count(int(*a))) {
            result.error =
                name + ": edge " + std::to_string(i) + " " +
                (*a == *b ? "starts and ends at one vertex" : "leaves a vertex another edge leaves");
            return result;
        }
        leaving[int(*a)] = int(edges.size());
        edges.emplace_back(int(*a), int(*b));
    }
    const auto crossingCount = next("the number of crossings", 0, most);
    if (!crossingCount) {
        return result;
    }
    const long long lastEdge = *edgeCount - 1;
    std::vector<std::pair<int, int>> crossings; // under edge, over edge
    for (long long i = 0; i < *crossingCount; ++i) {
        const auto under = next("a crossing's under edge", 0, lastEdge),
                   over = next("its over edge", 0, lastEdge);
        if (!under || !over) {
            return result;
        }
        crossings.emplace_back(int(*under), int(*over));
    }
    // Each component's vertices in order, from its first vertex along the edges.
    std::vector<std::vector<int>> paths;
    std::vector<bool> closed;
    std::vector<int> edgeComponent(edges.size(), -1);
    for (const auto& [first, last] : ends) {
        if (first > lastVertex || last > lastVertex) {
            result.error = name + ": a component names a vertex it does not have";
            return result;
        }
        std::vector<int> path{int(first)};
        int v = int(first);
        for (std::size_t guard = 0; guard <= edges.size(); ++guard) {
            const auto e = leaving.find(v);
            if (e == leaving.end()) {
                break;
            }
            edgeComponent[std::size_t(e->second)] = int(paths.size());
            v = edges[std::size_t(e->second)].second;
            if (v == int(first)) {
                break; // round a closed component
            }
            path.push_back(v);
        }
        const bool isClosed = v == int(first) && path.size() >= 3;
        if (!isClosed && path.back() != int(last)) {
            result.error = name + ": a component's edges do not lead from its first vertex to its last";
            return result;
        }
        paths.push_back(std::move(path));
        closed.push_back(isClosed);
    }
    // Room for the rope: the vertices far enough from the edges that pass them, the crossings from each
    // other. (Edges within three of the vertex along its own component are its own line's bends.)
    std::vector<std::pair<int, int>> place(vertices.size(), {-1, 0}); // component, position along it
    for (std::size_t c = 0; c < paths.size(); ++c) {
        for (std::size_t i = 0; i < paths[c].size(); ++i) {
            place[std::size_t(paths[c][i])] = {int(c), int(i)};
        }
    }
    const auto near = [&](int v, int w) {
        const auto [cv, pv] = place[std::size_t(v)];
        const auto [cw, pw] = place[std::size_t(w)];
        if (cv != cw || cv < 0) {
            return false;
        }
        const int size = int(paths[std::size_t(cv)].size());
        const int d = std::abs(pv - pw);
        return std::min(d, closed[std::size_t(cv)] ? size - d : d) <= 3;
    };
    // (Nor an edge that crosses one of the vertex's own edges: it passes the vertex at a crossing.)
    std::set<std::pair<int, int>> crossed;
    for (const auto& [under, over] : crossings) {
        crossed.insert({under, over});
        crossed.insert({over, under});
    }
    std::vector<std::vector<int>> incident(vertices.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        incident[std::size_t(edges[e].first)].push_back(int(e));
        incident[std::size_t(edges[e].second)].push_back(int(e));
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        for (std::size_t e = 0; e < edges.size(); ++e) {
            const auto [a, b] = edges[e];
            const bool crossesMine = std::any_of(incident[v].begin(), incident[v].end(), [&](int own) {
                return crossed.count({own, int(e)}) > 0;
            });
            if (!near(int(v), a) && !near(int(v), b) && !crossesMine) {
                nearest = std::min(nearest, distanceToSegment(vertices[v], vertices[std::size_t(a)],
                                                              vertices[std::size_t(b)]));
            }
        }
    }
    std::vector<Vec2> points; // where each crossing lies
    for (const auto& [under, over] : crossings) {
        const auto& u = edges[std::size_t(under)];
        const auto& o = edges[std::size_t(over)];
        const auto hit = crossing(vertices[std::size_t(u.first)], vertices[std::size_t(u.second)],
                                  vertices[std::size_t(o.first)], vertices[std::size_t(o.second)]);
        if (!hit) {
            result.error = name + ": edges " + std::to_string(under) + " and " + std::to_string(over) +
                           " are said to cross but do not";
            return result;
        }
        points.push_back(vertices[std::size_t(u.first)] +
                         hit->first * (vertices[std::size_t(u.second)] - vertices[std::size_t(u.first)]));
    }
    double nearestCrossings = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = i + 1; j < points.size(); ++j) {
            nearestCrossings = std::min(nearestCrossings, (points[i] - points[j]).norm());
        }
    }
    // A strand 3 r from another's centreline clears it; two crossings 6 r apart leave room to go from over
    // one to under the next.
    double scale = 0.0;
    if (std::isfinite(nearest) && nearest > 0) {
        scale = std::max(scale, 3.0 * radius / nearest);
    }
    if (std::isfinite(nearestCrossings) && nearestCrossings > 0) {
        scale = std::max(scale, 6.0 * radius / nearestCrossings);
    }
    if (!(scale > 0)) {
        scale = 1.0;
    }
    Scene scene;
    for (std::size_t c = 0; c < paths.size(); ++c) {
        std::vector<Vec3> line;
        for (const int v : paths[c]) {
            line.emplace_back(scale * vertices[std::size_t(v)].x(), scale * vertices[std::size_t(v)].y(),
                              radius);
        }
        Rope rope;
        rope.radius = radius;
        rope.closed = closed[c];
        rope.points = resampleEvenly(line, rope.closed, 0.5 * radius);
        // Over a crossing, 2 r higher, for 1.5 r either side, with a cosine step down over 3 r more.
        for (Vec3& p : rope.points) {
            for (std::size_t k = 0; k < crossings.size(); ++k) {
                if (edgeComponent[std::size_t(crossings[k].second)] != int(c)) {
                    continue;
                }
                const Vec2 at = scale * points[k];
                const double d = (p.head<2>() - at).norm();
                // Only near the over edge itself (the same component may pass the place elsewhere).
                const auto& o = edges[std::size_t(crossings[k].second)];
                if (distanceToSegment(p.head<2>(), scale * vertices[std::size_t(o.first)],
                                      scale * vertices[std::size_t(o.second)]) > 0.5 * radius) {
                    continue;
                }
                const double lift = d < 1.5 * radius ? 1.0
                                    : d < 4.5 * radius
                                        ? 0.5 * (1.0 + std::cos(M_PI * (d - 1.5 * radius) / (3.0 * radius)))
                                        : 0.0;
                p.z() = std::max(p.z(), radius + 2.0 * radius * lift);
            }
        }
        SceneObject o;
        o.id = "component-" + std::to_string(c + 1);
        o.name = paths.size() == 1 ? "Knot" : "Component " + std::to_string(c + 1);
        o.color = Scene::paletteColor(c);
        o.shape = std::move(rope);
        scene.objects.push_back(std::move(o));
    }
    result.scene = std::move(scene);
    return result;
}

LnkReadResult loadLnk(const std::filesystem::path& file, double radius) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return {std::nullopt, file.string() + ": cannot read the file"};
    }
    std::stringstream text;
    text << in.rdbuf();
    return readLnk(text.str(), file.string(), radius);
}

std::string lnkText(const Scene& scene) {
    // The ropes' top view, a vertex every few spheres (at least eight a rope), on a canvas about 500 pixels
    // across with a margin.
    Bounds bounds;
    for (const SceneObject& o : scene.objects) {
        if (o.isRope()) {
            bounds.add(objectBounds(o));
        }
    }
    const double extent =
        bounds.empty() ? 1.0 : std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
    const double scale = 500.0 / std::max(extent, 1e-9);
    struct Component {
        int first = 0, last = 0;
    };
    std::vector<Component> components;
    std::vector<std::pair<long, long>> vertices;
    std::vector<Vec3> at; // each vertex's scene point (for heights)
    std::vector<std::pair<int, int>> edges;
    for (const SceneObject& o : scene.objects) {
        if (!o.isRope() || o.rope().points.size() < 2) {
            continue;
        }
        const Rope& rope = o.rope();
        const std::size_t stride = std::max<std::size_t>(1, std::min<std::size_t>(4, rope.points.size() / 8));
        Component c;
        c.first = int(vertices.size());
        for (std::size_t i = 0; i < rope.points.size(); i += stride) {
            const Vec3& p = rope.points[i];
            const std::pair<long, long> v{std::lround(40.0 + scale * (p.x() - bounds.min.x())),
                                          std::lround(40.0 + scale * (bounds.max.y() - p.y()))};
            if (vertices.size() > std::size_t(c.first) && vertices.back() == v) {
                continue;
            }
            vertices.push_back(v);
            at.push_back(p);
        }
        if (!rope.closed && (rope.points.size() - 1) % stride != 0) {
            const Vec3& p = rope.points.back();
            vertices.emplace_back(std::lround(40.0 + scale * (p.x() - bounds.min.x())),
                                  std::lround(40.0 + scale * (bounds.max.y() - p.y())));
            at.push_back(p);
        }
        const int n = int(vertices.size()) - c.first;
        for (int i = 0; i + 1 < n; ++i) {
            edges.emplace_back(c.first + i, c.first + i + 1);
        }
        if (rope.closed) {
            edges.emplace_back(c.first + n - 1, c.first);
            c.last = c.first;
        } else {
            c.last = c.first + n - 1;
        }
        components.push_back(c);
    }
    const auto point = [&](int v) {
        return Vec2(double(vertices[std::size_t(v)].first), double(vertices[std::size_t(v)].second));
    };
    std::vector<std::pair<int, int>> crossings; // under, over
    for (std::size_t a = 0; a < edges.size(); ++a) {
        for (std::size_t b = a + 1; b < edges.size(); ++b) {
            const auto& e = edges[a];
            const auto& f = edges[b];
            if (e.first == f.first || e.first == f.second || e.second == f.first || e.second == f.second) {
                continue;
            }
            const auto hit = crossing(point(e.first), point(e.second), point(f.first), point(f.second));
            // Half-open, so that a crossing exactly at a vertex is counted once.
            if (!hit || hit->first >= 1 || hit->second >= 1) {
                continue;
            }
            const double za = at[std::size_t(e.first)].z() +
                              hit->first * (at[std::size_t(e.second)].z() - at[std::size_t(e.first)].z());
            const double zb = at[std::size_t(f.first)].z() +
                              hit->second * (at[std::size_t(f.second)].z() - at[std::size_t(f.first)].z());
            crossings.emplace_back(za < zb ? int(a) : int(b), za < zb ? int(b) : int(a));
        }
    }
    std::string out = "% Link Projection\n" + std::to_string(components.size()) + "\n";
    for (const Component& c : components) {
        out += std::to_string(c.first) + " " + std::to_string(c.last) + "\n";
    }
    out += std::to_string(vertices.size()) + "\n";
    for (const auto& [x, y] : vertices) {
        out += std::to_string(x) + " " + std::to_string(y) + "\n";
    }
    out += std::to_string(edges.size()) + "\n";
    for (const auto& [a, b] : edges) {
        out += std::to_string(a) + " " + std::to_string(b) + "\n";
    }
    out += std::to_string(crossings.size()) + "\n";
    for (const auto& [under, over] : crossings) {
        out += std::to_string(under) + " " + std::to_string(over) + "\n";
    }
    out += "-1\n";
    return out;
}

} // namespace ou::io

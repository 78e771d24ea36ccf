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

/// A projection's records after the header, each checked as it is read.
struct Projection {
    std::vector<std::pair<long long, long long>> ends; ///< each component's first and last vertex
    std::vector<Vec2> vertices;                        ///< y up (PLink's y runs down the screen)
    std::vector<std::pair<int, int>> edges;            ///< start vertex, end vertex
    std::map<int, int> leaving;                        ///< vertex -> the edge that starts there
    std::vector<std::pair<int, int>> crossings;        ///< under edge, over edge
};

/// Each component's vertices in order, from its first vertex along the edges.
struct ComponentPaths {
    std::vector<std::vector<int>> paths;
    std::vector<bool> closed;
    std::vector<int> edgeComponent; ///< the component each edge belongs to, -1 for none
};

constexpr long long most = 1'000'000;

/// The whole numbers of a projection, taken in order and checked against their ranges; the first failure
/// leaves "<name>: what is wrong" in the error.
class NumberStream {
public:
    NumberStream(std::vector<long long> numbers, const std::string& name, std::string& error)
        : numbers_(std::move(numbers)), name_(name), error_(error) {}

    /// The next number, `what` in the message, in [lo, hi]; nullopt when it is missing or out of range.
    std::optional<long long> next(const char* what, long long lo, long long hi) {
        if (at_ >= numbers_.size()) {
            refuse(std::string("the projection ends early (expected ") + what + ")");
            return std::nullopt;
        }
        const long long v = numbers_[at_++];
        if (v < lo || v > hi) {
            refuse(std::string(what) + " " + std::to_string(v) + " is out of range");
            return std::nullopt;
        }
        return v;
    }
    void refuse(const std::string& what) { error_ = name_ + ": " + what; }

private:
    std::vector<long long> numbers_;
    std::size_t at_ = 0;
    const std::string& name_;
    std::string& error_;
};

/// The whole numbers after the header line (PLink writes one record a line, whitespace between them), or
/// nullopt with the error set when the header or a number is wrong.
std::optional<std::vector<long long>> projectionNumbers(std::string_view text, const std::string& name,
                                                        std::string& error) {
    std::istringstream in{std::string(text)};
    std::string header;
    std::getline(in, header);
    if (header.rfind("% Link Projection", 0) != 0) {
        error = name + ": not a PLink projection (its first line is not \"% Link Projection\")";
        return std::nullopt;
    }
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
            error = name + ": expected a whole number, got \"" + word + "\"";
            return std::nullopt;
        }
    }
    return n;
}

bool readComponents(NumberStream& in, Projection& p) {
    const auto components = in.next("the number of components", 1, most);
    if (!components) {
        return false;
    }
    for (long long i = 0; i < *components; ++i) {
        const auto first = in.next("a component's first vertex", 0, most),
                   last = in.next("its last vertex", 0, most);
        if (!first || !last) {
            return false;
        }
        p.ends.emplace_back(*first, *last);
    }
    return true;
}

bool readVertices(NumberStream& in, Projection& p) {
    const auto vertexCount = in.next("the number of vertices", 2, most);
    if (!vertexCount) {
        return false;
    }
    for (long long i = 0; i < *vertexCount; ++i) {
        const auto x = in.next("a vertex's x", -most, most), y = in.next("a vertex's y", -most, most);
        if (!x || !y) {
            return false;
        }
        p.vertices.emplace_back(double(*x), -double(*y)); // PLink's y runs down the screen
    }
    return true;
}

/// The edges, each from a vertex to another, at most one leaving each vertex.
bool readEdges(NumberStream& in, Projection& p) {
    const long long lastVertex = static_cast<long long>(p.vertices.size()) - 1;
    const auto edgeCount = in.next("the number of edges", 1, most);
    if (!edgeCount) {
        return false;
    }
    for (long long i = 0; i < *edgeCount; ++i) {
        const auto a = in.next("an edge's start vertex", 0, lastVertex),
                   b = in.next("an edge's end vertex", 0, lastVertex);
        if (!a || !b) {
            return false;
        }
        if (*a == *b || p.leaving.count(int(*a))) {
            in.refuse("edge " + std::to_string(i) + " " +
                      (*a == *b ? "starts and ends at one vertex" : "leaves a vertex another edge leaves"));
            return false;
        }
        p.leaving[int(*a)] = int(p.edges.size());
        p.edges.emplace_back(int(*a), int(*b));
    }
    return true;
}

bool readCrossings(NumberStream& in, Projection& p) {
    const auto crossingCount = in.next("the number of crossings", 0, most);
    if (!crossingCount) {
        return false;
    }
    const long long lastEdge = static_cast<long long>(p.edges.size()) - 1;
    for (long long i = 0; i < *crossingCount; ++i) {
        const auto under = in.next("a crossing's under edge", 0, lastEdge),
                   over = in.next("its over edge", 0, lastEdge);
        if (!under || !over) {
            return false;
        }
        p.crossings.emplace_back(int(*under), int(*over));
    }
    return true;
}

/// Each component followed from its first vertex along the edges that leave each vertex, to its last
/// vertex or round to its first; nullopt with the error set when the edges do not lead there.
std::optional<ComponentPaths> traceComponents(const Projection& p, const std::string& name,
                                              std::string& error) {
    const long long lastVertex = static_cast<long long>(p.vertices.size()) - 1;
    ComponentPaths c;
    c.edgeComponent.assign(p.edges.size(), -1);
    for (const auto& [first, last] : p.ends) {
        if (first > lastVertex || last > lastVertex) {
            error = name + ": a component names a vertex it does not have";
            return std::nullopt;
        }
        std::vector<int> path{int(first)};
        int v = int(first);
        for (std::size_t guard = 0; guard <= p.edges.size(); ++guard) {
            const auto e = p.leaving.find(v);
            if (e == p.leaving.end()) {
                break;
            }
            c.edgeComponent[std::size_t(e->second)] = int(c.paths.size());
            v = p.edges[std::size_t(e->second)].second;
            if (v == int(first)) {
                break; // round a closed component
            }
            path.push_back(v);
        }
        const bool isClosed = v == int(first) && path.size() >= 3;
        if (!isClosed && path.back() != int(last)) {
            error = name + ": a component's edges do not lead from its first vertex to its last";
            return std::nullopt;
        }
        c.paths.push_back(std::move(path));
        c.closed.push_back(isClosed);
    }
    return c;
}

/// The least distance from a vertex to an edge that passes it: not its own line's bends (edges within three
/// of the vertex along its own component), nor an edge that crosses one of the vertex's own edges (it
/// passes the vertex at a crossing). Infinite when there is none.
double nearestPassingEdge(const Projection& p, const ComponentPaths& c) {
    std::vector<std::pair<int, int>> place(p.vertices.size(), {-1, 0}); // component, position along it
    for (std::size_t k = 0; k < c.paths.size(); ++k) {
        for (std::size_t i = 0; i < c.paths[k].size(); ++i) {
            place[std::size_t(c.paths[k][i])] = {int(k), int(i)};
        }
    }
    const auto near = [&](int v, int w) {
        const auto [cv, pv] = place[std::size_t(v)];
        const auto [cw, pw] = place[std::size_t(w)];
        if (cv != cw || cv < 0) {
            return false;
        }
        const int size = int(c.paths[std::size_t(cv)].size());
        const int d = std::abs(pv - pw);
        return std::min(d, c.closed[std::size_t(cv)] ? size - d : d) <= 3;
    };
    std::set<std::pair<int, int>> crossed;
    for (const auto& [under, over] : p.crossings) {
        crossed.insert({under, over});
        crossed.insert({over, under});
    }
    std::vector<std::vector<int>> incident(p.vertices.size());
    for (std::size_t e = 0; e < p.edges.size(); ++e) {
        incident[std::size_t(p.edges[e].first)].push_back(int(e));
        incident[std::size_t(p.edges[e].second)].push_back(int(e));
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < p.vertices.size(); ++v) {
        for (std::size_t e = 0; e < p.edges.size(); ++e) {
            const auto [a, b] = p.edges[e];
            const bool crossesMine = std::any_of(incident[v].begin(), incident[v].end(), [&](int own) {
                return crossed.count({own, int(e)}) > 0;
            });
            if (!near(int(v), a) && !near(int(v), b) && !crossesMine) {
                nearest = std::min(nearest, distanceToSegment(p.vertices[v], p.vertices[std::size_t(a)],
                                                              p.vertices[std::size_t(b)]));
            }
        }
    }
    return nearest;
}

/// Where each crossing lies, on its under edge; nullopt with the error set when its edges do not cross.
std::optional<std::vector<Vec2>> crossingPoints(const Projection& p, const std::string& name,
                                                std::string& error) {
    std::vector<Vec2> points;
    for (const auto& [under, over] : p.crossings) {
        const auto& u = p.edges[std::size_t(under)];
        const auto& o = p.edges[std::size_t(over)];
        const auto hit = crossing(p.vertices[std::size_t(u.first)], p.vertices[std::size_t(u.second)],
                                  p.vertices[std::size_t(o.first)], p.vertices[std::size_t(o.second)]);
        if (!hit) {
            error = name + ": edges " + std::to_string(under) + " and " + std::to_string(over) +
                    " are said to cross but do not";
            return std::nullopt;
        }
        points.push_back(p.vertices[std::size_t(u.first)] +
                         hit->first * (p.vertices[std::size_t(u.second)] - p.vertices[std::size_t(u.first)]));
    }
    return points;
}

/// The factor that draws the projection out until the rope has room: a strand 3 r from another's centreline
/// clears it; two crossings 6 r apart leave room to go from over one to under the next.
double roomScale(double nearestEdge, const std::vector<Vec2>& points, double radius) {
    double nearestCrossings = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = i + 1; j < points.size(); ++j) {
            nearestCrossings = std::min(nearestCrossings, (points[i] - points[j]).norm());
        }
    }
    double scale = 0.0;
    if (std::isfinite(nearestEdge) && nearestEdge > 0) {
        scale = std::max(scale, 3.0 * radius / nearestEdge);
    }
    if (std::isfinite(nearestCrossings) && nearestCrossings > 0) {
        scale = std::max(scale, 6.0 * radius / nearestCrossings);
    }
    if (!(scale > 0)) {
        scale = 1.0;
    }
    return scale;
}

/// Component `c`'s points raised where it passes over a crossing: 2 r higher for 1.5 r either side, with a
/// cosine step down over 3 r more.
void liftOverCrossings(Rope& rope, int c, const Projection& p, const ComponentPaths& paths,
                       const std::vector<Vec2>& points, double scale, double radius) {
    for (Vec3& q : rope.points) {
        for (std::size_t k = 0; k < p.crossings.size(); ++k) {
            if (paths.edgeComponent[std::size_t(p.crossings[k].second)] != c) {
                continue;
            }
            const Vec2 at = scale * points[k];
            const double d = (q.head<2>() - at).norm();
            // Only near the over edge itself (the same component may pass the place elsewhere).
            const auto& o = p.edges[std::size_t(p.crossings[k].second)];
            if (distanceToSegment(q.head<2>(), scale * p.vertices[std::size_t(o.first)],
                                  scale * p.vertices[std::size_t(o.second)]) > 0.5 * radius) {
                continue;
            }
            const double lift = d < 1.5 * radius ? 1.0
                                : d < 4.5 * radius
                                    ? 0.5 * (1.0 + std::cos(M_PI * (d - 1.5 * radius) / (3.0 * radius)))
                                    : 0.0;
            q.z() = std::max(q.z(), radius + 2.0 * radius * lift);
        }
    }
}

/// One rope per component, on the ground drawn out by `scale`, lifted over its crossings.
Scene ropeScene(const Projection& p, const ComponentPaths& paths, const std::vector<Vec2>& points,
                double scale, double radius) {
    Scene scene;
    for (std::size_t c = 0; c < paths.paths.size(); ++c) {
        std::vector<Vec3> line;
        for (const int v : paths.paths[c]) {
            line.emplace_back(scale * p.vertices[std::size_t(v)].x(), scale * p.vertices[std::size_t(v)].y(),
                              radius);
        }
        Rope rope;
        rope.radius = radius;
        rope.closed = paths.closed[c];
        rope.points = resampleEvenly(line, rope.closed, 0.5 * radius);
        liftOverCrossings(rope, int(c), p, paths, points, scale, radius);
        SceneObject o;
        o.id = "component-" + std::to_string(c + 1);
        o.name = paths.paths.size() == 1 ? "Knot" : "Component " + std::to_string(c + 1);
        o.color = Scene::paletteColor(c);
        o.shape = std::move(rope);
        scene.objects.push_back(std::move(o));
    }
    return scene;
}

} // namespace

LnkReadResult readLnk(std::string_view text, const std::string& name, double radius) {
    LnkReadResult result;
    auto numbers = projectionNumbers(text, name, result.error);
    if (!numbers) {
        return result;
    }
    NumberStream in(std::move(*numbers), name, result.error);
    Projection p;
    if (!readComponents(in, p) || !readVertices(in, p) || !readEdges(in, p) || !readCrossings(in, p)) {
        return result;
    }
    const auto paths = traceComponents(p, name, result.error);
    if (!paths) {
        return result;
    }
    const double nearestEdge = nearestPassingEdge(p, *paths);
    const auto points = crossingPoints(p, name, result.error);
    if (!points) {
        return result;
    }
    result.scene = ropeScene(p, *paths, *points, roomScale(nearestEdge, *points, radius), radius);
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

namespace {

/// The ropes' top view as a PLink projection draws it, before its crossings are found.
struct TopView {
    struct Component {
        int first = 0, last = 0;
    };
    std::vector<Component> components;
    std::vector<std::pair<long, long>> vertices; ///< canvas pixels, y down
    std::vector<Vec3> at;                        ///< each vertex's scene point (for heights)
    std::vector<std::pair<int, int>> edges;
};

/// The ropes' top view, a vertex every few spheres (at least eight a rope), on a canvas about 500 pixels
/// across with a margin.
TopView topView(const Scene& scene) {
    Bounds bounds;
    for (const SceneObject& o : scene.objects) {
        if (o.isRope()) {
            bounds.add(objectBounds(o));
        }
    }
    const double extent =
        bounds.empty() ? 1.0 : std::max(bounds.max.x() - bounds.min.x(), bounds.max.y() - bounds.min.y());
    const double scale = 500.0 / std::max(extent, 1e-9);
    const auto pixel = [&](const Vec3& p) {
        return std::pair<long, long>{std::lround(40.0 + scale * (p.x() - bounds.min.x())),
                                     std::lround(40.0 + scale * (bounds.max.y() - p.y()))};
    };
    TopView view;
    for (const SceneObject& o : scene.objects) {
        if (!o.isRope() || o.rope().points.size() < 2) {
            continue;
        }
        const Rope& rope = o.rope();
        const std::size_t stride = std::max<std::size_t>(1, std::min<std::size_t>(4, rope.points.size() / 8));
        TopView::Component c;
        c.first = int(view.vertices.size());
        for (std::size_t i = 0; i < rope.points.size(); i += stride) {
            const Vec3& p = rope.points[i];
            const std::pair<long, long> v = pixel(p);
            if (view.vertices.size() > std::size_t(c.first) && view.vertices.back() == v) {
                continue;
            }
            view.vertices.push_back(v);
            view.at.push_back(p);
        }
        if (!rope.closed && (rope.points.size() - 1) % stride != 0) {
            const Vec3& p = rope.points.back();
            view.vertices.push_back(pixel(p));
            view.at.push_back(p);
        }
        const int n = int(view.vertices.size()) - c.first;
        for (int i = 0; i + 1 < n; ++i) {
            view.edges.emplace_back(c.first + i, c.first + i + 1);
        }
        if (rope.closed) {
            view.edges.emplace_back(c.first + n - 1, c.first);
            c.last = c.first;
        } else {
            c.last = c.first + n - 1;
        }
        view.components.push_back(c);
    }
    return view;
}

/// Where the top view's edges cross, each as its lower edge then its upper one (by the heights of the scene
/// points there).
std::vector<std::pair<int, int>> topViewCrossings(const TopView& view) {
    const auto point = [&](int v) {
        return Vec2(double(view.vertices[std::size_t(v)].first),
                    double(view.vertices[std::size_t(v)].second));
    };
    const auto& at = view.at;
    std::vector<std::pair<int, int>> crossings; // under, over
    for (std::size_t a = 0; a < view.edges.size(); ++a) {
        for (std::size_t b = a + 1; b < view.edges.size(); ++b) {
            const auto& e = view.edges[a];
            const auto& f = view.edges[b];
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
    return crossings;
}

} // namespace

std::string lnkText(const Scene& scene) {
    const TopView view = topView(scene);
    const std::vector<std::pair<int, int>> crossings = topViewCrossings(view);
    std::string out = "% Link Projection\n" + std::to_string(view.components.size()) + "\n";
    for (const TopView::Component& c : view.components) {
        out += std::to_string(c.first) + " " + std::to_string(c.last) + "\n";
    }
    out += std::to_string(view.vertices.size()) + "\n";
    for (const auto& [x, y] : view.vertices) {
        out += std::to_string(x) + " " + std::to_string(y) + "\n";
    }
    out += std::to_string(view.edges.size()) + "\n";
    for (const auto& [a, b] : view.edges) {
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

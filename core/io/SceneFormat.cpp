#include "io/SceneFormat.h"

#include "io/MeshImport.h"
#include "io/OutputFile.h"
#include "io/Text.h"
#include "model/Polyline.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace ou {

bool isSceneColor(const std::string& s) {
    if (s.size() != 7 || s[0] != '#') {
        return false;
    }
    return std::all_of(s.begin() + 1, s.end(),
                       [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

namespace {

using Json = nlohmann::json;

/// A failure at a JSON path; caught at the top of parseScene and turned into the one message.
struct FormatError {
    std::string path;
    std::string what;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw FormatError{path, what};
}

std::string typeName(const Json& value) {
    switch (value.type()) {
    case Json::value_t::null:
        return "null";
    case Json::value_t::boolean:
        return "a boolean";
    case Json::value_t::string:
        return "a string";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::object:
        return "an object";
    case Json::value_t::binary:
        return "binary data";
    case Json::value_t::discarded:
        return "nothing";
    default:
        return "a number";
    }
}

std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}
std::string member(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

double finiteNumber(const Json& value, const std::string& path) {
    if (!value.is_number()) {
        fail(path, "expected a number, got " + typeName(value));
    }
    const double x = value.get<double>();
    if (!std::isfinite(x)) {
        fail(path, "expected a finite number");
    }
    return x;
}

double positiveNumber(const Json& value, const std::string& path) {
    const double x = finiteNumber(value, path);
    if (!(x > 0.0)) {
        fail(path, "must be greater than 0, got " + formatNumber(x));
    }
    if (x > maxSceneCoordinate) {
        fail(path, formatNumber(x) + " is more than the " + formatNumber(maxSceneCoordinate) +
                       " scene units a scene may span");
    }
    return x;
}

/// One coordinate of a point: a finite number no farther from the origin than a scene may span.
double coordinate(const Json& value, const std::string& path) {
    const double x = finiteNumber(value, path);
    if (std::abs(x) > maxSceneCoordinate) {
        fail(path, formatNumber(x) + " lies beyond the " + formatNumber(maxSceneCoordinate) +
                       " scene units a scene may span");
    }
    return x;
}

Vec3 point(const Json& value, const std::string& path) {
    if (!value.is_array()) {
        fail(path, "expected a point [x, y, z], got " + typeName(value));
    }
    if (value.size() != 3) {
        fail(path, "expected a point of 3 coordinates, got " + std::to_string(value.size()));
    }
    return Vec3(coordinate(value[0], index(path, 0)), coordinate(value[1], index(path, 1)),
                coordinate(value[2], index(path, 2)));
}

const Json& array(const Json& object, const std::string& key, const std::string& path) {
    const auto it = object.find(key);
    if (it == object.end()) {
        fail(path, "missing \"" + key + "\"");
    }
    if (!it->is_array()) {
        fail(member(path, key), "expected an array, got " + typeName(*it));
    }
    return *it;
}

/// Counts elements against the scene's limit as they are read.
struct ElementBudget {
    std::size_t used = 0;
    std::size_t limit = 0;
    void take(std::size_t n, const std::string& path) {
        used += n;
        if (used > limit) {
            fail(path,
                 "the scene has more than " + std::to_string(limit) + " elements (points, vertices, faces)");
        }
    }
};

/// Section "Scene format v1": rope points closer than 1e-9 are merged; farther apart than the radius, the
/// rope is resampled to an even spacing.
void normalizeRope(Rope& rope, const std::string& path, ElementBudget& budget,
                   std::vector<std::string>& warnings) {
    constexpr double mergeDistance = 1e-9;
    std::vector<Vec3> merged;
    merged.reserve(rope.points.size());
    for (const Vec3& p : rope.points) {
        if (merged.empty() || (p - merged.back()).norm() >= mergeDistance) {
            merged.push_back(p);
        }
    }
    if (rope.closed && merged.size() > 1 && (merged.back() - merged.front()).norm() < mergeDistance) {
        merged.pop_back();
    }
    if (merged.size() != rope.points.size()) {
        warnings.push_back(path + ": merged " + std::to_string(rope.points.size() - merged.size()) +
                           " coincident point(s)");
    }
    const std::size_t minimum = rope.closed ? 3 : 2;
    if (merged.size() < minimum) {
        fail(member(path, "points"), std::string(rope.closed ? "a closed" : "an open") +
                                         " rope needs at least " + std::to_string(minimum) +
                                         " distinct points");
    }
    rope.points = std::move(merged);

    double longest = 0.0;
    for (std::size_t i = 0; i < rope.segmentCount(); ++i) {
        longest = std::max(longest, (rope.points[(i + 1) % rope.points.size()] - rope.points[i]).norm());
    }
    if (longest <= rope.radius) {
        return;
    }
    const std::size_t before = rope.points.size();
    // The points the resampling makes count against the scene's limit before they are made (a rope strewn
    // over a vast range would otherwise ask for more memory than there is).
    const double spheres = std::ceil(rope.length() / rope.radius) + 1.0;
    if (spheres > double(before)) {
        budget.take(spheres < 1e18 ? std::size_t(spheres) - before : budget.limit + 1,
                    member(path, "points"));
    }
    rope.points = resampleEvenly(rope.points, rope.closed, rope.radius);
    warnings.push_back(path + ": points farther apart than the radius (" + formatNumber(longest) + " > " +
                       formatNumber(rope.radius) + "); resampled " + std::to_string(before) + " points to " +
                       std::to_string(rope.points.size()) + " evenly spaced");
}

bool isInside(const std::filesystem::path& folder, const std::filesystem::path& file) {
    const auto rel = file.lexically_relative(folder);
    return !rel.empty() && *rel.begin() != "..";
}

void readCloth(const Json& object, const std::string& path, const std::filesystem::path& sceneFile,
               Cloth& cloth, ElementBudget& budget) {
    const auto mesh = object.find("mesh");
    if (mesh != object.end()) {
        if (object.contains("vertices") || object.contains("faces")) {
            fail(path, "give either \"mesh\" or \"vertices\" and \"faces\", not both");
        }
        if (!mesh->is_string() || mesh->get<std::string>().empty()) {
            fail(member(path, "mesh"), "expected a mesh file name");
        }
        const std::string name = mesh->get<std::string>();
        const std::filesystem::path relative(name);
        if (relative.is_absolute()) {
            fail(member(path, "mesh"), "the mesh file must be given relative to the scene file");
        }
        std::error_code ec;
        const auto folder =
            std::filesystem::weakly_canonical(std::filesystem::absolute(sceneFile, ec).parent_path(), ec);
        const auto target = std::filesystem::weakly_canonical(folder / relative, ec);
        if (ec || !isInside(folder, target)) {
            fail(member(path, "mesh"), "the mesh file '" + name + "' is outside the scene's folder");
        }
        ImportedMesh imported = importMesh(target, budget.limit - std::min(budget.limit, budget.used));
        if (!imported.error.empty()) {
            fail(member(path, "mesh"), "'" + name + "': " + imported.error);
        }
        budget.take(imported.vertices.size() + imported.faces.size(), member(path, "mesh"));
        cloth.vertices = std::move(imported.vertices);
        cloth.faces = std::move(imported.faces);
        cloth.meshSource = name;
    } else {
        const Json& vertices = array(object, "vertices", path);
        const std::string vpath = member(path, "vertices");
        budget.take(vertices.size(), vpath);
        cloth.vertices.reserve(vertices.size());
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            cloth.vertices.push_back(point(vertices[i], index(vpath, i)));
        }
        const Json& faces = array(object, "faces", path);
        const std::string fpath = member(path, "faces");
        budget.take(faces.size(), fpath);
        cloth.faces.reserve(faces.size());
        for (std::size_t i = 0; i < faces.size(); ++i) {
            const Json& f = faces[i];
            const std::string here = index(fpath, i);
            if (!f.is_array() || f.size() != 3) {
                fail(here, "expected a triangle [i, j, k], got " +
                               (f.is_array() ? std::to_string(f.size()) + " indices" : typeName(f)));
            }
            Face face{};
            for (int k = 0; k < 3; ++k) {
                const Json& v = f[k];
                if (!v.is_number_integer()) {
                    fail(index(here, k), "expected a vertex index (an integer), got " + typeName(v));
                }
                const auto n = v.get<std::int64_t>();
                if (n < 0 || n >= static_cast<std::int64_t>(cloth.vertices.size())) {
                    fail(index(here, k), "vertex index " + std::to_string(n) +
                                             " is out of range (the cloth has " +
                                             std::to_string(cloth.vertices.size()) + " vertices)");
                }
                face[k] = static_cast<int>(n);
            }
            cloth.faces.push_back(face);
        }
    }
    if (cloth.faces.empty()) {
        fail(path, "a cloth needs at least one face");
    }
    for (std::size_t i = 0; i < cloth.faces.size(); ++i) {
        const Face& f = cloth.faces[i];
        const std::string here = index(member(path, "faces"), i);
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
            fail(here, "degenerate face: it repeats a vertex");
        }
        const Vec3 a = cloth.vertices[f[0]], b = cloth.vertices[f[1]], c = cloth.vertices[f[2]];
        const double longest =
            std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
        if ((b - a).cross(c - a).norm() <= 1e-12 * longest) {
            fail(here, "degenerate face: its vertices are collinear (zero area)");
        }
    }
}

const std::set<std::string> ropeKeys = {"kind",   "id",     "name",   "color",  "visible", "active",
                                        "radius", "closed", "points", "pinned", "spacing", "tight"};
const std::set<std::string> clothKeys = {"kind",    "id",     "name",      "color",
                                         "visible", "active", "thickness", "vertices",
                                         "faces",   "mesh",   "pinned",    "restVertices"};
const std::set<std::string> postKeys = {"kind",   "id",     "name",   "color", "visible",
                                        "active", "center", "radius", "height"};
const std::set<std::string> rodKeys = {"kind",   "id",   "name", "color", "visible",
                                       "active", "from", "to",   "radius"};
const std::set<std::string> ringKeys = {"kind",   "id",     "name",   "color",  "visible",
                                        "active", "center", "normal", "radius", "tube"};

/// A point of the ground [x, y].
Vec2 groundPoint(const Json& value, const std::string& path) {
    if (!value.is_array() || value.size() != 2) {
        fail(path, "expected a ground point [x, y], got " +
                       (value.is_array() ? "an array of " + std::to_string(value.size()) + " numbers"
                                         : typeName(value)));
    }
    return Vec2(coordinate(value[0], index(path, 0)), coordinate(value[1], index(path, 1)));
}

const Json& required(const Json& object, const std::string& key, const std::string& path) {
    const auto it = object.find(key);
    if (it == object.end()) {
        fail(path, "missing \"" + key + "\"");
    }
    return *it;
}

/// A post, rod or ring (format version 2): its placing points and sizes, each checked.
Fixture readFixture(const Json& object, const std::string& path, const std::string& kind) {
    Fixture f;
    if (kind == "post") {
        f.kind = FixtureKind::Post;
        const Vec2 c = groundPoint(required(object, "center", path), member(path, "center"));
        f.points = {Vec3(c.x(), c.y(), 0.0)};
        f.radius = positiveNumber(required(object, "radius", path), member(path, "radius"));
        f.height = positiveNumber(required(object, "height", path), member(path, "height"));
    } else if (kind == "rod") {
        f.kind = FixtureKind::Rod;
        f.points = {point(required(object, "from", path), member(path, "from")),
                    point(required(object, "to", path), member(path, "to"))};
        f.radius = positiveNumber(required(object, "radius", path), member(path, "radius"));
        if (!((f.points[1] - f.points[0]).norm() > 1e-9 * std::max(1.0, f.radius))) {
            fail(member(path, "to"), "a rod's two ends must differ (it has zero length)");
        }
    } else {
        f.kind = FixtureKind::Ring;
        f.points = {point(required(object, "center", path), member(path, "center"))};
        const Vec3 n = point(required(object, "normal", path), member(path, "normal"));
        if (!(n.norm() > 1e-12)) {
            fail(member(path, "normal"), "the normal must not be zero");
        }
        f.normal = n.normalized();
        f.radius = positiveNumber(required(object, "radius", path), member(path, "radius"));
        f.tube = positiveNumber(required(object, "tube", path), member(path, "tube"));
        if (!(f.tube < f.radius)) {
            fail(member(path, "tube"), "the tube (" + formatNumber(f.tube) +
                                           ") must be smaller than the ring's radius (" +
                                           formatNumber(f.radius) + ")");
        }
    }
    return f;
}

/// The optional "pinned" list: point indices below `count`, each once, read in increasing order.
std::vector<int> readPinned(const Json& object, const std::string& path, std::size_t count) {
    const auto it = object.find("pinned");
    if (it == object.end()) {
        return {};
    }
    const std::string here = member(path, "pinned");
    if (!it->is_array()) {
        fail(here, "expected an array of point indices, got " + typeName(*it));
    }
    std::vector<int> pinned;
    for (std::size_t i = 0; i < it->size(); ++i) {
        const Json& v = (*it)[i];
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= (long long)count) {
            fail(index(here, i),
                 "expected a point index from 0 to " + std::to_string(count - 1) + ", got " + v.dump());
        }
        pinned.push_back(v.get<int>());
    }
    std::sort(pinned.begin(), pinned.end());
    if (std::adjacent_find(pinned.begin(), pinned.end()) != pinned.end()) {
        fail(here, "a point is pinned twice");
    }
    return pinned;
}

/// The pins of a rope the loader resampled, from the points as read (`read`) to the points kept: each moves
/// to the nearest point kept (two that land on one point become one pin), and the warning says so.
std::vector<int> movePins(const std::vector<int>& pinned, const std::vector<Vec3>& read,
                          const std::vector<Vec3>& kept, const std::string& path,
                          std::vector<std::string>& warnings) {
    std::vector<int> moved;
    for (const int p : pinned) {
        std::size_t nearest = 0;
        for (std::size_t i = 1; i < kept.size(); ++i) {
            if ((kept[i] - read[std::size_t(p)]).squaredNorm() <
                (kept[nearest] - read[std::size_t(p)]).squaredNorm()) {
                nearest = i;
            }
        }
        moved.push_back(int(nearest));
    }
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    if (!pinned.empty()) {
        warnings.push_back(member(path, "pinned") + ": the points were renumbered on loading; " +
                           std::to_string(pinned.size()) + " pin(s) moved to the nearest new point");
    }
    return moved;
}

/// An optional true-or-false member: `value` is left as it is when the object does not have it.
void readFlag(const Json& object, const std::string& key, const std::string& path, bool& value) {
    if (const auto it = object.find(key); it != object.end()) {
        if (!it->is_boolean()) {
            fail(member(path, key), "expected true or false, got " + typeName(*it));
        }
        value = it->get<bool>();
    }
}

/// The object's "kind", one this version of the format has.
std::string readKind(const Json& object, const std::string& path, int version) {
    const auto kind = object.find("kind");
    const char* const kinds = "\"rope\", \"cloth\", \"post\", \"rod\" or \"ring\"";
    if (kind == object.end()) {
        fail(path, std::string("missing \"kind\" (") + kinds + ")");
    }
    const std::string kindName = kind->is_string() ? kind->get<std::string>() : std::string();
    const bool isFixture = kindName == "post" || kindName == "rod" || kindName == "ring";
    if (kindName != "rope" && kindName != "cloth" && !isFixture) {
        fail(member(path, "kind"), "unknown kind " + kind->dump() + " (expected " + kinds + ")");
    }
    if (isFixture && version < 2) {
        fail(member(path, "kind"), "a " + kindName +
                                       " needs format version 2 (\"version\": 2); this file says version " +
                                       std::to_string(version));
    }
    return kindName;
}

/// What every kind of object has: its id, name, colour (by default the palette's `ordinal`th) and flags.
void readCommonFields(const Json& object, const std::string& path, std::size_t ordinal, SceneObject& result) {
    const auto id = object.find("id");
    if (id == object.end()) {
        fail(path, "missing \"id\"");
    }
    if (!id->is_string()) {
        fail(member(path, "id"), "expected a string, got " + typeName(*id));
    }
    result.id = id->get<std::string>();
    if (result.id.empty()) {
        fail(member(path, "id"), "the id is empty");
    }
    result.name = result.id;
    if (const auto it = object.find("name"); it != object.end()) {
        if (!it->is_string()) {
            fail(member(path, "name"), "expected a string, got " + typeName(*it));
        }
        result.name = it->get<std::string>();
    }
    result.color = Scene::paletteColor(ordinal);
    if (const auto it = object.find("color"); it != object.end()) {
        if (!it->is_string() || !isSceneColor(it->get<std::string>())) {
            fail(member(path, "color"), "expected a colour \"#rrggbb\", got " + it->dump());
        }
        result.color = it->get<std::string>();
    }
    readFlag(object, "visible", path, result.visible);
    readFlag(object, "active", path, result.active);
}

/// A warning for each key the object's kind does not have.
void warnUnknownKeys(const Json& object, const std::string& path, const std::string& kindName,
                     std::vector<std::string>& warnings) {
    const std::set<std::string>& keys = kindName == "rope"    ? ropeKeys
                                        : kindName == "cloth" ? clothKeys
                                        : kindName == "post"  ? postKeys
                                        : kindName == "rod"   ? rodKeys
                                                              : ringKeys;
    for (const auto& [key, value] : object.items()) {
        if (!keys.contains(key)) {
            warnings.push_back(member(path, key) + ": unknown key, ignored");
        }
    }
}

/// A rope and its pins, normalized as "Scene format v1" says (the pins follow the points it moves).
void readRopeObject(const Json& object, const std::string& path, ElementBudget& budget,
                    std::vector<std::string>& warnings, SceneObject& result) {
    Rope rope;
    if (!object.contains("radius")) {
        fail(path, "missing \"radius\"");
    }
    rope.radius = positiveNumber(object["radius"], member(path, "radius"));
    readFlag(object, "closed", path, rope.closed);
    readFlag(object, "tight", path, rope.tight);
    const Json& points = array(object, "points", path);
    const std::string ppath = member(path, "points");
    budget.take(points.size(), ppath);
    const std::size_t minimum = rope.closed ? 3 : 2;
    if (points.size() < minimum) {
        fail(ppath, std::string(rope.closed ? "a closed" : "an open") + " rope needs at least " +
                        std::to_string(minimum) + " points, got " + std::to_string(points.size()));
    }
    rope.points.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        rope.points.push_back(point(points[i], index(ppath, i)));
    }
    if (const auto it = object.find("spacing"); it != object.end()) {
        rope.spacing = positiveNumber(*it, member(path, "spacing"));
    }
    const std::vector<Vec3> read = rope.points;
    normalizeRope(rope, path, budget, warnings);
    if (rope.points != read) {
        rope.spacing = 0.0; // resampled: made of other segments now
    }
    result.pinned = readPinned(object, path, read.size());
    if (rope.points != read) {
        result.pinned = movePins(result.pinned, read, rope.points, path, warnings);
    }
    result.shape = std::move(rope);
}

/// The optional "restVertices": one rest point per vertex, no edge of no length between them.
void readRestVertices(const Json& object, const std::string& path, Cloth& cloth, ElementBudget& budget) {
    if (!object.contains("restVertices")) {
        return;
    }
    const Json& rest = array(object, "restVertices", path);
    const std::string rpath = member(path, "restVertices");
    if (rest.size() != cloth.vertices.size()) {
        fail(rpath, "expected one rest point per vertex (" + std::to_string(cloth.vertices.size()) +
                        "), got " + std::to_string(rest.size()));
    }
    budget.take(rest.size(), rpath);
    cloth.restVertices.reserve(rest.size());
    for (std::size_t i = 0; i < rest.size(); ++i) {
        cloth.restVertices.push_back(point(rest[i], index(rpath, i)));
    }
    for (const Face& f : cloth.faces) {
        for (int e = 0; e < 3; ++e) {
            const int a = f[e], b = f[(e + 1) % 3];
            if (!((cloth.restVertices[std::size_t(a)] - cloth.restVertices[std::size_t(b)]).norm() > 0)) {
                fail(index(rpath, std::size_t(std::max(a, b))),
                     "the rest points of vertices " + std::to_string(std::min(a, b)) + " and " +
                         std::to_string(std::max(a, b)) + " coincide: an edge of no length");
            }
        }
    }
}

/// A cloth, its mesh inline or from a file beside the scene, and its pins.
void readClothObject(const Json& object, const std::string& path, const std::filesystem::path& sceneFile,
                     ElementBudget& budget, SceneObject& result) {
    Cloth cloth;
    if (!object.contains("thickness")) {
        fail(path, "missing \"thickness\"");
    }
    cloth.thickness = positiveNumber(object["thickness"], member(path, "thickness"));
    readCloth(object, path, sceneFile, cloth, budget);
    if (const std::string problem = clothThicknessProblem(cloth, cloth.thickness); !problem.empty()) {
        fail(member(path, "thickness"), problem);
    }
    readRestVertices(object, path, cloth, budget);
    result.pinned = readPinned(object, path, cloth.vertices.size());
    result.shape = std::move(cloth);
}

SceneObject readObject(const Json& object, const std::string& path, const std::filesystem::path& sceneFile,
                       std::size_t ordinal, int version, ElementBudget& budget,
                       std::vector<std::string>& warnings) {
    if (!object.is_object()) {
        fail(path, "expected an object, got " + typeName(object));
    }
    const std::string kindName = readKind(object, path, version);
    SceneObject result;
    readCommonFields(object, path, ordinal, result);
    warnUnknownKeys(object, path, kindName, warnings);
    if (kindName == "rope") {
        readRopeObject(object, path, budget, warnings, result);
    } else if (kindName == "cloth") {
        readClothObject(object, path, sceneFile, budget, result);
    } else {
        result.shape = readFixture(object, path, kindName);
        if (!object.contains("color")) {
            result.color = "#9a9a9a"; // fixtures are grey unless the file says otherwise
        }
    }
    return result;
}

/// The objects of the scene or of one step: each read, ids unique within the list.
std::vector<SceneObject> readObjects(const Json& objects, const std::string& path,
                                     const std::filesystem::path& sceneFile, int version,
                                     ElementBudget& budget, std::vector<std::string>& warnings) {
    std::vector<SceneObject> result;
    std::set<std::string> ids;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const std::string here = index(path, i);
        SceneObject object = readObject(objects[i], here, sceneFile, i, version, budget, warnings);
        if (!ids.insert(object.id).second) {
            fail(member(here, "id"), "duplicate id \"" + object.id + "\"");
        }
        result.push_back(std::move(object));
    }
    return result;
}

/// Line and column (from 1) of a byte offset, for syntax errors.
std::string lineColumn(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// The arrays of exactly three numbers in a JSON text (outside strings), in one pass: what the scene's
/// points, vertices and faces are.
std::size_t countNumberTriples(std::string_view text) {
    struct Open {
        int children = 0;
        bool allNumbers = true;
        bool empty = true;
    };
    std::vector<Open> stack;
    std::size_t triples = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                inString = false;
            }
            continue;
        }
        switch (c) {
        case '"':
            inString = true;
            if (!stack.empty()) {
                stack.back().allNumbers = false;
                stack.back().empty = false;
            }
            break;
        case '[':
        case '{':
            if (!stack.empty()) {
                stack.back().allNumbers = false;
                stack.back().empty = false;
            }
            stack.push_back({0, c == '[', true});
            break;
        case ']':
        case '}':
            if (!stack.empty()) {
                const Open open = stack.back();
                stack.pop_back();
                if (c == ']' && open.allNumbers && !open.empty && open.children + 1 == 3) {
                    ++triples;
                }
            }
            break;
        case ',':
            if (!stack.empty()) {
                ++stack.back().children;
            }
            break;
        default:
            if (!stack.empty() && c != ' ' && c != '\n' && c != '\r' && c != '\t') {
                stack.back().empty = false;
            }
            break;
        }
    }
    return triples;
}

struct TooDeep {
    std::size_t offset;
};

/// The JSON of a scene file, nested no deeper than `maxDepth` (refused while parsing, before anything deep
/// is built); nullopt with `problem` set when it is not valid JSON, a syntax error named by line and column.
std::optional<Json> parseJson(std::string_view text, int maxDepth, std::string& problem) {
    try {
        int deepest = 0;
        return Json::parse(text.begin(), text.end(), [&](int depth, Json::parse_event_t, Json&) {
            deepest = std::max(deepest, depth);
            if (depth > maxDepth) {
                throw TooDeep{0};
            }
            return true;
        });
    } catch (const TooDeep&) {
        problem = "the JSON is nested deeper than " + std::to_string(maxDepth) + " levels";
    } catch (const Json::parse_error& e) {
        const bool atEnd = e.byte >= text.size();
        std::string what = e.what();
        // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error
        // ...".
        if (const auto colon = what.find(": ", what.find("parse error")); colon != std::string::npos) {
            what = what.substr(colon + 2);
        }
        problem = atEnd
                      ? "not valid JSON: the file ends too early (truncated?) at " + lineColumn(text, e.byte)
                      : "not valid JSON at " + lineColumn(text, e.byte > 0 ? e.byte - 1 : 0) + ": " + what;
    } catch (const Json::exception& e) {
        problem = std::string("not valid JSON: ") + e.what();
    }
    return std::nullopt;
}

/// The top's "format" and "version": an Overunder scene of a version this reads.
int formatVersion(const Json& root) {
    if (!root.is_object()) {
        fail("", "expected a JSON object at the top, got " + typeName(root));
    }
    const auto format = root.find("format");
    if (format == root.end()) {
        fail("", "missing \"format\": this is not an Overunder scene");
    }
    if (*format != "overunder-scene") {
        fail("format",
             "expected \"overunder-scene\", got " + format->dump() + ": this is not an Overunder scene");
    }
    const auto version = root.find("version");
    if (version == root.end()) {
        fail("", "missing \"version\"");
    }
    if (!version->is_number_integer() || version->get<std::int64_t>() < 1) {
        fail("version", "expected a positive integer, got " + version->dump());
    }
    if (version->get<std::int64_t>() > sceneFormatVersion) {
        fail("version", "the file has format version " + version->dump() +
                            ", newer than this Overunder reads (" + std::to_string(sceneFormatVersion) +
                            "); please update Overunder");
    }
    return int(version->get<std::int64_t>());
}

/// The optional "steps": each a caption and the objects as they lie at that step.
std::vector<TyingStep> readSteps(const Json& root, const std::filesystem::path& sceneFile, int version,
                                 ElementBudget& budget, std::vector<std::string>& warnings) {
    std::vector<TyingStep> result;
    const auto steps = root.find("steps");
    if (steps == root.end()) {
        return result;
    }
    if (!steps->is_array()) {
        fail("steps", "expected an array of steps, got " + typeName(*steps));
    }
    for (std::size_t i = 0; i < steps->size(); ++i) {
        const Json& step = (*steps)[i];
        const std::string path = index("steps", i);
        if (!step.is_object()) {
            fail(path, "expected a step {\"caption\", \"objects\"}, got " + typeName(step));
        }
        TyingStep parsed;
        if (const auto caption = step.find("caption"); caption != step.end()) {
            if (!caption->is_string()) {
                fail(member(path, "caption"), "expected a string, got " + typeName(*caption));
            }
            parsed.caption = caption->get<std::string>();
        }
        parsed.objects = readObjects(array(step, "objects", path), member(path, "objects"), sceneFile,
                                     version, budget, warnings);
        for (const auto& [key, value] : step.items()) {
            if (key != "caption" && key != "objects") {
                warnings.push_back(member(path, key) + ": unknown key, ignored");
            }
        }
        result.push_back(std::move(parsed));
    }
    return result;
}

} // namespace

SceneLoadResult parseScene(std::string_view text, const std::filesystem::path& file,
                           const SceneLoadOptions& options) {
    SceneLoadResult result;
    const std::string name = file.string();
    auto error = [&](const std::string& where, const std::string& what) {
        result.scene.reset();
        result.error = name + ": " + (where.empty() ? "" : where + ": ") + what;
        // What was gathered before the refusal names the file as well.
        for (std::string& w : result.warnings) {
            if (w.rfind(name + ": ", 0) != 0) {
                w = name + ": " + w;
            }
        }
        return std::move(result);
    };
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        return error("", "the file is empty");
    }

    // Too many elements, before anything is parsed: every point, vertex and face is an array of three
    // numbers, counted in one pass over the bytes, about a tenth of the parse (a 10,000,001-point scene took
    // 16 s and 1.6 GB to be refused after parsing).
    if (const std::size_t triples = countNumberTriples(text); triples > options.maxElements) {
        return error("", "the scene has more than " + std::to_string(options.maxElements) +
                             " elements (points, vertices, faces): it holds " + std::to_string(triples));
    }
    std::string problem;
    const std::optional<Json> root = parseJson(text, options.maxDepth, problem);
    if (!root) {
        return error("", problem);
    }

    try {
        const int fileVersion = formatVersion(*root);
        ElementBudget budget{0, options.maxElements};
        Scene scene;
        scene.objects =
            readObjects(array(*root, "objects", ""), "objects", file, fileVersion, budget, result.warnings);
        scene.steps = readSteps(*root, file, fileVersion, budget, result.warnings);
        for (const auto& [key, value] : root->items()) {
            if (key != "format" && key != "version" && key != "objects" && key != "steps") {
                result.warnings.push_back(key + ": unknown key, ignored");
            }
        }
        for (std::string& w : result.warnings) {
            w = name + ": " + w;
        }
        result.scene = std::move(scene);
    } catch (const FormatError& e) {
        return error(e.path, e.what);
    } catch (const std::exception& e) {
        return error("", e.what());
    }
    return result;
}

SceneLoadResult loadScene(const std::filesystem::path& file, const SceneLoadOptions& options) {
    SceneLoadResult result;
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) {
        result.error = file.string() + ": the file does not exist";
        return result;
    }
    if (std::filesystem::is_directory(status)) {
        result.error = file.string() + ": is a folder, not a scene file";
        return result;
    }
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec && size > options.maxFileBytes) {
        result.error = file.string() + ": the file is too large (" + std::to_string(size) + " bytes)";
        return result;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        result.error = file.string() + ": cannot open the file for reading";
        return result;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) {
        result.error = file.string() + ": cannot read the file";
        return result;
    }
    return parseScene(buffer.str(), file, options);
}

} // namespace ou

#include "io/MeshImport.h"

#include "io/SceneFormat.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>

namespace ou {

namespace {

/// A refusal: the message names the line (or the element) where the file goes wrong.
struct MeshError {
    std::string what;
};

[[noreturn]] void refuse(const std::string& what) {
    throw MeshError{what};
}

std::string lineText(std::size_t line) {
    return "line " + std::to_string(line);
}

/// The file's lines, one at a time, with their numbers.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}
    /// The next line (without its end), or nullopt at the end of the text.
    std::optional<std::string_view> next() {
        if (at_ >= text_.size()) {
            return std::nullopt;
        }
        const std::size_t end = std::min(text_.find('\n', at_), text_.size());
        std::string_view line = text_.substr(at_, end - at_);
        at_ = end + 1;
        ++number_;
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        return line;
    }
    std::size_t number() const { return number_; }
    /// Where the next line starts (for the binary data after a PLY header).
    std::size_t offset() const { return std::min(at_, text_.size()); }

private:
    std::string_view text_;
    std::size_t at_ = 0;
    std::size_t number_ = 0;
};

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) {
            ++i;
        }
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') {
            ++j;
        }
        if (j > i) {
            out.push_back(line.substr(i, j - i));
        }
        i = j;
    }
    return out;
}

std::optional<double> number(std::string_view token) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
        return std::nullopt;
    }
    return value;
}

std::optional<long long> whole(std::string_view token) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
        return std::nullopt;
    }
    return value;
}

/// The checks every vertex gets, inline or from a file: finite, within the scene's span.
Vec3 checkedVertex(double x, double y, double z, const std::string& where) {
    const Vec3 p(x, y, z);
    if (!p.allFinite()) {
        refuse(where + ": a vertex coordinate is not a finite number");
    }
    if (p.cwiseAbs().maxCoeff() > maxSceneCoordinate) {
        refuse(where + ": a vertex lies beyond the " + std::to_string(int(maxSceneCoordinate)) +
               " scene units a scene may span");
    }
    return p;
}

/// A polygon as triangles (a fan from its first corner), its indices checked.
void addPolygon(ImportedMesh& mesh, const std::vector<long long>& corners, std::size_t vertexCount,
                const std::string& where) {
    if (corners.size() < 3) {
        refuse(where + ": a face needs at least 3 vertices, this one has " + std::to_string(corners.size()));
    }
    for (const long long c : corners) {
        if (c < 0 || static_cast<std::size_t>(c) >= vertexCount) {
            refuse(where + ": vertex index " + std::to_string(c) + " is out of range (the file has " +
                   std::to_string(vertexCount) + " vertices)");
        }
    }
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        mesh.faces.push_back({int(corners[0]), int(corners[k]), int(corners[k + 1])});
    }
}

void checkCount(long long count, std::size_t limit, const std::string& what) {
    if (count < 0) {
        refuse(what + " cannot be negative (" + std::to_string(count) + ")");
    }
    if (static_cast<unsigned long long>(count) > limit) {
        refuse(what + " (" + std::to_string(count) + ") is more than the " + std::to_string(limit) +
               " elements a scene may have");
    }
}

// --- OBJ
// ----------------------------------------------------------------------------------------------------

ImportedMesh readObj(std::string_view text, std::size_t limit) {
    ImportedMesh mesh;
    Lines lines(text);
    while (const auto line = lines.next()) {
        const auto t = tokens(*line);
        if (t.empty() || t[0].front() == '#') {
            continue;
        }
        const std::string where = lineText(lines.number());
        if (t[0] == "v") {
            // x y z and an optional weight or colour, which are not geometry.
            if (t.size() < 4) {
                refuse(where + ": a vertex needs three coordinates");
            }
            const auto x = number(t[1]), y = number(t[2]), z = number(t[3]);
            if (!x || !y || !z) {
                refuse(where + ": '" + std::string(*line) + "' is not a vertex of three numbers");
            }
            mesh.vertices.push_back(checkedVertex(*x, *y, *z, where));
            if (mesh.vertices.size() + mesh.faces.size() > limit) {
                checkCount(static_cast<long long>(mesh.vertices.size() + mesh.faces.size()), limit,
                           "the mesh");
            }
        } else if (t[0] == "f") {
            std::vector<long long> corners;
            for (std::size_t k = 1; k < t.size(); ++k) {
                // "i", "i/t", "i//n" or "i/t/n": the vertex index is before the first slash; negative
                // indices count back from the last vertex so far.
                const std::string_view first = t[k].substr(0, t[k].find('/'));
                const auto i = whole(first);
                if (!i || *i == 0) {
                    refuse(where + ": '" + std::string(t[k]) + "' is not a vertex index");
                }
                corners.push_back(*i > 0 ? *i - 1 : static_cast<long long>(mesh.vertices.size()) + *i);
            }
            addPolygon(mesh, corners, mesh.vertices.size(), where);
            if (mesh.vertices.size() + mesh.faces.size() > limit) {
                checkCount(static_cast<long long>(mesh.vertices.size() + mesh.faces.size()), limit,
                           "the mesh");
            }
        }
        // Normals, texture coordinates, groups and materials are not the cloth's geometry.
    }
    return mesh;
}

// --- OFF
// ----------------------------------------------------------------------------------------------------

ImportedMesh readOff(std::string_view text, std::size_t limit) {
    ImportedMesh mesh;
    Lines lines(text);
    // The lines that are not comments or blank, split into tokens.
    auto nextTokens = [&]() -> std::optional<std::vector<std::string_view>> {
        while (const auto line = lines.next()) {
            auto t = tokens(line->substr(0, line->find('#')));
            if (!t.empty()) {
                return t;
            }
        }
        return std::nullopt;
    };
    auto header = nextTokens();
    if (!header || ((*header)[0] != "OFF" && (*header)[0] != "COFF" && (*header)[0] != "NOFF" &&
                    (*header)[0] != "CNOFF")) {
        refuse("line 1: an OFF file starts with \"OFF\"");
    }
    std::vector<std::string_view> counts(header->begin() + 1, header->end());
    if (counts.empty()) {
        auto t = nextTokens();
        if (!t) {
            refuse("the file ends before the counts of vertices and faces");
        }
        counts = *t;
    }
    const std::string countsLine = lineText(lines.number());
    if (counts.size() < 2) {
        refuse(countsLine + ": expected the numbers of vertices and faces");
    }
    const auto nv = whole(counts[0]), nf = whole(counts[1]);
    if (!nv || !nf) {
        refuse(countsLine + ": the numbers of vertices and faces must be whole numbers");
    }
    checkCount(*nv, limit, countsLine + ": the number of vertices");
    checkCount(*nf, limit, countsLine + ": the number of faces");
    checkCount(*nv + *nf, limit, countsLine + ": the vertices and faces together");
    mesh.vertices.reserve(std::size_t(*nv));
    for (long long i = 0; i < *nv; ++i) {
        const auto t = nextTokens();
        if (!t) {
            refuse("the file ends after " + std::to_string(i) + " of its " + std::to_string(*nv) +
                   " vertices");
        }
        const std::string where = lineText(lines.number());
        const auto x = t->size() >= 3 ? number((*t)[0]) : std::nullopt;
        const auto y = t->size() >= 3 ? number((*t)[1]) : std::nullopt;
        const auto z = t->size() >= 3 ? number((*t)[2]) : std::nullopt;
        if (!x || !y || !z) {
            refuse(where + ": a vertex needs three numbers");
        }
        mesh.vertices.push_back(checkedVertex(*x, *y, *z, where));
    }
    for (long long i = 0; i < *nf; ++i) {
        const auto t = nextTokens();
        if (!t) {
            refuse("the file ends after " + std::to_string(i) + " of its " + std::to_string(*nf) + " faces");
        }
        const std::string where = lineText(lines.number());
        const auto n = whole((*t)[0]);
        if (!n || *n < 3 || *n > 1000 || static_cast<std::size_t>(*n) + 1 > t->size()) {
            refuse(where + ": a face is its number of vertices (3 to 1000) and as many indices");
        }
        std::vector<long long> corners;
        for (long long k = 1; k <= *n; ++k) {
            const auto c = whole((*t)[std::size_t(k)]);
            if (!c) {
                refuse(where + ": '" + std::string((*t)[std::size_t(k)]) + "' is not a vertex index");
            }
            corners.push_back(*c);
        }
        addPolygon(mesh, corners, mesh.vertices.size(), where);
    }
    return mesh;
}

// --- PLY
// ----------------------------------------------------------------------------------------------------

enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

std::optional<PlyType> plyType(std::string_view name) {
    static const std::array<std::pair<std::string_view, PlyType>, 16> names = {{
        {"char", PlyType::Int8},
        {"int8", PlyType::Int8},
        {"uchar", PlyType::Uint8},
        {"uint8", PlyType::Uint8},
        {"short", PlyType::Int16},
        {"int16", PlyType::Int16},
        {"ushort", PlyType::Uint16},
        {"uint16", PlyType::Uint16},
        {"int", PlyType::Int32},
        {"int32", PlyType::Int32},
        {"uint", PlyType::Uint32},
        {"uint32", PlyType::Uint32},
        {"float", PlyType::Float32},
        {"float32", PlyType::Float32},
        {"double", PlyType::Float64},
        {"float64", PlyType::Float64},
    }};
    for (const auto& [n, t] : names) {
        if (n == name) {
            return t;
        }
    }
    return std::nullopt;
}

std::size_t plySize(PlyType t) {
    switch (t) {
    case PlyType::Int8:
    case PlyType::Uint8:
        return 1;
    case PlyType::Int16:
    case PlyType::Uint16:
        return 2;
    case PlyType::Int32:
    case PlyType::Uint32:
    case PlyType::Float32:
        return 4;
    case PlyType::Float64:
        return 8;
    }
    return 1;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool list = false;
    PlyType countType = PlyType::Uint8;
};

struct PlyElement {
    std::string name;
    long long count = 0;
    std::vector<PlyProperty> properties;
};

/// The values of the data section, ASCII or binary, one at a time.
class PlyValues {
public:
    PlyValues(std::string_view data, bool ascii, bool bigEndian)
        : data_(data), ascii_(ascii), big_(bigEndian) {}

    /// The next value of this type, or nullopt at the end of the data.
    std::optional<double> next(PlyType type) {
        if (ascii_) {
            while (at_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[at_]))) {
                ++at_;
            }
            std::size_t end = at_;
            while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) {
                ++end;
            }
            if (end == at_) {
                return std::nullopt;
            }
            const auto v = number(data_.substr(at_, end - at_));
            at_ = end;
            if (!v) {
                refuse("a value of the data is not a number");
            }
            return v;
        }
        const std::size_t size = plySize(type);
        if (at_ + size > data_.size()) {
            return std::nullopt;
        }
        std::array<unsigned char, 8> bytes{};
        std::memcpy(bytes.data(), data_.data() + at_, size);
        at_ += size;
        if (big_ != (std::endian::native == std::endian::big)) {
            std::reverse(bytes.begin(), bytes.begin() + std::ptrdiff_t(size));
        }
        switch (type) {
        case PlyType::Int8:
            return double(std::bit_cast<std::int8_t>(bytes[0]));
        case PlyType::Uint8:
            return double(bytes[0]);
        case PlyType::Int16:
            return double(as<std::int16_t>(bytes));
        case PlyType::Uint16:
            return double(as<std::uint16_t>(bytes));
        case PlyType::Int32:
            return double(as<std::int32_t>(bytes));
        case PlyType::Uint32:
            return double(as<std::uint32_t>(bytes));
        case PlyType::Float32:
            return double(as<float>(bytes));
        case PlyType::Float64:
            return as<double>(bytes);
        }
        return std::nullopt;
    }

private:
    template <typename T>
    static T as(const std::array<unsigned char, 8>& bytes) {
        T value;
        std::memcpy(&value, bytes.data(), sizeof(T));
        return value;
    }

    std::string_view data_;
    std::size_t at_ = 0;
    bool ascii_;
    bool big_;
};

/// What a PLY header says: how the data is written and the elements in it.
struct PlyHeader {
    bool ascii = false;
    bool bigEndian = false;
    std::vector<PlyElement> elements;
};

/// A header's "property TYPE NAME" or "property list COUNTTYPE ITEMTYPE NAME" line, split into tokens.
PlyProperty plyProperty(const std::vector<std::string_view>& t, const std::string& where) {
    if (t.size() == 5 && t[1] == "list") {
        const auto count = plyType(t[2]), item = plyType(t[3]);
        if (!count || !item || *count == PlyType::Float32 || *count == PlyType::Float64) {
            refuse(where + ": a list property is \"property list COUNTTYPE ITEMTYPE NAME\"");
        }
        return {std::string(t[4]), *item, true, *count};
    }
    if (t.size() == 3) {
        const auto type = plyType(t[1]);
        if (!type) {
            refuse(where + ": unknown property type '" + std::string(t[1]) + "'");
        }
        return {std::string(t[2]), *type, false, PlyType::Uint8};
    }
    refuse(where + ": a property is \"property TYPE NAME\" or \"property list ...\"");
}

/// The header from "ply" to "end_header", its element counts checked against the limit.
PlyHeader readPlyHeader(Lines& lines, std::size_t limit) {
    const auto magic = lines.next();
    if (!magic || *magic != "ply") {
        refuse("line 1: a PLY file starts with \"ply\"");
    }
    PlyHeader header;
    bool formatSeen = false;
    bool ended = false;
    while (const auto line = lines.next()) {
        const auto t = tokens(*line);
        const std::string where = lineText(lines.number());
        if (t.empty() || t[0] == "comment" || t[0] == "obj_info") {
            continue;
        }
        if (t[0] == "end_header") {
            ended = true;
            break;
        }
        if (t[0] == "format") {
            if (t.size() < 3 ||
                (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian")) {
                refuse(where + ": the format is ascii, binary_little_endian or binary_big_endian");
            }
            header.ascii = t[1] == "ascii";
            header.bigEndian = t[1] == "binary_big_endian";
            formatSeen = true;
        } else if (t[0] == "element") {
            const auto count = t.size() == 3 ? whole(t[2]) : std::nullopt;
            if (!count) {
                refuse(where + ": an element is \"element NAME COUNT\"");
            }
            checkCount(*count, limit, where + ": the number of " + std::string(t[1]));
            header.elements.push_back({std::string(t[1]), *count, {}});
        } else if (t[0] == "property") {
            if (header.elements.empty()) {
                refuse(where + ": a property before any element");
            }
            header.elements.back().properties.push_back(plyProperty(t, where));
        } else {
            refuse(where + ": '" + std::string(t[0]) + "' has no place in a PLY header");
        }
    }
    if (!ended) {
        refuse("the header has no end_header (the file is cut short?)");
    }
    if (!formatSeen) {
        refuse("the header has no format line");
    }
    long long total = 0;
    for (const PlyElement& e : header.elements) {
        total += e.count;
    }
    checkCount(total, limit, "the elements together");
    return header;
}

/// Which of an element's properties the mesh takes: a vertex's x, y and z, a face's vertex index list
/// (-1 where there is none).
struct PlyColumns {
    std::array<int, 3> xyz = {-1, -1, -1};
    int indices = -1;
};

PlyColumns plyColumns(const PlyElement& e) {
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    PlyColumns columns;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const std::string& n = e.properties[k].name;
        if (isVertex && !e.properties[k].list && (n == "x" || n == "y" || n == "z")) {
            columns.xyz[std::size_t(n[0] - 'x')] = int(k);
        }
        if (isFace && e.properties[k].list && (n == "vertex_indices" || n == "vertex_index")) {
            columns.indices = int(k);
        }
    }
    if (isVertex && (columns.xyz[0] < 0 || columns.xyz[1] < 0 || columns.xyz[2] < 0)) {
        refuse("the vertex element has no x, y and z");
    }
    if (isFace && columns.indices < 0) {
        refuse("the face element has no vertex_indices list");
    }
    return columns;
}

/// One vertex or face of the data: its point (for a vertex) and its corners (for a face).
struct PlyItem {
    std::array<double, 3> point{};
    std::vector<long long> corners;
};

/// The next item of element `e` from the data; `where` names it ("vertex 12").
PlyItem readPlyItem(const PlyElement& e, const std::string& where, const PlyColumns& columns,
                    PlyValues& values) {
    PlyItem item;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        const auto endOfData = [&] {
            refuse("the data ends inside " + where + " of " + std::to_string(e.count));
        };
        if (prop.list) {
            const auto n = values.next(prop.countType);
            if (!n) {
                endOfData();
            }
            if (!(*n >= 0 && *n <= 1000) || *n != std::floor(*n)) {
                refuse(where + ": a list of " + std::to_string(*n) + " items (at most 1000)");
            }
            for (int c = 0; c < int(*n); ++c) {
                const auto v = values.next(prop.type);
                if (!v) {
                    endOfData();
                }
                if (int(k) == columns.indices) {
                    if (*v != std::floor(*v)) {
                        refuse(where + ": a vertex index is not a whole number");
                    }
                    item.corners.push_back(static_cast<long long>(std::clamp(*v, -1.0, 1e18)));
                }
            }
        } else {
            const auto v = values.next(prop.type);
            if (!v) {
                endOfData();
            }
            for (int a = 0; a < 3; ++a) {
                if (int(k) == columns.xyz[std::size_t(a)]) {
                    item.point[std::size_t(a)] = *v;
                }
            }
        }
    }
    return item;
}

ImportedMesh readPly(std::string_view text, std::size_t limit) {
    Lines lines(text);
    const PlyHeader header = readPlyHeader(lines, limit);
    ImportedMesh mesh;
    PlyValues values(text.substr(lines.offset()), header.ascii, header.bigEndian);
    bool sawVertices = false;
    for (const PlyElement& e : header.elements) {
        const bool isVertex = e.name == "vertex", isFace = e.name == "face";
        const PlyColumns columns = plyColumns(e);
        if (isFace && !sawVertices) {
            refuse("the faces come before the vertices");
        }
        sawVertices = sawVertices || isVertex;
        for (long long i = 0; i < e.count; ++i) {
            const std::string where = e.name + " " + std::to_string(i);
            const PlyItem item = readPlyItem(e, where, columns, values);
            if (isVertex) {
                mesh.vertices.push_back(checkedVertex(item.point[0], item.point[1], item.point[2], where));
            } else if (isFace) {
                addPolygon(mesh, item.corners, mesh.vertices.size(), where);
            }
        }
    }
    return mesh;
}

} // namespace

ImportedMesh importMesh(const std::filesystem::path& file, std::size_t maxElements) {
    ImportedMesh result;
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".obj" && ext != ".ply" && ext != ".off") {
        result.error = "unsupported mesh format '" + ext + "' (use .obj, .ply or .off)";
        return result;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        result.error = "mesh file not found";
        return result;
    }
    // No element of a mesh file takes less than 6 bytes; a file that could hold more than the limit is
    // refused before it is read.
    const auto size = std::filesystem::file_size(file, ec);
    if (ec || size > 64 * static_cast<std::uintmax_t>(maxElements) + 4096) {
        result.error = "the mesh file is too large for the " + std::to_string(maxElements) +
                       " elements a scene may have";
        return result;
    }
    std::ifstream in(file, std::ios::binary);
    std::string text(std::size_t(size), '\0');
    if (!in.read(text.data(), std::streamsize(size))) {
        result.error = "cannot read the mesh file";
        return result;
    }
    return importMeshText(text, ext.substr(1), maxElements);
}

ImportedMesh importMeshText(std::string_view text, const std::string& format, std::size_t maxElements) {
    ImportedMesh result;
    if (format != "obj" && format != "off" && format != "ply") {
        result.error = "unsupported mesh format '" + format + "' (use obj, ply or off)";
        return result;
    }
    try {
        ImportedMesh mesh = format == "obj"   ? readObj(text, maxElements)
                            : format == "off" ? readOff(text, maxElements)
                                              : readPly(text, maxElements);
        if (mesh.faces.empty()) {
            result.error = "the mesh file has no faces";
            return result;
        }
        return mesh;
    } catch (const MeshError& e) {
        result.error = e.what;
    } catch (const std::bad_alloc&) {
        result.error = "the mesh file is too large to read";
    }
    return result;
}

} // namespace ou

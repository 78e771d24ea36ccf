#include "io/MeshImport.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cctype>
#include <system_error>

namespace ou {

namespace {
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
}

ImportedMesh importMesh(const std::filesystem::path& file) {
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
    TriMesh mesh;
    try {
        OpenMesh::IO::Options options;
        if (!OpenMesh::IO::read_mesh(mesh, file.string(), options)) {
            result.error = "cannot read the mesh file (not a valid " + ext.substr(1) + " file)";
            return result;
        }
    } catch (const std::exception& e) {
        result.error = std::string("cannot read the mesh file: ") + e.what();
        return result;
    }
    result.vertices.reserve(mesh.n_vertices());
    for (const auto vh : mesh.vertices()) {
        const auto p = mesh.point(vh);
        result.vertices.emplace_back(p[0], p[1], p[2]);
    }
    result.faces.reserve(mesh.n_faces());
    for (const auto fh : mesh.faces()) {
        Face face{};
        int k = 0;
        for (const auto vh : mesh.fv_range(fh)) {
            if (k < 3) {
                face[k] = vh.idx();
            }
            ++k;
        }
        if (k == 3) {
            result.faces.push_back(face);
        }
    }
    if (result.faces.empty()) {
        result.error = "the mesh file has no faces";
    }
    return result;
}

} // namespace ou

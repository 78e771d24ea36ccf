#pragma once

// Triangle meshes from OBJ, PLY and OFF files, read with OpenMesh.

#include "model/Scene.h"

#include <filesystem>
#include <string>

namespace ou {

struct ImportedMesh {
    std::vector<Vec3> vertices;
    std::vector<Face> faces;
    /// Empty on success.
    std::string error;
};

/// Read a mesh file (polygons are triangulated). Never throws.
ImportedMesh importMesh(const std::filesystem::path& file);

} // namespace ou

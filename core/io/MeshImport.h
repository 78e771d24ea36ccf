#pragma once

// Triangle meshes from OBJ, OFF and PLY (ASCII and binary) files, read by the project's own readers so that a
// mesh file gets the checks inline vertices and faces get (finite coordinates within the scene's span,
// indices in range, the element limit counted before anything is made) and a message that says where it
// goes wrong, and so that no file can make the reader loop (OpenMesh's did, on a negative OFF vertex count
// and on a PLY cut short inside its header).

#include "model/Scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace ou {

struct ImportedMesh {
    std::vector<Vec3> vertices;
    std::vector<Face> faces;
    /// Empty on success.
    std::string error;
};

/// Read a mesh file (polygons are triangulated as fans). `maxElements`: the most vertices and faces it may
/// hold. Never throws.
ImportedMesh importMesh(const std::filesystem::path& file, std::size_t maxElements = 10'000'000);

/// The same for a mesh file's contents: `format` is "obj", "off" or "ply".
ImportedMesh importMeshText(std::string_view text, const std::string& format,
                            std::size_t maxElements = 10'000'000);

} // namespace ou

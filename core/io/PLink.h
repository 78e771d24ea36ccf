#pragma once

// PLink's link projections (SnapPy's link editor, `.lnk`, "% Link Projection"): read into ropes lying on the
// ground over and under as the projection says, and written from the ropes' top view.
//
// The format as PLink writes it: the header line; the number of components, then for each the indices of its
// first and last vertex (the same for a closed component); the number of vertices, then each as x y (screen
// pixels, y down); the number of edges, then each as the indices of its start and end vertex; the number of
// crossings, then each as the indices of its under and over edge; then the active vertex, or -1.

#include "model/Scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace ou::io {

struct LnkReadResult {
    /// Ropes of radius `radius`, one per component, drawn out until the projection's vertices and crossings
    /// have room for them, each strand 2 r higher where it passes over (settle them to bring them to rest).
    std::optional<Scene> scene;
    /// Empty on success; otherwise "<name>: what is wrong".
    std::string error;
};

/// Read a PLink projection. Never throws.
LnkReadResult readLnk(std::string_view text, const std::string& name, double radius = 0.5);
LnkReadResult loadLnk(const std::filesystem::path& file, double radius = 0.5);

/// The scene's ropes as a PLink projection: their top view, a vertex every few spheres, on a canvas about 500
/// pixels across, and each crossing with the lower strand's edge first.
std::string lnkText(const Scene& scene);

} // namespace ou::io

#pragma once

// Ropes from files other programs write: a PLink projection or 3D curves (KnotPlot, Ridgerunner, Geomview),
// read (io/PLink, io/Curves), settled on the ground and checked whole. overunder-cli new --lnk and --curve,
// and the app's File ▸ Open.

#include "model/Scene.h"
#include "physics/Simulator.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

namespace ou::io {

enum class RopeFileKind { Curves, PLink };

/// The kind a file's suffix names: .lnk a PLink projection, .xyz and .vect curves; nothing for others.
std::optional<RopeFileKind> ropeFileKindOf(const std::filesystem::path& file);

struct RopeImport {
    /// The ropes, settled and whole; none when not (see error).
    std::optional<Scene> scene;
    std::string error;
    /// The error is in the file itself (unreadable, malformed, more spheres than a scene may have), not in
    /// what the ropes did when settled (too slow, not whole).
    bool badFile = false;
    physics::SettleReport settle;
    std::size_t spheres = 0;
};

/// Read `file` as `kind` into ropes of `radius`, settle them (stopping at `deadline`) and check them whole.
RopeImport
importRopes(const std::filesystem::path& file, RopeFileKind kind, double radius = 0.5,
            std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

} // namespace ou::io

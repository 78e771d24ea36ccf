#pragma once

// The scene format (`.ovu`, JSON; version 1, and version 2 with fixed objects). See README.md "Scene format"
// for the schema.

#include "io/FileFormat.h"
#include "model/Scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ou {

struct SceneLoadOptions {
    /// Largest number of rope points, cloth vertices and cloth faces in one scene.
    std::size_t maxElements = 10'000'000;
    /// Deepest nesting of JSON arrays and objects accepted (a scene needs 5).
    int maxDepth = 64;
    /// Largest file accepted, in bytes.
    std::uintmax_t maxFileBytes = std::uintmax_t(1) << 30;
};

/// What loading produced: a scene, or one message naming the file, the JSON path and what is wrong.
struct SceneLoadResult {
    std::optional<Scene> scene;
    /// Empty on success. Otherwise "<file>: <json path>: <what is wrong>".
    std::string error;
    /// Things the loader changed and the user should know (resampled ropes, merged points, ignored keys).
    std::vector<std::string> warnings;

    bool ok() const { return scene.has_value(); }
};

/// No coordinate of a point or vertex may lie farther from the origin than this, in scene units: beyond it
/// the geometry means nothing (lengths and products overflow, spacings vanish in rounding). The loader
/// refuses such a file and saveScene never writes one.
constexpr double maxSceneCoordinate = 1e6;

/// The first coordinate of the scene's points that the loader would refuse (not finite, or beyond
/// maxSceneCoordinate), named by its JSON path ("objects[0].points[5][2]: ..."); empty when there is none.
/// What saveScene refuses to write, and what the Python module checks before each operation (points written
/// through a NumPy view reach no setter).
std::string coordinateProblem(const Scene& scene);

/// Why a cloth may not have `thickness` (it is not positive, or it is thicker than the cloth is wide: more
/// than the diagonal of its vertices' bounding box, where layers and contacts mean nothing and a settle runs
/// unbounded); empty when it may. Asked by the loader and by every setter of a cloth's thickness.
std::string clothThicknessProblem(const Cloth& cloth, double thickness);

/// A colour as the format writes it: "#rrggbb".
bool isSceneColor(const std::string& text);

/// Load a scene file. Never throws; never crashes on bad input.
SceneLoadResult loadScene(const std::filesystem::path& file, const SceneLoadOptions& options = {});

/// Parse scene text. `file` names the source in messages and is the base of relative mesh paths.
SceneLoadResult parseScene(std::string_view text, const std::filesystem::path& file,
                           const SceneLoadOptions& options = {});

/// The scene as format text (version 1, or 2 when it has fixed objects). Coordinates are written so that
/// parsing them gives the same bits.
std::string serializeScene(const Scene& scene);

/// Why `scene` may not be saved: a coordinate the loader refuses (coordinateProblem), or anything else that
/// would make the file unreadable, found by reading the text back as load() does (the points of an open rope
/// written through a view until they coincide). Empty when it may be; `text` then receives the format text.
std::string saveProblem(const Scene& scene, std::string* text = nullptr);

/// Write the scene through io::OutputFile (a temporary file, checked, then renamed), so a failed save never
/// damages the old file; a target that is not a regular file is refused. Returns an empty string on success,
/// otherwise the message (naming the file and the system's reason).
std::string saveScene(const Scene& scene, const std::filesystem::path& file);

/// The newest format version this reads; files with a newer version are refused. Version 2 adds the fixed
/// objects (posts, rods, rings); a scene without them is written as version 1.
inline constexpr int sceneFormatVersion = 2;

/// The scene format among the others (io::FileFormat): its name, file filter and suffix, and loadScene and
/// saveScene behind them, for whatever lists or writes formats by that interface.
class SceneFileFormat final : public io::FileFormat {
public:
    std::string name() const override { return "ovu"; }
    std::string fileFilter() const override { return "Overunder scenes (*.ovu)"; }
    std::string suffix() const override { return "ovu"; }
    /// saveScene: false with the reason in errorString(), the old file untouched.
    bool write(const Scene& scene, const std::filesystem::path& file) {
        error_ = saveScene(scene, file);
        return error_.empty();
    }
    /// loadScene.
    SceneLoadResult read(const std::filesystem::path& file, const SceneLoadOptions& options = {}) const {
        return loadScene(file, options);
    }
};

} // namespace ou

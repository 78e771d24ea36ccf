#include "io/RopeImport.h"

#include "check/SceneCheck.h"
#include "io/Curves.h"
#include "io/PLink.h"
#include "io/SceneFormat.h"
#include "io/Text.h"

namespace ou::io {

std::optional<RopeFileKind> ropeFileKindOf(const std::filesystem::path& file) {
    std::string suffix = file.extension().string();
    for (char& c : suffix) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    if (suffix == ".lnk") {
        return RopeFileKind::PLink;
    }
    if (suffix == ".xyz" || suffix == ".vect") {
        return RopeFileKind::Curves;
    }
    return std::nullopt;
}

RopeImport importRopes(const std::filesystem::path& file, RopeFileKind kind, double radius,
                       std::chrono::steady_clock::time_point deadline) {
    RopeImport result;
    Scene scene;
    if (kind == RopeFileKind::PLink) {
        LnkReadResult read = loadLnk(file, radius);
        if (!read.scene) {
            result.error = read.error;
            result.badFile = true;
            return result;
        }
        scene = std::move(*read.scene);
    } else {
        const CurvesReadResult read = loadCurves(file);
        if (!read.error.empty()) {
            result.error = read.error;
            result.badFile = true;
            return result;
        }
        scene = ropesFromCurves(read.curves, radius);
    }
    for (const SceneObject& o : scene.objects) {
        result.spheres += o.pointCount();
    }
    if (result.spheres > SceneLoadOptions{}.maxElements) {
        result.error = file.string() + ": the ropes would have " + std::to_string(result.spheres) +
                       " spheres of radius " + formatNumber(radius) +
                       ", more than a scene may have: a thicker radius";
        result.badFile = true;
        return result;
    }
    physics::SettleOptions settle;
    settle.deadline = deadline;
    result.settle = physics::settle(scene, settle);
    if (result.settle.timedOut) {
        result.error = file.string() + ": the settle took longer than the time limit";
        return result;
    }
    if (const check::CheckReport whole = check::checkScene(scene); !whole.whole()) {
        result.error = file.string() + ": the ropes do not come to rest physically whole (" +
                       whole.problems(scene).front() + ")";
        return result;
    }
    result.scene = std::move(scene);
    return result;
}

} // namespace ou::io

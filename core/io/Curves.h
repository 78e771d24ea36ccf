#pragma once

// 3D curves in and out: KnotPlot's plain text (x y z a line, a blank line between components) and Geomview's
// VECT (Ridgerunner's and Geomview's polylines), read into ropes and written from them. A curve made
// elsewhere has a scale of its own: it is drawn out until no two parts of it come closer than the rope's
// thickness allows, resampled at the rope's spacing, and laid above the ground for the settle to bring down.

#include "model/Scene.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ou::io {

struct Curve {
    std::vector<Vec3> points;
    bool closed = true;
};

struct CurvesReadResult {
    std::vector<Curve> curves;
    /// Empty on success; otherwise "<name>: line N: what is wrong".
    std::string error;
};

/// Read curves from text: VECT when its first word is VECT (or 4VECT is refused), else plain x y z lines
/// (commas or spaces between the numbers, # comments, a blank line between components; each component is a
/// closed curve, its last point dropped where it repeats the first). Never throws.
CurvesReadResult readCurves(std::string_view text, const std::string& name);
CurvesReadResult loadCurves(const std::filesystem::path& file);

/// The ropes of `curves`, radius `radius`: the curves scaled together (about the origin) so that no two parts
/// of one farther apart along it than the rope's thickness come closer than 2.4 radii (and no smaller than
/// they are), resampled at half a radius, centred on the origin and lifted to rest their lowest point on the
/// ground. Each rope is named "Curve 1", "Curve 2", ...
Scene ropesFromCurves(const std::vector<Curve>& curves, double radius);

/// The scene's ropes as plain x y z text (a component per rope, a blank line between, closed ropes written
/// once round) or as VECT (closed ropes as closed polylines, each rope its colour).
std::string xyzText(const Scene& scene);
std::string vectText(const Scene& scene);

} // namespace ou::io

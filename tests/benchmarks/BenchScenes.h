#pragma once

// Scenes shared by the benchmarks.

#include "model/Scene.h"

namespace ou::bench {

/// A rope of `spheres` spheres of radius 0.5 lying on the ground in a serpentine of rows of 100 spheres.
inline Scene serpentineRope(int spheres) {
    const double r = 0.5, spacing = 0.9 * r, rowGap = 2.5 * r;
    const int perRow = 100;
    Rope rope;
    rope.radius = r;
    for (int k = 0; k < spheres; ++k) {
        const int row = k / perRow, along = k % perRow;
        const double x = (row % 2 == 0 ? along : perRow - 1 - along) * spacing;
        // The turn at the end of each row is a half circle between this row and the next.
        rope.points.emplace_back(x, row * rowGap + (along == perRow - 1 ? 0.5 * rowGap : 0.0), r);
    }
    SceneObject o;
    o.id = "rope";
    o.name = "rope";
    o.color = "#cc3333";
    o.shape = std::move(rope);
    Scene scene;
    scene.objects.push_back(std::move(o));
    return scene;
}

} // namespace ou::bench

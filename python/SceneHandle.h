#pragma once

// What a Python Scene and the objects taken from it share: the scene, a lock for the operations that run
// without the GIL, and the point buffers NumPy views look into.
//
// A rope's points (a cloth's vertices) are handed to Python as NumPy arrays viewing the scene's own buffer,
// so that writing into the array moves the rope. A buffer therefore never goes away while a view may still
// look at it: operations run on a copy of the scene and are then taken back into the same buffers where an
// object keeps its number of points; a buffer that a view has seen and that must be replaced (a new number
// of points, an object removed) is kept aside, alive, until the scene itself is freed.

#include "model/Scene.h"

#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace ou::python {

struct SceneHandle {
    Scene scene;
    /// Held by an operation on the scene (with the GIL released) and by every access to it.
    std::mutex mutex;
    /// Data pointers of the point buffers handed to NumPy.
    std::set<const void*> viewed;
    /// Viewed buffers that the scene no longer uses.
    std::vector<std::vector<Vec3>> retired;

    /// Replace `points` by `replacement`, keeping the old buffer alive if a view has seen it. Where the
    /// number of points is the same, the values are copied into the old buffer instead (views follow).
    void replacePoints(std::vector<Vec3>& points, std::vector<Vec3> replacement);
    /// Take `result` (the scene after an operation on a copy) as the scene, through replacePoints for each
    /// object's points at the same position with the same id and kind; other objects' viewed buffers are
    /// kept aside.
    void adopt(Scene result);
    /// Keep aside the viewed buffers of these objects (about to be removed).
    void retire(std::vector<SceneObject>& objects);
};

using SceneRef = std::shared_ptr<SceneHandle>;

} // namespace ou::python

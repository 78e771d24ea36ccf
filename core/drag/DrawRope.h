#pragma once

// After a rope is laid along a stroke (model/RopeSketch): the settle that makes it rest on what it crosses,
// and the check that it is whole, for the app's Draw rope tool and overunder-cli draw alike.

#include "model/Scene.h"
#include "physics/Simulator.h"

#include <string>
#include <vector>

namespace ou::drag {

struct DrawnRopeSettle {
    physics::SettleReport settle;
    /// What is wrong with the settled scene, one sentence each; empty when it is whole, or when the scene
    /// before the rope was drawn was not whole itself (a drawing does not answer for it).
    std::vector<std::string> problems;
    /// The same, in a user's words (check::Wording::Plain), for the app's status bar.
    std::vector<std::string> problemsInWords;
};

/// Settle `laid` (the scene with the new rope, as layRope made it) and check it: the objects that were there
/// rest (and their stretch is measured) as in `before`, the scene before the rope was drawn; the new rope as
/// laid. The rest of the check is as for any operation.
/// The settle stops when the clock passes `deadline` (settle.timedOut).
DrawnRopeSettle settleDrawnRope(
    Scene& laid, const Scene& before,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

} // namespace ou::drag

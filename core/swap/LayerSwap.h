#pragma once

// The layer swap (paper sections 3.1 and 4.1): at a clicked point, the layer second from the top ends up
// above the top one, with the least change elsewhere; depths follow by least squares (section 4.1.3) and the
// simulation settles the result. The scene is changed only when the result checks out.

#include "check/SceneCheck.h"
#include "layers/ApparentLayers.h"
#include "model/Scene.h"
#include "physics/Simulator.h"
#include "swap/LayerProblem.h"
#include "swap/Search.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace ou::swap {

enum class Solver {
    Exact,      ///< the minimum-change repair search (default)
    Exhaustive, ///< the paper's enumeration, for comparison
};

struct SwapOptions {
    Solver solver = Solver::Exact;
    /// 0 for the best result; k for the k-th next best (nondecreasing score), wrapping around after the last,
    /// which is what repeated clicks at one point cycle through.
    int alternative = 0;
    /// Also count all valid combinations (the paper's Table 1).
    bool countCombinations = false;
    /// Limit for the count, in seconds (at most timeLimitSeconds); beyond it the count is -1.
    double countTimeLimitSeconds = 2.0;
    /// Limit for the search, in seconds; beyond it the swap stops and changes nothing.
    double timeLimitSeconds = 2.0;
    /// The whole swap (search and settle) stops when the clock passes this, and changes nothing.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    /// When set and it becomes true, the search stops and nothing changes (the app's Cancel button).
    const std::atomic<bool>* cancel = nullptr;
    /// Let the simulation settle the result.
    bool settle = true;
    /// Called with the layers at their new depths, before the settle (on the thread the swap runs on), so
    /// that a view can show them at once while the settle runs; not called when the search finds nothing.
    std::function<void(const Scene&)> onDepths;
    /// Called after each step of the settle with the scene as it stands (physics::SettleOptions::onStep).
    std::function<void(const Scene&)> onSettleStep;
    layers::LayerOptions layerOptions;
    /// How a result that is not physically whole is told in the message: with its figures (the CLI) or in a
    /// user's words (the app).
    check::Wording wording = check::Wording::Figures;
};

struct SwapTiming {
    double planarMapMs = 0.0; ///< apparent layers of the scene before the swap
    double searchMs = 0.0;
    double depthMs = 0.0; ///< least squares and the new vertex and sphere depths
    double settleMs = 0.0;
};

struct SwapResult {
    /// True when the scene was changed.
    bool ok = false;
    /// Why not, in words for the user (empty when the swap was done).
    std::string message;
    double score = 0.0;
    int flippedPairs = 0;
    /// Regions and layers of the list-graph component searched.
    int regions = 0;
    int layers = 0;
    /// With `countCombinations`: the number of valid combinations, -1 if the count hit the time limit.
    std::int64_t validCombinations = -1;
    /// The orders found, per region of the problem (original layer numbers, top first).
    LayerOrders orders;
    bool settled = false;
    /// The settle that followed (steps, whether it came to rest).
    physics::SettleReport settle;
    SwapTiming timing;
};

/// Swap at ground-plane point `at`. Refuses (ok = false, scene unchanged) where fewer than two layers lie,
/// when the search hits its time limit, or when the result fails its check (the request holds and no two
/// layers interpenetrate, in the recomputed layers). Never throws on bad input.
SwapResult layerSwap(Scene& scene, const Vec2& at, const SwapOptions& options = {});

/// Section 4.1.3: depths of the layers of the problem's regions for the new orders, by least squares:
/// consecutive layers a thickness apart, continuing layers at one depth, each layer weakly held at its old
/// depth; then lifted so that nothing is below the ground. Indexed like the problem's regions and their
/// layers (original numbers).
std::vector<std::vector<double>> solveLayerDepths(const Scene& scene, const layers::ApparentLayers& apparent,
                                                  const LayerProblem& problem, const LayerOrders& orders);

/// Move the spheres and cloth vertices of the problem's layers to the new depths: a sphere or vertex takes
/// the average depth of the layers it belongs to; rope spheres next to moved ones blend in over a few
/// spheres.
void applyLayerDepths(Scene& scene, const layers::ApparentLayers& apparent, const LayerProblem& problem,
                      const std::vector<std::vector<double>>& depths);

} // namespace ou::swap

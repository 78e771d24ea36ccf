#pragma once

// The combinatorial problem behind a layer swap (paper section 4.1.2; DESIGN.md "Validity of a layer order"):
// the regions of the list graph connected to the clicked one, their layers, and the constraints between them.
// Layers are numbered in their original order in each region, 0 on top.

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace ou::layers {
class ApparentLayers;
}

namespace ou::swap {

struct LayerProblem {
    struct Region {
        /// The region id in the ApparentLayers this came from (-1 for a made-up problem).
        int source = -1;
        /// Area, in square scene units: the weight of each reversed pair in the score.
        double area = 1.0;
        /// Number of layers (>= 2).
        int layers = 0;
    };
    /// One boundary edge between two regions of the problem: layer `first` of region a continues as layer
    /// `second` of region b (type I).
    struct Boundary {
        int a = -1;
        int b = -1;
        std::vector<std::pair<int, int>> continuing;
    };
    /// One boundary edge of a region where layers fold (type II): the pairs of layers joined by a fold there
    /// and the layers that continue across it. Layers that end at the edge are free.
    struct FoldLine {
        int region = -1;
        std::vector<std::pair<int, int>> folds;
        std::vector<int> continuing;
    };

    std::vector<Region> regions;
    std::vector<Boundary> boundaries;
    std::vector<FoldLine> foldLines;
    /// The clicked region: there, layer 1 must end up above layer 0.
    int clicked = 0;
    /// Folds at one line keep how they lie: nested ones their nesting, disjoint ones apart (DESIGN.md). Off,
    /// only the flat-folding rule holds (nested or disjoint, either way): for saying why a click has no
    /// result.
    bool foldsKeepHowTheyLie = true;
    /// Constraints the original configuration itself violated (inconsistent input), dropped.
    int droppedConstraints = 0;
};

/// A combination of layer orders: for each region of the problem, its layers top first (original numbers).
using LayerOrders = std::vector<std::vector<int>>;

/// The problem of a swap in `region` of the apparent layers: the regions of its list-graph component.
/// Constraints the original configuration violates (rounding in nearly degenerate scenes) are dropped and
/// counted, so that the original is always valid.
LayerProblem buildLayerProblem(const layers::ApparentLayers& layers, int region);

/// Drop the constraints the original order violates; returns how many.
int dropConstraintsViolatedByOriginal(LayerProblem& problem);

/// Whether fold `inner` (two layers of a region joined at a fold line) lies inside fold `outer` at the same
/// line in the original order: both its layers between the outer fold's two.
inline bool foldNestedIn(const std::pair<int, int>& inner, const std::pair<int, int>& outer) {
    const auto within = [&](int x) {
        return std::min(outer.first, outer.second) < x && x < std::max(outer.first, outer.second);
    };
    return inner != outer && within(inner.first) && within(inner.second);
}

/// Whether folds `a` and `b` lie apart at their line in the original order: neither between the other's
/// two layers.
inline bool foldsDisjoint(const std::pair<int, int>& a, const std::pair<int, int>& b) {
    return std::max(a.first, a.second) < std::min(b.first, b.second) ||
           std::max(b.first, b.second) < std::min(a.first, a.second);
}

/// The original orders (0, 1, 2, ... in each region).
LayerOrders originalOrders(const LayerProblem& problem);

/// Section 4.1.2: whether a combination has no type I or type II violation (and, with `request`, meets the
/// request in the clicked region). `why`, if given, receives the first violation found.
bool isValid(const LayerProblem& problem, const LayerOrders& orders, bool request = true,
             std::string* why = nullptr);

/// Type II inside one region alone, for an order (top first).
bool regionOrderValid(const LayerProblem& problem, int region, const std::vector<int>& order);

/// Σ over regions of area × number of pairs of layers reversed from the original (section 4.1.2).
double score(const LayerProblem& problem, const LayerOrders& orders);
/// The number of reversed pairs over all regions.
int flippedPairs(const LayerProblem& problem, const LayerOrders& orders);

} // namespace ou::swap

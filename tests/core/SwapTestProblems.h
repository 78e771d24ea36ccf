#pragma once

// Random layer problems with folds for test_swap: a strip folded flat on a line by simple folds (each fold
// lays one side over the other, on top), so the original is always a valid, physically folded state.

#include "swap/LayerProblem.h"

#include <algorithm>
#include <map>
#include <random>

namespace ou::testing {

struct FoldedStrip {
    /// Positions of the material points 0..cells on the line.
    std::vector<int> w;
    /// Stacking level of each cell (higher is on top).
    std::vector<int> level;
};

inline FoldedStrip foldStrip(std::mt19937& rng, int cells, int folds) {
    FoldedStrip s;
    for (int i = 0; i <= cells; ++i) {
        s.w.push_back(i);
    }
    s.level.assign(cells, 0);
    for (int f = 0; f < folds; ++f) {
        const int lo = *std::min_element(s.w.begin(), s.w.end());
        const int hi = *std::max_element(s.w.begin(), s.w.end());
        if (hi - lo < 2) {
            break;
        }
        const int at = std::uniform_int_distribution<int>(lo + 1, hi - 1)(rng);
        const bool right = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
        const int top = *std::max_element(s.level.begin(), s.level.end());
        std::vector<int> moved;
        for (int c = 0; c < cells; ++c) {
            const int a = std::min(s.w[c], s.w[c + 1]);
            const bool beyond = right ? a >= at : a < at;
            if (beyond) {
                moved.push_back(c);
            }
        }
        int movedTop = 0;
        for (int c : moved) {
            movedTop = std::max(movedTop, s.level[c]);
        }
        for (int c : moved) {
            s.level[c] = top + 1 + (movedTop - s.level[c]);
        }
        for (int i = 0; i <= cells; ++i) {
            const bool beyond = right ? s.w[i] > at : s.w[i] < at;
            if (beyond) {
                s.w[i] = 2 * at - s.w[i];
            }
        }
    }
    return s;
}

/// The layer problem of a swap in a folded strip, at a random region with two or more layers; nullopt when
/// there is none.
inline std::optional<swap::LayerProblem> stripProblem(std::mt19937& rng, int cells, int folds) {
    const FoldedStrip s = foldStrip(rng, cells, folds);
    const auto interval = [&](int c) { return std::min(s.w[c], s.w[c + 1]); };
    std::map<int, std::vector<int>> cellsAt; // interval -> cells top first
    for (int c = 0; c < cells; ++c) {
        cellsAt[interval(c)].push_back(c);
    }
    for (auto& [x, list] : cellsAt) {
        std::sort(list.begin(), list.end(), [&](int a, int b) { return s.level[a] > s.level[b]; });
    }
    const auto layerOf = [&](int x, int c) {
        const auto& list = cellsAt.at(x);
        return int(std::find(list.begin(), list.end(), c) - list.begin());
    };
    std::vector<int> multi;
    for (const auto& [x, list] : cellsAt) {
        if (list.size() >= 2) {
            multi.push_back(x);
        }
    }
    if (multi.empty()) {
        return std::nullopt;
    }
    // What cell c of interval x does at position q: -1 ends, else the cell on the other side (continues) or
    // in the same interval (folds).
    const auto across = [&](int c, int q) {
        const int j = s.w[c] == q ? c : c + 1;
        if (j == 0 || j == cells) {
            return -1;
        }
        return j == c ? c - 1 : c + 1;
    };
    const int clickedX = multi[std::uniform_int_distribution<std::size_t>(0, multi.size() - 1)(rng)];
    // The list-graph component of the clicked interval.
    std::vector<int> component = {clickedX};
    for (std::size_t k = 0; k < component.size(); ++k) {
        const int x = component[k];
        for (int n : {x - 1, x + 1}) {
            if (!cellsAt.contains(n) || cellsAt[n].size() < 2 ||
                std::find(component.begin(), component.end(), n) != component.end()) {
                continue;
            }
            bool continues = false;
            for (int c : cellsAt[x]) {
                const int o = across(c, std::max(x, n));
                continues = continues || (o >= 0 && interval(o) == n);
            }
            if (continues) {
                component.push_back(n);
            }
        }
    }
    std::sort(component.begin(), component.end());
    swap::LayerProblem problem;
    std::map<int, int> index;
    std::uniform_real_distribution<double> area(0.5, 2.0);
    for (int x : component) {
        index[x] = int(problem.regions.size());
        problem.regions.push_back({x, area(rng), int(cellsAt[x].size())});
    }
    problem.clicked = index[clickedX];
    for (int x : component) {
        for (int q : {x, x + 1}) {
            swap::LayerProblem::FoldLine line;
            line.region = index[x];
            swap::LayerProblem::Boundary b;
            const int n = q == x ? x - 1 : x + 1;
            const bool neighbourInProblem = index.contains(n);
            b.a = index[x];
            b.b = neighbourInProblem ? index[n] : -1;
            for (int c : cellsAt[x]) {
                const int o = across(c, q);
                if (o < 0) {
                    continue;
                }
                if (interval(o) == x) {
                    const int a = layerOf(x, c), bb = layerOf(x, o);
                    if (a < bb) {
                        line.folds.push_back({a, bb});
                    }
                } else {
                    line.continuing.push_back(layerOf(x, c));
                    if (neighbourInProblem) {
                        b.continuing.push_back({layerOf(x, c), layerOf(n, o)});
                    }
                }
            }
            if (!line.folds.empty()) {
                problem.foldLines.push_back(line);
            }
            if (neighbourInProblem && n > x && b.continuing.size() >= 2) {
                problem.boundaries.push_back(b);
            }
        }
    }
    return problem;
}

} // namespace ou::testing

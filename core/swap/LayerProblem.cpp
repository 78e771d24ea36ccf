// Section 4.1.2: the validity of a combination of layer orders, and the score.

#include "swap/LayerProblem.h"

#include "layers/ApparentLayers.h"

#include <algorithm>
#include <map>
#include <set>

namespace ou::swap {
namespace {

std::vector<int> positions(const std::vector<int>& order) {
    std::vector<int> pos(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        pos[order[k]] = int(k);
    }
    return pos;
}

bool between(int x, int a, int b) {
    return (a < x && x < b) || (b < x && x < a);
}

bool foldLineValid(const LayerProblem::FoldLine& line, const std::vector<int>& pos, std::string* why,
                   bool keepHowTheyLie) {
    for (const auto& [f1, f2] : line.folds) {
        for (int c : line.continuing) {
            if (between(pos[c], pos[f1], pos[f2])) {
                if (why) {
                    *why = "type II: layer " + std::to_string(c) + " continues between the fold of layers " +
                           std::to_string(f1) + " and " + std::to_string(f2);
                }
                return false;
            }
        }
    }
    for (std::size_t i = 0; i < line.folds.size(); ++i) {
        for (std::size_t j = i + 1; j < line.folds.size(); ++j) {
            const auto [a1, a2] = line.folds[i];
            const auto [b1, b2] = line.folds[j];
            if (between(pos[b1], pos[a1], pos[a2]) != between(pos[b2], pos[a1], pos[a2])) {
                if (why) {
                    *why = "type II: the folds of layers " + std::to_string(a1) + "-" + std::to_string(a2) +
                           " and " + std::to_string(b1) + "-" + std::to_string(b2) + " cross";
                }
                return false;
            }
            // Folds at one line keep how they lie (layers are numbered in their original order): nested
            // ones their nesting, disjoint ones apart.
            for (const auto& [inner, outer] :
                 {std::pair{line.folds[j], line.folds[i]}, std::pair{line.folds[i], line.folds[j]}}) {
                if (keepHowTheyLie && foldNestedIn(inner, outer) &&
                    !(between(pos[inner.first], pos[outer.first], pos[outer.second]) &&
                      between(pos[inner.second], pos[outer.first], pos[outer.second]))) {
                    if (why) {
                        *why = "type II: the fold of layers " + std::to_string(inner.first) + "-" +
                               std::to_string(inner.second) + " no longer lies inside the fold of layers " +
                               std::to_string(outer.first) + "-" + std::to_string(outer.second);
                    }
                    return false;
                }
            }
            if (keepHowTheyLie && foldsDisjoint(line.folds[i], line.folds[j]) &&
                (between(pos[b1], pos[a1], pos[a2]) || between(pos[a1], pos[b1], pos[b2]))) {
                if (why) {
                    *why = "type II: the folds of layers " + std::to_string(a1) + "-" + std::to_string(a2) +
                           " and " + std::to_string(b1) + "-" + std::to_string(b2) +
                           " lay apart and now one lies inside the other";
                }
                return false;
            }
        }
    }
    return true;
}

bool boundaryValid(const LayerProblem::Boundary& b, const std::vector<int>& posA,
                   const std::vector<int>& posB, std::string* why) {
    for (std::size_t i = 0; i < b.continuing.size(); ++i) {
        for (std::size_t j = i + 1; j < b.continuing.size(); ++j) {
            const auto [ia, ib] = b.continuing[i];
            const auto [ja, jb] = b.continuing[j];
            if (ia == ja || ib == jb) {
                continue;
            }
            if ((posA[ia] < posA[ja]) != (posB[ib] < posB[jb])) {
                if (why) {
                    *why = "type I: layers " + std::to_string(ia) + ", " + std::to_string(ja) +
                           " of region " + std::to_string(b.a) + " change order into region " +
                           std::to_string(b.b);
                }
                return false;
            }
        }
    }
    return true;
}

} // namespace

LayerOrders originalOrders(const LayerProblem& problem) {
    LayerOrders orders;
    for (const auto& r : problem.regions) {
        std::vector<int> order(r.layers);
        for (int k = 0; k < r.layers; ++k) {
            order[k] = k;
        }
        orders.push_back(std::move(order));
    }
    return orders;
}

bool regionOrderValid(const LayerProblem& problem, int region, const std::vector<int>& order) {
    const std::vector<int> pos = positions(order);
    for (const auto& line : problem.foldLines) {
        if (line.region == region && !foldLineValid(line, pos, nullptr, problem.foldsKeepHowTheyLie)) {
            return false;
        }
    }
    return true;
}

bool isValid(const LayerProblem& problem, const LayerOrders& orders, bool request, std::string* why) {
    if (orders.size() != problem.regions.size()) {
        if (why) {
            *why = "wrong number of regions";
        }
        return false;
    }
    std::vector<std::vector<int>> pos;
    for (std::size_t r = 0; r < orders.size(); ++r) {
        std::vector<int> sorted = orders[r];
        std::sort(sorted.begin(), sorted.end());
        for (int k = 0; k < int(sorted.size()); ++k) {
            if (sorted[k] != k || int(sorted.size()) != problem.regions[r].layers) {
                if (why) {
                    *why = "region " + std::to_string(r) + ": not a permutation of its layers";
                }
                return false;
            }
        }
        pos.push_back(positions(orders[r]));
    }
    for (const auto& line : problem.foldLines) {
        if (!foldLineValid(line, pos[line.region], why, problem.foldsKeepHowTheyLie)) {
            return false;
        }
    }
    for (const auto& b : problem.boundaries) {
        if (!boundaryValid(b, pos[b.a], pos[b.b], why)) {
            return false;
        }
    }
    if (request && !problem.regions.empty() && pos[problem.clicked][1] > pos[problem.clicked][0]) {
        if (why) {
            *why = "the request: layer 1 is not above layer 0 in the clicked region";
        }
        return false;
    }
    return true;
}

double score(const LayerProblem& problem, const LayerOrders& orders) {
    double total = 0.0;
    for (std::size_t r = 0; r < orders.size(); ++r) {
        const std::vector<int> pos = positions(orders[r]);
        int reversed = 0;
        for (int i = 0; i < int(pos.size()); ++i) {
            for (int j = i + 1; j < int(pos.size()); ++j) {
                reversed += pos[i] > pos[j] ? 1 : 0;
            }
        }
        total += problem.regions[r].area * reversed;
    }
    return total;
}

int flippedPairs(const LayerProblem&, const LayerOrders& orders) {
    int total = 0;
    for (const auto& order : orders) {
        const std::vector<int> pos = positions(order);
        for (int i = 0; i < int(pos.size()); ++i) {
            for (int j = i + 1; j < int(pos.size()); ++j) {
                total += pos[i] > pos[j] ? 1 : 0;
            }
        }
    }
    return total;
}

int dropConstraintsViolatedByOriginal(LayerProblem& problem) {
    int dropped = 0;
    for (auto& b : problem.boundaries) {
        // Keep a largest consistent set greedily: a continuing pair that reverses the order of one kept
        // before it is dropped.
        std::vector<std::pair<int, int>> kept;
        for (const auto& c : b.continuing) {
            bool ok = true;
            for (const auto& k : kept) {
                if (k.first == c.first || k.second == c.second ||
                    (k.first < c.first) != (k.second < c.second)) {
                    ok = false;
                }
            }
            if (ok) {
                kept.push_back(c);
            } else {
                ++dropped;
            }
        }
        b.continuing = std::move(kept);
    }
    for (auto& line : problem.foldLines) {
        std::vector<int> keep;
        for (int c : line.continuing) {
            bool ok = true;
            for (const auto& [f1, f2] : line.folds) {
                ok = ok && !between(c, f1, f2) && c != f1 && c != f2;
            }
            if (ok) {
                keep.push_back(c);
            } else {
                ++dropped;
            }
        }
        line.continuing = std::move(keep);
        std::vector<std::pair<int, int>> folds;
        for (const auto& f : line.folds) {
            bool ok = f.first != f.second;
            for (const auto& g : folds) {
                ok = ok && f.first != g.first && f.first != g.second && f.second != g.first &&
                     f.second != g.second &&
                     between(g.first, f.first, f.second) == between(g.second, f.first, f.second);
            }
            if (ok) {
                folds.push_back(f);
            } else {
                ++dropped;
            }
        }
        line.folds = std::move(folds);
    }
    problem.droppedConstraints += dropped;
    return dropped;
}

LayerProblem buildLayerProblem(const layers::ApparentLayers& apparent, int region) {
    LayerProblem problem;
    const std::vector<int> component = apparent.listGraphComponent(region);
    if (component.empty()) {
        return problem;
    }
    std::map<int, int> index;
    for (int id : component) {
        index[id] = int(problem.regions.size());
        const auto& r = apparent.regions()[id];
        problem.regions.push_back({id, r.area, int(r.layers.size())});
    }
    problem.clicked = index.at(region);
    for (int id : component) {
        const auto& r = apparent.regions()[id];
        const int here = index.at(id);
        for (const auto& edge : r.edges) {
            LayerProblem::FoldLine line;
            line.region = here;
            std::set<std::pair<int, int>> folds;
            for (std::size_t k = 0; k < edge.layers.size(); ++k) {
                const auto& lb = edge.layers[k];
                if (lb.kind == layers::LayerCrossing::Folds) {
                    folds.insert({std::min(int(k), lb.layer), std::max(int(k), lb.layer)});
                } else if (lb.kind == layers::LayerCrossing::Continues) {
                    line.continuing.push_back(int(k));
                }
            }
            if (!folds.empty()) {
                line.folds.assign(folds.begin(), folds.end());
                problem.foldLines.push_back(std::move(line));
            }
            // Type I across the edge, recorded once (from the side with the smaller id).
            const auto there = index.find(edge.neighbour);
            if (there == index.end() || edge.neighbour < id) {
                continue;
            }
            LayerProblem::Boundary b;
            b.a = here;
            b.b = there->second;
            for (std::size_t k = 0; k < edge.layers.size(); ++k) {
                if (edge.layers[k].kind == layers::LayerCrossing::Continues) {
                    b.continuing.push_back({int(k), edge.layers[k].layer});
                }
            }
            if (b.continuing.size() >= 2) {
                problem.boundaries.push_back(std::move(b));
            }
        }
    }
    // Many edges between the same two regions carry the same constraints: keep one of each.
    std::sort(problem.boundaries.begin(), problem.boundaries.end(), [](const auto& x, const auto& y) {
        return std::tie(x.a, x.b, x.continuing) < std::tie(y.a, y.b, y.continuing);
    });
    problem.boundaries.erase(std::unique(problem.boundaries.begin(), problem.boundaries.end(),
                                         [](const auto& x, const auto& y) {
                                             return x.a == y.a && x.b == y.b && x.continuing == y.continuing;
                                         }),
                             problem.boundaries.end());
    std::sort(problem.foldLines.begin(), problem.foldLines.end(), [](const auto& x, const auto& y) {
        return std::tie(x.region, x.folds, x.continuing) < std::tie(y.region, y.folds, y.continuing);
    });
    problem.foldLines.erase(std::unique(problem.foldLines.begin(), problem.foldLines.end(),
                                        [](const auto& x, const auto& y) {
                                            return x.region == y.region && x.folds == y.folds &&
                                                   x.continuing == y.continuing;
                                        }),
                            problem.foldLines.end());
    dropConstraintsViolatedByOriginal(problem);
    return problem;
}

} // namespace ou::swap

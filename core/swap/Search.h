#pragma once

// The search for the new layer orders of a swap (section 4.1.2; DESIGN.md "The search").
//
// ExactSearch: pair variables ("layer i above layer j" in a region) merged by an orientation-tracking
// union-find wherever type I or taco-tortilla conditions make them equal; transitivity triples and
// taco-taco conditions remain. Starting from the original with the requested pair flipped, it repairs
// violated constraints by branching on their free variables (branch i flips variable i and keeps the ones
// before it), with unit propagation and a lower bound from disjoint violated constraints. Explored
// best-first, the same tree yields the valid combinations in nondecreasing score.
//
// The exhaustive search is the paper's reference: all permutations per region, filtered, combined
// breadth-first from the clicked region.

#include "swap/LayerProblem.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace ou::swap {

struct SearchOptions {
    /// Wall-clock limit, in seconds; a search that reaches it stops and reports TimedOut.
    double timeLimitSeconds = 2.0;
    /// When set and it becomes true (the user pressed Cancel), the search stops as if at its time limit.
    const std::atomic<bool>* cancel = nullptr;
};

enum class SearchStatus {
    Found,     ///< `orders` holds a valid combination
    Exhausted, ///< no (further) valid combination exists
    TimedOut,  ///< the time limit was reached first
};

struct SearchResult {
    SearchStatus status = SearchStatus::Exhausted;
    LayerOrders orders;
    double score = 0.0;
    int flippedPairs = 0;
    /// Search nodes visited (exact) or partial combinations examined (exhaustive).
    std::int64_t nodes = 0;
};

/// The exact search; `next()` returns the valid combinations one by one in nondecreasing score.
class ExactSearch {
public:
    explicit ExactSearch(const LayerProblem& problem, const SearchOptions& options = {});
    ~ExactSearch();
    ExactSearch(const ExactSearch&) = delete;
    ExactSearch& operator=(const ExactSearch&) = delete;

    SearchResult next();
    /// Pair variables before and after merging.
    int pairVariables() const;
    int mergedVariables() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The best valid combination (alternative 0), or the `alternative`-th next best (in nondecreasing score;
/// counting wraps around after the last, so repeated clicks cycle).
SearchResult solveExact(const LayerProblem& problem, int alternative = 0, const SearchOptions& options = {});

/// The reference: the paper's exhaustive enumeration; returns the best combination.
SearchResult solveExhaustive(const LayerProblem& problem, const SearchOptions& options = {});

/// All valid combinations by the exhaustive enumeration, sorted by score (for tests).
std::vector<SearchResult> enumerateExhaustive(const LayerProblem& problem, const SearchOptions& options = {},
                                              bool* timedOut = nullptr);

/// The number of valid combinations meeting the request (the paper's Table 1), by the exact search's tree.
/// Returns -1 when the time limit is reached first.
std::int64_t countValidCombinations(const LayerProblem& problem, const SearchOptions& options = {});

} // namespace ou::swap

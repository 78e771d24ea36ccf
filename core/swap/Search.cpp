// Section 4.1.2 and DESIGN.md "The search": the exact minimum-change search and the paper's exhaustive one.

#include "swap/Search.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <numeric>
#include <queue>

namespace ou::swap {
namespace {

using Clock = std::chrono::steady_clock;

int pairIndex(int n, int i, int j) {
    return i * n - i * (i + 1) / 2 + (j - i - 1);
}

struct Deadline {
    Clock::time_point end;
    const std::atomic<bool>* cancel;
    explicit Deadline(const SearchOptions& options)
        : end(endAfter(options.timeLimitSeconds)), cancel(options.cancel) {}
    /// Now plus the limit, or never for a limit too long for the clock (inf or 1e300 seconds overflowed).
    static Clock::time_point endAfter(double seconds) {
        // A year: longer than any search is let run, and far inside the clock's range.
        constexpr double longest = 365.0 * 24 * 3600;
        if (!(seconds < longest)) {
            return Clock::time_point::max();
        }
        return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(std::max(0.0, seconds)));
    }
    bool passed() const {
        return (cancel != nullptr && cancel->load(std::memory_order_relaxed)) || Clock::now() >= end;
    }
};

} // namespace

struct ExactSearch::Impl {
    const LayerProblem& problem;
    SearchOptions options;
    Deadline deadline;

    // Pair variables and their classes.
    std::vector<int> base;
    int pairs = 0;
    std::vector<int> parent;
    std::vector<char> parity; // x_v = x_parent xor parity
    std::vector<int> classOf; // pair variable -> class
    int classes = 0;
    std::vector<double> weight;
    int requested = -1;
    bool infeasible = false;

    // Constraints over class flips y (1 = reversed from the original).
    struct Constraint {
        bool triple = false; // triple (a, b, c): forbidden (0,0,1) and (1,1,0); else xor of v[0..n) is 0
        int n = 0;
        int v[4] = {-1, -1, -1, -1};
    };
    std::vector<Constraint> constraints;
    std::vector<std::vector<int>> incident;

    // Search state.
    struct Node {
        std::vector<std::pair<int, char>> fixed;
        double cost = 0.0;
        double bound = 0.0;
        std::int64_t seq = 0;
    };
    struct Later {
        bool operator()(const std::shared_ptr<Node>& a, const std::shared_ptr<Node>& b) const {
            return a->bound != b->bound ? a->bound > b->bound : a->seq > b->seq;
        }
    };
    std::priority_queue<std::shared_ptr<Node>, std::vector<std::shared_ptr<Node>>, Later> open;
    std::shared_ptr<Node> toExpand; // the last solution: its subtree still holds solutions with more flips
    std::int64_t seq = 0;
    std::int64_t nodes = 0;
    std::vector<int> stamp;
    std::vector<char> value;
    int current = 0;
    std::vector<int> constraintStamp;
    int constraintRound = 0;

    Impl(const LayerProblem& p, const SearchOptions& o) : problem(p), options(o), deadline(o) { setUp(); }

    std::pair<int, char> find(int v) {
        char p = 0;
        int r = v;
        while (parent[r] != r) {
            p ^= parity[r];
            r = parent[r];
        }
        // Path compression with parity.
        int u = v;
        char pu = p;
        while (parent[u] != u) {
            const int next = parent[u];
            const char pn = pu ^ parity[u];
            parent[u] = r;
            parity[u] = pu;
            u = next;
            pu = pn;
        }
        return {r, p};
    }

    /// Literal "a above b" in region r: its variable and whether it is the negation.
    std::pair<int, char> literal(int r, int a, int b) const {
        const int n = problem.regions[r].layers;
        return a < b ? std::pair<int, char>{base[r] + pairIndex(n, a, b), 0}
                     : std::pair<int, char>{base[r] + pairIndex(n, b, a), 1};
    }

    void unite(std::pair<int, char> x, std::pair<int, char> y) {
        auto [rx, px] = find(x.first);
        auto [ry, py] = find(y.first);
        const char want = x.second ^ y.second ^ px ^ py; // x_rx xor x_ry must equal this
        if (rx == ry) {
            if (want != 0) {
                infeasible = true; // the original violates it; cannot happen after dropping such constraints
            }
            return;
        }
        parent[rx] = ry;
        parity[rx] = want;
    }

    /// DESIGN.md "The search": the pair variables and their classes, the constraints that remain between
    /// the classes, and the root of the search tree.
    void setUp() {
        numberPairs();
        // Equalities: type I across boundaries, taco-tortilla at fold lines.
        uniteContinuing();
        for (const auto& line : problem.foldLines) {
            uniteTacoTortilla(line);
            if (problem.foldsKeepHowTheyLie) {
                keepFoldsAsTheyLie(line);
            }
        }
        numberClasses();
        addTransitivity();
        addTacoTaco();
        indexConstraints();
        if (infeasible || requested < 0) {
            return;
        }
        pushRoot();
    }

    /// One variable per pair of layers of each region ("a above b"), each its own class to begin with.
    void numberPairs() {
        base.resize(problem.regions.size());
        for (std::size_t r = 0; r < problem.regions.size(); ++r) {
            base[r] = pairs;
            const int n = problem.regions[r].layers;
            pairs += n * (n - 1) / 2;
        }
        parent.resize(pairs);
        std::iota(parent.begin(), parent.end(), 0);
        parity.assign(pairs, 0);
    }

    /// Type I: two layers that continue together across a boundary keep their order on both sides.
    void uniteContinuing() {
        for (const auto& b : problem.boundaries) {
            for (std::size_t i = 0; i < b.continuing.size(); ++i) {
                for (std::size_t j = i + 1; j < b.continuing.size(); ++j) {
                    const auto [ia, ib] = b.continuing[i];
                    const auto [ja, jb] = b.continuing[j];
                    if (ia != ja && ib != jb) {
                        unite(literal(b.a, ia, ja), literal(b.b, ib, jb));
                    }
                }
            }
        }
    }

    /// Taco-tortilla: no layer that continues across a fold line lies between the two layers of a fold there.
    void uniteTacoTortilla(const LayerProblem::FoldLine& line) {
        for (const auto& [f1, f2] : line.folds) {
            for (int c : line.continuing) {
                if (c != f1 && c != f2) {
                    unite(literal(line.region, f1, c), literal(line.region, f2, c));
                }
            }
        }
    }

    /// Folds at one line keep how they lie: a depth change cannot bring one crease round another at the same
    /// place. Nested folds keep their nesting (each layer of the inner fold stays between the two of the
    /// outer one: the outer two lie on opposite sides of it); disjoint ones stay apart (the four pairs of
    /// their layers all one way).
    void keepFoldsAsTheyLie(const LayerProblem::FoldLine& line) {
        for (const auto& outer : line.folds) {
            for (const auto& inner : line.folds) {
                if (foldNestedIn(inner, outer)) {
                    for (const int c : {inner.first, inner.second}) {
                        auto opposite = literal(line.region, outer.second, c);
                        opposite.second ^= 1;
                        unite(literal(line.region, outer.first, c), opposite);
                    }
                } else if (outer < inner && foldsDisjoint(outer, inner)) {
                    const auto one = literal(line.region, outer.first, inner.first);
                    unite(one, literal(line.region, outer.first, inner.second));
                    unite(one, literal(line.region, outer.second, inner.first));
                    unite(one, literal(line.region, outer.second, inner.second));
                }
            }
        }
    }

    /// The classes of the united variables, their weights (the area they cover) and the requested class.
    void numberClasses() {
        classOf.assign(pairs, -1);
        std::vector<int> classOfRoot(pairs, -1);
        for (int v = 0; v < pairs; ++v) {
            const int r = find(v).first;
            if (classOfRoot[r] < 0) {
                classOfRoot[r] = classes++;
            }
            classOf[v] = classOfRoot[r];
        }
        weight.assign(classes, 0.0);
        for (std::size_t r = 0; r < problem.regions.size(); ++r) {
            const int n = problem.regions[r].layers;
            for (int k = 0; k < n * (n - 1) / 2; ++k) {
                weight[classOf[base[r] + k]] += problem.regions[r].area;
            }
        }
        if (!problem.regions.empty() && problem.regions[problem.clicked].layers >= 2) {
            requested =
                classOf[base[problem.clicked] + pairIndex(problem.regions[problem.clicked].layers, 0, 1)];
        }
    }

    /// Transitivity within each region: one constraint per triple of layers whose classes could break it.
    void addTransitivity() {
        for (std::size_t r = 0; r < problem.regions.size(); ++r) {
            const int n = problem.regions[r].layers;
            for (int i = 0; i < n; ++i) {
                for (int j = i + 1; j < n; ++j) {
                    for (int k = j + 1; k < n; ++k) {
                        const int a = classOf[base[r] + pairIndex(n, i, j)];
                        const int b = classOf[base[r] + pairIndex(n, j, k)];
                        const int c = classOf[base[r] + pairIndex(n, i, k)];
                        if (a == c || b == c) {
                            continue; // never violated
                        }
                        Constraint t;
                        t.triple = true;
                        t.n = 3;
                        t.v[0] = a;
                        t.v[1] = b;
                        t.v[2] = c;
                        constraints.push_back(t);
                    }
                }
            }
        }
    }

    /// Taco-taco: two folds at one line nest or are disjoint (the xor of the classes of their pairs is 0).
    void addTacoTaco() {
        for (const auto& line : problem.foldLines) {
            for (std::size_t i = 0; i < line.folds.size(); ++i) {
                for (std::size_t j = i + 1; j < line.folds.size(); ++j) {
                    const auto [a1, a2] = line.folds[i];
                    const auto [b1, b2] = line.folds[j];
                    std::vector<int> vs;
                    for (int a : {a1, a2}) {
                        for (int b : {b1, b2}) {
                            vs.push_back(classOf[literal(line.region, a, b).first]);
                        }
                    }
                    std::sort(vs.begin(), vs.end());
                    std::vector<int> odd;
                    for (std::size_t k = 0; k < vs.size();) {
                        std::size_t e = k;
                        while (e < vs.size() && vs[e] == vs[k]) {
                            ++e;
                        }
                        if ((e - k) % 2 == 1) {
                            odd.push_back(vs[k]);
                        }
                        k = e;
                    }
                    if (odd.empty()) {
                        continue;
                    }
                    Constraint x;
                    x.n = int(odd.size());
                    for (int k = 0; k < x.n; ++k) {
                        x.v[k] = odd[k];
                    }
                    constraints.push_back(x);
                }
            }
        }
    }

    /// The constraints without repeats, the constraints of each class, and the search's marks.
    void indexConstraints() {
        std::sort(constraints.begin(), constraints.end(), [](const Constraint& p, const Constraint& q) {
            return std::tie(p.triple, p.n, p.v[0], p.v[1], p.v[2], p.v[3]) <
                   std::tie(q.triple, q.n, q.v[0], q.v[1], q.v[2], q.v[3]);
        });
        constraints.erase(std::unique(constraints.begin(), constraints.end(),
                                      [](const Constraint& p, const Constraint& q) {
                                          return p.triple == q.triple && p.n == q.n &&
                                                 std::equal(p.v, p.v + 4, q.v);
                                      }),
                          constraints.end());
        incident.assign(classes, {});
        for (std::size_t c = 0; c < constraints.size(); ++c) {
            for (int k = 0; k < constraints[c].n; ++k) {
                auto& list = incident[constraints[c].v[k]];
                if (list.empty() || list.back() != int(c)) {
                    list.push_back(int(c));
                }
            }
        }
        stamp.assign(classes, -1);
        value.assign(classes, 0);
        constraintStamp.assign(constraints.size(), -1);
    }

    /// The root of the search: the requested class flipped, and what that forces.
    void pushRoot() {
        auto root = std::make_shared<Node>();
        current = 0;
        ++current;
        if (fix(requested, 1, *root) && propagate(*root, 0)) {
            root->bound = bound(*root);
            if (root->bound < std::numeric_limits<double>::infinity()) {
                root->seq = seq++;
                open.push(root);
            }
        }
    }

    bool isFixed(int c) const { return stamp[c] == current; }
    char val(int c) const { return isFixed(c) ? value[c] : 0; }

    bool fix(int c, char v, Node& node) {
        if (isFixed(c)) {
            return value[c] == v;
        }
        stamp[c] = current;
        value[c] = v;
        node.fixed.push_back({c, v});
        if (v) {
            node.cost += weight[c];
        }
        return true;
    }

    bool satisfiedWith(const Constraint& k, int free, char v) const {
        char y[4];
        for (int i = 0; i < k.n; ++i) {
            y[i] = k.v[i] == free ? v : val(k.v[i]);
        }
        if (k.triple) {
            return !((y[0] == y[1]) && (y[2] != y[0]));
        }
        char x = 0;
        for (int i = 0; i < k.n; ++i) {
            x ^= y[i];
        }
        return x == 0;
    }

    bool violated(const Constraint& k) const { return !satisfiedWith(k, -1, 0); }

    /// Unit propagation from the assignments of `node` starting at index `from`.
    bool propagate(Node& node, std::size_t from) {
        for (std::size_t q = from; q < node.fixed.size(); ++q) {
            const int c = node.fixed[q].first;
            for (int ci : incident[c]) {
                const Constraint& k = constraints[ci];
                int freeVar = -1, freeCount = 0;
                for (int i = 0; i < k.n; ++i) {
                    if (!isFixed(k.v[i]) && k.v[i] != freeVar) {
                        freeVar = k.v[i];
                        ++freeCount;
                    }
                }
                if (freeCount == 0) {
                    if (violated(k)) {
                        return false;
                    }
                } else if (freeCount == 1) {
                    const bool s0 = satisfiedWith(k, freeVar, 0), s1 = satisfiedWith(k, freeVar, 1);
                    if (!s0 && !s1) {
                        return false;
                    }
                    if (s0 != s1) {
                        fix(freeVar, s1 ? 1 : 0, node);
                    }
                }
            }
        }
        return true;
    }

    void restore(const Node& node) {
        ++current;
        for (const auto& [c, v] : node.fixed) {
            stamp[c] = current;
            value[c] = v;
        }
    }

    /// Violated constraints under the current state: only constraints touching a flipped class can be.
    std::vector<int> violatedNow(const Node& node) {
        std::vector<int> out;
        ++constraintRound;
        for (const auto& [c, v] : node.fixed) {
            if (!v) {
                continue;
            }
            for (int ci : incident[c]) {
                if (constraintStamp[ci] != constraintRound) {
                    constraintStamp[ci] = constraintRound;
                    if (violated(constraints[ci])) {
                        out.push_back(ci);
                    }
                }
            }
        }
        return out;
    }

    std::vector<int> freeVars(const Constraint& k) const {
        std::vector<int> out;
        for (int i = 0; i < k.n; ++i) {
            if (!isFixed(k.v[i]) && std::find(out.begin(), out.end(), k.v[i]) == out.end()) {
                out.push_back(k.v[i]);
            }
        }
        return out;
    }

    /// The cost so far plus, for violated constraints with disjoint free variables, the cheapest repair of
    /// each: every repair flips one of a violated constraint's free variables.
    double bound(const Node& node) {
        double b = node.cost;
        std::vector<int> used;
        for (int ci : violatedNow(node)) {
            const std::vector<int> fv = freeVars(constraints[ci]);
            if (fv.empty()) {
                return std::numeric_limits<double>::infinity();
            }
            bool disjoint = true;
            for (int v : fv) {
                disjoint = disjoint && std::find(used.begin(), used.end(), v) == used.end();
            }
            if (!disjoint) {
                continue;
            }
            double cheapest = std::numeric_limits<double>::infinity();
            for (int v : fv) {
                cheapest = std::min(cheapest, weight[v]);
                used.push_back(v);
            }
            b += cheapest;
        }
        return b;
    }

    /// Children of `node` (whose state is current): branch i flips free[i] and keeps free[0..i) unflipped.
    void branch(const std::shared_ptr<Node>& node, const std::vector<int>& free) {
        for (std::size_t i = 0; i < free.size(); ++i) {
            auto child = std::make_shared<Node>(*node);
            restore(*child);
            const std::size_t from = child->fixed.size();
            bool ok = true;
            for (std::size_t j = 0; j < i && ok; ++j) {
                ok = fix(free[j], 0, *child);
            }
            ok = ok && fix(free[i], 1, *child) && propagate(*child, from);
            if (!ok) {
                continue;
            }
            child->bound = bound(*child);
            if (child->bound < std::numeric_limits<double>::infinity()) {
                child->seq = seq++;
                open.push(child);
            }
        }
    }

    LayerOrders ordersOf() const {
        LayerOrders orders;
        for (std::size_t r = 0; r < problem.regions.size(); ++r) {
            const int n = problem.regions[r].layers;
            std::vector<int> above(n, 0);
            for (int i = 0; i < n; ++i) {
                for (int j = i + 1; j < n; ++j) {
                    const bool flipped = val(classOf[base[r] + pairIndex(n, i, j)]) != 0;
                    ++above[flipped ? i : j];
                }
            }
            std::vector<int> order(n);
            std::iota(order.begin(), order.end(), 0);
            std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return above[a] < above[b]; });
            orders.push_back(std::move(order));
        }
        return orders;
    }

    SearchResult next() {
        SearchResult result;
        if (toExpand) {
            // Solutions below the last one flip at least one more free class.
            restore(*toExpand);
            std::vector<int> free;
            for (int c = 0; c < classes; ++c) {
                if (!isFixed(c)) {
                    free.push_back(c);
                }
            }
            branch(toExpand, free);
            toExpand.reset();
        }
        while (!open.empty()) {
            if ((++nodes & 63) == 0 && deadline.passed()) {
                result.status = SearchStatus::TimedOut;
                result.nodes = nodes;
                return result;
            }
            std::shared_ptr<Node> node = open.top();
            open.pop();
            restore(*node);
            const std::vector<int> broken = violatedNow(*node);
            if (broken.empty()) {
                result.status = SearchStatus::Found;
                result.orders = ordersOf();
                result.score = node->cost;
                result.flippedPairs = flippedPairs(problem, result.orders);
                result.nodes = nodes;
                toExpand = node;
                return result;
            }
            // Branch on the violated constraint with the fewest free variables.
            std::vector<int> best;
            for (int ci : broken) {
                std::vector<int> fv = freeVars(constraints[ci]);
                if (best.empty() || fv.size() < best.size()) {
                    best = std::move(fv);
                }
                if (best.size() == 1) {
                    break;
                }
            }
            if (!best.empty()) {
                branch(node, best);
            }
        }
        result.status = SearchStatus::Exhausted;
        result.nodes = nodes;
        return result;
    }
};

ExactSearch::ExactSearch(const LayerProblem& problem, const SearchOptions& options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
ExactSearch::~ExactSearch() = default;
SearchResult ExactSearch::next() {
    return impl_->next();
}
int ExactSearch::pairVariables() const {
    return impl_->pairs;
}
int ExactSearch::mergedVariables() const {
    return impl_->classes;
}

SearchResult solveExact(const LayerProblem& problem, int alternative, const SearchOptions& options) {
    ExactSearch search(problem, options);
    std::vector<SearchResult> seen;
    for (int k = 0;; ++k) {
        SearchResult r = search.next();
        if (r.status == SearchStatus::TimedOut) {
            return r;
        }
        if (r.status == SearchStatus::Exhausted) {
            if (seen.empty()) {
                return r;
            }
            // Repeated clicks cycle: wrap around after the last.
            SearchResult again = seen[std::size_t(alternative) % seen.size()];
            again.nodes = r.nodes;
            return again;
        }
        if (k == alternative) {
            return r;
        }
        seen.push_back(std::move(r));
    }
}

std::int64_t countValidCombinations(const LayerProblem& problem, const SearchOptions& options) {
    ExactSearch search(problem, options);
    std::int64_t count = 0;
    for (;;) {
        const SearchResult r = search.next();
        if (r.status == SearchStatus::TimedOut) {
            return -1;
        }
        if (r.status == SearchStatus::Exhausted) {
            return count;
        }
        ++count;
    }
}

// ---------------------------------------------------------------------------------------------------------
// The reference: section 4.1.2 as the paper does it.

namespace {

/// The permutations of region r without type II violations, by the number of pairs they reverse; in the
/// clicked region, only those that meet the request.
std::vector<std::vector<int>> validPermutations(const LayerProblem& problem, int r) {
    std::vector<int> order(problem.regions[r].layers);
    std::iota(order.begin(), order.end(), 0);
    std::vector<std::pair<int, std::vector<int>>> valid;
    do {
        if (r == problem.clicked) {
            const auto p0 = std::find(order.begin(), order.end(), 0);
            const auto p1 = std::find(order.begin(), order.end(), 1);
            if (p1 > p0) {
                continue;
            }
        }
        if (regionOrderValid(problem, r, order)) {
            valid.push_back({flippedPairs(problem, {order}), order});
        }
    } while (std::next_permutation(order.begin(), order.end()));
    std::stable_sort(valid.begin(), valid.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::vector<int>> perms;
    for (auto& v : valid) {
        perms.push_back(std::move(v.second));
    }
    return perms;
}

/// The regions breadth-first from the clicked one (then from each region not yet reached, in order).
std::vector<int> breadthFirstFromClicked(const LayerProblem& problem) {
    const int R = int(problem.regions.size());
    std::vector<std::vector<int>> adjacent(R);
    for (const auto& b : problem.boundaries) {
        adjacent[b.a].push_back(b.b);
        adjacent[b.b].push_back(b.a);
    }
    std::vector<int> visit;
    std::vector<char> queued(R, 0);
    for (int start = problem.clicked, s = 0; int(visit.size()) < R; start = s++) {
        if (queued[start]) {
            continue;
        }
        std::size_t head = visit.size();
        visit.push_back(start);
        queued[start] = 1;
        while (head < visit.size()) {
            const int r = visit[head++];
            for (int n : adjacent[r]) {
                if (!queued[n]) {
                    queued[n] = 1;
                    visit.push_back(n);
                }
            }
        }
    }
    return visit;
}

/// Type I at one boundary: the layers that continue across it are in the same order in `orderA` (of its
/// region a) and in `orderB` (of region b).
bool orderKeptAcross(const LayerProblem::Boundary& b, const std::vector<int>& orderA,
                     const std::vector<int>& orderB) {
    std::vector<int> posA(orderA.size()), posB(orderB.size());
    for (std::size_t i = 0; i < orderA.size(); ++i) {
        posA[orderA[i]] = int(i);
    }
    for (std::size_t i = 0; i < orderB.size(); ++i) {
        posB[orderB[i]] = int(i);
    }
    for (std::size_t i = 0; i < b.continuing.size(); ++i) {
        for (std::size_t j = i + 1; j < b.continuing.size(); ++j) {
            const auto [ia, ib] = b.continuing[i];
            const auto [ja, jb] = b.continuing[j];
            if (ia != ja && ib != jb && (posA[ia] < posA[ja]) != (posB[ib] < posB[jb])) {
                return false;
            }
        }
    }
    return true;
}

} // namespace

std::vector<SearchResult> enumerateExhaustive(const LayerProblem& problem, const SearchOptions& options,
                                              bool* timedOut) {
    const Deadline deadline(options);
    if (timedOut) {
        *timedOut = false;
    }
    const int R = int(problem.regions.size());
    std::vector<SearchResult> out;
    if (R == 0) {
        return out;
    }
    std::vector<std::vector<std::vector<int>>> perms(R);
    for (int r = 0; r < R; ++r) {
        perms[r] = validPermutations(problem, r);
    }
    const std::vector<int> visit = breadthFirstFromClicked(problem);
    std::vector<int> rank(R);
    for (int k = 0; k < R; ++k) {
        rank[visit[k]] = k;
    }
    // The tentative solution set: one permutation index per visited region.
    std::vector<std::vector<int>> tentative = {{}};
    std::int64_t examined = 0;
    for (int k = 0; k < R; ++k) {
        const int r = visit[k];
        std::vector<const LayerProblem::Boundary*> checks;
        for (const auto& b : problem.boundaries) {
            if ((b.a == r && rank[b.b] < k) || (b.b == r && rank[b.a] < k)) {
                checks.push_back(&b);
            }
        }
        std::vector<std::vector<int>> grown;
        for (const auto& combo : tentative) {
            for (int p = 0; p < int(perms[r].size()); ++p) {
                if ((++examined & 1023) == 0 && deadline.passed()) {
                    if (timedOut) {
                        *timedOut = true;
                    }
                    return {};
                }
                const bool ok =
                    std::all_of(checks.begin(), checks.end(), [&](const LayerProblem::Boundary* b) {
                        const auto& orderA = b->a == r ? perms[r][p] : perms[b->a][combo[rank[b->a]]];
                        const auto& orderB = b->b == r ? perms[r][p] : perms[b->b][combo[rank[b->b]]];
                        return orderKeptAcross(*b, orderA, orderB);
                    });
                if (ok) {
                    std::vector<int> next = combo;
                    next.push_back(p);
                    grown.push_back(std::move(next));
                }
            }
        }
        tentative = std::move(grown);
    }
    for (const auto& combo : tentative) {
        SearchResult r;
        r.status = SearchStatus::Found;
        r.orders.resize(R);
        for (int k = 0; k < R; ++k) {
            r.orders[visit[k]] = perms[visit[k]][combo[k]];
        }
        r.score = score(problem, r.orders);
        r.flippedPairs = flippedPairs(problem, r.orders);
        r.nodes = examined;
        out.push_back(std::move(r));
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
    return out;
}

SearchResult solveExhaustive(const LayerProblem& problem, const SearchOptions& options) {
    bool timedOut = false;
    std::vector<SearchResult> all = enumerateExhaustive(problem, options, &timedOut);
    if (timedOut) {
        SearchResult r;
        r.status = SearchStatus::TimedOut;
        return r;
    }
    if (all.empty()) {
        return {};
    }
    return all.front();
}

} // namespace ou::swap

// Layer swap (sections 3.1, 4.1.2-4.1.3): validity, the exact search against the paper's exhaustive one,
// alternatives, counting, and whole swaps on scenes.

#include "LayerTestScenes.h"
#include "SwapTestProblems.h"
#include "TestSupport.h"
#include "check/SceneCheck.h"
#include "io/SceneFormat.h"
#include "knot/Identify.h"
#include "layers/ApparentLayers.h"
#include "physics/Simulator.h"
#include "swap/LayerSwap.h"
#include "swap/Search.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest/QtTest>
#include <nlohmann/json.hpp>
#include <set>

using namespace ou;
using namespace ou::swap;
using namespace ou::testing;

namespace {

/// Compare the exact search with the reference on one problem: the same optimum, the same number of valid
/// combinations, the same sorted scores; every exact result valid and distinct, in nondecreasing score.
void compareSolvers(const LayerProblem& problem, const char* what) {
    SearchOptions options;
    options.timeLimitSeconds = 20;
    bool timedOut = false;
    const std::vector<SearchResult> all = enumerateExhaustive(problem, options, &timedOut);
    QVERIFY(!timedOut);
    ExactSearch search(problem, options);
    std::vector<SearchResult> exact;
    for (;;) {
        SearchResult r = search.next();
        QVERIFY(r.status != SearchStatus::TimedOut);
        if (r.status == SearchStatus::Exhausted) {
            break;
        }
        exact.push_back(std::move(r));
    }
    QVERIFY2(all.size() == exact.size(),
             qPrintable(QString("%1: %2 valid by enumeration, %3 by the exact search")
                            .arg(what)
                            .arg(all.size())
                            .arg(exact.size())));
    std::set<LayerOrders> distinct;
    for (std::size_t k = 0; k < exact.size(); ++k) {
        std::string why;
        QVERIFY2(isValid(problem, exact[k].orders, true, &why), qPrintable(QString::fromStdString(why)));
        QVERIFY(std::abs(exact[k].score - score(problem, exact[k].orders)) < 1e-9);
        QVERIFY(std::abs(exact[k].score - all[k].score) < 1e-9);
        if (k > 0) {
            QVERIFY(exact[k].score >= exact[k - 1].score - 1e-9);
        }
        distinct.insert(exact[k].orders);
    }
    QCOMPARE(distinct.size(), exact.size());
    if (!all.empty()) {
        const SearchResult best = solveExact(problem);
        QCOMPARE(best.status, SearchStatus::Found);
        QVERIFY(std::abs(best.score - all.front().score) < 1e-9);
        const SearchResult ref = solveExhaustive(problem);
        QVERIFY(std::abs(ref.score - best.score) < 1e-9);
    }
}

layers::ApparentLayers layersOf(const Scene& scene) {
    return layers::ApparentLayers(scene);
}

/// For each two-layer region of the original: whether the strand that was on top is still on top.
std::vector<bool> sameCrossings(const Scene& before, const Scene& after) {
    const layers::ApparentLayers a(before), b(after);
    std::vector<bool> same;
    for (const auto& r : a.regions()) {
        if (r.layers.size() != 2) {
            continue;
        }
        const int at = b.regionAt(r.sample.x(), r.sample.y());
        if (at < 0 || b.regions()[at].layers.size() != 2) {
            same.push_back(false);
            continue;
        }
        const auto& top = b.regions()[at].layers[0].fractions;
        int shared = 0;
        for (int f : r.layers[0].fractions) {
            shared += std::binary_search(top.begin(), top.end(), f) ? 1 : 0;
        }
        same.push_back(shared > 0);
    }
    return same;
}

/// After a swap: the layers of the result are valid everywhere (nothing the original satisfied is broken).
void checkValidEverywhere(const Scene& scene) {
    const layers::ApparentLayers al(scene);
    for (const auto& r : al.regions()) {
        if (r.layers.size() >= 2) {
            QCOMPARE(buildLayerProblem(al, r.id).droppedConstraints, 0);
        }
    }
}

} // namespace

class TestSwap : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void validityRules() {
        // One region, four layers; folds 0-1 and 2-3 at one line, layer ... continues: none.
        LayerProblem p;
        p.regions = {{-1, 1.0, 4}};
        p.foldLines = {{0, {{0, 3}, {1, 2}}, {}}};
        QVERIFY(isValid(p, {{0, 1, 2, 3}}, false));
        std::string why;
        QVERIFY(!isValid(p, {{1, 0, 2, 3}}, true, &why)); // the folds interleave
        QVERIFY(why.find("type II") != std::string::npos);
        // Folds at one line keep how they lie (DESIGN.md): nested the other way round would pass the inner
        // crease through the outer fold; the whole stack turned over keeps the nesting.
        QVERIFY(!isValid(p, {{1, 0, 3, 2}}, true, &why));
        QVERIFY2(why.find("no longer lies inside") != std::string::npos, why.c_str());
        QVERIFY(isValid(p, {{3, 2, 1, 0}}, false));
        QVERIFY(isValid(p, {{3, 1, 2, 0}}, false));
        // Disjoint folds at one line stay apart: one cannot come to wrap round the other.
        p.foldLines = {{0, {{0, 1}, {2, 3}}, {}}};
        QVERIFY(isValid(p, {{2, 3, 0, 1}}, false));
        QVERIFY(!isValid(p, {{2, 1, 0, 3}}, false, &why));
        QVERIFY2(why.find("lay apart") != std::string::npos, why.c_str());
        // Taco-tortilla: a layer continuing across the fold line may not lie between the fold's layers.
        p.foldLines = {{0, {{0, 1}}, {2, 3}}};
        QVERIFY(!isValid(p, {{0, 2, 1, 3}}, false));
        QVERIFY(isValid(p, {{2, 0, 1, 3}}, false));
        // The paper's figure 2g-h: swapping the two top layers joined... at a fold with a tortilla.
        // Type I: the order of two continuing layers is the same on both sides.
        LayerProblem q;
        q.regions = {{-1, 1.0, 2}, {-1, 2.0, 2}};
        q.boundaries = {{0, 1, {{0, 0}, {1, 1}}}};
        QVERIFY(!isValid(q, {{1, 0}, {0, 1}}, true, &why));
        QVERIFY(why.find("type I") != std::string::npos);
        QVERIFY(isValid(q, {{1, 0}, {1, 0}}, true));
        QCOMPARE(score(q, {{1, 0}, {1, 0}}), 3.0);
        const SearchResult r = solveExact(q);
        QCOMPARE(r.status, SearchStatus::Found);
        QCOMPARE(r.score, 3.0);
        QCOMPARE(r.orders, (LayerOrders{{1, 0}, {1, 0}}));
    }

    void propagationFigure2() {
        // Figure 2c-f: a region of three layers A, B, C where A and B swap; two neighbours continue two pairs
        // each; the cheapest valid result is found and the others follow in order.
        LayerProblem p;
        p.regions = {{-1, 1.0, 3}, {-1, 0.5, 2}, {-1, 3.0, 2}};
        p.boundaries = {{0, 1, {{0, 0}, {2, 1}}}, {0, 2, {{1, 0}, {2, 1}}}};
        compareSolvers(p, "figure 2");
        const SearchResult best = solveExact(p);
        QCOMPARE(best.orders[0], (std::vector<int>{1, 0, 2})); // the least change: A, C stay in order
    }

    void foldForcesAnExtraSwap() {
        // Figure 2g-h: layers 1 and 2 are the two sides of a fold, layer 0 continues across the fold line.
        // Bringing 1 above 0 must bring 2 with it: 0 may not lie between 1 and 2.
        LayerProblem p;
        p.regions = {{-1, 1.0, 3}};
        p.foldLines = {{0, {{1, 2}}, {0}}};
        const SearchResult r = solveExact(p);
        QCOMPARE(r.status, SearchStatus::Found);
        QCOMPARE(r.flippedPairs, 2);
        QVERIFY(r.orders[0] == (std::vector<int>{1, 2, 0}) || r.orders[0] == (std::vector<int>{2, 1, 0}));
        compareSolvers(p, "figure 2g");
    }

    void napkinQuarters() {
        // The napkin folded twice: disjoint folds on x = 1 (0-1 and 2-3), and on y = 1 the inner fold (1-2)
        // inside the outer one (0-3), which wraps round it in a strip beyond the quarter. Folds keep how they
        // lie, so of the flat-folding orders (four on the quarter alone) one remains: the whole napkin turned
        // over. (With the paper's literal rule, "fold layers adjacent", the nested original itself would be
        // invalid.)
        const Scene scene = loadExample("napkin.ovu");
        const auto al = layersOf(scene);
        const LayerProblem p = buildLayerProblem(al, al.regionAt(0.5, 0.5));
        QCOMPARE(int(p.regions.size()), 2);
        QCOMPARE(p.droppedConstraints, 0);
        QCOMPARE(countValidCombinations(p), std::int64_t(1));
        const SearchResult only = solveExact(p, 0);
        QCOMPARE(only.status, SearchStatus::Found);
        QCOMPARE(only.orders[0], (std::vector<int>{3, 2, 1, 0}));
        QCOMPARE(only.orders[1], (std::vector<int>{1, 0}));
        // A second click cycles back to it.
        QCOMPARE(solveExact(p, 1).orders, only.orders);
        compareSolvers(p, "napkin");
        // The quarter alone, as a made-up problem with both fold lines in its one region: the same.
        LayerProblem quarter;
        quarter.regions = {{-1, 1.0, 4}};
        quarter.foldLines = {{0, {{0, 1}, {2, 3}}, {}}, {0, {{0, 3}, {1, 2}}, {}}};
        QCOMPARE(countValidCombinations(quarter), std::int64_t(1));
        QCOMPARE(solveExact(quarter).orders[0], (std::vector<int>{3, 2, 1, 0}));
        compareSolvers(quarter, "napkin quarter");
        // With the flat-folding rule alone (nested or disjoint, either way: what a refused click asks to say
        // why), four: the x folds swapped in place (two pairs), two with three swaps, and the turn-over.
        quarter.foldsKeepHowTheyLie = false;
        QCOMPARE(countValidCombinations(quarter), std::int64_t(4));
        QCOMPARE(solveExact(quarter).orders[0], (std::vector<int>{1, 0, 3, 2}));
        compareSolvers(quarter, "napkin quarter, flat folding");
    }

    void spiralReversesEverything() {
        const Scene scene = loadExample("spiral.ovu");
        const auto al = layersOf(scene);
        int clicked = -1;
        for (const auto& r : al.regions()) {
            if (r.layers.size() >= 2 && clicked < 0) {
                clicked = r.id;
            }
        }
        const LayerProblem p = buildLayerProblem(al, clicked);
        QVERIFY(p.regions.size() >= 2);
        QCOMPARE(countValidCombinations(p), std::int64_t(1));
        const SearchResult r = solveExact(p);
        QCOMPARE(r.status, SearchStatus::Found);
        for (std::size_t k = 0; k < p.regions.size(); ++k) {
            std::vector<int> reversed(p.regions[k].layers);
            std::iota(reversed.rbegin(), reversed.rend(), 0);
            QCOMPARE(r.orders[k], reversed);
        }
        compareSolvers(p, "spiral");
    }

    void examplesExactEqualsReference_data() {
        QTest::addColumn<QString>("file");
        for (const char* f :
             {"cards.ovu", "scarf.ovu", "ribbon.ovu", "tie.ovu", "trefoil.ovu", "napkin-half.ovu"}) {
            QTest::newRow(f) << f;
        }
    }
    void examplesExactEqualsReference() {
        QFETCH(QString, file);
        const Scene scene = loadExample(file.toStdString());
        const auto al = layersOf(scene);
        int tried = 0;
        for (const auto& r : al.regions()) {
            if (r.layers.size() < 2) {
                continue;
            }
            const LayerProblem p = buildLayerProblem(al, r.id);
            QCOMPARE(p.droppedConstraints, 0);
            compareSolvers(p, qPrintable(file));
            if (++tried >= 4) {
                break;
            }
        }
        QVERIFY(tried > 0);
    }

    void randomFoldedStrips() {
        std::mt19937 rng(2024);
        int compared = 0;
        for (int trial = 0; compared < 300 && trial < 2000; ++trial) {
            const int cells = std::uniform_int_distribution<int>(4, 9)(rng);
            const int folds = std::uniform_int_distribution<int>(1, 4)(rng);
            const auto p = stripProblem(rng, cells, folds);
            if (!p) {
                continue;
            }
            int largest = 0;
            for (const auto& r : p->regions) {
                largest = std::max(largest, r.layers);
            }
            if (largest > 6) {
                continue; // keep the reference fast
            }
            QVERIFY(isValid(*p, originalOrders(*p), false));
            compareSolvers(*p, qPrintable(QString("strip trial %1").arg(trial)));
            ++compared;
        }
        QVERIFY(compared >= 300);
    }

    void knotCrossings_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("crossings");
        // Changing one crossing of the trefoil's diagram leaves a diagram of the unknot; one crossing of the
        // cinquefoil's leaves the trefoil's.
        QTest::newRow("trefoil") << "trefoil.ovu" << 3;
        QTest::newRow("cinquefoil") << "cinquefoil.ovu" << 5;
        QTest::newRow("figure-eight") << "figure-eight.ovu" << 4;
    }
    void knotCrossings() {
        QFETCH(QString, file);
        QFETCH(int, crossings);
        const Scene original = loadExample(file.toStdString());
        const layers::ApparentLayers al(original);
        std::vector<Vec2> points;
        for (const auto& r : al.regions()) {
            if (r.layers.size() == 2) {
                points.push_back(r.sample);
            }
        }
        QCOMPARE(int(points.size()), crossings);
        // The crossing states are read at the original crossing points, so the simulation is left out here
        // (it moves the crossings a little); settledSwap below runs it.
        SwapOptions options;
        options.settle = false;
        for (int c = 0; c < crossings; ++c) {
            Scene scene = original.clone();
            const SwapResult r = layerSwap(scene, points[c], options);
            QVERIFY2(r.ok, r.message.c_str());
            QCOMPARE(r.flippedPairs, 1);
            const std::vector<bool> same = sameCrossings(original, scene);
            QCOMPARE(int(same.size()), crossings);
            for (int k = 0; k < crossings; ++k) {
                QCOMPARE(bool(same[k]), k != c); // that crossing alone flips
            }
            checkValidEverywhere(scene);
            // Swapping again at the same crossing restores the original crossing states.
            const SwapResult back = layerSwap(scene, points[c], options);
            QVERIFY2(back.ok, back.message.c_str());
            for (bool b : sameCrossings(original, scene)) {
                QVERIFY(b);
            }
        }
    }

    void hooksSeeTheSwapAsItGoes() {
        // What a view is handed while a swap runs (SwapOptions::onDepths, onSettleStep): the layers at their
        // new depths once, as a swap without the settle leaves them, then the scene after each step of the
        // settle, the last of them the result; and the result is the same, bit for bit, as without them.
        const Scene original = loadExample("trefoil.ovu");
        const layers::ApparentLayers al(original);
        Vec2 point;
        for (const auto& r : al.regions()) {
            if (r.layers.size() == 2) {
                point = r.sample;
            }
        }
        Scene plain = original.clone();
        const SwapResult without = layerSwap(plain, point, {});
        QVERIFY2(without.ok, without.message.c_str());
        Scene depthsOnly = original.clone();
        SwapOptions unsettled;
        unsettled.settle = false;
        QVERIFY(layerSwap(depthsOnly, point, unsettled).ok);

        std::vector<Scene> depths, steps;
        SwapOptions options;
        options.onDepths = [&](const Scene& s) { depths.push_back(s.clone()); };
        options.onSettleStep = [&](const Scene& s) { steps.push_back(s.clone()); };
        Scene hooked = original.clone();
        const SwapResult with = layerSwap(hooked, point, options);
        QVERIFY2(with.ok, with.message.c_str());
        QVERIFY(hooked == plain);
        QCOMPARE(int(depths.size()), 1);
        QVERIFY(depths.front() == depthsOnly);
        QCOMPARE(int(steps.size()), with.settle.steps);
        QVERIFY(with.settle.steps > 1);
        QVERIFY(!(steps.front() == steps.back()));
        QVERIFY(steps.back() == hooked);

        // Nothing to swap: no depths are handed over.
        depths.clear();
        Scene empty = original.clone();
        QVERIFY(!layerSwap(empty, Vec2(1e3, 1e3), options).ok);
        QVERIFY(depths.empty());
    }

    void clothSwaps_data() {
        QTest::addColumn<QString>("file");
        for (const char* f :
             {"napkin.ovu", "napkin-half.ovu", "spiral.ovu", "cards.ovu", "scarf.ovu", "ribbon.ovu"}) {
            QTest::newRow(f) << f;
        }
    }
    void clothSwaps() {
        // Every two-layer-or-more region of the example: the swap succeeds (the request holds in the result,
        // nothing interpenetrates, checked inside layerSwap) and the result is valid everywhere.
        QFETCH(QString, file);
        const Scene original = loadExample(file.toStdString());
        const layers::ApparentLayers al(original);
        int done = 0;
        for (const auto& r : al.regions()) {
            if (r.layers.size() < 2) {
                continue;
            }
            Scene scene = original.clone();
            SwapOptions options;
            options.settle = false; // compared region by region at the same points below
            const SwapResult result = layerSwap(scene, r.sample, options);
            QVERIFY2(result.ok, qPrintable(QString("at (%1, %2): %3")
                                               .arg(r.sample.x())
                                               .arg(r.sample.y())
                                               .arg(QString::fromStdString(result.message))));
            QVERIFY(!(scene == original));
            const layers::ApparentLayers after(scene);
            const auto& now = after.regions()[after.regionAt(r.sample.x(), r.sample.y())];
            QCOMPARE(now.layers.size(), r.layers.size());
            checkValidEverywhere(scene);
            ++done;
        }
        QVERIFY(done > 0);
    }

    void settledSwap_data() {
        QTest::addColumn<QString>("file");
        for (const char* f : {"trefoil.ovu", "cinquefoil.ovu", "napkin.ovu", "cards.ovu", "spiral.ovu"}) {
            QTest::newRow(f) << f;
        }
    }
    void settledSwap() {
        // With the simulation: the swap succeeds, a knot keeps its number of crossings, and the
        // settled result is valid everywhere (layerSwap itself checks the request and interpenetration).
        QFETCH(QString, file);
        Scene scene = loadExample(file.toStdString());
        const layers::ApparentLayers before(scene);
        const layers::Region* clicked = nullptr;
        int multi = 0;
        for (const auto& r : before.regions()) {
            if (r.layers.size() >= 2) {
                clicked = clicked ? clicked : &r;
                ++multi;
            }
        }
        QVERIFY(clicked);
        const SwapResult result = layerSwap(scene, clicked->sample);
        QVERIFY2(result.ok, result.message.c_str());
        QVERIFY(result.settled);
        const layers::ApparentLayers after(scene);
        int multiAfter = 0;
        for (const auto& r : after.regions()) {
            multiAfter += r.layers.size() >= 2 ? 1 : 0;
        }
        if (scene.objects.front().isRope()) {
            QCOMPARE(multiAfter, multi); // a knot keeps its crossings; settled cloth may slide at its folds
        }
        checkValidEverywhere(scene);
    }

    void scriptedRopesSwap() {
        // Issue 32: a Hopf link as a script writes it (spheres 0.3 apart, lifted in a steep ramp) swaps at
        // both crossings, whole: the settle evens its segments, which is no stretch. Each swap unlinks it.
        const Scene made = test::scripted::hopfLink();
        QVERIFY(check::checkScene(made).whole());
        QCOMPARE(std::abs(knot::identify(made).linkingNumbers.at(0).value), 1);
        for (const Vec2& at : {Vec2(0, 2.4), Vec2(0, -2.4)}) {
            Scene scene = made.clone();
            const SwapResult result = layerSwap(scene, at);
            QVERIFY2(result.ok, result.message.c_str());
            const check::CheckReport report = check::checkScene(scene, {}, &made);
            QVERIFY2(report.whole(), qPrintable(test::joined(report.problems(scene))));
            QCOMPARE(knot::identify(scene).linkingNumbers.at(0).value, 0);
        }
    }

    void quarteredNapkinSwapComesToRest() {
        // Issue 32: the napkin folded in quarters, its four laps swapped at the corner, comes to rest within
        // 300 steps (1,861 before) and, settled again, sleeps at once without moving.
        Scene scene = loadExample("napkin.ovu");
        const SwapResult result = layerSwap(scene, Vec2(0.5, 0.083));
        QVERIFY2(result.ok, result.message.c_str());
        QVERIFY(result.settle.converged);
        QVERIFY2(result.settle.steps <= 300, qPrintable(QString("%1 steps").arg(result.settle.steps)));
        const Scene swapped = scene.clone();
        const physics::SettleReport again = physics::settle(scene);
        QVERIFY(again.asleep);
        QVERIFY(again.steps <= 10);
        QCOMPARE(serializeScene(scene), serializeScene(swapped));
    }

    void spiralSwapReversesTheLaps() {
        Scene scene = loadExample("spiral.ovu");
        const layers::ApparentLayers al(scene);
        const layers::Region* three = nullptr;
        for (const auto& r : al.regions()) {
            if (r.layers.size() == 3) {
                three = &r;
            }
        }
        QVERIFY(three);
        const Vec2 at = three->sample;
        const auto before = three->layers;
        SwapOptions options;
        options.settle = false;
        const SwapResult result = layerSwap(scene, at, options);
        QVERIFY2(result.ok, result.message.c_str());
        const layers::ApparentLayers after(scene);
        const auto& now = after.regions()[after.regionAt(at.x(), at.y())].layers;
        // The laps come out in the reverse order: the one that was at the bottom is on top.
        for (std::size_t k = 0; k < 3; ++k) {
            int shared = 0;
            for (int f : now[k].fractions) {
                shared +=
                    std::binary_search(before[2 - k].fractions.begin(), before[2 - k].fractions.end(), f);
            }
            QVERIFY(shared > 0);
        }
    }

    void refusals() {
        // Fewer than two layers: refused with a message, nothing changed.
        Scene scene = crossingRopes();
        const Scene original = scene.clone();
        SwapResult r = layerSwap(scene, Vec2(0.5, 0.0));
        QVERIFY(!r.ok);
        QVERIFY(r.message.find("only one layer") != std::string::npos);
        r = layerSwap(scene, Vec2(5.0, 5.0));
        QVERIFY(!r.ok && r.message.find("no layer") != std::string::npos);
        r = layerSwap(scene, Vec2(NAN, 0.0));
        QVERIFY(!r.ok);
        QVERIFY(scene == original);
        // A search beyond its time limit stops and changes nothing.
        Scene tie = loadExample("tie.ovu");
        const Scene tieBefore = tie.clone();
        const layers::ApparentLayers al(tie);
        const layers::Region* big = nullptr;
        for (const auto& reg : al.regions()) {
            if (reg.layers.size() >= 2 &&
                (!big || al.listGraphComponent(reg.id).size() > al.listGraphComponent(big->id).size())) {
                big = &reg;
            }
        }
        SwapOptions options;
        options.solver = Solver::Exhaustive;
        options.timeLimitSeconds = 1e-6;
        r = layerSwap(tie, big->sample, options);
        QVERIFY(!r.ok);
        QVERIFY(r.message.find("longer than") != std::string::npos);
        QVERIFY(tie == tieBefore);
    }

    void everyClickOnTheTieSwaps_data() {
        QTest::addColumn<bool>("settledFirst");
        QTest::newRow("as loaded") << false;
        QTest::newRow("after the simulation settled it") << true;
    }

    void everyClickOnTheTieSwaps() {
        // The tie (the paper's hardest example: 46 regions, 98 layers): a click in any region with two
        // layers or more brings the second above the top and leaves the tie whole (checked by layerSwap
        // itself: no faces through each other, no stretch over 4%), including in its small regions: the face
        // covering a region's sample holds the layer's depth there.
        QFETCH(bool, settledFirst);
        Scene tie = loadExample("tie.ovu");
        if (settledFirst) {
            physics::settle(tie);
        }
        const auto al = layersOf(tie);
        int clicks = 0, index = 0;
        QStringList refused;
        for (const auto& reg : al.regions()) {
            if (reg.layers.size() < 2 || index++ % test::tableStride() != 0) {
                continue;
            }
            ++clicks;
            Scene copy = tie.clone();
            const SwapResult r = layerSwap(copy, reg.sample);
            if (!r.ok) {
                refused << QStringLiteral("(%1, %2): %3")
                               .arg(reg.sample.x())
                               .arg(reg.sample.y())
                               .arg(QString::fromStdString(r.message));
            }
        }
        // At least 90% of the clicks swap. The others are refused, saying why: parts of the tie float
        // several thicknesses above what they cover and drop in the settle, and a sliver of overlap there
        // can slide apart (no longer overlapping at the point) or a fold land through another.
        QVERIFY(clicks >= 30 / test::tableStride());
        // The share refused is the Release suite's to check (a tenth of the clicks says nothing of it).
        QVERIFY2(test::tableStride() > 1 || refused.size() * 10 <= clicks, qPrintable(refused.join("\n")));
    }

    void deterministic() {
        Scene a = loadExample("napkin.ovu"), b = loadExample("napkin.ovu");
        QVERIFY(layerSwap(a, Vec2(0.5, 0.5)).ok);
        QVERIFY(layerSwap(b, Vec2(0.5, 0.5)).ok);
        QVERIFY(a == b);
    }

    void alternativesCycleOnScenes() {
        // Repeated clicks with --alternative: distinct results in nondecreasing score, back to the first
        // after the last. A click on the scarf has 36 valid results (the depths alone, without the settle:
        // this is the search's cycling).
        const Scene original = loadExample("scarf.ovu");
        const Vec2 at(0.22134940745752946, 0.28897596400000003);
        std::vector<double> scores;
        std::vector<LayerOrders> orders;
        SwapOptions counting;
        counting.settle = false;
        counting.countCombinations = true;
        Scene counted = original.clone();
        const SwapResult all = layerSwap(counted, at, counting);
        QVERIFY2(all.ok, all.message.c_str());
        QCOMPARE(all.validCombinations, std::int64_t(36));
        for (const int k : {0, 1, 2, 3, 4, 36}) {
            Scene scene = original.clone();
            SwapOptions options;
            options.settle = false;
            options.alternative = k;
            const SwapResult r = layerSwap(scene, at, options);
            QVERIFY2(r.ok, r.message.c_str());
            scores.push_back(r.score);
            orders.push_back(r.orders);
        }
        for (int k = 1; k < 5; ++k) {
            QVERIFY(scores[k] >= scores[k - 1]);
            QVERIFY(orders[k] != orders[k - 1]);
        }
        QCOMPARE(orders[5], orders[0]);
    }

    void cli() {
        QTemporaryDir dir;
        const QString out = dir.filePath("out.ovu");
        QProcess p;
        p.start(OVERUNDER_CLI, {"swap", QString(OVERUNDER_EXAMPLES_DIR) + "/napkin.ovu", "--at", "0.5,0.5",
                                "-o", out, "--count", "--json"});
        QVERIFY(p.waitForFinished(test::processTimeoutMs));
        QCOMPARE(p.exitCode(), 0);
        const auto j = nlohmann::json::parse(p.readAllStandardOutput().toStdString());
        QCOMPARE(j["valid_combinations"].get<int>(), 1);
        QCOMPARE(j["flipped_pairs"].get<int>(), 7); // turned over: six pairs on the quarter, one on the strip
        QCOMPARE(j["regions"].get<int>(), 2);
        QCOMPARE(j["layers"].get<int>(), 6);
        for (const char* key : {"planar_map", "search", "depth", "settle"}) {
            QVERIFY(j["timing_ms"].contains(key));
        }
        const auto saved = loadScene(out.toStdString());
        QVERIFY(saved.ok());
        // Exhaustive gives the same score.
        QProcess q;
        q.start(OVERUNDER_CLI, {"swap", QString(OVERUNDER_EXAMPLES_DIR) + "/napkin.ovu", "--at", "0.5,0.5",
                                "-o", out, "--solver", "exhaustive", "--json"});
        QVERIFY(q.waitForFinished(test::processTimeoutMs));
        QCOMPARE(q.exitCode(), 0);
        QCOMPARE(nlohmann::json::parse(q.readAllStandardOutput().toStdString())["score"].get<double>(),
                 j["score"].get<double>());
        // Bad input and refusals.
        for (const QStringList& args :
             {QStringList{"swap", QString(OVERUNDER_EXAMPLES_DIR) + "/napkin.ovu", "--at", "x,1", "-o", out},
              QStringList{"swap", QString(OVERUNDER_EXAMPLES_DIR) + "/napkin.ovu", "--at", "0.5,0.5", "-o",
                          out, "--solver", "beam"}}) {
            QProcess bad;
            bad.start(OVERUNDER_CLI, args);
            QVERIFY(bad.waitForFinished(test::processTimeoutMs));
            QCOMPARE(bad.exitCode(), 2);
        }
        QProcess none;
        none.start(OVERUNDER_CLI,
                   {"swap", QString(OVERUNDER_EXAMPLES_DIR) + "/napkin.ovu", "--at", "9,9", "-o", out});
        QVERIFY(none.waitForFinished(test::processTimeoutMs));
        QCOMPARE(none.exitCode(), 1);
        QVERIFY(none.readAllStandardError().contains("nothing to swap"));
    }

    void randomRopeScenes() {
        std::mt19937 rng(99);
        int compared = 0;
        for (int trial = 0; trial < 20; ++trial) {
            const Scene scene = randomRopes(rng, 4, 2);
            const auto al = layersOf(scene);
            for (const auto& r : al.regions()) {
                if (r.layers.size() >= 2) {
                    const LayerProblem p = buildLayerProblem(al, r.id);
                    QCOMPARE(p.droppedConstraints, 0);
                    compareSolvers(p, "random ropes");
                    ++compared;
                    break;
                }
            }
        }
        QVERIFY(compared >= 10);
    }

    void ropeAndRailSwapAtTheirCrossing() {
        // A rope lying on the ground under a rail (its axis 2.2 above the ground): a click where they cross
        // lifts the rope over the rail (the rail holds its place: the rope is drawn in over it), and a
        // second click there puts it back under. Each result is whole and identify counts the turn (one
        // under the rail, none over it). A rail much higher than this needs more rope drawn in across the
        // ground than a swap's settle slides in: the swap is refused, as stretched (docs/FORMAT.md,
        // fixtures).
        const double r = 0.5;
        const Fixture rail = test::rail(2.2, 0.6);
        Scene scene;
        scene.objects.push_back(test::fixtureObject("rail", rail));
        scene.objects.push_back(
            test::ropeObject("rope", testing::straight({-12, 0, r}, {12, 0, r}, 0.5 * r), r));
        const auto heightAtRail = [&] {
            double z = 0.0;
            for (const Vec3& p : scene.objects[1].rope().points) {
                z = std::abs(p.x()) < 0.2 ? p.z() : z;
            }
            return z;
        };
        for (const bool toOver : {true, false}) {
            const Scene before = scene.clone();
            const SwapResult result = layerSwap(scene, Vec2(0, 0));
            QVERIFY2(result.ok, result.message.c_str());
            QCOMPARE(scene.objects[0].fixture(), rail);
            QVERIFY2(toOver ? heightAtRail() > 2.8 + 0.75 * r : heightAtRail() + r < 1.6,
                     qPrintable(QString::number(heightAtRail())));
            const check::CheckReport whole = check::checkScene(scene, {}, &before);
            QVERIFY2(whole.whole(), qPrintable(test::joined(whole.problems(scene))));
            const knot::KnotIdentification id = knot::identify(scene);
            QCOMPARE(int(id.fixtureLinking.size()), 1);
            QCOMPARE(std::abs(id.fixtureLinking.front().value), toOver ? 0 : 1);
        }
    }
};

QTEST_APPLESS_MAIN(TestSwap)
#include "test_swap.moc"

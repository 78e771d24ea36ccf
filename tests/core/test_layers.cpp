// Apparent layers (section 4.1.1): regions, layers top first, boundary classification, list graph.

#include "LayerTestScenes.h"
#include "TestSupport.h"
#include "layers/ApparentLayers.h"

#include <QProcess>
#include <QtTest/QtTest>
#include <nlohmann/json.hpp>
#include <set>

using namespace ou;
using namespace ou::layers;
using namespace ou::testing;

namespace {

std::vector<const Region*> multiLayer(const ApparentLayers& al) {
    std::vector<const Region*> out;
    for (const Region& r : al.regions()) {
        if (r.layers.size() >= 2) {
            out.push_back(&r);
        }
    }
    return out;
}

/// How many separate laps of objects cover a point, straight from the geometry (not from the map).
int coverageAt(const Scene& scene, const Vec2& p) {
    int count = 0;
    for (const SceneObject& o : scene.objects) {
        if (!o.active) {
            continue;
        }
        if (o.isRope()) {
            const Rope& r = o.rope();
            const int n = int(r.points.size());
            const int segs = r.closed ? n : n - 1;
            // Covered segments, grouped into laps: parts less than 2.5 r apart along the rope are one lap
            // (the inside of a bend), as DESIGN.md's layers are.
            double length = 0.0;
            for (int k = 0; k < segs; ++k) {
                length += (r.points[(k + 1) % n] - r.points[k]).head<2>().norm();
            }
            const int gap = std::max(1, int(std::ceil(2.5 * r.radius / (length / segs))));
            std::vector<int> covered;
            for (int k = 0; k < segs; ++k) {
                const Vec2 a = r.points[k].head<2>(), b = r.points[(k + 1) % n].head<2>();
                const double t =
                    std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
                if ((a + t * (b - a) - p).norm() < r.radius) {
                    covered.push_back(k);
                }
            }
            int runs = covered.empty() ? 0 : 1;
            for (std::size_t i = 1; i < covered.size(); ++i) {
                runs += covered[i] - covered[i - 1] > gap ? 1 : 0;
            }
            if (r.closed && runs > 1 && covered.front() + segs - covered.back() <= gap) {
                --runs;
            }
            count += runs;
        } else {
            // Laps of a cloth: faces containing p, grouped by shared vertices.
            const Cloth& c = o.cloth();
            std::vector<int> faces;
            for (int f = 0; f < int(c.faces.size()); ++f) {
                const auto& t = c.faces[f];
                const Vec2 a = c.vertices[t[0]].head<2>(), b = c.vertices[t[1]].head<2>(),
                           d = c.vertices[t[2]].head<2>();
                const auto cr = [](Vec2 u, Vec2 v) { return u.x() * v.y() - u.y() * v.x(); };
                const double area = cr(b - a, d - a);
                const double w0 = cr(b - p, d - p) / area, w1 = cr(d - p, a - p) / area, w2 = 1 - w0 - w1;
                if (std::min({w0, w1, w2}) > 1e-9) {
                    faces.push_back(f);
                }
            }
            count += int(faces.size()); // p is generic: strictly inside one face per lap
        }
    }
    return count;
}

/// Height of a layer above a point, from the geometry of its fractions; NaN where none is above it.
double layerHeightAt(const Scene& scene, const Layer& layer, const Vec2& p) {
    const SceneObject& o = scene.objects[layer.object];
    if (o.isRope()) {
        const Rope& r = o.rope();
        const int n = int(r.points.size());
        double best = INFINITY, z = NAN;
        for (int k : layer.segments) {
            const Vec3 a = r.points[k], b = r.points[(k + 1) % n];
            const Vec2 a2 = a.head<2>(), b2 = b.head<2>();
            const double t =
                std::clamp((p - a2).dot(b2 - a2) / std::max((b2 - a2).squaredNorm(), 1e-300), 0.0, 1.0);
            const double d = (a2 + t * (b2 - a2) - p).norm();
            if (d < best) {
                best = d;
                z = a.z() + t * (b.z() - a.z());
            }
        }
        return z;
    }
    const Cloth& c = o.cloth();
    for (int f : layer.fractions) {
        const auto& t = c.faces[f];
        const Vec2 a = c.vertices[t[0]].head<2>(), b = c.vertices[t[1]].head<2>(),
                   d = c.vertices[t[2]].head<2>();
        const auto cr = [](Vec2 u, Vec2 v) { return u.x() * v.y() - u.y() * v.x(); };
        const double area = cr(b - a, d - a);
        const double w0 = cr(b - p, d - p) / area, w1 = cr(d - p, a - p) / area, w2 = 1 - w0 - w1;
        if (std::min({w0, w1, w2}) > -1e-9) {
            return w0 * c.vertices[t[0]].z() + w1 * c.vertices[t[1]].z() + w2 * c.vertices[t[2]].z();
        }
    }
    return NAN;
}

/// The invariants every scene must satisfy.
void checkInvariants(const Scene& scene, const ApparentLayers& al, unsigned seed) {
    const PlanarMap& map = al.planarMap();
    QCOMPARE(map.vertexCount - int(map.edges.size()) + int(map.faces.size()), 1 + map.components);
    // Region areas sum to the area covered: compare with a grid estimate from the geometry.
    const Bounds b = scene.bounds();
    if (b.empty()) {
        return;
    }
    const int n = 120;
    const Vec2 lo = b.min.head<2>(), size = (b.max - b.min).head<2>();
    int covered = 0, agree = 0;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(0.05, 0.95);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const Vec2 p = lo + Vec2((i + jitter(rng)) / n * size.x(), (j + jitter(rng)) / n * size.y());
            const int laps = coverageAt(scene, p);
            const int region = al.regionAt(p.x(), p.y());
            covered += laps > 0 ? 1 : 0;
            const int layers = region >= 0 ? int(al.regions()[region].layers.size()) : 0;
            agree += layers == laps ? 1 : 0;
            if (region >= 0 && layers == laps) {
                // The depth order of the region holds here too.
                const auto& ls = al.regions()[region].layers;
                for (std::size_t k = 0; k + 1 < ls.size(); ++k) {
                    const double za = layerHeightAt(scene, ls[k], p), zb = layerHeightAt(scene, ls[k + 1], p);
                    if (std::isfinite(za) && std::isfinite(zb)) {
                        QVERIFY2(za > zb - 1e-9,
                                 qPrintable(QString("region %1 at (%2, %3): layer %4 not above %5")
                                                .arg(region)
                                                .arg(p.x())
                                                .arg(p.y())
                                                .arg(k)
                                                .arg(k + 1)));
                    }
                }
            }
        }
    }
    double sum = 0.0;
    for (const Region& r : al.regions()) {
        sum += r.area;
        QVERIFY(r.area > 0.0);
        QCOMPARE(al.regionAt(r.sample.x(), r.sample.y()), r.id);
        for (std::size_t k = 0; k + 1 < r.layers.size(); ++k) {
            QVERIFY(r.layers[k].depth >= r.layers[k + 1].depth);
        }
        for (const RegionEdge& e : r.edges) {
            QCOMPARE(e.layers.size(), r.layers.size());
            for (const LayerBoundary& lb : e.layers) {
                if (lb.kind == LayerCrossing::Continues) {
                    QVERIFY(e.neighbour >= 0 && lb.layer >= 0 &&
                            lb.layer < int(al.regions()[e.neighbour].layers.size()));
                } else if (lb.kind == LayerCrossing::Folds) {
                    QVERIFY(lb.layer >= 0 && lb.layer < int(r.layers.size()));
                }
            }
        }
    }
    const double cellArea = size.x() * size.y() / (n * n);
    const double estimate = covered * cellArea;
    QVERIFY2(std::abs(sum - estimate) <= 0.05 * estimate + 4 * n * cellArea,
             qPrintable(QString("regions %1, covered %2").arg(sum).arg(estimate)));
    // The number of layers matches the geometry almost everywhere (the rope outline is a polygon, so grid
    // points within a hair of a rope's edge may differ).
    QVERIFY2(agree >= 0.99 * n * n, qPrintable(QString("%1 of %2 points agree").arg(agree).arg(n * n)));
}

} // namespace

class TestLayers : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void twoCrossingRopes_data() {
        QTest::addColumn<bool>("aOver");
        QTest::newRow("a over b") << true;
        QTest::newRow("b over a") << false;
    }
    void twoCrossingRopes() {
        QFETCH(bool, aOver);
        const Scene scene = crossingRopes(aOver);
        const ApparentLayers al(scene);
        const auto multi = multiLayer(al);
        QCOMPARE(int(multi.size()), 1);
        const Region& x = *multi[0];
        QCOMPARE(int(x.layers.size()), 2);
        QCOMPARE(x.layers[0].object, aOver ? 0 : 1);
        QCOMPARE(al.regionAt(0.0, 0.0), x.id);
        QVERIFY(std::abs(x.area - 0.04) < 0.002); // a 2r x 2r square
        // Four arms, each one layer; the crossing's top layer continues into two of them and ends at two.
        QCOMPARE(int(al.regions().size()), 5);
        int continues = 0, ends = 0;
        for (const RegionEdge& e : x.edges) {
            if ((e.b - e.a).norm() < 1e-9) {
                continue; // a corner where two outlines meet within rounding
            }
            (e.layers[0].kind == LayerCrossing::Continues ? continues : ends) += 1;
            QVERIFY(e.layers[0].kind != LayerCrossing::Folds);
            QVERIFY(e.layers[0].kind != e.layers[1].kind);
        }
        QVERIFY(continues > 0 && ends > 0);
        QVERIFY(al.listGraph().empty());
        checkInvariants(scene, al, 1);
    }

    void inactiveObjectsAreLeftOut() {
        Scene scene = crossingRopes();
        scene.objects[1].active = false;
        const ApparentLayers al(scene);
        QVERIFY(multiLayer(al).empty());
        QCOMPARE(int(al.regions().size()), 1);
        QCOMPARE(al.regionAt(0.0, 0.5), -1);
    }

    void threeStrandsNearOnePoint() {
        Scene scene;
        const double r = 0.1;
        scene.objects.push_back(
            straightRope("a", {-1, 0}, {1, 0}, r, [&](double s) { return bump(s, 0.5, 4 * r, 0.15); }));
        scene.objects.push_back(straightRope("b", {-0.7, -0.7}, {0.72, 0.7}, r,
                                             [&](double s) { return bump(s, 0.5, 2 * r, 0.15); }));
        scene.objects.push_back(straightRope("c", {0.69, -0.72}, {-0.7, 0.7}, r, [](double) { return 0.0; }));
        const ApparentLayers al(scene);
        const int centre = al.regionAt(0.0, 0.0);
        QVERIFY(centre >= 0);
        const auto& ls = al.regions()[centre].layers;
        QCOMPARE(int(ls.size()), 3);
        QCOMPARE(ls[0].object, 0);
        QCOMPARE(ls[1].object, 1);
        QCOMPARE(ls[2].object, 2);
        // Around the centre, two-layer regions join it in the list graph.
        QVERIFY(al.listGraphComponent(centre).size() > 1);
        checkInvariants(scene, al, 2);
    }

    void torusKnots_data() {
        QTest::addColumn<int>("q");
        QTest::newRow("trefoil") << 3;
        QTest::newRow("cinquefoil") << 5;
    }
    void torusKnots() {
        QFETCH(int, q);
        const Scene scene = torusKnot(q);
        const ApparentLayers al(scene);
        const auto multi = multiLayer(al);
        QCOMPARE(int(multi.size()), q); // one two-layer region per crossing
        for (const Region* r : multi) {
            QCOMPARE(int(r->layers.size()), 2);
            QVERIFY(r->layers[0].depth > r->layers[1].depth + 0.1);
            QCOMPARE(r->layers[0].object, 0);
            QCOMPARE(r->layers[1].object, 0);
        }
        QVERIFY(al.listGraph().empty());
        checkInvariants(scene, al, 3);
    }

    void napkinFoldedInHalf() {
        const Scene scene = loadExample("napkin-half.ovu");
        const ApparentLayers al(scene);
        QCOMPARE(int(al.regions().size()), 1);
        const Region& r = al.regions()[0];
        QCOMPARE(int(r.layers.size()), 2);
        QVERIFY(std::abs(r.area - 2.0) < 1e-9);
        int folds = 0;
        for (const RegionEdge& e : r.edges) {
            const bool onFold = std::abs(e.a.x() - 1.0) < 1e-9 && std::abs(e.b.x() - 1.0) < 1e-9;
            for (std::size_t k = 0; k < 2; ++k) {
                if (onFold) {
                    QCOMPARE(e.layers[k].kind, LayerCrossing::Folds);
                    QCOMPARE(e.layers[k].layer, int(1 - k));
                    ++folds;
                } else {
                    QCOMPARE(e.layers[k].kind, LayerCrossing::Ends);
                }
            }
        }
        QVERIFY(folds > 0);
        checkInvariants(scene, al, 4);
    }

    void napkinInQuarters() {
        // The napkin folded twice. Its second fold (y = 1) folds a stack of two, so its outer fold (layers 0
        // and 3) wraps round the inner one (1 and 2), the outer crease two thicknesses further out: beyond
        // the quarter, a strip of two layers along y = 1.
        const Scene scene = loadExample("napkin.ovu");
        const ApparentLayers al(scene);
        QCOMPARE(int(al.regions().size()), 2);
        const Region& quarter = al.regions()[al.regionAt(0.5, 0.5)];
        const Region& strip = al.regions()[al.regionAt(0.5, 1.02)];
        QCOMPARE(int(quarter.layers.size()), 4);
        QCOMPARE(int(strip.layers.size()), 2);
        QVERIFY(std::abs(quarter.area - 1.0) < 0.01);
        QVERIFY2(std::abs(strip.area - 0.04) < 0.005, qPrintable(QString::number(strip.area)));
        // On x = 1 the folds are disjoint (0-1, 2-3); on y = 1 the inner fold folds (1-2) and the outer
        // layers go on into the strip; elsewhere the napkin ends.
        int inner = 0, continuing = 0;
        for (const RegionEdge& e : quarter.edges) {
            const bool onX = std::abs(e.a.x() - 1.0) < 1e-9 && std::abs(e.b.x() - 1.0) < 1e-9;
            const bool onY = e.neighbour == strip.id; // y = 1, and its corner at (1, 1.02)
            for (int k = 0; k < 4; ++k) {
                const LayerBoundary lb = e.layers[k];
                if (onX) {
                    QCOMPARE(lb.kind, LayerCrossing::Folds);
                    QCOMPARE(lb.layer, k ^ 1);
                } else if (onY && (k == 1 || k == 2)) {
                    QCOMPARE(lb.kind, LayerCrossing::Folds);
                    QCOMPARE(lb.layer, 3 - k);
                    ++inner;
                } else if (onY) {
                    QCOMPARE(lb.kind, LayerCrossing::Continues);
                    ++continuing;
                } else {
                    QCOMPARE(lb.kind, LayerCrossing::Ends);
                }
            }
        }
        QVERIFY(inner > 0 && continuing > 0);
        // The strip's two layers are the outer fold: they fold into each other at its far side.
        int outer = 0;
        for (const RegionEdge& e : strip.edges) {
            if (e.neighbour < 0 && std::min(e.a.y(), e.b.y()) > 1.0 + 0.02 - 1e-9) { // the far side
                QCOMPARE(e.layers[0].kind, LayerCrossing::Folds);
                QCOMPARE(e.layers[0].layer, 1);
                ++outer;
            }
        }
        QVERIFY(outer > 0);
        checkInvariants(scene, al, 5);
    }

    void spiral() {
        const Scene scene = loadExample("spiral.ovu");
        const ApparentLayers al(scene);
        QCOMPARE(int(al.regions().size()), 4);
        QCOMPARE(al.layerCount(), 7);
        // One sheet (no folds); where laps overlap, one layer per lap, all of the same sheet.
        for (const Region& r : al.regions()) {
            for (const Layer& l : r.layers) {
                QCOMPARE(l.sheet, 0);
            }
        }
        QCOMPARE(int(al.listGraph().size()), 1);
        checkInvariants(scene, al, 6);
    }

    void cards() {
        const Scene scene = loadExample("cards.ovu");
        const ApparentLayers al(scene);
        const auto multi = multiLayer(al);
        QCOMPARE(int(multi.size()), 3);
        // A over B, B over C, C over A.
        std::set<std::pair<int, int>> over;
        for (const Region* r : multi) {
            QCOMPARE(int(r->layers.size()), 2);
            over.insert({r->layers[0].object, r->layers[1].object});
        }
        QCOMPARE(over, (std::set<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 0}}));
        checkInvariants(scene, al, 7);
    }

    void examplesKeepInvariants_data() {
        QTest::addColumn<QString>("file");
        for (const char* f : {"scarf.ovu", "ribbon.ovu", "tie.ovu"}) {
            QTest::newRow(f) << f;
        }
    }
    void examplesKeepInvariants() {
        QFETCH(QString, file);
        const Scene scene = loadExample(file.toStdString());
        QVERIFY(!scene.objects.empty());
        const ApparentLayers al(scene);
        QVERIFY(multiLayer(al).size() >= 10);
        checkInvariants(scene, al, 8);
    }

    void randomRopeScenes() {
        std::mt19937 rng(42);
        for (int trial = 0; trial < 8; ++trial) {
            const Scene scene = randomRopes(rng, 4, 2);
            const ApparentLayers al(scene);
            checkInvariants(scene, al, 100 + trial);
        }
    }

    void degenerateInputs() {
        // Coincident ropes, ropes touching side by side, a rope along a cloth's edge, coincident cloths.
        Scene scene;
        const double r = 0.1;
        scene.objects.push_back(straightRope("a", {-1, 0}, {1, 0}, r, [](double) { return 0.0; }));
        scene.objects.push_back(straightRope("b", {-1, 0}, {1, 0}, r, [&](double) { return 2 * r; }));
        scene.objects.push_back(straightRope("c", {-1, 2 * r}, {1, 2 * r}, r, [](double) { return 0.0; }));
        scene.objects.push_back(straightRope("d", {-1, -1 + r}, {1, -1 + r}, r, [](double) { return 0.0; }));
        scene.objects.push_back(flatCloth("e", {-1, -1}, 2.0, 0.4));
        scene.objects.push_back(flatCloth("f", {-1, -1}, 2.0, 0.5));
        const ApparentLayers al(scene);
        const int at = al.regionAt(0.0, 0.0);
        QVERIFY(at >= 0);
        QCOMPARE(int(al.regions()[at].layers.size()), 4); // f, e, b, a
        QCOMPARE(al.regions()[at].layers[0].object, 5);
        QCOMPARE(al.regions()[at].layers[3].object, 0);
        checkInvariants(scene, al, 9);
        // An empty scene and a scene of inactive objects give an empty structure.
        const ApparentLayers none(Scene{});
        QVERIFY(none.regions().empty());
        QCOMPARE(none.regionAt(0, 0), -1);
    }

    void rebuildAfterChange() {
        Scene scene = crossingRopes(true);
        ApparentLayers al(scene);
        QCOMPARE(al.regions()[al.regionAt(0, 0)].layers[0].object, 0);
        for (Vec3& p : scene.objects[0].rope().points) {
            p.z() = 0.1;
        }
        for (Vec3& p : scene.objects[1].rope().points) {
            p.z() = 0.3;
        }
        al.rebuild(scene);
        QCOMPARE(al.regions()[al.regionAt(0, 0)].layers[0].object, 1);
    }

    void cliPrintsTheJson() {
        QProcess cli;
        cli.start(OVERUNDER_CLI, {"layers", QString(OVERUNDER_EXAMPLES_DIR) + "/scarf.ovu", "--json"});
        QVERIFY(cli.waitForFinished(test::processTimeoutMs));
        QCOMPARE(cli.exitCode(), 0);
        const auto j = nlohmann::json::parse(cli.readAllStandardOutput().toStdString());
        const Scene scene = loadExample("scarf.ovu");
        const ApparentLayers al(scene);
        QCOMPARE(j["regions"].size(), al.regions().size());
        QCOMPARE(j["edges"].size(), al.listGraph().size());
        QVERIFY(j["timing_ms"].contains("planar_map") && j["timing_ms"].contains("list_graph"));
        for (std::size_t i = 0; i < al.regions().size(); ++i) {
            const auto& jr = j["regions"][i];
            QCOMPARE(jr["id"].get<int>(), int(i));
            QCOMPARE(jr["layers"].size(), al.regions()[i].layers.size());
            QVERIFY(jr["layers"][0].contains("object") && jr["layers"][0].contains("fractions") &&
                    jr["layers"][0].contains("depth"));
            QCOMPARE(jr["sample"].size(), std::size_t(2));
        }
        // Bad input: a clear message and exit code 2.
        QProcess bad;
        bad.start(OVERUNDER_CLI, {"layers", "/nonexistent/scene.ovu"});
        QVERIFY(bad.waitForFinished(test::processTimeoutMs));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(!bad.readAllStandardError().isEmpty());
    }
};

QTEST_APPLESS_MAIN(TestLayers)
#include "test_layers.moc"

// The planar map (CGAL arrangement behind PlanarMap.h): exact handling of degenerate input.

#include "layers/PlanarMap.h"

#include <QtTest/QtTest>
#include <cmath>
#include <random>

using namespace ou::layers;

namespace {

std::vector<MapSegment> square(double x, double y, double s) {
    return {{{x, y}, {x + s, y}},
            {{x + s, y}, {x + s, y + s}},
            {{x + s, y + s}, {x, y + s}},
            {{x, y + s}, {x, y}}};
}

void checkEuler(const PlanarMap& map) {
    QCOMPARE(map.vertexCount - int(map.edges.size()) + int(map.faces.size()), 1 + map.components);
}

double boundedArea(const PlanarMap& map) {
    double sum = 0.0;
    for (const auto& f : map.faces) {
        sum += f.area;
    }
    return sum;
}

int boundedFaces(const PlanarMap& map) {
    int n = 0;
    for (const auto& f : map.faces) {
        n += f.unbounded ? 0 : 1;
    }
    return n;
}

} // namespace

class TestPlanarMap : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void emptyInput() {
        const PlanarMap map = buildPlanarMap({});
        QCOMPARE(int(map.faces.size()), 1);
        QVERIFY(map.faces[0].unbounded);
        QCOMPARE(map.vertexCount, 0);
    }

    void square_() {
        const PlanarMap map = buildPlanarMap(square(0, 0, 2));
        QCOMPARE(boundedFaces(map), 1);
        QCOMPARE(int(map.edges.size()), 4);
        QVERIFY(std::abs(boundedArea(map) - 4.0) < 1e-12);
        checkEuler(map);
        for (const auto& e : map.edges) {
            QVERIFY(e.faceLeft != e.faceRight);
        }
    }

    void duplicateAndOverlappingSegments() {
        // Two folds on the same line (a napkin folded twice): the same square three times, plus a segment
        // overlapping one side partly.
        auto segs = square(0, 0, 1);
        auto again = square(0, 0, 1);
        segs.insert(segs.end(), again.begin(), again.end());
        segs.insert(segs.end(), again.begin(), again.end());
        segs.push_back({{0.25, 0.0}, {0.75, 0.0}});
        segs.push_back({{0.5, 0.0}, {1.5, 0.0}});
        const PlanarMap map = buildPlanarMap(segs);
        QCOMPARE(boundedFaces(map), 1);
        QVERIFY(std::abs(boundedArea(map) - 1.0) < 1e-12);
        checkEuler(map);
    }

    void touchingSquaresAndVertexOnEdge() {
        auto segs = square(0, 0, 1);
        auto b = square(1, 0.25, 0.5); // shares part of the side x = 1: vertices on an edge
        segs.insert(segs.end(), b.begin(), b.end());
        auto c = square(2, 0, 1); // touches b only at ... nothing; touches a corner of nothing
        segs.insert(segs.end(), c.begin(), c.end());
        segs.push_back({{1.5, 0.5}, {2.0, 0.5}}); // a segment ending on c's edge: vertex on edge
        const PlanarMap map = buildPlanarMap(segs);
        QCOMPARE(boundedFaces(map), 3);
        QVERIFY(std::abs(boundedArea(map) - (1.0 + 0.25 + 1.0)) < 1e-12);
        checkEuler(map);
        QCOMPARE(map.components, 1);
    }

    void holes() {
        auto segs = square(0, 0, 4);
        auto inner = square(1, 1, 1);
        segs.insert(segs.end(), inner.begin(), inner.end());
        const PlanarMap map = buildPlanarMap(segs);
        QCOMPARE(boundedFaces(map), 2);
        bool found = false;
        for (const auto& f : map.faces) {
            if (!f.unbounded && f.rings.size() == 2) {
                found = true;
                QVERIFY(std::abs(f.area - 15.0) < 1e-12);
            }
        }
        QVERIFY(found);
        QCOMPARE(map.components, 2);
        checkEuler(map);
    }

    void degenerateSegmentsAreSkipped() {
        auto segs = square(0, 0, 1);
        segs.push_back({{0.5, 0.5}, {0.5, 0.5}});
        segs.push_back({{NAN, 0.0}, {1.0, 1.0}});
        segs.push_back({{0.0, 0.0}, {INFINITY, 1.0}});
        const PlanarMap map = buildPlanarMap(segs);
        QCOMPARE(boundedFaces(map), 1);
        checkEuler(map);
    }

    void nearlyParallelAndConcurrent() {
        // Many segments through one point, and nearly parallel pairs: exact constructions keep it consistent.
        std::vector<MapSegment> segs;
        for (int i = 0; i < 12; ++i) {
            const double a = M_PI * i / 12;
            segs.push_back({{-std::cos(a), -std::sin(a)}, {std::cos(a), std::sin(a)}});
        }
        segs.push_back({{-1, 0.3}, {1, 0.3 + 1e-13}});
        segs.push_back({{-1, 0.3}, {1, 0.3}});
        const PlanarMap map = buildPlanarMap(segs);
        checkEuler(map);
    }

    void randomSegmentsKeepEuler() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<MapSegment> segs;
            for (int i = 0; i < 40; ++i) {
                // Snap some coordinates to a coarse grid to force collinear overlaps and shared endpoints.
                auto p = [&] {
                    double x = u(rng), y = u(rng);
                    if (u(rng) < 0.5) {
                        x = std::round(x * 4) / 4;
                        y = std::round(y * 4) / 4;
                    }
                    return Point2(x, y);
                };
                segs.push_back({p(), p()});
            }
            const PlanarMap map = buildPlanarMap(segs);
            checkEuler(map);
            for (const auto& f : map.faces) {
                QVERIFY(f.area >= 0.0);
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestPlanarMap)
#include "test_planar_map.moc"

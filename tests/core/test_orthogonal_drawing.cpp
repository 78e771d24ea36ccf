// The grid drawing `new` lays knots out from: every diagram of the table drawn plane (no two segments meet
// but at a crossing or a bend of their own arc), each crossing's four arcs leaving it at right angles in the
// code's order round it, compact, a twist drawn as a row; a rotation system that is no plane 4-valent graph
// gives no drawing.

#include "TestSupport.h"
#include "knot/Identify.h"
#include "knot/KnotLayout.h"
#include "knot/OrthogonalDrawing.h"

#include <QtTest/QtTest>
#include <cmath>

using namespace ou;

namespace {

/// The direction (0 east, 1 north, 2 west, 3 south) from p to q on the grid, or −1 when they are not on one
/// grid line or are the same point.
int directionOf(const Vec2& p, const Vec2& q) {
    const Vec2 d = q - p;
    if (d.y() == 0 && d.x() != 0) {
        return d.x() > 0 ? 0 : 2;
    }
    if (d.x() == 0 && d.y() != 0) {
        return d.y() > 0 ? 1 : 3;
    }
    return -1;
}

struct Segment {
    Vec2 a, b;
    int edge = 0, index = 0; ///< its edge, and its place along the edge from the tail
};

/// Whether two axis-parallel segments share any point, and if they do, the one point when it is only one.
bool meet(const Segment& s, const Segment& t, std::optional<Vec2>& only) {
    const Vec2 sLow = s.a.cwiseMin(s.b), sHigh = s.a.cwiseMax(s.b);
    const Vec2 tLow = t.a.cwiseMin(t.b), tHigh = t.a.cwiseMax(t.b);
    const Vec2 low = sLow.cwiseMax(tLow), high = sHigh.cwiseMin(tHigh);
    if (low.x() > high.x() || low.y() > high.y()) {
        return false;
    }
    only = low == high ? std::optional(low) : std::nullopt;
    return true;
}

/// What is wrong with `drawing` as a plane orthogonal drawing of `g` on the grid, or empty.
std::string problemWith(const knot::PlaneRotation& g, const knot::OrthogonalDrawing& drawing) {
    if (int(drawing.vertex.size()) != g.vertices || drawing.bends.size() != g.edges.size()) {
        return "a vertex or an edge is missing";
    }
    std::vector<Vec2> all = drawing.vertex;
    for (const auto& bends : drawing.bends) {
        all.insert(all.end(), bends.begin(), bends.end());
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        const Vec2& p = all[i];
        if (p.x() != std::round(p.x()) || p.y() != std::round(p.y()) || p.x() < 0 || p.y() < 0 ||
            p.x() > drawing.width || p.y() > drawing.height) {
            return "a point off the grid";
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (all[j] == p) {
                return "two points of the drawing at one place";
            }
        }
    }
    std::vector<Segment> segments;
    std::vector<int> leaves(2 * g.edges.size()); // the direction each dart leaves its vertex in
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
        std::vector<Vec2> line = {drawing.vertex[std::size_t(g.edges[e][0])]};
        line.insert(line.end(), drawing.bends[e].begin(), drawing.bends[e].end());
        line.push_back(drawing.vertex[std::size_t(g.edges[e][1])]);
        for (std::size_t i = 0; i + 1 < line.size(); ++i) {
            const int d = directionOf(line[i], line[i + 1]);
            if (d < 0) {
                return "edge " + std::to_string(e) + " leaves the grid lines";
            }
            if (i > 0 && std::abs(d - directionOf(line[i - 1], line[i])) % 2 != 1) {
                return "edge " + std::to_string(e) + " does not turn a right angle at a bend";
            }
            segments.push_back({line[i], line[i + 1], int(e), int(i)});
        }
        leaves[2 * e] = directionOf(line[0], line[1]);
        leaves[2 * e + 1] = directionOf(line[line.size() - 1], line[line.size() - 2]);
    }
    for (int v = 0; v < g.vertices; ++v) {
        const auto& r = g.rotation[std::size_t(v)];
        for (std::size_t s = 0; s < r.size(); ++s) {
            const int here = leaves[std::size_t(r[s])], next = leaves[std::size_t(r[(s + 1) % r.size()])];
            if ((next - here + 4) % 4 != 1) {
                return "the arcs round vertex " + std::to_string(v) + " are not a right angle apart " +
                       "counterclockwise in the code's order";
            }
        }
    }
    for (std::size_t i = 0; i < segments.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            std::optional<Vec2> only;
            if (!meet(segments[i], segments[j], only)) {
                continue;
            }
            const bool atVertex = only && std::find(drawing.vertex.begin(), drawing.vertex.end(), *only) !=
                                              drawing.vertex.end();
            const bool atOwnBend = only && segments[i].edge == segments[j].edge &&
                                   std::abs(segments[i].index - segments[j].index) == 1;
            if (!atVertex && !atOwnBend) {
                return "edges " + std::to_string(segments[i].edge) + " and " +
                       std::to_string(segments[j].edge) + " meet away from a crossing";
            }
        }
    }
    return {};
}

std::optional<knot::OrthogonalDrawing> drawn(const knot::PlaneRotation& g) {
    return knot::drawOrthogonally(g);
}

knot::PlaneRotation rotationOf(knot::KnotSource source, const std::string& text) {
    const knot::KnotReadResult read = knot::readKnot(source, text);
    return read.code ? knot::planeRotation(*read.code) : knot::PlaneRotation{};
}

} // namespace

class TestOrthogonalDrawing : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyTableDiagramIsDrawnPlaneAndSmall() {
        // The diagram `new` takes for every knot of the table (3_1 to 10_165), drawn round its best outer
        // face: plane, its crossings' arcs in the code's order (a mirror image would be another knot), and
        // spanning no more grid units than the knot has crossings (7_4's drawing is 4 by 4).
        int drawnCount = 0, index = 0;
        double widest = 0;
        for (const knot::TableKnot& t : knot::rolfsenTable()) {
            if (t.crossingNumber == 0 || index++ % test::tableStride() != 0) {
                continue;
            }
            const knot::PlaneRotation g = rotationOf(knot::KnotSource::Name, t.name);
            QCOMPARE(g.vertices, t.crossingNumber);
            const auto drawing = drawn(g);
            QVERIFY2(drawing, t.name.c_str());
            const std::string problem = problemWith(g, *drawing);
            QVERIFY2(problem.empty(), (t.name + ": " + problem).c_str());
            const double span = std::max(drawing->width, drawing->height);
            QVERIFY2(span <= t.crossingNumber,
                     qPrintable(QStringLiteral("%1 spans %2 units").arg(t.name.c_str()).arg(span)));
            widest = std::max(widest, span / t.crossingNumber);
            ++drawnCount;
        }
        qInfo("the widest drawing spans %.2f units a crossing", widest);
        QVERIFY(drawnCount >= 248 / test::tableStride());
    }

    void censusKnotsAndLinksAreDrawnPlane_data() {
        QTest::addColumn<int>("source");
        QTest::addColumn<QString>("code");
        const int name = int(knot::KnotSource::Name), pd = int(knot::KnotSource::Pd);
        QTest::newRow("11n_34") << name << "11n_34";
        QTest::newRow("12a_1") << name << "12a_1";
        QTest::newRow("12n_242") << name << "12n_242";
        QTest::newRow("Borromean rings") << name << "Borromean rings";
        QTest::newRow("Whitehead link") << name << "Whitehead link";
        QTest::newRow("3_1#4_1") << name << "3_1#4_1";
        // A kink: an arc from a crossing back to it, round a face of its own.
        QTest::newRow("kinked unknot") << pd << "[[1,1,2,2]]";
        QTest::newRow("kinked trefoil") << pd << "[[1,5,2,4],[3,1,4,6],[5,3,6,7],[7,8,8,2]]";
    }

    void censusKnotsAndLinksAreDrawnPlane() {
        QFETCH(int, source);
        QFETCH(QString, code);
        const knot::PlaneRotation g = rotationOf(knot::KnotSource(source), code.toStdString());
        QVERIFY(g.vertices > 0);
        const auto drawing = drawn(g);
        QVERIFY(drawing);
        const std::string problem = problemWith(g, *drawing);
        QVERIFY2(problem.empty(), problem.c_str());
        QVERIFY2(std::max(drawing->width, drawing->height) <= std::max(g.vertices, 2),
                 qPrintable(QString::number(std::max(drawing->width, drawing->height))));
    }

    void aTwistIsARow() {
        // σ1^n closed: the torus knots and links T(2, n), a twist of n crossings. Its drawing is a row: at
        // most 4 units across however long the twist is, and a unit longer for each crossing (a conformal
        // drawing packed each crossing inside the last).
        for (int n = 2; n <= 11; ++n) {
            std::string word = "1";
            for (int i = 1; i < n; ++i) {
                word += ",1";
            }
            const knot::PlaneRotation g = rotationOf(knot::KnotSource::Braid, word);
            QCOMPARE(g.vertices, n);
            const auto drawing = drawn(g);
            QVERIFY(drawing);
            const std::string problem = problemWith(g, *drawing);
            QVERIFY2(problem.empty(), problem.c_str());
            const double across = std::min(drawing->width, drawing->height),
                         along = std::max(drawing->width, drawing->height);
            QVERIFY2(across <= 4 && along <= std::max(n - 1, 3),
                     qPrintable(QStringLiteral("T(2, %1) is %2 by %3").arg(n).arg(along).arg(across)));
        }
    }

    void whatIsNoPlane4ValentGraphGivesNoDrawing() {
        const knot::PlaneRotation trefoil = rotationOf(knot::KnotSource::Name, "3_1");
        QVERIFY(drawn(trefoil));
        // Two arcs swapped round one crossing: the faces no longer number crossings + 2.
        knot::PlaneRotation swapped = trefoil;
        std::swap(swapped.rotation[0][1], swapped.rotation[0][2]);
        QVERIFY(knot::planeFaces(swapped).size() != trefoil.edges.size() - trefoil.vertices + 2);
        QVERIFY(!drawn(swapped));
        // A dart listed at a vertex it does not leave.
        knot::PlaneRotation misplaced = trefoil;
        std::swap(misplaced.rotation[0][0], misplaced.rotation[1][0]);
        QVERIFY(!drawn(misplaced));
        // A crossing of three arcs.
        knot::PlaneRotation three = trefoil;
        three.rotation[0].pop_back();
        QVERIFY(!drawn(three));
        // No outer face to draw round.
        QVERIFY(!knot::drawOrthogonally(trefoil, {}));
        QVERIFY(!knot::drawOrthogonally(trefoil, {-1, 99}));
    }
};

QTEST_APPLESS_MAIN(TestOrthogonalDrawing)
#include "test_orthogonal_drawing.moc"

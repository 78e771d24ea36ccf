// Tests of the simulation (core/physics): draping, knots that stay tied, a folded napkin that stays folded,
// extreme drags, interpenetrating input, determinism, and `overunder-cli settle`.

#include "RopeChecks.h"
#include "TestSupport.h"
#include "check/SceneCheck.h"
#include "io/SceneFormat.h"
#include "model/Fixture.h"
#include "model/Polyline.h"
#include "physics/Simulator.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

using namespace ou;
using namespace ou::testing;

namespace {

// Largest relative deviation of a segment length from the given spacing of each rope.
double worstSpacing(const Scene& scene, const std::vector<std::vector<double>>& rest) {
    double worst = 0;
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        if (!scene.objects[k].isRope()) {
            continue;
        }
        const Rope& rope = scene.objects[k].rope();
        for (std::size_t i = 0; i < rope.segmentCount(); ++i) {
            const double len = (rope.points[(i + 1) % rope.points.size()] - rope.points[i]).norm();
            worst = std::max(worst, std::abs(len - rest[k][i]) / rest[k][i]);
        }
    }
    return worst;
}

std::vector<std::vector<double>> segmentLengths(const Scene& scene) {
    std::vector<std::vector<double>> out;
    for (const SceneObject& o : scene.objects) {
        std::vector<double> lengths;
        if (o.isRope()) {
            const Rope& rope = o.rope();
            for (std::size_t i = 0; i < rope.segmentCount(); ++i) {
                lengths.push_back((rope.points[(i + 1) % rope.points.size()] - rope.points[i]).norm());
            }
        }
        out.push_back(std::move(lengths));
    }
    return out;
}

bool allFinite(const Scene& scene) {
    for (const SceneObject& o : scene.objects) {
        for (const Vec3& p : o.points()) {
            if (!p.allFinite()) {
                return false;
            }
        }
    }
    return true;
}

// Segment pq crosses triangle abc (strictly: both ends on opposite sides, the crossing inside the face).
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a);
    const double dp = (p - a).dot(n), dq = (q - a).dot(n);
    if (dp * dq >= 0) {
        return false;
    }
    const Vec3 x = p + (q - p) * (dp / (dp - dq));
    const double s1 = (b - a).cross(x - a).dot(n), s2 = (c - b).cross(x - b).dot(n),
                 s3 = (a - c).cross(x - c).dot(n);
    return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
}

bool trianglesIntersect(const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u) {
    for (int e = 0; e < 3; ++e) {
        if (segmentCrossesTriangle(t[e], t[(e + 1) % 3], u[0], u[1], u[2]) ||
            segmentCrossesTriangle(u[e], u[(e + 1) % 3], t[0], t[1], t[2])) {
            return true;
        }
    }
    return false;
}

// Number of pairs of faces (not sharing a vertex) of the cloth that intersect.
int intersectingFacePairs(const Cloth& cloth) {
    int count = 0;
    const auto& v = cloth.vertices;
    for (std::size_t f = 0; f < cloth.faces.size(); ++f) {
        for (std::size_t g = f + 1; g < cloth.faces.size(); ++g) {
            const Face& a = cloth.faces[f];
            const Face& b = cloth.faces[g];
            bool shared = false;
            for (int i : a) {
                for (int j : b) {
                    shared = shared || i == j;
                }
            }
            if (!shared && trianglesIntersect({v[a[0]], v[a[1]], v[a[2]]}, {v[b[0]], v[b[1]], v[b[2]]})) {
                ++count;
            }
        }
    }
    return count;
}

// --- Scenes ------------------------------------------------------------------------------------------------

// A trefoil: the projection (sin t + 2 sin 2t, cos t − 2 cos 2t), alternating over and under, resting at z =
// r with the over-strands raised to 3r at the crossings.
Scene trefoilScene(double r) {
    std::vector<Vec3> curve;
    const double scale = 12 * r;
    for (int k = 0; k < 600; ++k) {
        const double t = 2 * std::numbers::pi * k / 600;
        curve.emplace_back(scale * (std::sin(t) + 2 * std::sin(2 * t)),
                           scale * (std::cos(t) - 2 * std::cos(2 * t)), r);
    }
    Scene scene;
    scene.objects.push_back(ropeObject("trefoil", resampleEvenly(curve, true, 0.9 * r), r, true));
    Rope& rope = scene.objects[0].rope();
    // Crossing events in order along the rope; alternate over and under.
    std::vector<Crossing> cs = crossings(scene);
    std::vector<double> events;
    for (const Crossing& c : cs) {
        events.push_back(c.arcA);
        events.push_back(c.arcB);
    }
    std::sort(events.begin(), events.end());
    const std::vector<double> arc = arcLengths(rope.points, true);
    const double total = arc.back();
    for (std::size_t e = 0; e < events.size(); e += 2) { // every other event is an over-crossing
        for (std::size_t i = 0; i < rope.points.size(); ++i) {
            double d = std::abs(arc[i] - events[e]);
            d = std::min(d, total - d);
            const double width = 5 * r;
            if (d < width) {
                const double bump = 0.5 * (1 + std::cos(std::numbers::pi * d / width));
                rope.points[i].z() = std::max(rope.points[i].z(), r + 2 * r * bump);
            }
        }
    }
    // A rope is as long lifted as lying: its spheres evenly spaced along the lifted curve.
    rope.points = resampleEvenly(rope.points, true, 0.9 * r);
    return scene;
}

// A napkin: a grid of (2m + 1) × (rows) vertices folded in half along the middle column, the upper half lying
// on the lower one a thickness t above it.
Scene foldedNapkin(int m, int rows, double h, double t) {
    Scene scene;
    scene.objects.push_back(
        test::clothObject("napkin", test::gridCloth(2 * m + 1, rows, t, [&](int i, int j) {
                              const double y = j * h;
                              if (i < m) {
                                  return Vec3(i * h, y, 0.5 * t);
                              }
                              if (i == m) {
                                  return Vec3(m * h + 0.5 * t, y, t);
                              }
                              return Vec3((2 * m - i) * h, y, 1.5 * t);
                          })));
    return scene;
}

Scene drapedScene(double r) {
    Scene scene;
    scene.objects.push_back(ropeObject("under", straight({0, -15 * r, r}, {0, 15 * r, r}, 0.9 * r), r));
    scene.objects.push_back(
        ropeObject("over", straight({-15 * r, 0, 3 * r}, {15 * r, 0, 3 * r}, 0.9 * r), r));
    return scene;
}

QByteArray serialized(const Scene& scene) {
    return QByteArray::fromStdString(serializeScene(scene));
}

} // namespace

class TestPhysics : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void drapedRopeRestsOnTheGroundAndOverTheCrossing();
    void knotsStayTied_data();
    void knotsStayTied();
    void foldedNapkinStaysFoldedWithoutIntersections();
    void clothRestsOnARope();
    void extremeDragsStayFiniteAndKeepTheLength();
    void deformableDragMovesTheEndAndTheRestFollows();
    void intactDragMovesTheWholeRope();
    void pinnedPointsHoldWhileTheRestFalls();
    void interpenetratingInputIsPushedApartGently();
    void settleIsDeterministic();
    void settleReportsTheStepLimit();
    void settleStopsAtItsDeadline();
    void settledSceneSleeps();
    void cliSettle();
    void cliSettleRejectsBadInput();
    void cliSettleTimeLimit();
    void ropeDrapesOverARail();
    void ropeRoundAPostStaysRoundIt();
    void ropeRestsOnARingAndNothingEntersIt();
};

namespace {

/// The deepest any rope sphere lies inside any fixture, as a fraction of its radius (0 when none does).
double deepestInFixtures(const Scene& scene) {
    double deepest = 0.0;
    for (const SceneObject& f : scene.objects) {
        if (!f.isFixed()) {
            continue;
        }
        for (const SceneObject& o : scene.objects) {
            if (!o.isRope()) {
                continue;
            }
            for (const Vec3& p : o.rope().points) {
                deepest = std::max(deepest, 1.0 - fixtureDistance(f.fixture(), p).distance / o.rope().radius);
            }
        }
    }
    return deepest;
}

/// How many times the rope turns round the vertical line through `axis`, seen from above.
double turnsRound(const Rope& rope, const Vec2& axis) {
    double angle = 0.0;
    for (std::size_t i = 0; i + 1 < rope.points.size(); ++i) {
        const Vec2 a = rope.points[i].head<2>() - axis, b = rope.points[i + 1].head<2>() - axis;
        angle += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    return angle / (2.0 * std::numbers::pi);
}

} // namespace

void TestPhysics::ropeDrapesOverARail() {
    // A rope dropped across a rail 3 above the ground (radius 0.8) hangs over it: its middle rests on the
    // rail's top, both ends come down to the ground, nothing of it inside the rail, and the rail stays.
    const double r = 0.5;
    Scene scene;
    const Fixture rail = test::rail(3.0, 0.8);
    scene.objects.push_back(test::fixtureObject("rail", rail));
    scene.objects.push_back(ropeObject("rope", straight({-10, 0, 4.4}, {10, 0, 4.4}, 0.5 * r), r));
    const physics::SettleReport report = physics::settle(scene);
    QVERIFY2(report.converged, qPrintable(QStringLiteral("no rest after %1 steps").arg(report.steps)));
    QCOMPARE(scene.objects[0].fixture(), rail);
    const auto& p = scene.objects[1].rope().points;
    const auto top =
        std::max_element(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); });
    QVERIFY2(std::abs(top->z() - (3.0 + 0.8 + r)) < 0.05 * r && std::abs(top->x()) < 2 * r,
             qPrintable(QStringLiteral("highest sphere at (%1, %2)").arg(top->x()).arg(top->z())));
    QVERIFY2(std::abs(p.front().z() - r) < 0.05 * r && std::abs(p.back().z() - r) < 0.05 * r,
             qPrintable(QStringLiteral("ends at z = %1 and %2").arg(p.front().z()).arg(p.back().z())));
    const double deepest = deepestInFixtures(scene);
    QVERIFY2(deepest < 0.02, qPrintable(QString::number(deepest)));
    const check::CheckReport whole = check::checkScene(scene);
    QVERIFY2(whole.whole(), qPrintable(QString::fromStdString(
                                whole.problems(scene).empty() ? "" : whole.problems(scene)[0])));
    // The check finds a rope pushed into the rail, and names both.
    scene.objects[1].rope().points[p.size() / 2] = Vec3(0, 0, 3.2);
    const check::CheckReport inside = check::checkScene(scene);
    QVERIFY(!inside.whole());
    QCOMPARE(inside.inFixtures.size(), std::size_t(1));
    const std::string problem = inside.problems(scene).back();
    QVERIFY2(problem.find("rope lies inside rail") != std::string::npos, problem.c_str());
}

void TestPhysics::ropeRoundAPostStaysRoundIt() {
    // A rope laid once round a post (radius 1), its two ends running off the same way, settles round it:
    // still a whole turn round the post's axis, none of it inside the post.
    const double r = 0.5;
    Scene scene;
    Fixture post;
    post.kind = FixtureKind::Post;
    post.points = {Vec3(0, 0, 0)};
    post.radius = 1.0;
    post.height = 6.0;
    scene.objects.push_back(test::fixtureObject("post", post));
    std::vector<Vec3> path;
    const double around = 1.0 + r + 0.05;
    for (double x = -10; x < 0; x += 0.25) {
        path.emplace_back(x, -around, r);
    }
    // A turn and a quarter, climbing a rope's width so that the end crosses over the start.
    const int n = 60;
    for (int i = 0; i <= n; ++i) {
        const double a = -0.5 * std::numbers::pi + 2.5 * std::numbers::pi * i / n;
        path.emplace_back(around * std::cos(a), around * std::sin(a), r + 2.0 * r * i / n);
    }
    for (double x = -0.25; x > -10; x -= 0.25) {
        path.emplace_back(x, around, 3 * r);
    }
    scene.objects.push_back(ropeObject("rope", resampleEvenly(path, false, 0.5 * r), r));
    const double before = turnsRound(scene.objects[1].rope(), Vec2(0, 0));
    const physics::SettleReport report = physics::settle(scene);
    QVERIFY(allFinite(scene));
    QCOMPARE(scene.objects[0].fixture(), post);
    const double after = turnsRound(scene.objects[1].rope(), Vec2(0, 0));
    QVERIFY2(std::abs(after - before) < 0.1,
             qPrintable(QStringLiteral("%1 turns, %2 before").arg(after).arg(before)));
    const double deepest = deepestInFixtures(scene);
    QVERIFY2(deepest < 0.02, qPrintable(QString::number(deepest)));
    (void)report;
}

void TestPhysics::ropeRestsOnARingAndNothingEntersIt() {
    // A ring lying on the ground (tube 0.4) and a rope dropped across it: where it crosses the ring it rests
    // on the tube, beside and inside the ring on the ground.
    const double r = 0.5;
    Scene scene;
    Fixture ring;
    ring.kind = FixtureKind::Ring;
    ring.points = {Vec3(0, 0, 0.4)};
    ring.normal = Vec3::UnitZ();
    ring.radius = 3.0;
    ring.tube = 0.4;
    scene.objects.push_back(test::fixtureObject("ring", ring));
    scene.objects.push_back(ropeObject("rope", straight({-8, 0.3, 2.0}, {8, 0.3, 2.0}, 0.5 * r), r));
    const physics::SettleReport report = physics::settle(scene);
    QVERIFY2(report.converged, qPrintable(QStringLiteral("no rest after %1 steps").arg(report.steps)));
    QCOMPARE(scene.objects[0].fixture(), ring);
    double onTube = 0.0, middle = INFINITY;
    for (const Vec3& p : scene.objects[1].rope().points) {
        if (std::abs(std::abs(p.x()) - 3.0) < 0.2) {
            onTube = std::max(onTube, p.z());
        }
        if (std::abs(p.x()) < 0.5) {
            middle = std::min(middle, p.z());
        }
    }
    QVERIFY2(std::abs(onTube - (0.4 + 0.4 + r)) < 0.05 * r, qPrintable(QString::number(onTube)));
    QVERIFY2(middle < 1.2 * r, qPrintable(QString::number(middle)));
    const double deepest = deepestInFixtures(scene);
    QVERIFY2(deepest < 0.02, qPrintable(QString::number(deepest)));
}

void TestPhysics::drapedRopeRestsOnTheGroundAndOverTheCrossing() {
    const double r = 0.5;
    Scene scene = drapedScene(r);
    const physics::SettleReport report = physics::settle(scene);
    QVERIFY2(report.converged, qPrintable(QStringLiteral("no rest after %1 steps").arg(report.steps)));
    const Rope& under = scene.objects[0].rope();
    const Rope& over = scene.objects[1].rope();
    for (const Vec3& p : under.points) {
        QVERIFY2(std::abs(p.z() - r) < 0.05 * r, qPrintable(QStringLiteral("under at z = %1").arg(p.z())));
    }
    double crossingZ = 0;
    int far = 0;
    for (const Vec3& p : over.points) {
        if (std::abs(p.x()) < 0.5 * r) {
            crossingZ = std::max(crossingZ, p.z());
        }
        if (std::abs(p.x()) > 8 * r) {
            ++far;
            QVERIFY2(
                std::abs(p.z() - r) < 0.05 * r,
                qPrintable(
                    QStringLiteral("over at x = %1 has z = %2, not on the ground").arg(p.x()).arg(p.z())));
        }
    }
    QVERIFY(far > 10);
    QVERIFY2(std::abs(crossingZ - 3 * r) < 0.15 * r,
             qPrintable(QStringLiteral("crossing at z = %1").arg(crossingZ)));
    // Both sides came down: the ends are on the ground on both sides of the crossing.
    QVERIFY(over.points.front().x() < -8 * r && over.points.back().x() > 8 * r);
}

void TestPhysics::knotsStayTied_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("generated trefoil") << QString();
    const QDir examples(QStringLiteral(OVERUNDER_EXAMPLES_DIR));
    for (const QString& name : examples.entryList({QStringLiteral("*.ovu")}, QDir::Files, QDir::Name)) {
        // The rope examples: those whose first object is a rope (the cloth examples have none).
        const SceneLoadResult loaded = loadScene(examples.filePath(name).toStdString());
        if (loaded.ok() && !loaded.scene->objects.empty() && loaded.scene->objects[0].isRope()) {
            QTest::newRow(qPrintable(name)) << examples.filePath(name);
        }
    }
}

void TestPhysics::knotsStayTied() {
    QFETCH(QString, file);
    Scene scene;
    if (file.isEmpty()) {
        scene = trefoilScene(0.5);
    } else {
        SceneLoadResult loaded = loadScene(file.toStdString());
        QVERIFY2(loaded.ok(), loaded.error.c_str());
        scene = std::move(*loaded.scene);
    }
    double radius = 0;
    for (const SceneObject& o : scene.objects) {
        if (o.isRope()) {
            radius = std::max(radius, o.rope().radius);
        }
    }
    QVERIFY2(radius > 0, "the scene has no rope");
    const std::vector<Crossing> before = crossings(scene);
    const auto rest = segmentLengths(scene);
    QVERIFY(!before.empty() || file.contains(QStringLiteral("unknot")));
    const physics::SettleReport report = physics::settle(scene);
    QVERIFY(allFinite(scene));
    const QString changed = compareCrossings(before, crossings(scene), 4 * radius);
    QVERIFY2(changed.isEmpty(), qPrintable(changed));
    QString where;
    const double closest = closestNonNeighbours(scene, &where);
    QVERIFY2(closest >= 0.95, qPrintable(QStringLiteral("%1 at %2 of 2r").arg(where).arg(closest)));
    const double spacing = worstSpacing(scene, rest);
    QVERIFY2(spacing <= 0.05, qPrintable(QStringLiteral("chain spacing off by %1").arg(spacing)));
    for (const SceneObject& o : scene.objects) {
        if (o.isFixed()) {
            continue; // its points place it (a rail's ends may be anywhere), and nothing moves them
        }
        for (const Vec3& p : o.points()) {
            QVERIFY(p.z() >= (o.isRope() ? o.rope().radius : 0.5 * o.cloth().thickness) - 1e-9);
        }
    }
    qInfo("%s: %d steps, %s",
          qPrintable(file.isEmpty() ? QStringLiteral("trefoil") : QFileInfo(file).fileName()), report.steps,
          report.converged ? "at rest" : "step limit");
}

void TestPhysics::foldedNapkinStaysFoldedWithoutIntersections() {
    const int m = 8, rows = 9;
    const double h = 0.1, t = 0.04;
    Scene scene = foldedNapkin(m, rows, h, t);
    QCOMPARE(intersectingFacePairs(scene.objects[0].cloth()), 0);
    // Drop it from a little height, so that the layers must come down onto each other.
    for (Vec3& p : scene.objects[0].cloth().vertices) {
        p.z() += 2 * t;
    }
    const physics::SettleReport report = physics::settle(scene);
    qInfo("napkin: %d steps, %s, %g ms", report.steps, report.converged ? "at rest" : "step limit",
          report.milliseconds);
    const Cloth& cloth = scene.objects[0].cloth();
    QVERIFY(allFinite(scene));
    QCOMPARE(intersectingFacePairs(cloth), 0);
    const int cols = 2 * m + 1;
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i + 1 < m; ++i) {
            const Vec3& lower = cloth.vertices[j * cols + i];
            const Vec3& upper = cloth.vertices[j * cols + (2 * m - i)];
            QVERIFY2(std::abs(lower.z() - 0.5 * t) < 0.1 * t,
                     qPrintable(QStringLiteral("lower layer at z = %1").arg(lower.z())));
            const double gap = upper.z() - lower.z();
            QVERIFY2(
                gap > 0.9 * t && gap < 1.3 * t,
                qPrintable(QStringLiteral("layers %1 apart at column %2, row %3").arg(gap).arg(i).arg(j)));
            // Still folded: the upper layer lies over the lower one in the top view.
            QVERIFY((upper - lower).head<2>().norm() < 0.5 * h);
        }
    }
}

void TestPhysics::clothRestsOnARope() {
    const double r = 0.2, t = 0.05, h = 0.2;
    Scene scene;
    scene.objects.push_back(ropeObject("rope", straight({0, -3, r}, {0, 3, r}, 0.9 * r), r));
    SceneObject o;
    o.id = "card";
    o.name = "card";
    o.color = "#33cc33";
    Cloth cloth;
    cloth.thickness = t;
    const int n = 11;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            cloth.vertices.emplace_back(-1 + i * h, -1 + j * h, 2 * r + t);
        }
    }
    for (int j = 0; j + 1 < n; ++j) {
        for (int i = 0; i + 1 < n; ++i) {
            const int a = j * n + i;
            cloth.faces.push_back({a, a + 1, a + n + 1});
            cloth.faces.push_back({a, a + n + 1, a + n});
        }
    }
    o.shape = std::move(cloth);
    scene.objects.push_back(std::move(o));
    physics::settle(scene);
    QVERIFY(allFinite(scene));
    const Cloth& c = scene.objects[1].cloth();
    double top = 0;
    for (const Vec3& p : c.vertices) {
        if (std::abs(p.x()) < 0.05) {
            top = std::max(top, p.z());
        }
    }
    // Over the rope the card lies at 2r + t/2; the rope itself stayed on the ground.
    QVERIFY2(std::abs(top - (2 * r + 0.5 * t)) < 0.2 * r,
             qPrintable(QStringLiteral("card at %1 over the rope").arg(top)));
    for (const Vec3& p : scene.objects[0].rope().points) {
        QVERIFY(std::abs(p.z() - r) < 0.05 * r);
    }
    // Away from the rope the card drapes down to the ground.
    for (const Vec3& p : c.vertices) {
        if (std::abs(p.x()) > 0.75) {
            QVERIFY2(std::abs(p.z() - 0.5 * t) < 0.2 * t,
                     qPrintable(QStringLiteral("card at x = %1 has z = %2").arg(p.x()).arg(p.z())));
        }
    }
    // No sphere inside the card.
    for (const Vec3& s : scene.objects[0].rope().points) {
        for (const Face& f : c.faces) {
            const Vec3 centre = (c.vertices[f[0]] + c.vertices[f[1]] + c.vertices[f[2]]) / 3;
            QVERIFY((centre - s).norm() > 0.8 * (r + 0.5 * t) || centre.z() > s.z());
        }
    }
}

void TestPhysics::extremeDragsStayFiniteAndKeepTheLength() {
    const double r = 0.5;
    Scene scene;
    scene.objects.push_back(ropeObject("rope", straight({-10 * r, 0, r}, {10 * r, 0, r}, 0.9 * r), r));
    scene.objects.push_back(ropeObject("other", straight({0, -8 * r, r}, {0, 8 * r, r}, 0.9 * r), r));
    const double length = scene.objects[0].rope().length();
    const auto rest = segmentLengths(scene);
    physics::Simulator sim(scene);
    std::mt19937_64 random(12345);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const int spheres = static_cast<int>(scene.objects[0].rope().points.size());
    for (int step = 0; step < 10000; ++step) {
        if (step % 7 == 0) {
            physics::DragTarget drag;
            drag.object = static_cast<int>(random() % 2);
            drag.point = static_cast<int>(random() % spheres) %
                         static_cast<int>(scene.objects[drag.object].pointCount());
            const double reach = (step % 3 == 0) ? 1e6 : 10 * r;
            drag.target = Vec3(unit(random), unit(random), unit(random)) * reach;
            drag.intact = random() % 4 == 0;
            QVERIFY(sim.setDrag(drag));
        }
        if (step % 97 == 0) {
            sim.clearDrag();
        }
        if (step % 501 == 0) {
            physics::DragTarget bad;
            bad.object = 0;
            bad.point = 0;
            bad.target =
                Vec3(std::numeric_limits<double>::quiet_NaN(), 0, std::numeric_limits<double>::infinity());
            QVERIFY(!sim.setDrag(bad));
        }
        sim.step();
        if (!allFinite(scene)) {
            QFAIL(qPrintable(QStringLiteral("non-finite coordinate after step %1").arg(step)));
        }
        QVERIFY(std::isfinite(sim.lastMotion()));
        if (step == 5000) {
            // A caller writes garbage into the scene between steps: it is ignored.
            scene.objects[1].rope().points[2] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
            scene.objects[1].rope().points[3] = Vec3::Constant(std::numeric_limits<double>::infinity());
        }
    }
    const double after = scene.objects[0].rope().length();
    QVERIFY2(std::abs(after - length) / length < 0.05,
             qPrintable(QStringLiteral("%1 -> %2").arg(length).arg(after)));
    QVERIFY2(worstSpacing(scene, rest) < 0.05,
             qPrintable(QStringLiteral("spacing %1").arg(worstSpacing(scene, rest))));
}

void TestPhysics::deformableDragMovesTheEndAndTheRestFollows() {
    const double r = 0.5;
    Scene scene;
    scene.objects.push_back(ropeObject("rope", straight({0, 0, r}, {10 * r, 0, r}, 0.9 * r), r));
    const auto rest = segmentLengths(scene);
    const int last = static_cast<int>(scene.objects[0].rope().points.size()) - 1;
    physics::Simulator sim(scene);
    physics::DragTarget drag;
    drag.object = 0;
    drag.point = last;
    drag.target = Vec3(20 * r, 0, r);
    QVERIFY(sim.setDrag(drag));
    for (int i = 0; i < 200; ++i) {
        sim.step();
    }
    const Rope& rope = scene.objects[0].rope();
    QVERIFY((rope.points[last] - drag.target).norm() < 1e-9);
    // The rope followed the end: the first sphere moved by about as much, the spacing held.
    QVERIFY2(rope.points[0].x() > 8 * r,
             qPrintable(QStringLiteral("first sphere at x = %1").arg(rope.points[0].x())));
    QVERIFY(worstSpacing(scene, rest) < 0.05);
}

void TestPhysics::intactDragMovesTheWholeRope() {
    const double r = 0.5;
    Scene scene;
    std::vector<Vec3> arc;
    for (int k = 0; k <= 40; ++k) {
        const double a = std::numbers::pi * k / 40;
        arc.emplace_back(6 * r * std::cos(a), 6 * r * std::sin(a), r);
    }
    scene.objects.push_back(ropeObject("arc", resampleEvenly(arc, false, 0.9 * r), r));
    const std::vector<Vec3> startPoints = scene.objects[0].rope().points;
    physics::Simulator sim(scene);
    physics::DragTarget drag;
    drag.object = 0;
    drag.point = 3;
    drag.target = startPoints[3] + Vec3(5 * r, -2 * r, 0);
    drag.intact = true;
    QVERIFY(sim.setDrag(drag));
    for (int i = 0; i < 100; ++i) {
        sim.step();
    }
    const Vec3 shift = Vec3(5 * r, -2 * r, 0);
    for (std::size_t i = 0; i < startPoints.size(); ++i) {
        const Vec3 moved = scene.objects[0].rope().points[i] - startPoints[i];
        QVERIFY2((moved - shift).norm() < 0.05 * r,
                 qPrintable(QStringLiteral("sphere %1 moved by (%2, %3, %4)")
                                .arg(i)
                                .arg(moved.x())
                                .arg(moved.y())
                                .arg(moved.z())));
    }
}

void TestPhysics::pinnedPointsHoldWhileTheRestFalls() {
    // A rope held up at one end, three radii above the ground: settling drops the rest to the ground and
    // leaves the held sphere where it is, the rope hanging from it unstretched.
    const double r = 0.5;
    Scene scene;
    scene.objects.push_back(ropeObject("held", straight({0, 0, 4 * r}, {20 * r, 0, 4 * r}, 0.5 * r), r));
    scene.objects[0].pinned = {0};
    const Vec3 held = scene.objects[0].rope().points[0];
    const physics::SettleReport report = physics::settle(scene);
    QVERIFY(report.converged);
    const auto& p = scene.objects[0].rope().points;
    QCOMPARE(p[0], held);
    QVERIFY2(std::abs(p.back().z() - r) < 0.01 * r, qPrintable(QString::number(p.back().z())));
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        QVERIFY2((p[i + 1] - p[i]).norm() < 1.05 * 0.5 * r, qPrintable(QString::number(i)));
    }
    // Without the pin it lies on the ground.
    scene.objects[0].pinned.clear();
    physics::settle(scene);
    QVERIFY(std::abs(scene.objects[0].rope().points[0].z() - r) < 0.01 * r);
}

void TestPhysics::interpenetratingInputIsPushedApartGently() {
    const double r = 0.5;
    Scene scene;
    // Two ropes lying through each other at the same depth, and a third lying along the first, half a radius
    // off.
    scene.objects.push_back(ropeObject("a", straight({-8 * r, 0, r}, {8 * r, 0, r}, 0.9 * r), r));
    scene.objects.push_back(ropeObject("b", straight({0, -8 * r, r}, {0, 8 * r, r}, 0.9 * r), r));
    scene.objects.push_back(ropeObject("c", straight({-8 * r, 0.5 * r, r}, {8 * r, 0.5 * r, r}, 0.9 * r), r));
    const Scene original = scene.clone();
    physics::Simulator sim(scene);
    double largestStep = 0;
    for (int i = 0; i < 600; ++i) {
        sim.step();
        largestStep = std::max(largestStep, sim.lastMotion());
    }
    QVERIFY(allFinite(scene));
    QVERIFY2(largestStep <= r, qPrintable(QStringLiteral("a step moved %1").arg(largestStep)));
    QString where;
    const double closest = closestNonNeighbours(scene, &where);
    QVERIFY2(closest >= 0.95, qPrintable(QStringLiteral("%1 still at %2 of 2r").arg(where).arg(closest)));
    // Pushed apart, not thrown: nothing ended far from where it started.
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        for (std::size_t i = 0; i < scene.objects[k].pointCount(); ++i) {
            QVERIFY((scene.objects[k].points()[i] - original.objects[k].points()[i]).norm() < 6 * r);
        }
    }
}

void TestPhysics::settleIsDeterministic() {
    Scene base = drapedScene(0.5);
    Scene napkin = foldedNapkin(4, 5, 0.1, 0.04);
    base.objects.push_back(std::move(napkin.objects[0]));
    for (Vec3& p : base.objects[2].cloth().vertices) {
        p += Vec3(2, 2, 0.1);
    }
    Scene first = base.clone();
    Scene second = base.clone();
    physics::settle(first);
    std::thread other([&] { physics::settle(second); });
    other.join();
    QVERIFY(serialized(first) != serialized(base));
    QCOMPARE(serialized(first), serialized(second));
    // A drag sequence, twice.
    auto dragged = [&] {
        Scene s = base.clone();
        physics::Simulator sim(s);
        physics::DragTarget drag;
        drag.object = 1;
        drag.point = 0;
        drag.target = Vec3(-3, 4, 0.5);
        sim.setDrag(drag);
        for (int i = 0; i < 150; ++i) {
            sim.step();
        }
        return serialized(s);
    };
    QCOMPARE(dragged(), dragged());
}

void TestPhysics::settleReportsTheStepLimit() {
    Scene scene = drapedScene(0.5);
    physics::SettleOptions options;
    options.maxSteps = 5;
    const physics::SettleReport report = physics::settle(scene, options);
    QVERIFY(!report.converged);
    QCOMPARE(report.steps, 5);
    QVERIFY(report.finalMotion > 0);
    Scene again = drapedScene(0.5);
    const physics::SettleReport full = physics::settle(again);
    QVERIFY(full.converged);
    QVERIFY(full.steps > 5 && full.steps < physics::SettleOptions{}.maxSteps);
    QVERIFY(full.finalMotion < 1e-3 * 0.5);
}

namespace {
/// A serpentine of `spheres` spheres held 3 radii above the ground: let go, it falls for a while.
Scene fallingSerpentine(int spheres) {
    Scene scene = test::serpentineRope(spheres);
    for (Vec3& p : scene.objects.front().rope().points) {
        p.z() += 3.0;
    }
    return scene;
}
} // namespace

void TestPhysics::settleStopsAtItsDeadline() {
    // The limit an operation gives its settle holds: the settle stops when the clock passes it and says so.
    Scene unlimited = fallingSerpentine(3000);
    const physics::SettleReport full = physics::settle(unlimited);
    QVERIFY(full.converged && !full.timedOut);
    Scene scene = fallingSerpentine(3000);
    physics::SettleOptions options;
    options.deadline = std::chrono::steady_clock::now(); // already passed: not one step
    const physics::SettleReport report = physics::settle(scene, options);
    QVERIFY(report.timedOut);
    QVERIFY(!report.converged);
    QCOMPARE(report.steps, 0);
    QCOMPARE(serialized(scene), serialized(fallingSerpentine(3000)));
    options.deadline = physics::deadlineAfter(0.05 * full.milliseconds / 1000.0);
    const physics::SettleReport cut = physics::settle(scene, options);
    QVERIFY(cut.timedOut);
    QVERIFY2(cut.steps < full.steps, qPrintable(QString("%1 of %2 steps").arg(cut.steps).arg(full.steps)));
}

void TestPhysics::settledSceneSleeps() {
    // A scene at rest, let go again, sleeps: it is left exactly as it was after the first ten steps. A scene
    // that is not at rest (the rope over a crossing, let go in the air) does not.
    Scene scene = drapedScene(0.5);
    const physics::SettleReport first = physics::settle(scene);
    QVERIFY(first.converged && !first.asleep && first.steps > 10);
    const QByteArray settled = serialized(scene);
    const physics::SettleReport again = physics::settle(scene);
    QVERIFY(again.asleep && again.converged);
    QCOMPARE(again.steps, 10);
    QCOMPARE(serialized(scene), settled);
    physics::SettleOptions awake;
    awake.sleepDistance = 0; // no sleep: stepped until each step moves less than the tolerance
    const physics::SettleReport stepped = physics::settle(scene, awake);
    QVERIFY(stepped.converged && !stepped.asleep);
}

namespace {
using Run = test::CliRun;
using test::runCli;
} // namespace

void TestPhysics::cliSettle() {
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("draped.ovu"));
    const QString out = dir.filePath(QStringLiteral("settled.ovu"));
    QCOMPARE(QString::fromStdString(saveScene(drapedScene(0.5), in.toStdString())), QString());
    const Run run =
        runCli({QStringLiteral("settle"), in, QStringLiteral("-o"), out, QStringLiteral("--json")});
    QVERIFY2(run.code == 0, run.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(run.out).object();
    QVERIFY(json.value(QStringLiteral("converged")).toBool());
    QVERIFY(json.value(QStringLiteral("steps")).toInt() > 0);
    QVERIFY(json.value(QStringLiteral("finalMotion")).toDouble() < 1e-3);
    QVERIFY(json.contains(QStringLiteral("milliseconds")));
    SceneLoadResult loaded = loadScene(out.toStdString());
    QVERIFY2(loaded.ok(), loaded.error.c_str());
    // The file holds the same result as settling in the process.
    Scene expected = drapedScene(0.5);
    physics::settle(expected);
    QCOMPARE(serialized(*loaded.scene), serialized(expected));
}

void TestPhysics::cliSettleRejectsBadInput() {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out.ovu"));
    Run run = runCli(
        {QStringLiteral("settle"), dir.filePath(QStringLiteral("missing.ovu")), QStringLiteral("-o"), out});
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("missing.ovu"));
    QVERIFY(!QFile::exists(out));
    const QString in = dir.filePath(QStringLiteral("in.ovu"));
    QCOMPARE(QString::fromStdString(saveScene(drapedScene(0.5), in.toStdString())), QString());
    run = runCli({QStringLiteral("settle"), in});
    QCOMPARE(run.code, 2);
    run = runCli({QStringLiteral("settle"), in, QStringLiteral("-o"), out, QStringLiteral("--max-steps"),
                  QStringLiteral("-3")});
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("--max-steps"));
    QVERIFY(!QFile::exists(out));
}

void TestPhysics::cliSettleTimeLimit() {
    // settle --time-limit: a settle that takes longer stops, says so and writes nothing (exit 1).
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("falling.ovu"));
    const QString out = dir.filePath(QStringLiteral("out.ovu"));
    QCOMPARE(QString::fromStdString(saveScene(fallingSerpentine(20000), in.toStdString())), QString());
    Run run = runCli({QStringLiteral("settle"), in, QStringLiteral("-o"), out, QStringLiteral("--time-limit"),
                      QStringLiteral("0.2")});
    QCOMPARE(run.code, 1);
    QVERIFY2(run.err.contains("took longer than 0.2 s"), run.err.constData());
    QVERIFY(run.err.contains("nothing was written"));
    QVERIFY(!QFile::exists(out));
    run = runCli({QStringLiteral("settle"), in, QStringLiteral("-o"), out, QStringLiteral("--time-limit"),
                  QStringLiteral("soon")});
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("--time-limit"));
    QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestPhysics)
#include "test_physics.moc"

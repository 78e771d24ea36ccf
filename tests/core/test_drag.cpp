// Tests of layer-aware dragging (core/drag, paper section 4.2): a rope end dragged over or under a rope, the
// order kept with what the dragged strand already crosses (Figure 5), a card dragged under another, the depth
// bounds themselves, and `overunder-cli drag`.

#include "RopeChecks.h"
#include "TestSupport.h"
#include "check/SceneCheck.h"
#include "drag/LayerDrag.h"
#include "io/SceneFormat.h"
#include "knot/Identify.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace ou;
using namespace ou::testing;

namespace {

const double r = 0.5;

// A rope along y at x = x0, resting on the ground; optionally raised to 3r where it crosses y = 0.
SceneObject crossRope(const std::string& id, double x0, bool raisedAtZero = false) {
    std::vector<Vec3> points = straight({x0, -8 * r, r}, {x0, 8 * r, r}, 0.9 * r);
    if (raisedAtZero) {
        for (Vec3& p : points) {
            const double d = std::abs(p.y());
            if (d < 4 * r) {
                p.z() = r + 2 * r * 0.5 * (1 + std::cos(M_PI * d / (4 * r)));
            }
        }
    }
    return ropeObject(id, std::move(points), r);
}

// The crossings of rope `a` with rope `b`: for each, whether a is on top.
std::vector<bool> crossingStates(const Scene& scene, int a, int b) {
    std::vector<bool> out;
    for (const Crossing& c : crossings(scene)) {
        if (c.ropeA == a && c.ropeB == b) {
            out.push_back(c.aOver);
        } else if (c.ropeA == b && c.ropeB == a) {
            out.push_back(!c.aOver);
        }
    }
    return out;
}

int lastSphere(const Scene& scene, int object) {
    return static_cast<int>(scene.objects[object].pointCount()) - 1;
}

// A flat square card of n × n vertices h apart, lying on the ground from `corner`.
Cloth card(const Vec2& corner, int n, double h, double t) {
    return test::gridCloth(
        n, n, t, [&](int i, int j) { return Vec3(corner.x() + i * h, corner.y() + j * h, 0.5 * t); });
}

// The mean depth of the cloth's vertices inside the xy box.
double meanDepthIn(const Cloth& cloth, const Vec2& lo, const Vec2& hi) {
    double sum = 0;
    int count = 0;
    for (const Vec3& p : cloth.vertices) {
        if (p.x() > lo.x() && p.x() < hi.x() && p.y() > lo.y() && p.y() < hi.y()) {
            sum += p.z();
            ++count;
        }
    }
    return count > 0 ? sum / count : std::nan("");
}

// Along each rope, whether it goes over (true) or under at each of its crossings in turn.
std::vector<bool> overUnderAlong(const Scene& scene, int rope) {
    std::vector<std::pair<double, bool>> along;
    for (const Crossing& c : crossings(scene)) {
        if (c.ropeA == rope) {
            along.emplace_back(c.arcA, c.aOver);
        }
        if (c.ropeB == rope) {
            along.emplace_back(c.arcB, !c.aOver);
        }
    }
    std::sort(along.begin(), along.end());
    std::vector<bool> out;
    for (const auto& a : along) {
        out.push_back(a.second);
    }
    return out;
}

} // namespace

class TestDrag : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void depthBoundsOfSection42();
    void ropeEndOverOrUnder_data();
    void ropeEndOverOrUnder();
    void figure5KeepsTheOrderWithWhatItAlreadyCrosses();
    void tyingAnOverhandKnot_data();
    void tyingAnOverhandKnot();
    void aPinnedStandingPartHolds();
    void cardDraggedUnderAnotherEndsBelow();
    void ropeEndOverOrUnderARail_data();
    void ropeEndOverOrUnderARail();
    void acrossScriptedRopes();
    void cliDrag();
    void cliDragRejectsBadInput();
    void cliPin();
};

void TestDrag::depthBoundsOfSection42() {
    // A rope end at z = r just left of a rope lying on the ground, another rope lying over that one.
    Scene scene;
    scene.objects.push_back(crossRope("low", 0));
    scene.objects.push_back(ropeObject("dragged", straight({-8 * r, 0, r}, {-2.5 * r, 0, r}, 0.9 * r), r));
    const int end = lastSphere(scene, 1);
    const drag::ProjectedFractions projected(scene);
    const Vec2 from = scene.objects[1].rope().points[end].head<2>();
    const Vec2 onto(0, 0);
    // Over: the rope newly met is the lower bound, the end goes a thickness above it.
    drag::DepthDecision over = drag::dragDepth(scene, projected, 1, end, from, r, onto, drag::DragMode::Over);
    QVERIFY(over.lower && !over.upper);
    QCOMPARE(over.lower->object, 0);
    QCOMPARE(over.depth, 3 * r);
    // Under: it is the upper bound; the end stays on the ground below it, the bounds being too close.
    drag::DepthDecision under =
        drag::dragDepth(scene, projected, 1, end, from, r, onto, drag::DragMode::Under);
    QVERIFY(under.upper && !under.lower);
    QCOMPARE(under.upper->object, 0);
    QCOMPARE(under.depth, r);
    // Nothing met: the end keeps (or comes down towards) its depth.
    drag::DepthDecision free =
        drag::dragDepth(scene, projected, 1, end, from, 2 * r, from + Vec2(0, -4 * r), drag::DragMode::Over);
    QVERIFY(!free.lower && !free.upper);
    QVERIFY(free.depth < 2 * r && free.depth >= r);
    // Already over a rope (it is in L), moving along it: the lower bound continues and the order is kept, in
    // either mode.
    const Vec2 above(0, 0);
    for (const drag::DragMode mode : {drag::DragMode::Over, drag::DragMode::Under}) {
        drag::DepthDecision keep =
            drag::dragDepth(scene, projected, 1, end, above, 3 * r, above + Vec2(0, 0.2 * r), mode);
        QVERIFY(keep.lower);
        QCOMPARE(keep.lower->object, 0);
        QCOMPARE(keep.depth, 3 * r);
    }
}

void TestDrag::ropeEndOverOrUnder_data() {
    QTest::addColumn<bool>("under");
    QTest::newRow("over") << false;
    QTest::newRow("under (--under)") << true;
}

void TestDrag::ropeEndOverOrUnder() {
    QFETCH(bool, under);
    Scene scene;
    scene.objects.push_back(crossRope("lying", 0));
    scene.objects.push_back(
        ropeObject("dragged", straight({-24 * r, 0.5 * r, r}, {-3 * r, 0.5 * r, r}, 0.9 * r), r));
    QVERIFY(crossings(scene).empty());
    drag::LayerDragOptions options;
    options.mode = under ? drag::DragMode::Under : drag::DragMode::Over;
    drag::dragAlong(scene, 1, lastSphere(scene, 1), Vec2(5 * r, 0), options);
    const std::vector<bool> states = crossingStates(scene, 1, 0);
    QCOMPARE(states.size(), std::size_t(1));
    QCOMPARE(states[0], !under);
    QString where;
    const double closest = closestNonNeighbours(scene, &where);
    QVERIFY2(closest >= 0.95, qPrintable(QStringLiteral("%1 at %2 of 2r").arg(where).arg(closest)));
}

void TestDrag::figure5KeepsTheOrderWithWhatItAlreadyCrosses() {
    // A already lies over D and under E; drag its end over B, then under C.
    Scene scene;
    scene.objects.push_back(ropeObject("A", straight({-50 * r, 0, r}, {-2.5 * r, 0, r}, 0.9 * r), r));
    for (Vec3& p : scene.objects[0].rope().points) {
        const double d = std::abs(p.x() + 24 * r);
        if (d < 4 * r) {
            p.z() = r + 2 * r * 0.5 * (1 + std::cos(M_PI * d / (4 * r))); // over D at x = −24r
        }
    }
    scene.objects.push_back(crossRope("B", 0));
    scene.objects.push_back(crossRope("C", 6 * r));
    scene.objects.push_back(crossRope("D", -24 * r));
    scene.objects.push_back(crossRope("E", -18 * r, true)); // over A at x = −18r
    physics::settle(scene);
    QCOMPARE(crossingStates(scene, 0, 3), std::vector<bool>{true});
    QCOMPARE(crossingStates(scene, 0, 4), std::vector<bool>{false});
    const int end = lastSphere(scene, 0);
    drag::LayerDragOptions over;
    drag::dragAlong(scene, 0, end, Vec2(3 * r, 0), over);
    QCOMPARE(crossingStates(scene, 0, 1), std::vector<bool>{true});
    drag::LayerDragOptions under;
    under.mode = drag::DragMode::Under;
    drag::dragAlong(scene, 0, end, Vec2(9 * r, 0), under);
    QCOMPARE(crossingStates(scene, 0, 1), std::vector<bool>{true});
    QCOMPARE(crossingStates(scene, 0, 2), std::vector<bool>{false});
    QCOMPARE(crossingStates(scene, 0, 3), std::vector<bool>{true});
    QCOMPARE(crossingStates(scene, 0, 4), std::vector<bool>{false});
    QString where;
    const double closest = closestNonNeighbours(scene, &where);
    QVERIFY2(closest >= 0.95, qPrintable(QStringLiteral("%1 at %2 of 2r").arg(where).arg(closest)));
}

void TestDrag::tyingAnOverhandKnot_data() {
    QTest::addColumn<int>("flipped"); // the drag made in the other mode (−1: none)
    QTest::addColumn<bool>("trefoil");
    QTest::newRow("as tied: the overhand knot") << -1 << true;
    QTest::newRow("the loop laid under the standing part") << 2 << false;
    QTest::newRow("the end passed over the standing part") << 4 << false;
    QTest::newRow("the end passed under the top of the loop") << 5 << false;
}

void TestDrag::tyingAnOverhandKnot() {
    // A straight rope along the x axis, its working end (sphere 0) at x = −40r. It is long (112r) because the
    // rope follows its end: every drag draws the standing part in along its length.
    QFETCH(int, flipped);
    QFETCH(bool, trefoil);
    Scene scene;
    scene.objects.push_back(ropeObject("rope", straight({-40 * r, 0, r}, {72 * r, 0, r}, 0.5 * r), r));
    struct Drag {
        Vec2 to;
        drag::DragMode mode;
    };
    const drag::DragMode over = drag::DragMode::Over, under = drag::DragMode::Under;
    const std::vector<Drag> drags = {
        {{-40 * r, 14 * r}, over},     // up
        {{-23.2 * r, 14 * r}, over},   // right
        {{-23.2 * r, -8.4 * r}, over}, // down over the standing part: a loop
        {{-31.6 * r, -8.4 * r}, over}, // left, below the standing part
        {{-31.6 * r, 5.6 * r}, under}, // up under the standing part, into the loop
        {{-31.6 * r, 19.6 * r}, over}, // out over the top of the loop
    };
    for (int k = 0; k < static_cast<int>(drags.size()); ++k) {
        drag::LayerDragOptions options;
        options.mode = drags[k].mode;
        if (k == flipped) {
            options.mode = options.mode == over ? under : over;
        }
        drag::dragAlong(scene, 0, 0, drags[k].to, options);
        QString where;
        const double closest = closestNonNeighbours(scene, &where);
        QVERIFY2(closest >= 0.95,
                 qPrintable(QStringLiteral("drag %1: %2 at %3 of 2r").arg(k + 1).arg(where).arg(closest)));
    }
    // The three crossings of the overhand knot, over and under in turn along the rope (the trefoil's
    // diagram); with one of them the other way round, two in a row on one side (an unknot).
    const std::vector<bool> along = overUnderAlong(scene, 0);
    QCOMPARE(along.size(), std::size_t(6));
    bool alternating = true;
    for (std::size_t i = 1; i < along.size(); ++i) {
        alternating = alternating && along[i] != along[i - 1];
    }
    QCOMPARE(alternating, trefoil);
    const knot::KnotIdentification id = knot::identify(scene);
    if (trefoil) {
        QVERIFY2(id.knot == "3_1" || id.knot == "3_1*", id.knot.c_str());
    } else {
        QCOMPARE(id.knot, std::string("0_1"));
    }
}

void TestDrag::aPinnedStandingPartHolds() {
    // A straight rope held at sphere 150 (x = 17.5): dragging its end draws rope in only up to the pin, and
    // no further than the rope between reaches; beyond the pin nothing moves, and the rope never stretches.
    Scene scene;
    scene.objects.push_back(ropeObject("rope", straight({-40 * r, 0, r}, {72 * r, 0, r}, 0.5 * r), r));
    const int pin = 150;
    scene.objects[0].pinned = {pin};
    const std::vector<Vec3> before = scene.objects[0].rope().points;
    const double reach = pin * 0.5 * r; // the rope between the end and the pin
    auto longestSegment = [&] {
        double longest = 0;
        const auto& p = scene.objects[0].rope().points;
        for (std::size_t i = 0; i + 1 < p.size(); ++i) {
            longest = std::max(longest, (p[i + 1] - p[i]).norm());
        }
        return longest;
    };
    auto beyondUnchanged = [&] {
        const auto& p = scene.objects[0].rope().points;
        for (std::size_t i = pin; i < p.size(); ++i) {
            if ((p[i] - before[i]).norm() > 1e-3 * r) { // the settle's rounding moves them by ~1e-6
                return false;
            }
        }
        return true;
    };
    // Within reach: the end gets there.
    drag::dragAlong(scene, 0, 0, Vec2(-40 * r, 14 * r));
    drag::dragAlong(scene, 0, 0, Vec2(-23.2 * r, 14 * r));
    QVERIFY((scene.objects[0].rope().points[0].head<2>() - Vec2(-23.2 * r, 14 * r)).norm() < 0.5 * r);
    QVERIFY(beyondUnchanged());
    QVERIFY2(longestSegment() < 1.02 * 0.5 * r, qPrintable(QString::number(longestSegment())));
    // Out of reach: the end stops short, at most the rope's length from the pin.
    drag::dragAlong(scene, 0, 0, Vec2(-120 * r, 0));
    const Vec3 end = scene.objects[0].rope().points[0];
    const double fromPin = (end - before[pin]).head<2>().norm();
    QVERIFY2(fromPin <= reach * 1.001, qPrintable(QString::number(fromPin / reach)));
    QVERIFY2(fromPin > 0.9 * reach, qPrintable(QString::number(fromPin / reach)));
    QVERIFY(beyondUnchanged());
    QVERIFY2(longestSegment() < 1.02 * 0.5 * r, qPrintable(QString::number(longestSegment())));
    QString where;
    const double closest = closestNonNeighbours(scene, &where);
    QVERIFY2(closest >= 0.95, qPrintable(QStringLiteral("%1 at %2 of 2r").arg(where).arg(closest)));

    // A closed ring pinned at one sphere and pulled far away at the opposite one: it goes no farther than
    // half its length from the pin, and does not stretch.
    Scene ring;
    std::vector<Vec3> circle;
    for (int k = 0; k < 64; ++k) {
        const double a = 2 * M_PI * k / 64;
        circle.emplace_back(10 * r * std::cos(a), 10 * r * std::sin(a), r);
    }
    ring.objects.push_back(ropeObject("ring", circle, r, true));
    ring.objects[0].pinned = {0};
    const double half = 0.5 * ring.objects[0].rope().length();
    drag::dragAlong(ring, 0, 32, Vec2(-80 * r, 0));
    const auto& p = ring.objects[0].rope().points;
    QVERIFY2((p[32] - circle[0]).head<2>().norm() <= half * 1.001,
             qPrintable(QString::number((p[32] - circle[0]).head<2>().norm() / half)));
    QCOMPARE(p[0], circle[0]);
    const double spacing = (circle[1] - circle[0]).norm();
    for (std::size_t i = 0; i < p.size(); ++i) {
        QVERIFY2((p[(i + 1) % p.size()] - p[i]).norm() < 1.05 * spacing, qPrintable(QString::number(i)));
    }
}

void TestDrag::cardDraggedUnderAnotherEndsBelow() {
    const double h = 0.1, t = 0.04;
    const int n = 9;
    Scene scene;
    scene.objects.push_back(test::clothObject("still", card({0, 0}, n, h, t)));
    scene.objects.push_back(test::clothObject("moving", card({-1.0, 0.2}, n, h, t)));
    // Drag the moving card by its middle vertex, intact, until it lies half under the still one.
    drag::LayerDragOptions options;
    options.mode = drag::DragMode::Under;
    options.intact = true;
    const int middle = (n / 2) * n + n / 2;
    const Vec3 start = scene.objects[1].cloth().vertices[middle];
    drag::dragAlong(scene, 1, middle, start.head<2>() + Vec2(0.6, 0), options, 60);
    const Cloth& still = scene.objects[0].cloth();
    const Cloth& moving = scene.objects[1].cloth();
    for (const SceneObject& o : scene.objects) {
        for (const Vec3& p : o.points()) {
            QVERIFY(p.allFinite());
        }
    }
    // Where they overlap, the moving card is below the still one, a thickness apart.
    const Vec2 lo(0.05, 0.25), hi(0.35, 0.75);
    const double movingDepth = meanDepthIn(moving, lo, hi), stillDepth = meanDepthIn(still, lo, hi);
    QVERIFY2(movingDepth < stillDepth - 0.8 * t,
             qPrintable(QStringLiteral("moving at %1, still at %2").arg(movingDepth).arg(stillDepth)));
    // No vertex of one card inside the other (closer than 0.8 t to the other's faces, within them).
    for (int k = 0; k < 2; ++k) {
        const Cloth& a = scene.objects[k].cloth();
        const Cloth& b = scene.objects[1 - k].cloth();
        for (const Vec3& p : a.vertices) {
            for (const Face& f : b.faces) {
                const Vec3 n3 =
                    (b.vertices[f[1]] - b.vertices[f[0]]).cross(b.vertices[f[2]] - b.vertices[f[0]]);
                const double d = (p - b.vertices[f[0]]).dot(n3.normalized());
                const Vec2 q = p.head<2>();
                auto side = [&](int i, int j) {
                    const Vec2 e = (b.vertices[f[j]] - b.vertices[f[i]]).head<2>();
                    const Vec2 w = q - b.vertices[f[i]].head<2>();
                    return e.x() * w.y() - e.y() * w.x();
                };
                const bool inside = side(0, 1) > 0 && side(1, 2) > 0 && side(2, 0) > 0;
                QVERIFY2(!inside || std::abs(d) > 0.8 * t,
                         qPrintable(QStringLiteral("a vertex %1 from a face").arg(d)));
            }
        }
    }
}

namespace {
using Run = test::CliRun;
using test::runCli;
Scene twoRopes() {
    Scene scene;
    scene.objects.push_back(crossRope("lying", 0));
    scene.objects.push_back(
        ropeObject("dragged", straight({-24 * r, 0.5 * r, r}, {-3 * r, 0.5 * r, r}, 0.9 * r), r));
    return scene;
}
} // namespace

void TestDrag::acrossScriptedRopes() {
    // Issue 32: ropes written by a script, their spheres unevenly spaced about 0.3 apart: the end of c
    // dragged across a and b (and, with Shift, under them) comes to rest whole, over (under) both.
    for (const bool under : {false, true}) {
        Scene scene = test::scripted::threeRopes();
        const Scene before = scene.clone();
        drag::LayerDragOptions options;
        options.mode = under ? drag::DragMode::Under : drag::DragMode::Over;
        const drag::DragReport report = drag::dragAlong(scene, 2, lastSphere(scene, 2), Vec2(8, 6), options);
        QVERIFY2(report.problems.empty(), qPrintable(test::joined(report.problems)));
        QVERIFY(check::checkScene(scene, {}, &before).whole());
        for (const int other : {0, 1}) {
            const std::vector<bool> states = crossingStates(scene, 2, other);
            QVERIFY(!states.empty());
            for (const bool over : states) {
                QCOMPARE(over, !under);
            }
        }
    }
}

void TestDrag::cliDrag() {
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("in.ovu"));
    QCOMPARE(QString::fromStdString(saveScene(twoRopes(), in.toStdString())), QString());
    const QString end = QString::number(lastSphere(twoRopes(), 1));
    for (const bool under : {false, true}) {
        const QString out = dir.filePath(under ? QStringLiteral("under.ovu") : QStringLiteral("over.ovu"));
        QStringList args{
            QStringLiteral("drag"),       in,  QStringLiteral("--object"), QStringLiteral("dragged"),
            QStringLiteral("--fraction"), end, QStringLiteral("--to"),     QStringLiteral("2.5,0"),
            QStringLiteral("-o"),         out, QStringLiteral("--json")};
        if (under) {
            args << QStringLiteral("--under");
        }
        const Run run = runCli(args);
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject json = QJsonDocument::fromJson(run.out).object();
        QCOMPARE(json.value(QStringLiteral("mode")).toString(),
                 under ? QStringLiteral("under") : QStringLiteral("over"));
        QVERIFY(json.value(QStringLiteral("dragSteps")).toInt() >= 32); // 8r, no step longer than r/4
        SceneLoadResult loaded = loadScene(out.toStdString());
        QVERIFY2(loaded.ok(), loaded.error.c_str());
        QCOMPARE(crossingStates(*loaded.scene, 1, 0), std::vector<bool>{!under});
    }
}

void TestDrag::cliDragRejectsBadInput() {
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("in.ovu"));
    const QString out = dir.filePath(QStringLiteral("out.ovu"));
    QCOMPARE(QString::fromStdString(saveScene(twoRopes(), in.toStdString())), QString());
    auto args = [&](const QString& object, const QString& fraction, const QString& to) {
        return QStringList{QStringLiteral("drag"),       in,       QStringLiteral("--object"), object,
                           QStringLiteral("--fraction"), fraction, QStringLiteral("--to"),     to,
                           QStringLiteral("-o"),         out};
    };
    Run run = runCli(args(QStringLiteral("nope"), QStringLiteral("0"), QStringLiteral("1,1")));
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("nope"));
    run = runCli(args(QStringLiteral("dragged"), QStringLiteral("9999"), QStringLiteral("1,1")));
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("out of range"));
    run = runCli(args(QStringLiteral("dragged"), QStringLiteral("0"), QStringLiteral("1;1")));
    QCOMPARE(run.code, 2);
    QVERIFY(run.err.contains("--to"));
    run = runCli(args(QStringLiteral("dragged"), QStringLiteral("0"), QStringLiteral("inf,1")));
    QCOMPARE(run.code, 2);
    QVERIFY(!QFile::exists(out));
}

void TestDrag::cliPin() {
    // `overunder-cli pin` holds points, `--off` lets them go; a bad index changes nothing.
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("in.ovu"));
    QCOMPARE(QString::fromStdString(saveScene(twoRopes(), in.toStdString())), QString());
    const QString out = dir.filePath(QStringLiteral("out.ovu"));
    Run run = runCli({QStringLiteral("pin"), in, QStringLiteral("--object"), QStringLiteral("dragged"),
                      QStringLiteral("--fraction"), QStringLiteral("3,0"), QStringLiteral("-o"), out,
                      QStringLiteral("--json")});
    QVERIFY2(run.code == 0, run.err.constData());
    QCOMPARE(QJsonDocument::fromJson(run.out).object().value(QStringLiteral("pinned")).toArray().size(), 2);
    SceneLoadResult loaded = loadScene(out.toStdString());
    QVERIFY2(loaded.ok(), loaded.error.c_str());
    QCOMPARE(loaded.scene->objects[1].pinned, (std::vector<int>{0, 3}));
    run = runCli({QStringLiteral("info"), out, QStringLiteral("--json")});
    QCOMPARE(QJsonDocument::fromJson(run.out)
                 .object()
                 .value(QStringLiteral("objects"))
                 .toArray()
                 .at(1)
                 .toObject()
                 .value(QStringLiteral("pinned"))
                 .toArray()
                 .size(),
             2);
    run = runCli({QStringLiteral("pin"), out, QStringLiteral("--object"), QStringLiteral("dragged"),
                  QStringLiteral("--fraction"), QStringLiteral("0"), QStringLiteral("--off"),
                  QStringLiteral("-o"), out});
    QVERIFY2(run.code == 0, run.err.constData());
    loaded = loadScene(out.toStdString());
    QCOMPARE(loaded.scene->objects[1].pinned, (std::vector<int>{3}));
    const QByteArray kept = test::readTextFile(out).toUtf8();
    run = runCli({QStringLiteral("pin"), out, QStringLiteral("--object"), QStringLiteral("dragged"),
                  QStringLiteral("--fraction"), QStringLiteral("100000"), QStringLiteral("-o"), out});
    QCOMPARE(run.code, 2);
    QVERIFY2(run.err.contains("out of range"), run.err.constData());
    QCOMPARE(test::readTextFile(out).toUtf8(), kept);
    run = runCli({QStringLiteral("pin"), out, QStringLiteral("--object"), QStringLiteral("dragged"),
                  QStringLiteral("--fraction"), QStringLiteral("1,"), QStringLiteral("-o"), out});
    QCOMPARE(run.code, 2);
    // A fixture never moves: pinning it is refused (it said "1 pinned point(s)" and wrote a key the loader
    // then dropped).
    Scene withRail = twoRopes();
    withRail.objects.push_back(test::fixtureObject("rail", test::rail(2.0, 0.3)));
    QCOMPARE(QString::fromStdString(saveScene(withRail, in.toStdString())), QString());
    run = runCli({QStringLiteral("pin"), in, QStringLiteral("--object"), QStringLiteral("rail"),
                  QStringLiteral("--fraction"), QStringLiteral("0"), QStringLiteral("-o"), out});
    QCOMPARE(run.code, 2);
    QVERIFY2(run.err.contains("it never moves"), run.err.constData());
    QCOMPARE(test::readTextFile(out).toUtf8(), kept);
}

void TestDrag::ropeEndOverOrUnderARail_data() {
    QTest::addColumn<bool>("under");
    QTest::newRow("over") << false;
    QTest::newRow("under (Shift)") << true;
}

void TestDrag::ropeEndOverOrUnderARail() {
    // A rope's end dragged across a rail 3 above the ground passes over it (and the rope behind it, which
    // would slip under it where there is room, is lifted over as it follows) or, with Shift, under it. The
    // rail never moves; the rope is whole; identify counts the turns as the user sees them: one under the
    // rail (its ends closed above everything), none over it.
    QFETCH(bool, under);
    const Fixture rail = test::rail(3.0, 0.8);
    Scene scene;
    scene.objects.push_back(test::fixtureObject("rail", rail));
    scene.objects.push_back(ropeObject("rope", straight({-3, 0, r}, {-30, 0, r}, 0.5 * r), r));
    const Scene before = scene.clone();
    drag::LayerDragOptions options;
    options.mode = under ? drag::DragMode::Under : drag::DragMode::Over;
    const drag::DragReport report = drag::dragAlong(scene, 1, 0, Vec2(5, 0), options);
    QVERIFY2(report.problems.empty(), qPrintable(test::joined(report.problems)));
    QCOMPARE(scene.objects[0].fixture(), rail);
    const check::CheckReport whole = check::checkScene(scene, {}, &before);
    QVERIFY2(whole.whole(), qPrintable(test::joined(whole.problems(scene))));
    const Rope& rope = scene.objects[1].rope();
    QVERIFY(rope.points.front().x() > 3.0); // the end went all the way across
    const double top = 3.0 + 0.8, bottom = 3.0 - 0.8;
    int overRail = 0;
    for (const Vec3& p : rope.points) {
        if (std::abs(p.x()) < 0.4) {
            ++overRail;
            if (under) {
                QVERIFY2(p.z() + r < bottom, qPrintable(QStringLiteral("z %1 under the rail").arg(p.z())));
            } else {
                QVERIFY2(p.z() > top + 0.25 * r, qPrintable(QStringLiteral("z %1 over the rail").arg(p.z())));
            }
        }
    }
    QVERIFY(overRail >= 2); // the rope lies across the rail, not round its end
    const knot::KnotIdentification id = knot::identify(scene);
    QCOMPARE(int(id.fixtureLinking.size()), 1);
    QCOMPARE(std::abs(id.fixtureLinking.front().value), under ? 1 : 0);
}

QTEST_GUILESS_MAIN(TestDrag)
#include "test_drag.moc"

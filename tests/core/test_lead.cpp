// Tests of leading a rope's end (core/drag/Lead, overunder-cli lead and add): a straight rope led along the
// diagram of an alternating knot becomes that knot, whole and smooth; a rope led twice round a post is round
// it twice; what was laid stays where it lies; a crossing made under lifts what it passes under; a rope too
// short for the path changes nothing.

#include "LeadPaths.h"
#include "RopeChecks.h"
#include "TestSupport.h"
#include "check/SceneCheck.h"
#include "drag/Lead.h"
#include "io/SceneFormat.h"
#include "knot/Identify.h"
#include "knot/KnotLayout.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <numbers>

using namespace ou;
using namespace ou::testing;

namespace {

const double r = 0.5;

/// A straight rope on the ground from `from` to `to` (its last sphere, the end that is led), spheres half a
/// radius apart.
SceneObject straightRope(const std::string& id, const Vec2& from, const Vec2& to) {
    return ropeObject(id, straight({from.x(), from.y(), r}, {to.x(), to.y(), r}, 0.5 * r), r);
}

std::string withoutMirror(std::string name) {
    if (!name.empty() && name.back() == '*') {
        name.pop_back();
    }
    return name;
}

} // namespace

class TestLead : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void ledAlongAnAlternatingDiagramIsThatKnot_data() {
        QTest::addColumn<QString>("knot");
        for (const char* k : {"3_1", "5_1", "4_1", "5_2"}) {
            QTest::newRow(k) << QString::fromLatin1(k);
        }
    }

    void ledAlongAnAlternatingDiagramIsThatKnot() {
        QFETCH(QString, knot);
        test::LeadPlan plan = test::planAlongDiagram(knot.toStdString(), r);
        const std::vector<test::PathCrossing> expected = test::alternatingCrossings(plan.path);
        const std::set<int> under = test::underNumbers(expected);
        const Scene before = plan.scene.clone();
        const drag::LeadReport report = drag::leadAlong(plan.scene, 0, drag::RopeEnd::Last, plan.path, under);
        QVERIFY2(!report.ranOut, "the rope was long enough for the path");
        QVERIFY2(report.problems.empty(), qPrintable(test::joined(report.problems)));
        QCOMPARE(report.crossings.size(), expected.size());
        QVERIFY(!(plan.scene == before));
        const check::CheckReport whole = check::checkScene(plan.scene);
        QVERIFY2(whole.whole(), qPrintable(test::joined(whole.problems(plan.scene))));
        QVERIFY2(whole.ropes.front().largestCurvature <= 0.6,
                 qPrintable(QStringLiteral("k·r %1").arg(whole.ropes.front().largestCurvature)));
        const knot::KnotIdentification id = knot::identify(plan.scene);
        QCOMPARE(QString::fromStdString(withoutMirror(id.knot)), knot);
    }

    void ledTwiceRoundAPostGoesRoundItTwice() {
        Scene scene;
        Fixture post;
        post.kind = FixtureKind::Post;
        post.points = {Vec3(0, 0, 0)};
        post.radius = 1.0;
        post.height = 3.0;
        scene.objects.push_back(straightRope("rope", {-100, -5.5}, {0, -5.5}));
        scene.objects.push_back(test::fixtureObject("post", post));
        // A spiral in, twice round the post, then straight out across both turns.
        std::vector<Vec2> path;
        for (int k = 0; k <= 160; ++k) {
            const double t = k / 160.0, angle = -std::numbers::pi / 2 + 4 * std::numbers::pi * t;
            const double radius = 5.5 - 3.5 * t;
            path.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
        }
        path.emplace_back(0, -12);
        const drag::LeadReport report = drag::leadAlong(scene, 0, drag::RopeEnd::Last, path);
        QVERIFY(!report.ranOut);
        QVERIFY2(report.problems.empty(), qPrintable(test::joined(report.problems)));
        QCOMPARE(int(report.crossings.size()), 2);
        const knot::KnotIdentification id = knot::identify(scene);
        QCOMPARE(int(id.fixtureLinking.size()), 1);
        QCOMPARE(std::abs(id.fixtureLinking.front().value), 2);
    }

    void whatWasLaidStaysWhereItLies() {
        Scene scene;
        scene.objects.push_back(straightRope("rope", {60, 0}, {0, 0}));
        drag::Lead lead(scene, 0, drag::RopeEnd::Last);
        // A loop to the left, then on along the ground.
        std::vector<Vec2> loop;
        for (int k = 0; k <= 40; ++k) {
            const double a = 2 * std::numbers::pi * k / 40.0;
            loop.emplace_back(-4 - 4 * std::sin(a), 4 - 4 * std::cos(a));
        }
        QVERIFY(lead.follow(loop));
        const std::vector<Vec3> laid = scene.objects[0].rope().points;
        const std::size_t n = laid.size();
        QVERIFY(lead.moveTo({-4, -10}));
        QVERIFY(lead.moveTo({10, -14}));
        const std::vector<Vec3>& now = scene.objects[0].rope().points;
        // Each point of the loop is still a point of the rope (the rope slid along its own line), and the
        // standing part came in along its own line: its far end moved along y = 0 by the length laid.
        for (std::size_t i = n - 120; i < n - 30; i += 7) {
            double nearest = std::numeric_limits<double>::infinity();
            for (std::size_t j = 1; j < now.size(); ++j) {
                const Vec3 d = now[j] - now[j - 1];
                const double t = std::clamp((laid[i] - now[j - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
                nearest = std::min(nearest, (now[j - 1] + t * d - laid[i]).norm());
            }
            QVERIFY2(nearest < 0.02 * r,
                     qPrintable(QStringLiteral("sphere %1 moved %2").arg(i).arg(nearest)));
        }
        QVERIFY(std::abs(now.front().y()) < 1e-9);
        QVERIFY(now.front().x() < laid.front().x() - 10 * r);
        // The length of rope is kept.
        QVERIFY(std::abs(Rope(scene.objects[0].rope()).length() - 60.0) < 0.01 * 60.0);
    }

    void aCrossingMadeUnderLiftsWhatItPassesUnder() {
        Scene scene;
        scene.objects.push_back(straightRope("rope", {30, -6}, {0, -6}));
        scene.objects.push_back(straightRope("other", {-4, -12}, {-4, 12}));
        std::size_t middle = 0;
        for (std::size_t i = 0; i < scene.objects[1].rope().points.size(); ++i) {
            if (std::abs(scene.objects[1].rope().points[i].y()) <
                std::abs(scene.objects[1].rope().points[middle].y())) {
                middle = i;
            }
        }
        drag::Lead lead(scene, 0, drag::RopeEnd::Last);
        lead.setMode(drag::DragMode::Under);
        QVERIFY(lead.moveTo({-3, -6}));
        QVERIFY(lead.moveTo({-4, 0}));
        QVERIFY(lead.moveTo({-12, 0}));
        QCOMPARE(int(lead.crossings().size()), 1);
        QCOMPARE(QString::fromStdString(lead.crossings().front().object), QStringLiteral("other"));
        QVERIFY(lead.crossings().front().under);
        const Vec3& lifted = scene.objects[1].rope().points[middle];
        QVERIFY2(lifted.z() > 2.5 * r, qPrintable(QStringLiteral("z %1").arg(lifted.z())));
        lead.finish();
        QVERIFY2(lead.problems().empty(), qPrintable(test::joined(lead.problems())));
        const std::vector<Crossing> made = crossings(scene);
        QCOMPARE(int(made.size()), 1);
        QVERIFY2(made.front().ropeA == 0 && !made.front().aOver, "the led rope lies under the other");
    }

    void aRopeTooShortForThePathChangesNothing() {
        Scene scene;
        scene.objects.push_back(straightRope("rope", {10, 0}, {0, 0}));
        const Scene before = scene.clone();
        const drag::LeadReport report =
            drag::leadAlong(scene, 0, drag::RopeEnd::Last, {Vec2(-5, 0), Vec2(-5, 20), Vec2(20, 20)});
        QVERIFY(report.ranOut);
        QVERIFY(scene == before);
    }

    void theStandingPartComesInOnlyUpToWhereItIsHeld() {
        Scene scene;
        scene.objects.push_back(straightRope("rope", {30, 0}, {0, 0}));
        scene.objects[0].setPinned(40, true); // 10 units from the far end, 20 from the led end
        drag::Lead lead(scene, 0, drag::RopeEnd::Last);
        QVERIFY(!lead.follow({Vec2(-8, 0), Vec2(-8, 30)}));
        QVERIFY(lead.ranOut());
        QVERIFY(lead.laidLength() < 10.0);
        QVERIFY(lead.laidLength() > 8.0);
    }

    void aClosedRopeHasNoEnd() {
        Scene scene;
        std::vector<Vec3> ring;
        for (int k = 0; k < 80; ++k) {
            ring.emplace_back(5 * std::cos(2 * std::numbers::pi * k / 80),
                              5 * std::sin(2 * std::numbers::pi * k / 80), r);
        }
        scene.objects.push_back(ropeObject("ring", ring, r, true));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, drag::Lead(scene, 0, drag::RopeEnd::First));
    }

    void cliLeadsAndAdds() {
        QTemporaryDir dir;
        Scene scene;
        scene.objects.push_back(straightRope("rope", {-80, -4}, {0, -4}));
        const QString file = dir.filePath("straight.ovu"), posted = dir.filePath("posted.ovu"),
                      led = dir.filePath("led.ovu");
        QCOMPARE(QString::fromStdString(saveScene(scene, file.toStdString())), QString());
        // add: a post; a second one through the rope is refused and writes nothing.
        test::CliRun run =
            test::runCli({"add", file, "--post", "0,0", "--radius", "1", "--height", "3", "-o", posted});
        QVERIFY2(run.code == 0, run.err.constData());
        run = test::runCli({"add", posted, "--post", "-10,-4", "--radius", "1", "--height", "3", "-o", led});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains("pass through"), run.err.constData());
        QVERIFY(!QFile::exists(led));
        run = test::runCli({"add", posted, "--ring", "0,20,3", "--normal", "0,0,0", "--radius", "2", "--tube",
                            "0.3", "-o", led});
        QCOMPARE(run.code, 2);
        QVERIFY2(run.err.contains("normal"), run.err.constData());
        run = test::runCli({"add", posted, "--post", "0,0", "--ring", "0,20,3", "-o", led});
        QCOMPARE(run.code, 2);
        // lead: round the post and out across the first turn, that crossing under.
        QStringList path;
        for (int k = 0; k <= 80; ++k) {
            const double a = -std::numbers::pi / 2 + 2 * std::numbers::pi * k / 80.0;
            path << QStringLiteral("%1,%2").arg(4 * std::cos(a)).arg(4 * std::sin(a));
        }
        path << QStringLiteral("1,-12");
        run = test::runCli({"lead", posted, "--object", "rope", "--end", "last", "--path", path.join(' '),
                            "--under", "1", "-o", led, "--json"});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(run.out).object();
        const QJsonArray made = j["crossings"].toArray();
        QCOMPARE(made.size(), 1);
        QCOMPARE(made[0].toObject()["with"].toString(), QStringLiteral("rope"));
        QVERIFY(made[0].toObject()["under"].toBool());
        const SceneLoadResult result = loadScene(led.toStdString());
        QVERIFY(result.ok());
        QCOMPARE(std::abs(knot::identify(*result.scene).fixtureLinking.front().value), 1);
        // Bad input: no such end, a path that is not points, a crossing number that was not made.
        const QString other = dir.filePath("other.ovu");
        QCOMPARE(test::runCli(
                     {"lead", posted, "--object", "rope", "--end", "middle", "--path", "0,0", "-o", other})
                     .code,
                 2);
        QCOMPARE(test::runCli(
                     {"lead", posted, "--object", "rope", "--end", "last", "--path", "0,0 x", "-o", other})
                     .code,
                 2);
        run = test::runCli({"lead", posted, "--object", "rope", "--end", "last", "--path", path.join(' '),
                            "--under", "4", "-o", other});
        QCOMPARE(run.code, 1);
        QVERIFY(!QFile::exists(other));
        // A rope too short: exit 1, nothing written.
        run = test::runCli(
            {"lead", posted, "--object", "rope", "--end", "last", "--path", "-60,-6 -60,60", "-o", other});
        QCOMPARE(run.code, 1);
        QVERIFY2(run.err.contains("too short"), run.err.constData());
        QVERIFY(!QFile::exists(other));
    }
};

QTEST_GUILESS_MAIN(TestLead)
#include "test_lead.moc"

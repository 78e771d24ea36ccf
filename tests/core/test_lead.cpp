// Tests of leading a rope's end (core/drag/Lead, overunder-cli lead and add): a straight rope led along the
// diagram of an alternating knot becomes that knot, whole and smooth; a rope led twice round a post is round
// it twice; what was laid stays where it lies; a crossing made under lifts what it passes under; a rope too
// short for the path changes nothing.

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
/// The tightest turn the end takes (k·r 0.45).
const double turnRadius = r / 0.45;

/// A straight rope on the ground from `from` to `to` (its last sphere, the end that is led), spheres half a
/// radius apart.
SceneObject straightRope(const std::string& id, const Vec2& from, const Vec2& to) {
    return ropeObject(id, straight({from.x(), from.y(), r}, {to.x(), to.y(), r}, 0.5 * r), r);
}

double pathLength(const std::vector<Vec2>& path) {
    double length = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
        length += (path[i] - path[i - 1]).norm();
    }
    return length;
}

/// The crossings the end makes along `path` (leaving from `start`): counted in the order the end reaches
/// them (each crossing's second passage), and those of them that an alternating diagram passes under (the
/// passages along the path alternate over, under, over, ...).
std::set<int> alternatingUnders(const Vec2& start, const std::vector<Vec2>& path, int& made) {
    std::vector<Vec3> points{Vec3(start.x(), start.y(), 0)};
    for (const Vec2& p : path) {
        points.emplace_back(p.x(), p.y(), 0);
    }
    Scene scene;
    scene.objects.push_back(ropeObject("path", points, r));
    std::vector<double> passages, second;
    for (const Crossing& c : crossings(scene)) {
        passages.push_back(c.arcA);
        passages.push_back(c.arcB);
        second.push_back(std::max(c.arcA, c.arcB));
    }
    std::sort(passages.begin(), passages.end());
    std::sort(second.begin(), second.end());
    std::set<int> under;
    for (std::size_t k = 0; k < second.size(); ++k) {
        const auto at = std::lower_bound(passages.begin(), passages.end(), second[k]) - passages.begin();
        if (at % 2 == 1) {
            under.insert(int(k) + 1);
        }
    }
    made = int(second.size());
    return under;
}

/// A scene with one straight rope and the path that leads its end along the diagram `new` draws for `name`:
/// from a point on the outside of the diagram (its rightmost), once round, and out again to the right
/// before it closes, so that both ends lie outside.
struct LeadPlan {
    Scene scene;
    std::vector<Vec2> path;
};

LeadPlan planAlongDiagram(const std::string& name) {
    const knot::KnotReadResult read = knot::readKnot(knot::KnotSource::Name, name);
    if (!read.code) {
        qFatal("%s", read.error.c_str());
    }
    knot::KnotLayoutOptions options;
    options.radius = r;
    const knot::KnotLayoutResult layout = knot::layOutKnot(*read.code, options);
    if (!layout.scene) {
        qFatal("%s", layout.error.c_str());
    }
    std::vector<Vec2> curve;
    for (const Vec3& p : layout.scene->objects.front().rope().points) {
        curve.emplace_back(2.0 * p.x(), 2.0 * p.y()); // drawn out, so that the lead need not turn as tight
    }
    // Start at the rightmost point, going up (counterclockwise there).
    const auto c = std::size_t(std::max_element(curve.begin(), curve.end(),
                                                [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); }) -
                               curve.begin());
    std::rotate(curve.begin(), curve.begin() + std::ptrdiff_t(c), curve.end());
    if (curve[1].y() < curve[0].y()) {
        std::reverse(curve.begin() + 1, curve.end());
    }
    const Vec2 start = curve.front();
    // The standing part comes in from the right, below the start, its end turning up into the diagram.
    const Vec2 end = start + Vec2(1.5 * turnRadius, -1.5 * turnRadius);
    // Round the diagram, stopping short of the start: once the curve is well below the standing part.
    std::size_t stop = curve.size() - 1;
    double back = 0;
    while (stop > curve.size() / 2 && (back < 8 * r || curve[stop].y() > end.y() - 3 * r)) {
        back += (curve[stop] - curve[stop - 1]).norm();
        --stop;
    }
    LeadPlan plan;
    plan.path.assign(curve.begin(), curve.begin() + std::ptrdiff_t(stop) + 1);
    const Vec2 last = plan.path.back();
    plan.path.emplace_back(last.x() + 2 * turnRadius, last.y() - turnRadius);
    plan.path.emplace_back(start.x() + 12 * r, last.y() - turnRadius);
    const double needed = pathLength(plan.path) + 12 * r;
    plan.scene.objects.push_back(straightRope("rope", end + Vec2(needed + 20 * r, 0), end));
    return plan;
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
        LeadPlan plan = planAlongDiagram(knot.toStdString());
        const Vec2 start = plan.scene.objects[0].rope().points.back().head<2>();
        int expected = 0;
        const std::set<int> under = alternatingUnders(start, plan.path, expected);
        const Scene before = plan.scene.clone();
        const drag::LeadReport report = drag::leadAlong(plan.scene, 0, drag::RopeEnd::Last, plan.path, under);
        QVERIFY2(!report.ranOut, "the rope was long enough for the path");
        QVERIFY2(report.problems.empty(), qPrintable(test::joined(report.problems)));
        QCOMPARE(int(report.crossings.size()), expected);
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

QTEST_MAIN(TestLead)
#include "test_lead.moc"

// Tying steps: capture, interpolation for replay, and the arrows of a step sheet.

#include "io/SceneFormat.h"
#include "steps/TyingSteps.h"

#include <QTest>

using namespace ou;

namespace {

Scene example(const char* name) {
    auto result = loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / name);
    if (!result.ok()) {
        qFatal("%s", result.error.c_str());
    }
    return std::move(*result.scene);
}

} // namespace

class TestSteps : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void captureCopiesTheObjects() {
        Scene s = example("trefoil.ovu");
        const TyingStep step = steps::capture(s, "Make a loop");
        QCOMPARE(step.caption, std::string("Make a loop"));
        QVERIFY(step.objects == s.objects);
        s.objects[0].rope().points[0].x() += 1.0; // the step does not follow later edits
        QVERIFY(!(step.objects == s.objects));
    }

    void interpolationEndsAtTheSteps() {
        const Scene s = example("trefoil.ovu");
        TyingStep a = steps::capture(s, "a");
        TyingStep b = a;
        for (Vec3& p : b.objects[0].rope().points) {
            p.x() += 4.0;
        }
        QVERIFY(steps::interpolate(a, b, 0.0) == a.objects);
        QVERIFY(steps::interpolate(a, b, 1.0) == b.objects);
        const auto half = steps::interpolate(a, b, 0.5);
        QCOMPARE(half.size(), std::size_t(1));
        QVERIFY(std::abs(half[0].rope().points[10].x() - (a.objects[0].rope().points[10].x() + 2.0)) < 1e-12);
        // Monotone in t (ease in and out, no overshoot).
        double last = a.objects[0].rope().points[0].x();
        for (int k = 1; k <= 20; ++k) {
            const double x = steps::interpolate(a, b, k / 20.0)[0].rope().points[0].x();
            QVERIFY(x >= last);
            last = x;
        }
        // Bad t never produces garbage.
        QVERIFY(steps::interpolate(a, b, std::nan("")) == a.objects);
        QVERIFY(steps::interpolate(a, b, 7.0) == b.objects);
    }

    void ropesWithDifferentSphereCountsMatchByArcLength() {
        TyingStep a, b;
        SceneObject o;
        o.id = "r";
        Rope r;
        r.radius = 0.5;
        r.points = {{0, 0, 0.5}, {0.5, 0, 0.5}, {1, 0, 0.5}};
        o.shape = r;
        a.objects.push_back(o);
        r.points = {{0, 2, 0.5}, {0.25, 2, 0.5}, {0.5, 2, 0.5}, {0.75, 2, 0.5}, {1, 2, 0.5}};
        o.shape = r;
        b.objects.push_back(o);
        const auto mid = steps::interpolate(a, b, 0.5);
        QCOMPARE(mid[0].rope().points.size(), std::size_t(5));
        for (std::size_t i = 0; i < 5; ++i) {
            QVERIFY(std::abs(mid[0].rope().points[i].x() - 0.25 * double(i)) < 1e-12);
            QVERIFY(std::abs(mid[0].rope().points[i].y() - 1.0) < 1e-12);
        }
    }

    void objectsAppearAndLeaveHalfWay() {
        const Scene s = example("hopf-link.ovu");
        TyingStep both = steps::capture(s, "both");
        TyingStep one = both;
        one.objects.pop_back();
        QCOMPARE(steps::interpolate(one, both, 0.4).size(), std::size_t(1));
        QCOMPARE(steps::interpolate(one, both, 0.6).size(), std::size_t(2));
        QCOMPARE(steps::interpolate(both, one, 0.4).size(), std::size_t(2));
        QCOMPARE(steps::interpolate(both, one, 0.6).size(), std::size_t(1));
    }

    void arrowsFollowTheMovingStrand() {
        const Scene s = example("hopf-link.ovu");
        TyingStep a = steps::capture(s, "a");
        TyingStep b = a;
        // Move one end region of the second ring by 3 units; the first ring stays.
        auto& points = b.objects[1].rope().points;
        for (std::size_t i = 0; i < 10; ++i) {
            points[i].y() += 3.0 * double(10 - i) / 10.0;
        }
        const auto arrows = steps::motionArrows(a, b, 1.0);
        QCOMPARE(arrows.size(), std::size_t(1));
        QCOMPARE(arrows[0].objectId, b.objects[1].id);
        QVERIFY(std::abs(arrows[0].distance - 3.0) < 1e-9);
        QVERIFY((arrows[0].end - arrows[0].start - Vec2(0, 3)).norm() < 1e-9);
        QVERIFY(steps::motionArrows(a, a, 0.01).empty());
    }
};

QTEST_GUILESS_MAIN(TestSteps)
#include "test_steps.moc"

// Knot diagrams, codes, invariants (through Regina) and identification.

#include "KnotScenes.h"
#include "TestSupport.h"
#include "io/SceneFormat.h"
#include "knot/Codes.h"
#include "knot/Diagram.h"
#include "knot/Identify.h"
#include "knot/Invariants.h"
#include "knot/KnotTableData.h"

#include <QtCore/QDir>
#include <QtCore/QFile>
#include <QtCore/QJsonDocument>
#include <QtCore/QJsonObject>
#include <QtCore/QProcess>
#include <QtCore/QTemporaryDir>
#include <QtTest/QtTest>
#include <algorithm>
#include <numbers>

using namespace ou;
using namespace ou::test;

namespace {

void compareGolden(const std::string& actual, const QString& name) {
    ou::test::compareGolden(actual, "knot", name);
}

/// Swap the crossing of the torus knot whose strands pass at t = π/6 and 7π/6, by flipping z near them.
Scene trefoilWithOneCrossingSwapped() {
    Scene s;
    s.objects.push_back(ropeFromCurve(
        "knot",
        [](double t) {
            Vec3 p = torusKnot(t, 3, false);
            if (std::abs(t - pi / 6.0) < 0.25 || std::abs(t - 7.0 * pi / 6.0) < 0.25) {
                p.z() = 0.6 - p.z();
            }
            return p;
        },
        0.0, 2.0 * pi, 240, true));
    return s;
}

Scene squareKnotScene(bool granny) {
    Scene s;
    s.objects.push_back(overhandRope("left", false, -4.0, "#2980b9"));
    s.objects.push_back(overhandRope("right", !granny, 4.0, "#c0392b"));
    return s;
}

} // namespace

class TestKnot : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void hitchesAreLinksWithTheirFixtures() {
        // A rope laid once round a post (its two ends running off to the left), a rope taken once round a
        // rail (over it, down behind, under it and up in front), and the same ropes only passing by: the
        // turns round each fixture are the linking numbers identify reports; passing by, over or under is
        // none.
        const double r = 0.5;
        Scene scene;
        SceneObject post;
        post.id = post.name = "post";
        Fixture p;
        p.kind = FixtureKind::Post;
        p.points = {Vec3(0, 0, 0)};
        p.radius = 1.0;
        p.height = 6.0;
        post.shape = p;
        scene.objects.push_back(post);
        // In along y = -1.55 to below the post, almost once round it counterclockwise (330°, climbing a
        // rope's width), and out to the left over the way in.
        std::vector<Vec3> round;
        for (double x = -10; x < 0; x += 0.25) {
            round.emplace_back(x, -1.55, r);
        }
        for (int i = 0; i <= 55; ++i) {
            const double a = -0.5 * std::numbers::pi + (330.0 / 180.0) * std::numbers::pi * i / 55;
            round.emplace_back(1.55 * std::cos(a), 1.55 * std::sin(a), r + 2.0 * r * i / 55);
        }
        const Vec3 last = round.back();
        for (int i = 1; i <= 40; ++i) {
            const double t = i / 40.0;
            round.emplace_back(last.x() + t * (-10 - last.x()), last.y() + t * (-3 - last.y()), 3 * r);
        }
        SceneObject rope;
        rope.id = rope.name = "rope";
        rope.shape = Rope{r, false, round, 0.0};
        scene.objects.push_back(rope);
        knot::KnotIdentification id = knot::identify(scene);
        QCOMPARE(id.components, 2);
        QCOMPARE(id.fixtureLinking.size(), std::size_t(1));
        QCOMPARE(id.fixtureLinking[0].fixture, std::string("post"));
        QCOMPARE(id.fixtureLinking[0].ropes, std::vector<std::string>{"rope"});
        QCOMPARE(std::abs(id.fixtureLinking[0].value), 1);
        // Round the other way (its mirror image): the other sign.
        const int once = id.fixtureLinking[0].value;
        for (Vec3& q : round) {
            q.y() = -q.y();
        }
        scene.objects[1].rope().points = round;
        QCOMPARE(knot::identify(scene).fixtureLinking[0].value, -once);
        // Passing by the post, or two ropes lying apart whose ends the closure joins round the post: no turn,
        // and not linked.
        scene.objects[1].rope().points = {Vec3(-5, -2, r), Vec3(0, -2, r), Vec3(5, -2, r)};
        id = knot::identify(scene);
        QCOMPARE(id.fixtureLinking[0].value, 0);
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("unlink"));
        SceneObject other = scene.objects[1];
        other.id = other.name = "other";
        other.rope().points = {Vec3(-5, 2, r), Vec3(0, 2, r), Vec3(5, 2, r)};
        scene.objects.push_back(other);
        id = knot::identify(scene);
        QCOMPARE(id.fixtureLinking.size(), std::size_t(1));
        QCOMPARE(id.fixtureLinking[0].value, 0);

        // A rail 3 above the ground along y; a rope over it, under it, and once round it. The rope's ends are
        // closed above everything, the rail below: a rope draped over the rail goes round it no times, one
        // lying under it once (lift its ends and the rail hangs in it).
        Scene rail;
        SceneObject bar;
        bar.id = bar.name = "rail";
        Fixture b;
        b.kind = FixtureKind::Rod;
        b.points = {Vec3(0, -8, 3), Vec3(0, 8, 3)};
        b.radius = 0.8;
        bar.shape = b;
        rail.objects.push_back(bar);
        rope.shape = Rope{r, false, {Vec3(-8, 0, r), Vec3(-1, 0, 4.3), Vec3(1, 0, 4.3), Vec3(8, 0, r)}, 0.0};
        rail.objects.push_back(rope);
        QCOMPARE(knot::identify(rail).fixtureLinking[0].value, 0);
        rope.shape = Rope{r, false, {Vec3(-8, 0, r), Vec3(8, 0, r)}, 0.0};
        rail.objects[1] = rope;
        QCOMPARE(std::abs(knot::identify(rail).fixtureLinking[0].value), 1);
        // Round it: in from the left, over the rail to the right, back under it, and over it again to
        // the right.
        rope.shape =
            Rope{r,
                 false,
                 {Vec3(-8, -1, r), Vec3(-1, -1, 3.5), Vec3(1, -0.5, 4.3), Vec3(1.5, 0, 3), Vec3(1, 0.5, 1.5),
                  Vec3(-1, 0.5, 1.5), Vec3(-1.5, 1, 3), Vec3(-1, 1.5, 3.5), Vec3(1, 1.5, 4.3), Vec3(8, 2, r)},
                 0.0};
        rail.objects[1] = rope;
        id = knot::identify(rail);
        QCOMPARE(std::abs(id.fixtureLinking[0].value), 1);
        QCOMPARE(id.components, 2);
    }

    void rightHandedTrefoilHasPositiveCrossings() {
        const Scene scene = torusKnotScene(3, false);
        const knot::Diagram d = knot::buildDiagram(scene);
        QCOMPARE(d.components.size(), std::size_t(1));
        QCOMPARE(d.crossingCount(), std::size_t(3));
        for (const knot::Crossing& c : d.crossings) {
            QCOMPARE(c.sign, 1);
            QVERIFY(c.overZ > c.underZ);
        }
        QCOMPARE(d.writhe(), 3);
    }

    // The PD convention: the PD code of a right-handed trefoil, read back by Regina's fromPD, gives the
    // right-handed trefoil's Jones polynomial t + t^3 − t^4 (KnotInfo), not its mirror.
    void pdCodeOfRightHandedTrefoilGivesItsJonesPolynomial() {
        const knot::Diagram d = knot::buildDiagram(torusKnotScene(3, false));
        const knot::PdCode pd = knot::pdCode(d);
        QCOMPARE(pd.size(), std::size_t(3));
        knot::Polynomials fromPd;
        std::string error;
        QVERIFY2(knot::polynomialsFromPd(pd, fromPd, error), error.c_str());
        QCOMPARE(QString::fromStdString(fromPd.jones), QStringLiteral("t + t^3 - t^4"));
        QCOMPARE(QString::fromStdString(knot::polynomials(d).jones), QStringLiteral("t + t^3 - t^4"));
        // Each X[a, b, c, d] starts at the incoming under-strand: a and c are consecutive edges.
        for (const auto& x : pd) {
            QVERIFY(x[2] == x[0] % 6 + 1);
        }
    }

    void leftHandedTrefoilIsTheTablesThreeOne() {
        const knot::KnotIdentification id = knot::identify(torusKnotScene(3, true));
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("3_1"));
        QCOMPARE(QString::fromStdString(id.name), QStringLiteral("trefoil"));
        QCOMPARE(QString::fromStdString(id.jones), QStringLiteral("-t^(-4) + t^(-3) + t^(-1)"));
        QVERIFY(!id.mirror);
        QCOMPARE(id.writhe, -3);
    }

    void codesMatchGoldenFiles() {
        const knot::Diagram d = knot::buildDiagram(torusKnotScene(3, false));
        const std::string text =
            knot::pdText(knot::pdCode(d)) + "\n" + knot::gaussText(d) + *knot::dtCode(d) + "\n";
        compareGolden(text, QStringLiteral("trefoil-right.codes"));
    }

    void identifiesKnots_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("knot");
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("crossings");
        QTest::newRow("right-handed trefoil") << 0 << "3_1*"
                                              << "trefoil" << 3;
        QTest::newRow("cinquefoil") << 1 << "5_1*"
                                    << "cinquefoil" << 5;
        QTest::newRow("septafoil, left-handed") << 2 << "7_1"
                                                << "septafoil" << 7;
        QTest::newRow("figure-eight") << 3 << "4_1"
                                      << "figure-eight knot" << 4;
        QTest::newRow("three-twist (Lissajous 3,2,7)") << 4 << "5_2"
                                                       << "three-twist knot" << -1;
        QTest::newRow("stevedore (Lissajous 3,2,5)") << 5 << "6_1"
                                                     << "stevedore knot" << -1;
        QTest::newRow("overhand knot in an open rope") << 6 << "3_1*"
                                                       << "trefoil" << 3;
        QTest::newRow("(2,11) torus knot, from Regina's census") << 7 << "11a_367"
                                                                 << "" << -1;
    }

    void identifiesKnots() {
        QFETCH(int, which);
        QFETCH(QString, knot);
        QFETCH(QString, name);
        QFETCH(int, crossings);
        Scene scene;
        const auto eight = [](double t) {
            const double r = 2.0 + std::cos(2.0 * t);
            return Vec3(r * std::cos(3.0 * t), r * std::sin(3.0 * t), 0.3 + 0.2 * std::sin(4.0 * t));
        };
        switch (which) {
        case 0:
            scene = torusKnotScene(3, false);
            break;
        case 1:
            scene = torusKnotScene(5, false, 400);
            break;
        case 2:
            scene = torusKnotScene(7, true, 600);
            break;
        case 3:
            scene.objects.push_back(ropeFromCurve("knot", eight, 0.0, 2.0 * pi, 400, true));
            break;
        case 4:
            scene = lissajousScene(3, 2, 7, 0.7, 0.2, 0.0);
            break;
        case 5:
            scene = lissajousScene(3, 2, 5, 1.5, 0.2, 0.0);
            break;
        case 6:
            scene.objects.push_back(overhandRope("rope", false, 0.0, "#2980b9"));
            break;
        default:
            scene = torusKnotScene(11, false, 1000);
            break;
        }
        const knot::KnotIdentification id = knot::identify(scene);
        QCOMPARE(id.components, 1);
        if (crossings >= 0) {
            QCOMPARE(id.crossings, crossings);
        }
        // The base name (chirality aside) for curves whose handedness is not worked out by hand.
        QString got = QString::fromStdString(id.knot);
        if (!knot.endsWith('*') && crossings < 0) {
            got.remove('*');
        }
        QCOMPARE(got, knot);
        QCOMPARE(QString::fromStdString(id.name), name);
        QVERIFY(id.inTable);
    }

    // Every knot of the Rolfsen table, laid out as a closed braid of ropes, is named correctly, or the
    // candidates name it when the invariants cannot decide; never a wrong name.
    void everyRolfsenKnotAsRopesIsNamed() {
        QStringList rows = QString::fromUtf8(knot::data::rolfsenBraidsTsv).split('\n', Qt::SkipEmptyParts);
        knot::IdentifyOptions options;
        options.useCensus = false;
        int named = 0, ambiguous = 0, knots = 0;
        QStringList undecided;
        for (const QString& row : rows) {
            const QStringList f = row.split('\t');
            if (row.startsWith('#') || f[0] == "name") {
                continue;
            }
            std::vector<int> word;
            for (const QString& g : f.value(2).split(',', Qt::SkipEmptyParts)) {
                word.push_back(g.toInt());
            }
            const Scene scene = closedBraidScene(f[1].toInt(), word);
            const knot::Diagram d = knot::buildDiagram(scene);
            QCOMPARE(int(d.crossingCount()), int(word.size()));
            const knot::KnotIdentification id = knot::identify(d, options);
            ++knots;
            QCOMPARE(id.components, 1);
            if (!id.knot.empty()) {
                QVERIFY2(QString::fromStdString(id.knot) == f[0],
                         qPrintable(f[0] + " named " + id.knot.c_str()));
                ++named;
            } else {
                QVERIFY2(std::find(id.candidates.begin(), id.candidates.end(), f[0].toStdString()) !=
                             id.candidates.end(),
                         qPrintable(f[0] + ": " + id.note.c_str()));
                ++ambiguous;
                undecided << f[0];
            }
        }
        QCOMPARE(knots, 250);
        qInfo("%d named, %d left to candidates: %s", named, ambiguous, qPrintable(undecided.join(' ')));
        QCOMPARE(named, 250); // the complement and its volume settle what the polynomials leave open
    }

    void linksAsClosedBraids_data() {
        QTest::addColumn<int>("strands");
        QTest::addColumn<QString>("word");
        QTest::addColumn<QString>("link");
        QTest::addColumn<int>("components");
        QTest::newRow("Hopf link") << 2 << "1,1"
                                   << "L2a1" << 2;
        QTest::newRow("Borromean rings") << 3 << "1,-2,1,-2,1,-2"
                                         << "L6a4" << 3;
        QTest::newRow("Whitehead link") << 3 << "1,1,-2,1,-2"
                                        << "L5a1" << 2;
        QTest::newRow("2-component unlink") << 2 << "1,-1"
                                            << "unlink" << 2;
    }

    void linksAsClosedBraids() {
        QFETCH(int, strands);
        QFETCH(QString, word);
        QFETCH(QString, link);
        QFETCH(int, components);
        std::vector<int> w;
        for (const QString& g : word.split(',')) {
            w.push_back(g.toInt());
        }
        const knot::KnotIdentification id = knot::identify(closedBraidScene(strands, w));
        QCOMPARE(id.components, components);
        QCOMPARE(QString::fromStdString(id.knot).remove('*'), link);
    }

    void swappingOneCrossingOfTheTrefoilUnknotsIt() {
        const Scene scene = trefoilWithOneCrossingSwapped();
        const knot::Diagram d = knot::buildDiagram(scene);
        QCOMPARE(d.crossingCount(), std::size_t(3));
        QCOMPARE(d.writhe(), 1);
        const knot::KnotIdentification id = knot::identify(scene);
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("0_1"));
        QCOMPARE(QString::fromStdString(id.summary()), QStringLiteral("unknot"));
        QCOMPARE(id.simplifiedCrossings, 0);
    }

    void squareKnotOfTwoRopesIsTrefoilSumMirror() {
        const knot::KnotIdentification id = knot::identify(squareKnotScene(false));
        QCOMPARE(id.components, 1);
        QCOMPARE(id.crossings, 6);
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("3_1#3_1*"));
        QCOMPARE(QString::fromStdString(id.name), QStringLiteral("square knot"));
        QVERIFY(!id.mirror);
        QCOMPARE(id.writhe, 0);
    }

    void grannyKnotIsTrefoilSumTrefoil() {
        const knot::KnotIdentification id = knot::identify(squareKnotScene(true));
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("3_1*#3_1*"));
        QCOMPARE(QString::fromStdString(id.name), QStringLiteral("granny knot (closed)"));
        QVERIFY(id.mirror);
    }

    void eachRopeClosureMakesOneComponentPerRope() {
        knot::IdentifyOptions options;
        options.diagram.closure = knot::Closure::EachRope;
        const knot::KnotIdentification id = knot::identify(squareKnotScene(false), options);
        QCOMPARE(id.components, 2);
        QCOMPARE(id.linkingNumbers.size(), std::size_t(1));
        QCOMPARE(id.linkingNumbers[0].value, 0);
        // Each rope closed by itself is a trefoil, the two lie apart: a split link, named by its parts.
        QVERIFY(id.inTable);
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("3_1* ⊔ 3_1"));
    }

    void largeDiagramsFallBackToTheJonesPolynomial() {
        knot::IdentifyOptions options;
        options.maxHomflyCrossings = 0; // as if every diagram were too large for HOMFLY-PT
        const knot::KnotIdentification square = knot::identify(squareKnotScene(false), options);
        QVERIFY(square.homfly.empty());
        QCOMPARE(QString::fromStdString(square.knot), QStringLiteral("3_1#3_1*"));
        QVERIFY(QString::fromStdString(square.note).contains("Jones polynomial alone"));
        options.maxJonesCrossings = 2;
        const knot::KnotIdentification none = knot::identify(torusKnotScene(5, false, 400), options);
        QVERIFY(none.knot.empty());
        QVERIFY(none.jones.empty());
        QVERIFY(QString::fromStdString(none.note).contains("too many"));
    }

    void hopfLink() {
        const knot::KnotIdentification id = knot::identify(hopfScene());
        QCOMPARE(id.components, 2);
        QCOMPARE(id.crossings, 2);
        QCOMPARE(std::abs(id.linkingNumbers.at(0).value), 1);
        QCOMPARE(QString::fromStdString(id.knot), QStringLiteral("L2a1"));
        QCOMPARE(QString::fromStdString(id.name), QStringLiteral("Hopf link"));
    }

    void borromeanRings() {
        const knot::KnotIdentification id = knot::identify(borromeanScene());
        QCOMPARE(id.components, 3);
        for (const knot::LinkingNumber& l : id.linkingNumbers) {
            QCOMPARE(l.value, 0);
        }
        QCOMPARE(QString::fromStdString(id.knot).remove('*'), QStringLiteral("L6a4"));
        QCOMPARE(QString::fromStdString(id.name), QStringLiteral("Borromean rings"));
    }

    void strandThroughAVertexCrossesOnce() {
        // B passes exactly through A's edge at its vertex (2, 0), over it there and under A at (4, 2).
        const std::vector<Vec3> a = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
        const std::vector<Vec3> b = {{1, -2, 1}, {2, 0, 1}, {2.5, 2, 1}, {6, 2, -3}, {6, -2, -3}};
        const knot::Diagram d = knot::buildDiagram(std::vector<std::vector<Vec3>>{a, b});
        QCOMPARE(d.crossingCount(), std::size_t(2));
        QCOMPARE(std::abs(d.linkingNumber(0, 1)), 1);
        QCOMPARE(QString::fromStdString(knot::identify(d).knot).remove('*'), QStringLiteral("L2a1"));
    }

    void pdRoundTripThroughReginaKeepsTheJonesPolynomial_data() {
        QTest::addColumn<int>("which");
        QTest::newRow("trefoil") << 0;
        QTest::newRow("cinquefoil") << 1;
        QTest::newRow("Hopf link") << 2;
        QTest::newRow("Borromean rings") << 3;
        QTest::newRow("square knot") << 4;
    }

    void pdRoundTripThroughReginaKeepsTheJonesPolynomial() {
        QFETCH(int, which);
        const Scene scene = which == 0   ? torusKnotScene(3, true)
                            : which == 1 ? torusKnotScene(5, false, 400)
                            : which == 2 ? hopfScene()
                            : which == 3 ? borromeanScene()
                                         : squareKnotScene(false);
        const knot::Diagram d = knot::buildDiagram(scene);
        knot::Polynomials fromPd;
        std::string error;
        QVERIFY2(knot::polynomialsFromPd(knot::pdCode(d), fromPd, error), error.c_str());
        const knot::Polynomials direct = knot::polynomials(d);
        // The PD code is the one Regina writes for the same diagram (Knot Atlas conventions).
        QCOMPARE(QString::fromStdString(knot::pdText(knot::pdCode(d))),
                 QString::fromStdString(knot::reginaPdText(d)));
        QCOMPARE(QString::fromStdString(fromPd.jones), QString::fromStdString(direct.jones));
        QCOMPARE(QString::fromStdString(fromPd.homfly), QString::fromStdString(direct.homfly));
    }

    void emptyAndDegenerateScenesAreReportedNotCrashed() {
        Scene empty;
        const knot::KnotIdentification none = knot::identify(empty);
        QCOMPARE(none.components, 0);
        QVERIFY(none.knot.empty());
        QCOMPARE(QString::fromStdString(none.summary()), QStringLiteral("no rope"));

        Scene dot;
        SceneObject o;
        o.id = "dot";
        o.shape = Rope{0.5, false, {Vec3(0, 0, 0.5)}};
        dot.objects.push_back(o);
        const knot::Diagram d = knot::buildDiagram(dot);
        QCOMPARE(d.components.size(), std::size_t(0));
        QCOMPARE(d.warnings.size(), std::size_t(1));
        QVERIFY(QString::fromStdString(d.warnings[0]).contains("dot"));

        Scene straight; // an open rope without crossings is the unknot
        straight.objects.push_back(ropeFromCurve(
            "line", [](double t) { return Vec3(t, 0.0, 0.1); }, 0.0, 5.0, 20, false));
        QCOMPARE(QString::fromStdString(knot::identify(straight).knot), QStringLiteral("0_1"));
    }

    void rolfsenTableMatchesTheKnotAtlas() {
        const auto table = knot::rolfsenTable();
        QCOMPARE(table.size(), std::size_t(250));
        QCOMPARE(QString::fromStdString(table[1].name), QStringLiteral("3_1"));
        QCOMPARE(QString::fromStdString(table[1].jones), QStringLiteral("-t^(-4) + t^(-3) + t^(-1)"));
        QCOMPARE(QString::fromStdString(table[2].jones), QStringLiteral("t^(-2) - t^(-1) + 1 - t + t^2"));
        int amphichiral = 0;
        for (const knot::TableKnot& k : table) {
            if (!k.amphichiral) {
                continue;
            }
            ++amphichiral;
            // An amphichiral knot's Jones polynomial is symmetric under t -> 1/t.
            QVERIFY2(k.jones == k.jonesMirror, k.name.c_str());
        }
        QCOMPARE(amphichiral, 21);
    }

    void compiledTablesEqualTheResourceFiles_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("compiled");
        QTest::newRow("rolfsen") << "rolfsen-braids.tsv" << QString::fromUtf8(knot::data::rolfsenBraidsTsv);
        QTest::newRow("names") << "common-knot-names.tsv"
                               << QString::fromUtf8(knot::data::commonKnotNamesTsv);
        QTest::newRow("amphichiral") << "amphichiral.tsv" << QString::fromUtf8(knot::data::amphichiralTsv);
        QTest::newRow("knotinfo mirrors")
            << "knotinfo-mirrors.tsv" << QString::fromUtf8(knot::data::knotinfoMirrorsTsv);
    }

    void compiledTablesEqualTheResourceFiles() {
        QFETCH(QString, file);
        QFETCH(QString, compiled);
        QCOMPARE(compiled, readTextFile(QStringLiteral(OVERUNDER_SOURCE_DIR "/resources/knots/") + file));
    }

    // Data-driven over the example scenes once they are on main.
    void exampleScenes_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("knot");
        QTest::addColumn<int>("components");
        QTest::newRow("trefoil") << "trefoil.ovu"
                                 << "3_1" << 1;
        QTest::newRow("figure-eight") << "figure-eight.ovu"
                                      << "4_1" << 1;
        QTest::newRow("cinquefoil") << "cinquefoil.ovu"
                                    << "5_1" << 1;
        QTest::newRow("overhand") << "overhand.ovu"
                                  << "3_1" << 1;
        QTest::newRow("hopf-link") << "hopf-link.ovu"
                                   << "L2a1" << 2;
        QTest::newRow("square-knot") << "square-knot.ovu"
                                     << "3_1#3_1*" << 1;
    }

    void exampleScenes() {
        QFETCH(QString, file);
        QFETCH(QString, knot);
        QFETCH(int, components);
        const QString path = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/") + file;
        QVERIFY2(QFile::exists(path), qPrintable("missing example " + path));
        const SceneLoadResult loaded = loadScene(path.toStdString());
        QVERIFY2(loaded.ok(), loaded.error.c_str());
        const knot::KnotIdentification id = knot::identify(*loaded.scene);
        QCOMPARE(id.components, components);
        QString got = QString::fromStdString(id.knot);
        if (!knot.contains('#')) {
            got.remove('*'); // the examples' handedness is the example's choice; a sum's chirality is not
        }
        QCOMPARE(got, knot);
    }

    void cliIdentifyPrintsJson() {
        QTemporaryDir dir;
        const QString file = dir.filePath("trefoil.ovu");
        QVERIFY(saveScene(torusKnotScene(3, false), file.toStdString()).empty());
        QProcess cli;
        cli.start(QStringLiteral(OVERUNDER_CLI), {"identify", file, "--json"});
        QVERIFY(cli.waitForFinished(test::processTimeoutMs));
        QCOMPARE(cli.exitCode(), 0);
        const QJsonObject j = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        QCOMPARE(j["components"].toInt(), 1);
        QCOMPARE(j["crossings"].toInt(), 3);
        QCOMPARE(j["writhe"].toInt(), 3);
        QCOMPARE(j["jones"].toString(), QStringLiteral("t + t^3 - t^4"));
        QCOMPARE(j["knot"].toString(), QStringLiteral("3_1*"));
        QCOMPARE(j["name"].toString(), QStringLiteral("trefoil"));
        QCOMPARE(j["in_table"].toBool(), true);
        QVERIFY(j.contains("homfly"));

        QProcess bad;
        bad.start(QStringLiteral(OVERUNDER_CLI), {"identify", dir.filePath("missing.ovu")});
        QVERIFY(bad.waitForFinished(test::processTimeoutMs));
        QCOMPARE(bad.exitCode(), 2);
        QVERIFY(bad.readAllStandardError().contains("missing.ovu"));
    }
};

QTEST_GUILESS_MAIN(TestKnot)
#include "test_knot.moc"

// overunder-cli on hostile input, each through the real executable and real files: a clear message and an
// exit code, nothing written, never a crash, a hang or a damaged device.

#include "TestSupport.h"
#include "io/SceneFormat.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>

using namespace ou;

namespace {

struct Run {
    int code = -1;
    QString err;
    qint64 ms = 0;
};

/// test::runCli, timed.
Run cli(const QStringList& args, int timeoutMs = 60000) {
    QElapsedTimer clock;
    clock.start();
    const test::CliRun r = test::runCli(args, timeoutMs);
    return {r.code, QString::fromUtf8(r.err), clock.elapsed()};
}

const QString trefoil = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/trefoil.ovu");
const QString steps = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/overhand-steps.ovu");

void write(const QString& file, const QByteArray& text) {
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

} // namespace

class TestCliHardening : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void gridFactorsAreCheckedBeforeTheirProduct() {
        // 65536 × 65536 overflowed int to 0 and passed the check; the sheet then divided by zero (SIGFPE).
        QTemporaryDir dir;
        for (const char* grid : {"65536x65536", "46341x46341", "65x1", "0x3"}) {
            const Run r =
                cli({"steps", steps, "--format", "pdf", "--grid", grid, "-o", dir.filePath("s.pdf")});
            QVERIFY2(r.code == 2 && r.err.contains("--grid needs"), qPrintable(QString(grid) + ": " + r.err));
            QVERIFY(!QFile::exists(dir.filePath("s.pdf")));
        }
        QCOMPARE(cli({"steps", steps, "--format", "pdf", "--grid", "8x8", "-o", dir.filePath("s.pdf")}).code,
                 0);
    }

    void stepImagesWithoutASuffixTakeTheFormats() {
        QTemporaryDir dir;
        const Run r = cli({"steps", steps, "--format", "png", "-o", dir.filePath("sheet")});
        QCOMPARE(r.code, 0);
        QVERIFY(QFileInfo(dir.filePath("sheet-01.png")).size() > 1000);
        QVERIFY(!QFile::exists(dir.filePath("sheet-01")));
    }

    void hugeCoordinatesAndRadiiAreRefusedWhereTheyAre() {
        // One coordinate of 1.8e19 turned a closed rope into one point, and settle wrote a file that did not
        // load again.
        QTemporaryDir dir;
        const QString file = dir.filePath("huge.ovu");
        write(file, R"({"format": "overunder-scene", "version": 1, "objects": [{"kind": "rope", "id": "r",
            "radius": 0.5, "closed": true, "points": [[0,0,0.5],[1,0,0.5],[1.8e19,1,0.5],[0,1,0.5]]}]})");
        for (const QStringList& args :
             {QStringList{"info", file}, QStringList{"settle", file, "-o", dir.filePath("o.ovu")},
              QStringList{"identify", file},
              QStringList{"export", file, "--format", "pd", "-o", dir.filePath("o.txt")}}) {
            const Run r = cli(args);
            QVERIFY2(r.code == 2 && r.err.contains("objects[0].points[2][0]: 1.8e+19 lies beyond the 1e+06"),
                     qPrintable(args.first() + ": " + r.err));
        }
        QVERIFY(!QFile::exists(dir.filePath("o.ovu")) && !QFile::exists(dir.filePath("o.txt")));
    }

    void ropesResampledPastTheLimitAreRefusedBeforeTheyAreMade() {
        // A two-point rope 1e5 long of radius 1e-4 asked for a billion spheres (4.2 GB, or bad_alloc).
        QTemporaryDir dir;
        const QString file = dir.filePath("long.ovu");
        write(file, R"({"format": "overunder-scene", "version": 1, "objects": [{"kind": "rope", "id": "r",
            "radius": 1e-4, "points": [[0,0,0.5],[1e5,0,0.5]]}]})");
        const Run r = cli({"info", file});
        QVERIFY2(r.code == 2 && r.err.contains("more than 10000000") && r.ms < 10000, qPrintable(r.err));
    }

    void aSceneOfTooManyPointsIsRefusedBeforeItIsParsed() {
        // 10,000,001 points: refused after 16 s and 1.6 GB before; counted before parsing now.
        QTemporaryDir dir;
        const QString file = dir.filePath("many.ovu");
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(R"({"format": "overunder-scene", "version": 1, "objects": [{"kind": "rope", "id": "r",
                "radius": 0.5, "points": [)");
            QByteArray chunk;
            for (int i = 0; i < 100000; ++i) {
                chunk += "[1,2,0.5],";
            }
            for (int k = 0; k < 100; ++k) {
                f.write(chunk);
            }
            f.write("[1,2,0.5]]}]}");
        }
        const Run r = cli({"info", file});
        QVERIFY2(r.code == 2 && r.err.contains("more than 10000000 elements") &&
                     r.err.contains("it holds 10000001"),
                 qPrintable(r.err));
        QVERIFY2(r.ms < 8000, qPrintable(QString("%1 ms").arg(r.ms)));
    }

    void savingToADeviceIsRefusedAndNeverReplacesIt() {
        // As root, -o /dev/null turned the device into a regular file (the save renames a temporary file);
        // writing through to it said nothing had been lost when nothing was kept. A target that is not a
        // regular file is refused before anything is written, and stays what it was.
        for (const char* device : {"/dev/null", "/dev/full"}) {
            const Run r = cli({"settle", trefoil, "-o", device});
            QVERIFY2(r.code == 1 &&
                         r.err.contains(QString(device) + ": cannot write: it is not a regular file"),
                     qPrintable(r.err));
            QVERIFY(std::filesystem::is_character_file(device));
        }
    }

    void hugePicturesAndThickClothAreRefusedAtOnce() {
        // Issue 34, item 11: a GIF 20,000 pixels wide of a 40-step tying grew past 9.7 GB; a cloth of
        // thickness 1e6 was read and settled for 35 s. Both are refused at once, saying which limit.
        QTemporaryDir dir;
        Scene many = test::loadExample("overhand-steps.ovu");
        while (many.steps.size() < 40) {
            many.steps.push_back(many.steps[many.steps.size() % 7]);
        }
        const QString file = dir.filePath("forty.ovu");
        QCOMPARE(QString::fromStdString(saveScene(many, file.toStdString())), QString());
        const Run gif =
            cli({"steps", file, "--format", "gif", "--width", "20000", "-o", dir.filePath("a.gif")});
        QVERIFY2(gif.code == 1 && gif.err.contains("41 picture(s) of 20000") &&
                     gif.err.contains("more than the 1.1 GB an export may"),
                 qPrintable(gif.err));
        QVERIFY2(gif.ms < 5000, qPrintable(QString("%1 ms").arg(gif.ms)));
        QVERIFY(!QFileInfo::exists(dir.filePath("a.gif")));

        const QString thick = dir.filePath("thick.ovu");
        write(thick, R"({"format": "overunder-scene", "version": 1, "objects": [{"kind": "cloth", "id": "c",
            "thickness": 1e6, "vertices": [[0,0,0.5],[1,0,0.5],[0,1,0.5]], "faces": [[0,1,2]]}]})");
        const Run settle = cli({"settle", thick, "-o", dir.filePath("out.ovu")});
        QVERIFY2(settle.code == 2 && settle.err.contains("objects[0].thickness") &&
                     settle.err.contains("a cloth is at most as thick as it is wide"),
                 qPrintable(settle.err));
        QVERIFY2(settle.ms < 5000, qPrintable(QString("%1 ms").arg(settle.ms)));
    }

    void warningsNameTheFileEvenWhenTheLoadIsRefused() {
        QTemporaryDir dir;
        const QString file = dir.filePath("bad.ovu");
        write(file, R"({"format": "overunder-scene", "version": 1, "objects": [
            {"kind": "rope", "id": "r", "radius": 0.5, "points": [[0,0,0.5],[0,0,0.5],[0.4,0,0.5]]},
            {"kind": "rope", "id": "s", "radius": -1, "points": [[0,0,0.5],[0.4,0,0.5]]}]})");
        const Run r = cli({"info", file});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("warning: " + file + ": objects[0]: merged 1 coincident point(s)"),
                 qPrintable(r.err));
        write(file, R"({"format": "overunder-scene", "version": 1, "objects": [
            {"kind": "rope", "id": "r", "radius": 0.5, "points": [[0,0,0.5],[0,0,0.5]]}]})");
        const Run open = cli({"info", file});
        QVERIFY2(open.code == 2 && open.err.contains("an open rope needs at least 2"), qPrintable(open.err));
    }

    void dragsAreBounded() {
        QTemporaryDir dir;
        const QString out = dir.filePath("d.ovu");
        // --to 1e15 overflowed an int cast and dragged in one step: beyond the scene's span, refused.
        Run r = cli({"drag", trefoil, "--object", "rope-1", "--fraction", "0", "--to", "1e15,0", "-o", out});
        QVERIFY2(r.code == 2 && r.err.contains("lies beyond"), qPrintable(r.err));
        // A path that would run for minutes stops at the time limit, writes nothing and says so.
        r = cli({"drag", trefoil, "--object", "rope-1", "--fraction", "0", "--to", "1e5,0", "--time-limit",
                 "1", "-o", out});
        QVERIFY2(r.code == 1 && r.err.contains("was stopped after") && r.ms < 20000, qPrintable(r.err));
        r = cli({"drag", trefoil, "--object", "rope-1", "--fraction", "0", "--to", "3,0", "--steps",
                 "1000000", "--time-limit", "1", "-o", out});
        QVERIFY2(r.code == 1 && r.err.contains("of its 1000000 steps"), qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
        r = cli({"drag", trefoil, "--object", "rope-1", "--fraction", "0", "--to", "3,0", "--time-limit", "0",
                 "-o", out});
        QVERIFY2(r.code == 2 && r.err.contains("--time-limit"), qPrintable(r.err));
    }

    void everyLongOperationStopsAtItsTimeLimit() {
        // Issue 32: the limit covers all an operation does, its settle too; past it the operation says so,
        // exits 1 and writes nothing. A rope of 30,000 spheres let go three radii above the ground settles
        // for 45 s.
        QTemporaryDir dir;
        const QString falling = dir.filePath("falling.ovu");
        Scene scene = test::serpentineRope(30000);
        for (Vec3& p : scene.objects.front().rope().points) {
            p.z() += 3.0;
        }
        QCOMPARE(QString::fromStdString(saveScene(scene, falling.toStdString())), QString());
        const QString out = dir.filePath("out.ovu");
        const struct {
            QStringList args;
            const char* said;
        } cases[] = {
            {{"drag", falling, "--object", "rope", "--fraction", "0", "--to", "-2,0", "--steps", "1",
              "--time-limit", "5"},
             "was stopped while the scene settled"}, // its one step takes a tenth of a second, its settle 45
                                                     // s
            {{"draw", falling, "--stroke", "-5,-5 -5,50", "--time-limit", "0.5"}, "took longer than 0.5 s"},
            {{"settle", falling, "--time-limit", "0.5"}, "took longer than 0.5 s"},
            {{"swap", QStringLiteral(OVERUNDER_EXAMPLES_DIR "/napkin.ovu"), "--at", "0.5,0.083",
              "--time-limit", "0.05"},
             "while the scene settled"},
            {{"new", "--knot", "10_43", "--time-limit", "0.01"}, "took longer than its time limit"},
        };
        for (const auto& c : cases) {
            const Run r = cli(c.args + QStringList{"-o", out});
            QVERIFY2(r.code == 1 && r.err.contains(c.said), qPrintable(c.args.join(' ') + ": " + r.err));
            QVERIFY2(r.ms < 20000, qPrintable(c.args.join(' ') + QString(": %1 ms").arg(r.ms)));
            QVERIFY(!QFile::exists(out));
        }
    }

    void aSwapTimeLimitTooLongForTheClockIsNoLimit() {
        // inf or 1e300 seconds overflowed the deadline, which then lay in the past.
        QTemporaryDir dir;
        Run r = cli(
            {"swap", trefoil, "--at", "-3.88,-2.17", "--time-limit", "1e300", "-o", dir.filePath("s.ovu")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"swap", trefoil, "--at", "-3.88,-2.17", "--time-limit", "inf", "-o", dir.filePath("s.ovu")});
        QVERIFY2(r.code == 2 && r.err.contains("--time-limit"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliHardening)
#include "test_cli_hardening.moc"

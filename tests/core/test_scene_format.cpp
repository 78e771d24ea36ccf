// The scene format (v1, and v2 with fixed objects): round trip, every kind of bad input, the examples,
// resampling, and the CLI's front door.

#include "TestSupport.h"
#include "io/SceneFormat.h"
#include "model/Polyline.h"
#include "physics/Simulator.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sys/resource.h>

using namespace ou;

namespace {

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string scene(const std::string& objects) {
    return R"({"format": "overunder-scene", "version": 1, "objects": [)" + objects + "]}";
}

const std::string rope =
    R"({"kind": "rope", "id": "r", "radius": 0.5, "points": [[0, 0, 0.5], [0.3, 0, 0.5]]})";

/// A version-2 scene of these objects.
std::string scene2(const std::string& objects) {
    return R"({"format": "overunder-scene", "version": 2, "objects": [)" + objects + "]}";
}

const std::string post = R"({"kind": "post", "id": "post", "center": [0, 0], "radius": 1.0, "height": 8.0})";
const std::string rod =
    R"({"kind": "rod", "id": "rail", "from": [0, -8, 3.0], "to": [0, 8, 3.0], "radius": 0.8})";
const std::string ring =
    R"({"kind": "ring", "id": "ring", "center": [0, 0, 1.2], "normal": [0, 0, 1], "radius": 3.0, "tube": 0.4})";
const std::string cloth = R"({"kind": "cloth", "id": "c", "thickness": 0.05,
    "vertices": [[0, 0, 0.025], [1, 0, 0.025], [0, 1, 0.025]], "faces": [[0, 1, 2]]})";

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameBits(const Scene& a, const Scene& b) {
    if (a.objects.size() != b.objects.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
        const auto& pa = a.objects[i].points();
        const auto& pb = b.objects[i].points();
        if (pa.size() != pb.size()) {
            return false;
        }
        for (std::size_t k = 0; k < pa.size(); ++k) {
            for (int c = 0; c < 3; ++c) {
                if (!sameBits(pa[k][c], pb[k][c])) {
                    return false;
                }
            }
        }
    }
    return a == b;
}

struct CliResult {
    int exitCode;
    QString out;
    QString err;
};

CliResult runCli(const QStringList& args) {
    const test::CliRun run = test::runCli(args);
    return {run.code, QString::fromUtf8(run.out), QString::fromUtf8(run.err)};
}

} // namespace

class TestSceneFormat : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void minimalSceneLoadsWithDefaults() {
        const auto result = parseScene(scene(rope + "," + cloth), "mem.ovu");
        QVERIFY2(result.ok(), result.error.c_str());
        const Scene& s = *result.scene;
        QCOMPARE(s.objects.size(), std::size_t(2));
        QCOMPARE(s.objects[0].name, std::string("r")); // name defaults to the id
        QVERIFY(s.objects[0].visible && s.objects[0].active);
        QCOMPARE(s.objects[0].color, Scene::paletteColor(0));
        QCOMPARE(s.objects[1].color, Scene::paletteColor(1));
        QVERIFY(s.objects[0].isRope());
        QCOMPARE(s.objects[1].cloth().faces.size(), std::size_t(1));
    }

    void roundTripKeepsEveryBit() {
        // Awkward doubles: negative zero, subnormals, values with long expansions, huge and tiny magnitudes.
        Scene s;
        SceneObject r;
        r.id = "rope \"quoted\" ü";
        r.name = "Blue\nrope";
        r.color = "#2980b9";
        r.active = false;
        Rope shape;
        shape.radius = 0.1 + 0.2;
        shape.closed = true;
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const double x0 = -0.0;
        shape.points = {{x0, 1.0 / 3.0, 5e-324}, {1e3, -2.2250738585072014e-308, 0.1}};
        for (int i = 0; i < 200; ++i) {
            shape.points.push_back(Vec3(u(rng), u(rng) * 1e-7, u(rng) * 1e2));
        }
        r.shape = shape;
        s.objects.push_back(r);
        SceneObject c;
        c.id = "cloth";
        c.name = "cloth";
        c.color = "#000000";
        c.visible = false;
        Cloth cl;
        cl.thickness = 1.0 / 7.0;
        cl.vertices = {{0, 0, 0}, {1, 0, std::nextafter(0.0, 1.0)}, {0, 1, -1e-17}};
        cl.faces = {{0, 1, 2}};
        c.shape = cl;
        s.objects.push_back(c);

        // Parse directly from text: loading normalises ropes, so build a file without resampling needs first.
        const std::string text = serializeScene(s);
        const auto parsed = parseScene(text, "mem.ovu");
        QVERIFY2(parsed.ok(), parsed.error.c_str());
        // The rope's points are far apart, so the loader resamples; compare the cloth and the flags exactly,
        // and the rope through a file whose points need no resampling.
        QCOMPARE(parsed.scene->objects[1], s.objects[1]);
        QVERIFY(!parsed.scene->objects[0].active);
        QCOMPARE(parsed.scene->objects[0].id, s.objects[0].id);
        QCOMPARE(parsed.scene->objects[0].name, s.objects[0].name);

        Scene dense;
        SceneObject d = r;
        Rope ds = shape;
        ds.radius = 1e6;
        ds.points.resize(2);
        ds.points[1] = Vec3(0.1 + 0.2, -0.0, 1e-300);
        ds.points.push_back(Vec3(1.0 / 3.0, 2.0 / 3.0, 4.9406564584124654e-324));
        d.shape = ds;
        dense.objects.push_back(d);
        dense.objects.push_back(c);
        const auto again = parseScene(serializeScene(dense), "mem.ovu");
        QVERIFY2(again.ok(), again.error.c_str());
        QVERIFY(again.warnings.empty());
        QVERIFY(sameBits(*again.scene, dense));
        // And saving what was loaded gives the same text.
        QCOMPARE(serializeScene(*again.scene), serializeScene(dense));
    }

    void saveWritesAtomicallyAndReloads() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("scene.ovu").toStdString();
        const auto loaded = loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / "trefoil.ovu");
        QVERIFY2(loaded.ok(), loaded.error.c_str());
        QCOMPARE(saveScene(*loaded.scene, file), std::string());
        const auto back = loadScene(file);
        QVERIFY2(back.ok(), back.error.c_str());
        QVERIFY(sameBits(*back.scene, *loaded.scene));
        QCOMPARE(readFile(file), serializeScene(*loaded.scene));
        // No temporary file is left beside it.
        QCOMPARE(std::distance(std::filesystem::directory_iterator(dir.path().toStdString()), {}), 1);
    }

    void failedSaveLeavesTheOldFile() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("scene.ovu").toStdString();
        writeFile(file, scene(rope));
        const std::string before = readFile(file);
        const auto big = loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / "cinquefoil.ovu");
        QVERIFY(big.ok());
        // A file size limit makes the write fail half-way, as a full disk would (it binds root too).
        struct rlimit old {};
        ::getrlimit(RLIMIT_FSIZE, &old);
        const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
        struct rlimit small = old;
        small.rlim_cur = 4096;
        ::setrlimit(RLIMIT_FSIZE, &small);
        const std::string message = saveScene(*big.scene, file);
        ::setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, oldHandler);
        QVERIFY2(!message.empty(), "the save should have failed");
        QVERIFY2(QString::fromStdString(message).startsWith(QString::fromStdString(file.string())),
                 message.c_str());
        QCOMPARE(readFile(file), before);
        // Nothing but the old file is left in the folder.
        QCOMPARE(std::distance(std::filesystem::directory_iterator(dir.path().toStdString()), {}), 1);
        // Saving into a folder that does not exist fails with a message too.
        QVERIFY(
            !saveScene(*big.scene, std::filesystem::path(dir.path().toStdString()) / "no" / "x.ovu").empty());
    }

    void sceneFormatIsAFileFormat() {
        // The scene format behind the interface the exports have: its filter and suffix as a file dialog
        // offers them, a write that reads back bit for bit, and a failed write that says why and keeps the
        // old file.
        SceneFileFormat format;
        const io::FileFormat& asFormat = format;
        QCOMPARE(asFormat.suffix(), std::string("ovu"));
        QVERIFY(asFormat.fileFilter().find("(*.ovu)") != std::string::npos);
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("scene.ovu").toStdString();
        const auto loaded = format.read(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / "trefoil.ovu");
        QVERIFY2(loaded.ok(), loaded.error.c_str());
        QVERIFY2(format.write(*loaded.scene, file), format.errorString().c_str());
        QVERIFY(format.errorString().empty());
        const auto back = format.read(file);
        QVERIFY2(back.ok(), back.error.c_str());
        QVERIFY(sameBits(*back.scene, *loaded.scene));
        const std::string before = readFile(file);
        QVERIFY(!format.write(Scene{}, std::filesystem::path(dir.path().toStdString()) / "no" / "x.ovu"));
        QVERIFY(!format.errorString().empty());
        QCOMPARE(readFile(file), before);
    }

    void badInput_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("what");

        auto row = [](const char* name, const std::string& text, const char* where, const char* what) {
            QTest::newRow(name) << QString::fromStdString(text) << where << what;
        };
        row("not json", "hello", "not valid JSON at line 1", "syntax error");
        row("truncated", R"({"format": "overunder-scene", "version": 1, "objects": [)", "", "truncated");
        row("empty", "", "", "the file is empty");
        row("whitespace only", "  \n\t ", "", "the file is empty");
        row("deep nesting", std::string(100000, '['), "", "nested deeper than 64 levels");
        row("top not object", "[1, 2]", "", "expected a JSON object at the top");
        row("no format", R"({"version": 1, "objects": []})", "", "missing \"format\"");
        row("wrong format", R"({"format": "svg", "version": 1, "objects": []})",
            "format:", "expected \"overunder-scene\"");
        row("newer version", R"({"format": "overunder-scene", "version": 3, "objects": []})",
            "version:", "newer than this Overunder reads");
        row("version not integer", R"({"format": "overunder-scene", "version": "1", "objects": []})",
            "version:", "expected a positive integer");
        row("objects not array", R"({"format": "overunder-scene", "version": 1, "objects": {}})",
            "objects:", "expected an array");
        row("unknown kind", scene(R"({"kind": "tube", "id": "t"})"),
            "objects[0].kind:", "unknown kind \"tube\"");
        row("missing kind", scene(R"({"id": "t"})"), "objects[0]:", "missing \"kind\"");
        row("duplicate id", scene(rope + "," + rope), "objects[1].id:", "duplicate id \"r\"");
        row("empty id", scene(R"({"kind": "rope", "id": "", "radius": 1, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].id:", "the id is empty");
        row("id not string", scene(R"({"kind": "rope", "id": 3, "radius": 1, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].id:", "expected a string");
        row("radius zero", scene(R"({"kind": "rope", "id": "r", "radius": 0, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].radius:", "must be greater than 0");
        row("radius negative",
            scene(R"({"kind": "rope", "id": "r", "radius": -1, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].radius:", "must be greater than 0");
        row("radius not finite",
            scene(R"({"kind": "rope", "id": "r", "radius": 1e999, "points": [[0,0,1],[1,0,1]]})"),
            "not valid JSON", "");
        row("radius string",
            scene(R"({"kind": "rope", "id": "r", "radius": "big", "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].radius:", "expected a number");
        row("thickness zero", scene(R"({"kind": "cloth", "id": "c", "thickness": 0,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]]})"),
            "objects[0].thickness:", "must be greater than 0");
        // Issue 34, item 11: a cloth 1e6 thick on a 1-unit mesh was read, and its settle ran 35 s to "point
        // not finite".
        row("thickness beyond the cloth", scene(R"({"kind": "cloth", "id": "c", "thickness": 1e6,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]]})"),
            "objects[0].thickness:", "more than the cloth's own extent 1.41421");
        row("coordinate string",
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1],[2,"x",1]]})"),
            "objects[0].points[2][1]:", "expected a number, got a string");
        row("coordinate null",
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,null]]})"),
            "objects[0].points[1][2]:", "expected a number, got null");
        row("coordinate NaN",
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[NaN,0,1]]})"),
            "not valid JSON", "");
        row("point of two", scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0]]})"),
            "objects[0].points[1]:", "expected a point of 3 coordinates");
        row("one point", scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1]]})"),
            "objects[0].points:", "needs at least 2 points");
        row("closed two points",
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "closed": true, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].points:", "needs at least 3 points");
        row("coincident points",
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[0,0,1]]})"),
            "objects[0].points:", "needs at least 2 distinct points");
        row("face out of range", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2],[0,1,3]]})"),
            "objects[0].faces[1][2]:", "vertex index 3 is out of range");
        row("face negative", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[-1,1,2]]})"),
            "objects[0].faces[0][0]:", "out of range");
        row("face not integer", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,1.5]]})"),
            "objects[0].faces[0][2]:", "expected a vertex index");
        row("face repeats vertex", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,1]]})"),
            "objects[0].faces[0]:", "degenerate face");
        row("face collinear", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[2,0,0]], "faces": [[0,1,2]]})"),
            "objects[0].faces[0]:", "zero area");
        row("rest shape of another count", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]], "restVertices": [[0,0,0],[1,0,0]]})"),
            "objects[0].restVertices:", "one rest point per vertex (3), got 2");
        row("rest shape with an edge of no length", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]],
            "restVertices": [[0,0,0],[0,0,0],[0,1,0]]})"),
            "objects[0].restVertices[1]:", "rest points of vertices 0 and 1 coincide");
        row("rest point not a point", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]],
            "restVertices": [[0,0,0],[1,0],[0,1,0]]})"),
            "objects[0].restVertices[1]:", "expected a point of 3 coordinates");
        row("no faces", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1,
            "vertices": [[0,0,0]], "faces": []})"),
            "objects[0]:", "at least one face");
        row("missing mesh", scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1, "mesh": "nothere.obj"})"),
            "objects[0].mesh:", "not found");
        row("mesh outside folder",
            scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1, "mesh": "../outside.obj"})"),
            "objects[0].mesh:", "outside the scene's folder");
        row("mesh absolute",
            scene(R"({"kind": "cloth", "id": "c", "thickness": 0.1, "mesh": "/etc/passwd"})"),
            "objects[0].mesh:", "relative to the scene file");
        row("bad color",
            scene(
                R"({"kind": "rope", "id": "r", "color": "blue", "radius": 1, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].color:", "expected a colour");
        const std::string withSteps =
            R"({"format": "overunder-scene", "version": 1, "objects": [], "steps": )";
        row("steps not array", withSteps + "{}}", "steps:", "expected an array of steps");
        row("step not object", withSteps + "[3]}", "steps[0]:", "expected a step");
        row("step caption not string", withSteps + R"([{"caption": 1, "objects": []}]})",
            "steps[0].caption:", "expected a string");
        row("step without objects", withSteps + R"([{"caption": "a"}]})", "steps[0]:", "missing \"objects\"");
        row("step bad coordinate",
            withSteps + R"([{"caption": "a", "objects": []}, {"objects": [)" + rope +
                R"(, {"kind": "rope", "id": "s", "radius": 1, "points": [[0,0,1],[1,0,true]]}]}]})",
            "steps[1].objects[1].points[1][2]:", "expected a number, got a boolean");
        row("step duplicate id", withSteps + R"([{"objects": [)" + rope + "," + rope + "]}]}",
            "steps[0].objects[1].id:", "duplicate id");
        row("pinned not array",
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1]], "pinned": 1})"),
            "objects[0].pinned:", "expected an array of point indices");
        row("pinned out of range",
            scene(
                R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1]], "pinned": [0, 2]})"),
            "objects[0].pinned[1]:", "expected a point index from 0 to 1, got 2");
        row("pinned not whole",
            scene(
                R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1]], "pinned": [0.5]})"),
            "objects[0].pinned[0]:", "expected a point index");
        row("pinned twice",
            scene(
                R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1]], "pinned": [1, 1]})"),
            "objects[0].pinned:", "a point is pinned twice");
        row("spacing not positive",
            scene(
                R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1]], "spacing": -0.5})"),
            "objects[0].spacing:", "must be greater than 0");
        // Fixed objects (version 2): each bad value named by its path.
        row("post in version 1", scene(post), "objects[0].kind:", "a post needs format version 2");
        row("post radius zero",
            scene2(R"({"kind": "post", "id": "p", "center": [0, 0], "radius": 0, "height": 8})"),
            "objects[0].radius:", "must be greater than 0");
        row("post height negative",
            scene2(R"({"kind": "post", "id": "p", "center": [0, 0], "radius": 1, "height": -2})"),
            "objects[0].height:", "must be greater than 0");
        row("post height missing", scene2(R"({"kind": "post", "id": "p", "center": [0, 0], "radius": 1})"),
            "objects[0]:", "missing \"height\"");
        row("post center 3d",
            scene2(R"({"kind": "post", "id": "p", "center": [0, 0, 0], "radius": 1, "height": 2})"),
            "objects[0].center:", "expected a ground point [x, y]");
        row("rod zero length",
            scene2(R"({"kind": "rod", "id": "r", "from": [1, 2, 3], "to": [1, 2, 3], "radius": 0.5})"),
            "objects[0].to:", "zero length");
        row("rod radius huge",
            scene2(R"({"kind": "rod", "id": "r", "from": [0, 0, 3], "to": [1, 0, 3], "radius": 1e300})"),
            "objects[0].radius:", "scene units a scene may span");
        row("rod end not a point",
            scene2(R"({"kind": "rod", "id": "r", "from": [0, 0], "to": [1, 0, 3], "radius": 1})"),
            "objects[0].from:", "expected a point of 3 coordinates");
        row("ring zero normal",
            scene2(R"({"kind": "ring", "id": "g", "center": [0, 0, 1], "normal": [0, 0, 0], "radius": 3,
                       "tube": 0.4})"),
            "objects[0].normal:", "the normal must not be zero");
        row("ring tube too thick",
            scene2(R"({"kind": "ring", "id": "g", "center": [0, 0, 1], "normal": [0, 0, 1], "radius": 1,
                       "tube": 1})"),
            "objects[0].tube:", "must be smaller than the ring's radius");
        row("ring tube missing",
            scene2(R"({"kind": "ring", "id": "g", "center": [0, 0, 1], "normal": [0, 0, 1], "radius": 1})"),
            "objects[0]:", "missing \"tube\"");
        row("unknown kind", scene2(R"({"kind": "hook", "id": "h"})"),
            "objects[0].kind:", "unknown kind \"hook\"");
        row("visible not bool",
            scene(R"({"kind": "rope", "id": "r", "visible": 1, "radius": 1, "points": [[0,0,1],[1,0,1]]})"),
            "objects[0].visible:", "expected true or false");
    }

    void badInput() {
        QFETCH(QString, text);
        QFETCH(QString, where);
        QFETCH(QString, what);
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("bad.ovu").toStdString();
        writeFile(file, text.toStdString());
        const auto result = loadScene(file);
        QVERIFY(!result.ok());
        const QString message = QString::fromStdString(result.error);
        QVERIFY2(message.startsWith(QString::fromStdString(file.string()) + ": "), qPrintable(message));
        QVERIFY2(message.contains(where), qPrintable(message));
        QVERIFY2(message.contains(what), qPrintable(message));
        // The CLI says the same thing once, and exits with 2.
        const CliResult cli = runCli({"info", QString::fromStdString(file.string())});
        QCOMPARE(cli.exitCode, 2);
        QVERIFY2(cli.err.contains(message), qPrintable(cli.err));
        QVERIFY(cli.out.isEmpty());
    }

    void fixturesRoundTripAsVersion2() {
        const std::string text = scene2(post + ", " + rod + ", " + ring + ", " + rope);
        const SceneLoadResult parsed = parseScene(text, "fixtures.ovu");
        QVERIFY2(parsed.ok(), parsed.error.c_str());
        const Scene& s = *parsed.scene;
        QCOMPARE(s.objects.size(), std::size_t(4));
        QVERIFY(s.objects[0].isFixed() && s.objects[1].isFixed() && s.objects[2].isFixed());
        QCOMPARE(s.objects[0].fixture().kind, FixtureKind::Post);
        QCOMPARE(s.objects[0].fixture().height, 8.0);
        QCOMPARE(s.objects[1].fixture().points[1], Vec3(0, 8, 3));
        QCOMPARE(s.objects[2].fixture().tube, 0.4);
        // Grey unless the file gives a colour; the rope keeps the palette's.
        QCOMPARE(s.objects[0].color, std::string("#9a9a9a"));
        // Written as version 2 and read back to the same bits; bounds from the shapes.
        const std::string written = serializeScene(s);
        QVERIFY(written.find("\"version\": 2") != std::string::npos);
        const SceneLoadResult again = parseScene(written, "again.ovu");
        QVERIFY2(again.ok(), again.error.c_str());
        QVERIFY(*again.scene == s);
        const Bounds postBounds = objectBounds(s.objects[0]);
        QCOMPARE(postBounds.min, Vec3(-1, -1, 0));
        QCOMPARE(postBounds.max, Vec3(1, 1, 8));
        const Bounds ringBounds = objectBounds(s.objects[2]);
        QVERIFY(std::abs(ringBounds.max.x() - 3.4) < 1e-12 && std::abs(ringBounds.max.z() - 1.6) < 1e-12);
        // Without fixtures a scene is still written as version 1, which older readers open.
        Scene ropesOnly;
        ropesOnly.objects.push_back(s.objects[3]);
        QVERIFY(serializeScene(ropesOnly).find("\"version\": 1") != std::string::npos);
        // info names them.
        QTemporaryDir dir;
        const QString file = dir.filePath("fixtures.ovu");
        writeFile(file.toStdString(), text);
        const auto info = runCli({"info", file});
        QCOMPARE(info.exitCode, 0);
        QVERIFY2(info.out.contains("post, fixed, radius 1 at (0, 0), 8 high"), qPrintable(info.out));
        QVERIFY2(info.out.contains("rod, fixed, radius 0.8 from (0, -8, 3) to (0, 8, 3)"),
                 qPrintable(info.out));
        QVERIFY2(info.out.contains("ring, fixed, radius 3, tube 0.4"), qPrintable(info.out));
        const auto json = runCli({"info", file, "--json"});
        const auto j = nlohmann::json::parse(json.out.toStdString());
        QCOMPARE(j["objects"][1]["kind"].get<std::string>(), std::string("rod"));
        QCOMPARE(j["objects"][1]["fixed"].get<bool>(), true);
    }

    void pinnedPointsSurviveSaveAndLoad() {
        // Pins of a cloth (and below, of a rope) are written in increasing order and read back; a file
        // without pins has none, and writes none.
        Scene s = test::loadExample("cards.ovu");
        QVERIFY(s.objects.size() >= 2);
        s.objects[0].pinned = {0, 3};
        const std::string text = serializeScene(s);
        QVERIFY(text.find("\"pinned\": [0, 3]") != std::string::npos);
        const auto parsed = parseScene(text, "mem.ovu");
        QVERIFY2(parsed.ok(), parsed.error.c_str());
        QCOMPARE(parsed.scene->objects[0].pinned, (std::vector<int>{0, 3}));
        QVERIFY(parsed.scene->objects[1].pinned.empty());
        QVERIFY(serializeScene(test::loadExample("cards.ovu")).find("pinned") == std::string::npos);
        // Listed out of order, read in order.
        const std::string rope =
            R"({"format": "overunder-scene", "version": 1, "objects": [{"kind": "rope", "id": "r", "radius": 1, )"
            R"("points": [[0,0,1],[0.5,0,1],[1,0,1]], "pinned": [2, 0]}]})";
        const auto ordered = parseScene(rope, "mem.ovu");
        QVERIFY2(ordered.ok(), ordered.error.c_str());
        QCOMPARE(ordered.scene->objects[0].pinned, (std::vector<int>{0, 2}));
        // A rope the loader resamples has new point numbers: each pin moves to the nearest new point (the
        // end stays the end, the middle one the point nearest (5, 0)), and it says so. (They were dropped.)
        const std::string sparse =
            R"({"format": "overunder-scene", "version": 1, "objects": [{"kind": "rope", "id": "r", "radius": 1, )"
            R"("points": [[0,0,1],[5,0,1],[10,0,1]], "pinned": [0, 1, 2]}]})";
        const auto resampled = parseScene(sparse, "mem.ovu");
        QVERIFY2(resampled.ok(), resampled.error.c_str());
        const SceneObject& r = resampled.scene->objects[0];
        QVERIFY(r.pointCount() > 3);
        QCOMPARE(int(r.pinned.size()), 3);
        QCOMPARE(r.pinned.front(), 0);
        QCOMPARE(r.pinned.back(), int(r.pointCount()) - 1);
        QVERIFY((r.points()[std::size_t(r.pinned[1])] - Vec3(5, 0, 1)).norm() <= 0.5);
        bool said = false;
        for (const std::string& w : resampled.warnings) {
            said = said || w.find("3 pin(s) moved to the nearest new point") != std::string::npos;
        }
        QVERIFY(said);
    }

    void ropeSpacingSurvivesSaveAndLoad() {
        // A settled rope records the rest length of its segments, and a file gives it back to the bit; a rope
        // without one writes none, and a rope the loader resamples drops its spacing (other segments now).
        Scene s = test::loadExample("trefoil.ovu");
        QVERIFY(serializeScene(s).find("spacing") == std::string::npos);
        physics::SettleOptions quick;
        quick.maxSteps = 20;
        physics::settle(s, quick);
        const double spacing = s.objects[0].rope().spacing;
        QVERIFY2(spacing > 0.24 && spacing < 0.26, qPrintable(QString::number(spacing)));
        const auto parsed = parseScene(serializeScene(s), "mem.ovu");
        QVERIFY2(parsed.ok(), parsed.error.c_str());
        QVERIFY(sameBits(parsed.scene->objects[0].rope().spacing, spacing));
        QVERIFY(sameBits(*parsed.scene, s));
        const auto sparse = parseScene(
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[5,0,1]], "spacing": 5})"),
            "r.ovu");
        QVERIFY2(sparse.ok(), sparse.error.c_str());
        QCOMPARE(sparse.scene->objects[0].rope().spacing, 0.0);
    }

    void clothRestShapeSurvivesSaveAndLoad() {
        // A settled cloth records the shape it rests in (what its edges are made of), and a file gives it
        // back to the bit, so that settled again it is held to the same shape; a cloth never settled writes
        // none.
        Scene s = test::loadExample("napkin-half.ovu");
        const std::vector<Vec3> made = s.objects[0].cloth().vertices;
        QVERIFY(serializeScene(s).find("restVertices") == std::string::npos);
        physics::SettleOptions quick;
        quick.maxSteps = 20;
        physics::settle(s, quick);
        const Cloth& settled = s.objects[0].cloth();
        QVERIFY(settled.knowsRest());
        QVERIFY(settled.restVertices == made); // the shape it was let go in
        QVERIFY(settled.vertices != made);
        const auto parsed = parseScene(serializeScene(s), "mem.ovu");
        QVERIFY2(parsed.ok(), parsed.error.c_str());
        QVERIFY(sameBits(*parsed.scene, s));
    }

    void stepsSurviveSaveAndLoad() {
        const auto loaded = loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / "square-knot.ovu");
        QVERIFY(loaded.ok());
        Scene s = loaded.scene->clone();
        s.steps.push_back({"Lay the two ropes side by side", {s.objects[0]}});
        s.steps.push_back({"Right over left \"and\" under", s.objects});
        s.steps.push_back({"", {}});
        s.steps[1].objects[1].points()[7].z() += 1.0 / 3.0 * 1e-3;
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("steps.ovu").toStdString();
        QCOMPARE(saveScene(s, file), std::string());
        const auto back = loadScene(file);
        QVERIFY2(back.ok(), back.error.c_str());
        QVERIFY(back.warnings.empty());
        QCOMPARE(back.scene->steps.size(), std::size_t(3));
        QVERIFY(*back.scene == s);
        QVERIFY(
            sameBits(back.scene->steps[1].objects[1].points()[7].z(), s.steps[1].objects[1].points()[7].z()));
        QCOMPARE(back.scene->steps[1].caption, s.steps[1].caption);
        // A file without steps stays valid and saves without a "steps" key.
        QVERIFY(serializeScene(*loaded.scene).find("\"steps\"") == std::string::npos);
    }

    void tooManyElements() {
        SceneLoadOptions options;
        options.maxElements = 5;
        const auto result = parseScene(
            scene(R"({"kind": "rope", "id": "r", "radius": 1, "points": [[0,0,1],[1,0,1],[2,0,1]]},)"
                  R"({"kind": "rope", "id": "s", "radius": 1, "points": [[0,0,1],[1,0,1],[2,0,1]]})"),
            "big.ovu", options);
        QVERIFY(!result.ok());
        // Refused before the JSON is parsed, counting its points, vertices and faces.
        QVERIFY2(QString::fromStdString(result.error).contains("the scene has more than 5 elements") &&
                     QString::fromStdString(result.error).contains("it holds 6"),
                 result.error.c_str());
        // The default limit is ten million.
        QCOMPARE(SceneLoadOptions{}.maxElements, std::size_t(10'000'000));
        // The spheres a rope is resampled into count too, before they are made: two points 1e5 apart on a
        // rope of radius 1e-4 would ask for a billion spheres (fuzzing: 4.2 GB and 30 s, or bad_alloc).
        const auto far = parseScene(
            scene(R"({"kind": "rope", "id": "r", "radius": 1e-4, "points": [[0,0,0.5],[1e5,0,0.5]]})"),
            "far.ovu");
        QVERIFY(!far.ok());
        QVERIFY2(
            QString::fromStdString(far.error).contains("objects[0].points: the scene has more than 10000000"),
            far.error.c_str());
        // Coordinates beyond a million scene units mean nothing (1.8e19 turned a rope into one point):
        // refused, where they are.
        const auto huge = parseScene(
            scene(
                R"({"kind": "rope", "id": "r", "radius": 0.5, "points": [[0,0,0.5],[1,0,0.5],[1.8e19,0,0.5]]})"),
            "huge.ovu");
        QVERIFY(!huge.ok());
        QVERIFY2(QString::fromStdString(huge.error).contains("objects[0].points[2][0]: 1.8e+19 lies beyond"),
                 huge.error.c_str());
        const auto wide = parseScene(
            scene(R"({"kind": "rope", "id": "r", "radius": 1e7, "points": [[0,0,0],[1,0,0]]})"), "wide.ovu");
        QVERIFY(!wide.ok() && QString::fromStdString(wide.error).contains("objects[0].radius"));
    }

    void savingNeverReplacesADeviceAndNeverWritesWhatCannotBeRead() {
        // -o /dev/null is refused and the device stays a device (a save through a temporary file and a
        // rename made it a regular file, as root); a scene with a point beyond the limit is not written at
        // all.
        Scene s = test::loadExample("trefoil.ovu");
        for (const char* device : {"/dev/null", "/dev/full"}) {
            const QString refused = QString::fromStdString(saveScene(s, device));
            QVERIFY2(refused.startsWith(device) && refused.contains("is not a regular file"),
                     qPrintable(refused));
            QVERIFY(std::filesystem::is_character_file(device));
        }
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("t.ovu").toStdString();
        QCOMPARE(QString::fromStdString(saveScene(s, file)), QString());
        const auto before = std::filesystem::file_size(file);
        s.objects[0].rope().points[3].x() = 2e6;
        const std::string refused = saveScene(s, file);
        QVERIFY2(QString::fromStdString(refused).contains("not saved"), refused.c_str());
        QCOMPARE(std::filesystem::file_size(file), before);
        QVERIFY(loadScene(file).ok());
        // Points that each pass the check but that the loader refuses together (an open rope's, made to
        // coincide through a Python view): not written either.
        Scene same = test::loadExample("overhand.ovu");
        for (Vec3& p : same.objects[0].rope().points) {
            p = same.objects[0].rope().points[0];
        }
        const std::string unreadable = saveScene(same, file);
        QVERIFY2(
            QString::fromStdString(unreadable).contains("not saved: objects[0].points: an open rope needs"),
            unreadable.c_str());
        QCOMPARE(std::filesystem::file_size(file), before);
        const std::string folder = saveScene(test::loadExample("trefoil.ovu"), dir.path().toStdString());
        QVERIFY2(QString::fromStdString(folder).contains("is not a regular file (a folder)"), folder.c_str());
        QVERIFY(std::filesystem::is_directory(dir.path().toStdString()));
    }

    void missingFileAndFolder() {
        QTemporaryDir dir;
        const auto missing = loadScene(std::filesystem::path(dir.path().toStdString()) / "none.ovu");
        QVERIFY(!missing.ok());
        QVERIFY(QString::fromStdString(missing.error).contains("does not exist"));
        const auto folder = loadScene(dir.path().toStdString());
        QVERIFY(!folder.ok());
        QVERIFY(QString::fromStdString(folder.error).contains("is a folder"));
    }

    void meshFileInsideFolder() {
        QTemporaryDir dir;
        std::filesystem::create_directories(std::filesystem::path(dir.path().toStdString()) / "meshes");
        writeFile(std::filesystem::path(dir.path().toStdString()) / "meshes" / "quad.obj",
                  "v 0 0 0.025\nv 1 0 0.025\nv 1 1 0.025\nv 0 1 0.025\nf 1 2 3 4\n");
        const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / "cloth.ovu";
        writeFile(file,
                  scene(R"({"kind": "cloth", "id": "c", "thickness": 0.05, "mesh": "meshes/quad.obj"})"));
        const auto result = loadScene(file);
        QVERIFY2(result.ok(), result.error.c_str());
        const Cloth& c = result.scene->objects[0].cloth();
        QCOMPARE(c.vertices.size(), std::size_t(4));
        QCOMPARE(c.faces.size(), std::size_t(2)); // the quad is triangulated
        QCOMPARE(c.meshSource, std::string("meshes/quad.obj"));
        // A broken mesh file is reported at the mesh key.
        writeFile(std::filesystem::path(dir.path().toStdString()) / "meshes" / "broken.off",
                  "OFF\n3 1\n0 0\n");
        writeFile(file,
                  scene(R"({"kind": "cloth", "id": "c", "thickness": 0.05, "mesh": "meshes/broken.off"})"));
        const auto broken = loadScene(file);
        QVERIFY(!broken.ok());
        QVERIFY2(QString::fromStdString(broken.error).contains("objects[0].mesh:"), broken.error.c_str());
    }

    void resamplingEvensOutSpacing() {
        const auto result = parseScene(
            scene(
                R"({"kind": "rope", "id": "r", "radius": 0.5, "points": [[0,0,0.5],[0.3,0,0.5],[3,0,0.5],[3,4,0.5]]})"),
            "r.ovu");
        QVERIFY2(result.ok(), result.error.c_str());
        QCOMPARE(result.warnings.size(), std::size_t(1));
        QVERIFY(QString::fromStdString(result.warnings[0]).contains("resampled"));
        const Rope& r = result.scene->objects[0].rope();
        // Ends kept, length kept (a polyline with a corner: the corner is cut by at most one spacing).
        QCOMPARE(r.points.front(), Vec3(0, 0, 0.5));
        QCOMPARE(r.points.back(), Vec3(3, 4, 0.5));
        double shortest = 1e9, longest = 0;
        for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
            const double d = (r.points[i + 1] - r.points[i]).norm();
            shortest = std::min(shortest, d);
            longest = std::max(longest, d);
        }
        QVERIFY(longest <= 0.5);
        // Even along the arc: 7 units of arc in 15 steps; chords only shorten at the corner.
        QCOMPARE(r.points.size(), std::size_t(16));
        QVERIFY(shortest > 0.3);
        // A saved resampled rope loads again without being resampled (to the bit).
        const auto again = parseScene(serializeScene(*result.scene), "r.ovu");
        QVERIFY(again.ok());
        QVERIFY(again.warnings.empty());
        QVERIFY(sameBits(*again.scene, *result.scene));
    }

    void closeCoincidentPointsAreMerged() {
        const auto result = parseScene(scene(R"({"kind": "rope", "id": "r", "radius": 1, "closed": true,
            "points": [[0,0,1],[0.5,0,1],[0.5,1e-12,1],[0.5,0.5,1],[0,0.5,1],[0,1e-10,1]]})"),
                                       "r.ovu");
        QVERIFY2(result.ok(), result.error.c_str());
        QCOMPARE(result.scene->objects[0].rope().points.size(), std::size_t(4));
        QVERIFY(QString::fromStdString(result.warnings.at(0)).contains("merged 2"));
    }

    void resampleClosedPolyline() {
        const std::vector<Vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        const auto out = resampleEvenly(square, true, 0.3);
        // 4 units of arc at <= 0.3: 14 segments, 14 points for a closed loop.
        QCOMPARE(out.size(), std::size_t(14));
        QCOMPARE(out.front(), square.front());
        for (std::size_t i = 0; i < out.size(); ++i) {
            QVERIFY((out[(i + 1) % out.size()] - out[i]).norm() <= 0.3);
        }
    }

    void examplesLoad_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("ropes");
        for (const auto& [name, ropes] : std::vector<std::pair<const char*, int>>{{"trefoil", 1},
                                                                                  {"figure-eight", 1},
                                                                                  {"cinquefoil", 1},
                                                                                  {"overhand", 1},
                                                                                  {"square-knot", 2},
                                                                                  {"hopf-link", 2}}) {
            QTest::newRow(name) << name << ropes;
        }
    }

    void examplesLoad() {
        QFETCH(QString, name);
        QFETCH(int, ropes);
        const auto result =
            loadScene(std::filesystem::path(OVERUNDER_EXAMPLES_DIR) / (name.toStdString() + ".ovu"));
        QVERIFY2(result.ok(), result.error.c_str());
        QVERIFY2(result.warnings.empty(), result.warnings.empty() ? "" : result.warnings[0].c_str());
        QCOMPARE(int(result.scene->objects.size()), ropes);
        for (const SceneObject& o : result.scene->objects) {
            QVERIFY(o.isRope());
            const Rope& r = o.rope();
            // Resting on the ground: the lowest sphere touches it, nothing is higher than a strand over
            // another.
            double low = 1e9, high = -1e9;
            for (const Vec3& p : r.points) {
                low = std::min(low, p.z());
                high = std::max(high, p.z());
            }
            QVERIFY(std::abs(low - r.radius) < 1e-6);
            QVERIFY(high <= 3.0 * r.radius * 1.01);
            QVERIFY(high >= 3.0 * r.radius * 0.99);
        }
        // No two spheres interpenetrate (chain neighbours within 2r of arc excepted).
        const auto& objects = result.scene->objects;
        for (std::size_t a = 0; a < objects.size(); ++a) {
            for (std::size_t b = a; b < objects.size(); ++b) {
                const Rope& ra = objects[a].rope();
                const Rope& rb = objects[b].rope();
                const double spacing = ra.length() / double(ra.segmentCount());
                const auto window = static_cast<std::ptrdiff_t>(std::ceil(2.0 * ra.radius / spacing));
                for (std::size_t i = 0; i < ra.points.size(); ++i) {
                    for (std::size_t j = (a == b ? i + 1 : 0); j < rb.points.size(); ++j) {
                        if (a == b) {
                            const auto n = static_cast<std::ptrdiff_t>(ra.points.size());
                            std::ptrdiff_t d = std::abs(std::ptrdiff_t(i) - std::ptrdiff_t(j));
                            if (ra.closed) {
                                d = std::min(d, n - d);
                            }
                            if (d <= window) {
                                continue;
                            }
                        }
                        const double dist = (ra.points[i] - rb.points[j]).norm();
                        QVERIFY2(
                            dist >= (ra.radius + rb.radius) * (1 - 1e-6),
                            qPrintable(
                                QString("%1: spheres %2 and %3 at %4").arg(name).arg(i).arg(j).arg(dist)));
                    }
                }
            }
        }
    }

    void cliInfoJson() {
        const CliResult cli =
            runCli({"info", QString(OVERUNDER_EXAMPLES_DIR) + "/square-knot.ovu", "--json"});
        QCOMPARE(cli.exitCode, 0);
        const auto j = nlohmann::json::parse(cli.out.toStdString());
        QCOMPARE(j["objects"].size(), std::size_t(2));
        QCOMPARE(j["objects"][0]["kind"].get<std::string>(), std::string("rope"));
        QVERIFY(j["objects"][0]["spheres"].get<int>() > 100);
        QCOMPARE(j["objects"][1]["id"].get<std::string>(), std::string("rope-2"));
        QVERIFY(j["objects"][0]["bounds"]["min"][2].get<double>() >= -1e-9);
        QVERIFY(j["objects"][0]["pinned"].is_array() && j["objects"][0]["pinned"].empty());
    }

    void cliHelpAndUsage() {
        QCOMPARE(runCli({"info", "--help"}).exitCode, 0);
        QVERIFY(runCli({"info", "--help"}).out.contains("Usage: overunder-cli info"));
        QCOMPARE(runCli({"info"}).exitCode, 2);
        QCOMPARE(runCli({"info", "a.ovu", "--frobnicate"}).exitCode, 2);
        QCOMPARE(runCli({"no-such-command"}).exitCode, 2);
        QCOMPARE(runCli({"--help"}).exitCode, 0);
        const CliResult text = runCli({"info", QString(OVERUNDER_EXAMPLES_DIR) + "/trefoil.ovu"});
        QCOMPARE(text.exitCode, 0);
        QVERIFY(text.out.contains("rope-1"));
        QVERIFY(text.out.contains("spheres"));
    }
};

QTEST_GUILESS_MAIN(TestSceneFormat)
#include "test_scene_format.moc"

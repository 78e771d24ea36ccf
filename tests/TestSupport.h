#pragma once

// Helpers shared by the test executables: golden files by paths fixed at build time, runs of overunder-cli;
// the examples and scenes built in code are in TestScenes.h.

#include "TestScenes.h"
#include "check/SceneCheck.h"
#include "io/SceneFormat.h"
#include "layers/ApparentLayers.h"
#include "swap/LayerSwap.h"

#include <QtCore/QDir>
#include <QtCore/QFile>
#include <QtCore/QProcess>
#include <QtCore/QString>
#include <QtTest/QtTest>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ou::test {

inline QString readTextFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QString::fromUtf8(f.readAll());
}

/// Write `text` to the file at `path` (replacing it); false when it cannot be written whole.
inline bool writeTextFile(const QString& path, const QByteArray& text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

/// The golden file `name` under tests/data/`folder`.
inline QString goldenPath(const QString& folder, const QString& name) {
    return QStringLiteral(OVERUNDER_TEST_DATA_DIR "/") + folder + "/" + name;
}

/// Compare with a golden file; OVERUNDER_UPDATE_GOLDEN=1 rewrites it instead.
inline void compareGolden(const std::string& actual, const QString& folder, const QString& name) {
    const QString path = goldenPath(folder, name);
    if (qEnvironmentVariableIsSet("OVERUNDER_UPDATE_GOLDEN")) {
        QDir().mkpath(QFileInfo(path).path());
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(actual.data(), qint64(actual.size()));
        return;
    }
    const QString expected = readTextFile(path);
    QVERIFY2(!expected.isEmpty(), qPrintable("missing golden file " + path));
    QCOMPARE(QString::fromStdString(actual), expected);
}

/// How far apart the items of a whole-table walk are taken: every one in the Release suite, every tenth under
/// scripts/sanitize (OVERUNDER_SANITIZED=1), where the instrumented code runs ten to twenty times slower and
/// the same code paths are reached by the sample.
inline int tableStride() {
    return qEnvironmentVariableIsSet("OVERUNDER_SANITIZED") ? 10 : 1;
}

/// Messages joined with "; " for a failing check's description (QVERIFY2 builds it even when the check
/// passes, so it must not assume there is one).
inline QString joined(const std::vector<std::string>& messages) {
    QStringList out;
    for (const std::string& m : messages) {
        out << QString::fromStdString(m);
    }
    return out.join("; ");
}

/// A swap at every region of two layers or more of `scene` (each on a copy of it), as a click there would
/// make: the first that is refused, does not come to rest within `maxSettleSteps`, is not whole (the scene
/// as the rest shape) or has what `also` finds wrong with the result, in words, or empty. `swaps` counts
/// those done.
inline QString everySwapProblem(const Scene& scene, std::size_t& swaps,
                                int maxSettleSteps = std::numeric_limits<int>::max(),
                                const std::function<QString(const Scene&)>& also = {}) {
    swaps = 0;
    const layers::ApparentLayers apparent(scene);
    for (const auto& region : apparent.regions()) {
        if (region.layers.size() < 2) {
            continue;
        }
        const QString at = QStringLiteral("swap at (%1, %2): ").arg(region.sample.x()).arg(region.sample.y());
        Scene copy = scene.clone();
        const swap::SwapResult result = swap::layerSwap(copy, region.sample);
        if (!result.ok) {
            return at + QString::fromStdString(result.message);
        }
        if (!result.settle.converged || result.settle.steps > maxSettleSteps) {
            return at + QStringLiteral("settled in %1 steps (converged: %2)")
                            .arg(result.settle.steps)
                            .arg(result.settle.converged);
        }
        const check::CheckReport whole = check::checkScene(copy, {}, &scene);
        if (!whole.whole()) {
            return at + joined(whole.problems(copy));
        }
        if (const QString wrong = also ? also(copy) : QString(); !wrong.isEmpty()) {
            return at + wrong;
        }
        ++swaps;
    }
    return {};
}

/// How long a test waits for a process before calling it hung: long, as it is there to catch a hang, not to
/// time a run (speed is measured in overunder-bench), and the sanitizer build runs ten to twenty times
/// slower.
constexpr int processTimeoutMs = 900'000;

/// What overunder-cli printed and returned (code -1: it did not finish in time, -2: it crashed).
struct CliRun {
    int code = -1;
    QByteArray out, err;
};

/// Run overunder-cli with these arguments and wait for it.
inline CliRun runCli(const QStringList& arguments, int timeoutMs = processTimeoutMs) {
    QProcess process;
    process.start(QStringLiteral(OVERUNDER_CLI), arguments);
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        return {-1, {}, "timed out"};
    }
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2,
            process.readAllStandardOutput(), process.readAllStandardError()};
}

} // namespace ou::test

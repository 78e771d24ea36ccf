// Determinism (as Box2D's test_determinism keeps it): settling each example gives the same bytes on every run
// and every commit. The hashes below are of the settled scenes as saveScene writes them; a change to the
// physics that moves anything changes them, and they are then updated on purpose, in the same commit, with
// the reason.
//
// To print the current hashes: OVERUNDER_PRINT_HASHES=1 test_determinism

#include "TestSupport.h"
#include "io/SceneFormat.h"
#include "physics/Simulator.h"

#include <QtTest>
#include <cinttypes>
#include <cstdio>

using namespace ou;

namespace {

/// FNV-1a, 64 bits: the same on every machine and compiler, unlike std::hash.
std::uint64_t fnv1a(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

struct Expected {
    const char* example;
    std::uint64_t hash;
    int steps;
};

// The settled examples: the hash of what saveScene writes, and the steps the settle took.
const Expected expected[] = {
    {"bowline-steps.ovu", 0xae59f6e5e8cfd8f2ull, 40},
    {"cards.ovu", 0x6f06c393aa41d6c7ull, 30},
    {"cinquefoil.ovu", 0x5673da275068afa4ull, 97},
    {"clove-hitch-steps.ovu", 0x9cd7570bd5aa6972ull, 10},
    {"cow-hitch-steps.ovu", 0x42f823542b7000a4ull, 46},
    {"double-overhand-steps.ovu", 0x1802b091880fc890ull, 33},
    {"figure-eight-loop-steps.ovu", 0x98ecd6be079770e5ull, 55},
    {"figure-eight-steps.ovu", 0x7eaf92a308b891edull, 10},
    {"figure-eight.ovu", 0x614f1c456d017aa6ull, 72},
    {"granny-knot-steps.ovu", 0xb51091e12c1a78ebull, 84},
    {"hopf-link.ovu", 0x79af9805da4b5e31ull, 95},
    {"napkin-half.ovu", 0xb00f5f96e79ba98cull, 37},
    {"napkin.ovu", 0x7084aa64825ea21full, 240},
    {"overhand-steps.ovu", 0xfd281fb76dfaa14bull, 10},
    {"overhand.ovu", 0x763f6e63ad3b6d31ull, 97},
    {"ribbon.ovu", 0xe1dde1274932a465ull, 70},
    {"round-turn-steps.ovu", 0x8b6f60a7619e5550ull, 85},
    {"scarf.ovu", 0x4ebf871b50dd09ebull, 79},
    {"sheet-bend-steps.ovu", 0xbab006ad250e0341ull, 72},
    {"spiral.ovu", 0xede8bf2251614956ull, 25},
    {"square-knot-steps.ovu", 0x3709117ea36d80d1ull, 45},
    {"square-knot.ovu", 0x207e56bef44b0a36ull, 74},
    {"stevedore-steps.ovu", 0x2d6402e13f7bd062ull, 10},
    {"tie.ovu", 0x2ce5769346680c44ull, 83},
    {"trefoil.ovu", 0x897db7efd6b7d38dull, 96},
    {"two-half-hitches-steps.ovu", 0x60805b950484035bull, 97},
};

} // namespace

class TestDeterminism : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void settlingEachExampleGivesTheSameBytes() {
        const bool print = qEnvironmentVariableIsSet("OVERUNDER_PRINT_HASHES");
        for (const Expected& e : expected) {
            Scene scene = test::loadExample(e.example);
            const physics::SettleReport report = physics::settle(scene);
            const std::string bytes = serializeScene(scene);
            const std::uint64_t hash = fnv1a(bytes);
            if (print) {
                std::printf("    {\"%s\", 0x%016" PRIx64 "ull, %d},\n", e.example, hash, report.steps);
                continue;
            }
            // Twice in one process too: nothing carried over from one settle to the next.
            Scene again = test::loadExample(e.example);
            physics::settle(again);
            QCOMPARE(fnv1a(serializeScene(again)), hash);
            QVERIFY2(
                hash == e.hash && report.steps == e.steps,
                qPrintable(QString("%1: hash %2 in %3 steps, expected %4 in %5 (if the physics changed on "
                                   "purpose, update the table)")
                               .arg(e.example)
                               .arg(hash, 16, 16, QChar('0'))
                               .arg(report.steps)
                               .arg(e.hash, 16, 16, QChar('0'))
                               .arg(e.steps)));
        }
    }
};

QTEST_GUILESS_MAIN(TestDeterminism)
#include "test_determinism.moc"

// Every output of overunder-cli through the one writer (io::OutputFile), on real files: on a full disk (a
// small tmpfs, mounted when the test runs as root) a command exits 1, names the file and says the disk is
// full, and leaves the old file byte for byte as it was (or no file where there was none), with no temporary
// left beside it; a FIFO or a device as the target is refused and stays what it is.

#include "TestSupport.h"
#include "io/OutputFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cerrno>
#include <fcntl.h>
#include <filesystem>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace ou;

namespace {

const QString trefoil = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/trefoil.ovu");
const QString steps = QStringLiteral(OVERUNDER_EXAMPLES_DIR "/overhand-steps.ovu");

/// A tmpfs of 200 KiB mounted on a temporary folder for the test's life (root only).
class SmallDisk {
public:
    SmallDisk() {
        if (::geteuid() != 0) {
            why_ =
                "the full-disk cases need a small tmpfs of their own, and mounting one needs root (CI runs "
                "the tests as root)";
            return;
        }
        if (::mount("tmpfs", QFile::encodeName(folder_.path()).constData(), "tmpfs", 0, "size=200k") != 0) {
            why_ = "cannot mount a tmpfs: " + QString::fromLocal8Bit(std::strerror(errno));
            return;
        }
        mounted_ = true;
    }
    ~SmallDisk() {
        if (mounted_) {
            ::umount2(QFile::encodeName(folder_.path()).constData(), MNT_DETACH);
        }
    }
    SmallDisk(const SmallDisk&) = delete;
    SmallDisk& operator=(const SmallDisk&) = delete;

    bool mounted() const { return mounted_; }
    QString whyNot() const { return why_; }
    QString filePath(const QString& name) const { return folder_.filePath(name); }

    /// Fill the disk until `room` bytes are left (0: full to the last block).
    bool fill(qint64 room) {
        const QByteArray path = QFile::encodeName(filePath(QStringLiteral("filler")));
        const int fd = ::open(path.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) {
            return false;
        }
        const QByteArray block(4096, 'x');
        qint64 written = 0;
        while (true) {
            const ssize_t n = ::write(fd, block.constData(), std::size_t(block.size()));
            if (n <= 0) {
                break;
            }
            written += n;
        }
        const bool full = errno == ENOSPC;
        if (room > 0) {
            // Give back a little: a file can then be written part way before the disk is full again.
            (void)::ftruncate(fd, std::max<qint64>(0, written - room));
        }
        ::fsync(fd);
        ::close(fd);
        return full;
    }
    void empty() { QFile::remove(filePath(QStringLiteral("filler"))); }

private:
    QTemporaryDir folder_;
    bool mounted_ = false;
    QString why_;
};

QByteArray readAll(const QString& file) {
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList entries(const QString& folder) {
    return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                                  QDir::Name);
}

/// A command that writes `target` (the first file it writes) given as -o OUT; `base` is OUT itself.
struct Output {
    QStringList arguments; ///< with "OUT" where the output goes
    QString base;          ///< the name given to -o
    QString target;        ///< the (first) file written
};

QStringList withOutput(const QStringList& arguments, const QString& out) {
    QStringList a = arguments;
    a.replaceInStrings(QStringLiteral("OUT"), out);
    return a;
}

void addOutputs() {
    QTest::addColumn<Output>("output");
    const auto row = [](const char* name, QStringList arguments, const QString& base, const QString& target) {
        QTest::newRow(name) << Output{std::move(arguments), base, target};
    };
    row("new", {"new", "--knot", "3_1", "-o", "OUT"}, "k.ovu", "k.ovu");
    row("edit", {"edit", trefoil, "--object", "rope-1", "--name", "Renamed", "-o", "OUT"}, "e.ovu", "e.ovu");
    row("scene save (settle)", {"settle", trefoil, "-o", "OUT"}, "s.ovu", "s.ovu");
    for (const char* format : {"svg", "pdf", "tikz", "pd", "gauss"}) {
        const QString file = QStringLiteral("d.") + format;
        row(qPrintable(QStringLiteral("export ") + format),
            {"export", trefoil, "--format", format, "-o", "OUT"}, file, file);
    }
    for (const char* format : {"pdf", "gif", "html"}) {
        const QString file = QStringLiteral("st.") + format;
        row(qPrintable(QStringLiteral("steps ") + format), {"steps", steps, "--format", format, "-o", "OUT"},
            file, file);
    }
    row("steps png", {"steps", steps, "--format", "png", "-o", "OUT"}, "st.png", "st-01.png");
}

} // namespace

Q_DECLARE_METATYPE(Output)

class TestFullDisk : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aFullDiskKeepsTheOldFile_data() { addOutputs(); }
    void aFullDiskKeepsTheOldFile() {
        // Full to the last block (a 0-byte file was left in place of the old one) and with a little room
        // (an 8,192-byte truncated file): exit 1, the file and the reason named, the old file as it was.
        QFETCH(Output, output);
        SmallDisk disk;
        if (!disk.mounted()) {
            QSKIP(qPrintable(disk.whyNot()));
        }
        const QByteArray old = "the old file, which must survive\n";
        for (const qint64 room : {qint64(0), qint64(12 * 1024)}) {
            for (const bool existed : {true, false}) {
                const QString target = disk.filePath(output.target);
                QFile::remove(target);
                if (existed) {
                    QFile f(target);
                    QVERIFY(f.open(QIODevice::WriteOnly) && f.write(old) == old.size());
                }
                QVERIFY(disk.fill(room));
                const QStringList before = entries(disk.filePath({}));
                const test::CliRun r = test::runCli(withOutput(output.arguments, disk.filePath(output.base)));
                const QString err = QString::fromUtf8(r.err);
                const QString where = QStringLiteral("room %1, %2: ").arg(room).arg(existed ? "old" : "new");
                if (r.code == 0) {
                    // What fitted in the room left was written whole: only a small output can.
                    QVERIFY2(room > 0 && QFileInfo(target).size() > 0 && QFileInfo(target).size() <= room,
                             qPrintable(where + "exit 0 on a full disk"));
                } else {
                    QVERIFY2(r.code == 1, qPrintable(where + QString::number(r.code) + " " + err));
                    QVERIFY2(err.contains(disk.filePath(output.target.left(output.target.indexOf('.')))) &&
                                 err.contains("No space left on device"),
                             qPrintable(where + err));
                    QVERIFY2(!err.contains("libpng"), qPrintable(where + err));
                    if (existed) {
                        QCOMPARE(readAll(target), old);
                    } else {
                        QVERIFY2(!QFileInfo::exists(target), qPrintable(where + target));
                    }
                    QCOMPARE(entries(disk.filePath({})), before); // no temporary, no st-02.png
                }
                disk.empty();
            }
        }
    }

    void aFifoOrADeviceIsRefusedAndStaysWhatItIs_data() { addOutputs(); }
    void aFifoOrADeviceIsRefusedAndStaysWhatItIs() {
        // export and steps renamed a temporary file over a FIFO or a device (as root, -o /dev/null replaced
        // /dev/null) and exited 0.
        QFETCH(Output, output);
        QTemporaryDir dir;
        const QString fifo = dir.filePath(output.target);
        QVERIFY(::mkfifo(QFile::encodeName(fifo).constData(), 0644) == 0);
        const test::CliRun r = test::runCli(withOutput(output.arguments, dir.filePath(output.base)), 60000);
        QVERIFY2(r.code == 1 && r.err.contains(fifo.toUtf8() + ": cannot write: it is not a regular file"),
                 r.err.constData());
        struct stat st {};
        QVERIFY(::stat(QFile::encodeName(fifo).constData(), &st) == 0 && S_ISFIFO(st.st_mode));
        QCOMPARE(entries(dir.path()), QStringList{output.target});

        if (output.base != output.target) {
            return; // a base name for numbered files: /dev/null-01.png would be a new file in /dev
        }
        const test::CliRun null = test::runCli(withOutput(output.arguments, QStringLiteral("/dev/null")));
        QVERIFY2(null.code == 1 && null.err.contains("/dev/null: cannot write: it is not a regular file"),
                 null.err.constData());
        QVERIFY(std::filesystem::is_character_file("/dev/null"));
    }

    void theWriterKeepsPermissionsAndLeavesNothingOnFailure() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("kept.txt").toStdString();
        QCOMPARE(QString::fromStdString(io::writeFile(file, std::string_view("one"))), QString());
        std::filesystem::permissions(file, std::filesystem::perms(0640));
        QCOMPARE(QString::fromStdString(io::writeFile(file, std::string_view("two"))), QString());
        QCOMPARE(readAll(dir.filePath("kept.txt")), QByteArray("two"));
        QCOMPARE(int(std::filesystem::status(file).permissions()), 0640);
        {
            // Not committed: the old file stays and the temporary goes.
            io::OutputFile out(file);
            QVERIFY(out.open());
            QVERIFY(out.write("three"));
            QCOMPARE(entries(dir.path()).size(), 2);
        }
        QCOMPARE(readAll(dir.filePath("kept.txt")), QByteArray("two"));
        QCOMPARE(entries(dir.path()), QStringList{"kept.txt"});
        // A folder that does not exist: the reason, and the file named.
        const std::string missing =
            io::writeFile(dir.filePath("no/such.txt").toStdString(), std::string_view("x"));
        QVERIFY2(
            QString::fromStdString(missing).contains("no/such.txt: cannot write: No such file or directory"),
            missing.c_str());
        // All or nothing: the second file cannot be written, so the first is not replaced either.
        QVERIFY(::mkfifo(QFile::encodeName(dir.filePath("b.txt")).constData(), 0644) == 0);
        io::OutputFiles both;
        io::OutputFile* a = both.add(file);
        QVERIFY(a && a->write("four"));
        QVERIFY(!both.add(dir.filePath("b.txt").toStdString()));
        QVERIFY(!both.commit());
        QCOMPARE(readAll(dir.filePath("kept.txt")), QByteArray("two"));
        QCOMPARE(entries(dir.path()), (QStringList{"b.txt", "kept.txt"}));
    }
};

QTEST_GUILESS_MAIN(TestFullDisk)
#include "test_full_disk.moc"

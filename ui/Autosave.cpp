#include "Autosave.h"

#include "io/OutputFile.h"
#include "io/SceneFormat.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QUuid>

namespace ou::ui {

namespace {

QString pathFileOf(const QString& recovery) {
    return recovery + QStringLiteral(".path");
}

bool writeAtomically(const QString& file, const QByteArray& bytes) {
    return io::writeFile(file.toStdString(), bytes).empty();
}

/// A lock that never goes stale by age: only when its owner's process is gone (a window may stay open for
/// days).
std::unique_ptr<QLockFile> lockFor(const QString& file) {
    auto lock = std::make_unique<QLockFile>(file);
    lock->setStaleLockTime(0);
    return lock;
}

} // namespace

Autosave::Autosave(Document* document, const QString& folder, QObject* parent)
    : QObject(parent), document_(document), folder_(folder),
      id_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {
    QDir().mkpath(folder_);
    lock_ = lockFor(lockFileOf(recoveryFile()));
    lock_->tryLock(0); // a new id: nobody else holds it
    timer_.setInterval(30000);
    connect(&timer_, &QTimer::timeout, this, &Autosave::tick);
    timer_.start();
}

Autosave::~Autosave() {
    waitForWrite();
    // The locks go with the window: a recovery file still here (the window was not closed cleanly) is then
    // anyone's to claim, and so is one claimed but not yet answered.
}

QString Autosave::recoveryFile() const {
    return QDir(folder_).filePath(QStringLiteral("recovery-%1.ovu").arg(id_));
}

QString Autosave::lockFileOf(const QString& recovery) const {
    QString lock = recovery;
    lock.chop(4); // ".ovu"
    return lock + QStringLiteral(".lock");
}

void Autosave::waitForWrite() {
    if (writing_.valid()) {
        writing_.wait();
    }
}

void Autosave::tick() {
    if (!document_->isModified()) {
        if (lastIndex_ != -1) {
            discard(); // undone back to what is saved: nothing to recover any more
        }
        return;
    }
    if (document_->undoStack()->index() == lastIndex_) {
        return;
    }
    if (writing_.valid() && writing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        return; // the last one is still being written: the next tick takes the newest scene
    }
    lastIndex_ = document_->undoStack()->index();
    // The text is made here (the scene may change as soon as this returns), the disk is written off the UI
    // thread.
    const QByteArray text = QByteArray::fromStdString(serializeScene(document_->scene()));
    const QByteArray path = document_->filePath().toUtf8();
    const QString file = recoveryFile();
    QDir().mkpath(folder_);
    writing_ = std::async(std::launch::async, [text, path, file] {
        if (writeAtomically(pathFileOf(file), path)) {
            writeAtomically(file, text);
        }
    });
}

void Autosave::saveNow() {
    lastIndex_ = -1;
    waitForWrite();
    tick();
    waitForWrite();
}

void Autosave::discard() {
    waitForWrite();
    lastIndex_ = -1;
    QFile::remove(recoveryFile());
    QFile::remove(pathFileOf(recoveryFile()));
}

std::optional<Autosave::Recovered> Autosave::claim() {
    claimed_.reset();
    claimedFile_.clear();
    const QDir dir(folder_);
    // The newest first; "recovery.ovu" is the one file of the versions before there was one per window.
    const QFileInfoList found = dir.entryInfoList(
        {QStringLiteral("recovery-*.ovu"), QStringLiteral("recovery.ovu")}, QDir::Files, QDir::Time);
    // A lock whose window is gone and left no recovery file (it had nothing unsaved) goes: taking it removes
    // the dead owner's, letting it go removes it.
    for (const QString& lock : dir.entryList({QStringLiteral("recovery-*.lock")}, QDir::Files)) {
        QString scene = dir.filePath(lock);
        scene.chop(5);
        if (!QFileInfo::exists(scene + QStringLiteral(".ovu"))) {
            lockFor(dir.filePath(lock))->tryLock(0);
        }
    }
    for (const QFileInfo& info : found) {
        const QString file = info.absoluteFilePath();
        if (file == QFileInfo(recoveryFile()).absoluteFilePath()) {
            continue;
        }
        // Taking the lock is the claim: it fails while the owner lives, and only one window can take a
        // stale one (QLockFile removes a dead owner's lock under a lock of its own).
        std::unique_ptr<QLockFile> lock = lockFor(lockFileOf(file));
        if (!lock->tryLock(0)) {
            continue;
        }
        if (!QFileInfo::exists(file)) {
            continue; // another window claimed it, offered it and removed it just before
        }
        SceneLoadResult loaded = loadScene(file.toStdString());
        claimed_ = std::move(lock);
        claimedFile_ = file;
        if (!loaded.ok()) {
            releaseClaim(); // a recovery file that does not load is no help
            continue;
        }
        Recovered r{
            std::move(*loaded.scene), {}, info.lastModified().toString(QStringLiteral("HH:mm")), file};
        QFile path(pathFileOf(file));
        if (path.open(QIODevice::ReadOnly)) {
            r.originalPath = QString::fromUtf8(path.readAll());
        }
        return r;
    }
    return std::nullopt;
}

void Autosave::releaseClaim() {
    if (!claimed_) {
        return;
    }
    QFile::remove(claimedFile_);
    QFile::remove(pathFileOf(claimedFile_));
    claimed_->unlock();
    claimed_.reset();
    claimedFile_.clear();
}

} // namespace ou::ui

#include "Autosave.h"

#include "io/SceneFormat.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace ou::ui {

namespace {

QString pathFileOf(const QString& recovery) {
    return recovery + QStringLiteral(".path");
}

bool writeAtomically(const QString& file, const QByteArray& bytes) {
    QSaveFile out(file);
    return out.open(QIODevice::WriteOnly) && out.write(bytes) == bytes.size() && out.commit();
}

} // namespace

Autosave::Autosave(Document* document, const QString& folder, QObject* parent)
    : QObject(parent), document_(document), folder_(folder) {
    timer_.setInterval(30000);
    connect(&timer_, &QTimer::timeout, this, &Autosave::tick);
    timer_.start();
}

Autosave::~Autosave() {
    waitForWrite();
}

QString Autosave::recoveryFile() const {
    return QDir(folder_).filePath(QStringLiteral("recovery.ovu"));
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

std::optional<Autosave::Recovered> Autosave::pending() const {
    const QString file = recoveryFile();
    if (!QFileInfo::exists(file)) {
        return std::nullopt;
    }
    SceneLoadResult loaded = loadScene(file.toStdString());
    if (!loaded.ok()) {
        return std::nullopt; // a recovery file that does not load is no help
    }
    Recovered r{
        std::move(*loaded.scene), {}, QFileInfo(file).lastModified().toString(QStringLiteral("HH:mm"))};
    QFile path(pathFileOf(file));
    if (path.open(QIODevice::ReadOnly)) {
        r.originalPath = QString::fromUtf8(path.readAll());
    }
    return r;
}

} // namespace ou::ui

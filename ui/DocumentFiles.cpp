#include "DocumentFiles.h"

#include "Autosave.h"
#include "BackgroundTask.h"
#include "Document.h"
#include "io/RopeImport.h"
#include "io/SceneFormat.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <memory>

namespace ou::ui {

namespace {

constexpr int maxRecentFiles = 8;

/// The file a scene is saved as, asked for: a name typed without a suffix takes `.ovu` (the dialog asks
/// before replacing that file), so that File ▸ Open lists it. Empty when cancelled.
QString askSceneFile(QWidget* parent, const QString& title, const QString& start) {
    const SceneFileFormat format;
    QFileDialog dialog(parent, title, start,
                       QString::fromStdString(format.fileFilter()) + QObject::tr(";;All files (*)"));
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix(QString::fromStdString(format.suffix()));
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) {
        return {};
    }
    return dialog.selectedFiles().front();
}

} // namespace

DocumentFiles::DocumentFiles(Document* document, BackgroundTask* tasks, Autosave* autosave, QWidget* window)
    : QObject(window), document_(document), tasks_(tasks), autosave_(autosave), window_(window) {}

bool DocumentFiles::maybeSave() {
    if (!document_->isModified()) {
        return true;
    }
    QMessageBox::StandardButton answer =
        unsavedChangesHandler_
            ? unsavedChangesHandler_()
            : QMessageBox::question(
                  window_, tr("Unsaved changes"), tr("The scene has unsaved changes. Save them first?"),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        return save();
    }
    return answer == QMessageBox::Discard;
}

void DocumentFiles::load(const QString& path, bool asCopy) {
    if (tasks_->isRunning()) {
        Q_EMIT busy();
        return;
    }
    if (!maybeSave()) {
        return;
    }
    auto result = std::make_shared<SceneLoadResult>();
    // A PLink projection or a 3D curve (KnotPlot, Ridgerunner, Geomview) comes in as ropes, settled, in a new
    // untitled scene: saving it writes a scene, never over the file it came from.
    const std::optional<io::RopeFileKind> kind = io::ropeFileKindOf(path.toStdString());
    asCopy = asCopy || kind.has_value();
    tasks_->run(
        tr("Loading %1").arg(QFileInfo(path).fileName()),
        [result, kind, file = path.toStdString()](const std::atomic<bool>&) {
            if (!kind) {
                *result = SceneFileFormat().read(file);
                return;
            }
            io::RopeImport imported = io::importRopes(file, *kind);
            result->error = imported.error;
            result->scene = std::move(imported.scene);
        },
        [this, result, path, asCopy] {
            if (!result->ok()) {
                Q_EMIT failed(QString::fromStdString(result->error));
                return;
            }
            Q_EMIT aboutToReplace();
            document_->reset(std::move(*result->scene),
                             asCopy ? QString() : QFileInfo(path).absoluteFilePath());
            if (!asCopy) {
                addRecentFile(QFileInfo(path).absoluteFilePath());
            }
            QStringList warnings;
            for (const std::string& w : result->warnings) {
                warnings << QString::fromStdString(w);
            }
            Q_EMIT loaded(path, asCopy, warnings);
        });
}

bool DocumentFiles::save() {
    if (document_->filePath().isEmpty()) {
        const QString path = askSceneFile(window_, tr("Save scene"), {});
        return !path.isEmpty() && saveAs(path);
    }
    return saveAs(document_->filePath());
}

bool DocumentFiles::saveAs(const QString& path) {
    const QString error = document_->saveAs(path);
    if (!error.isEmpty()) {
        Q_EMIT failed(error);
        return false;
    }
    addRecentFile(QFileInfo(path).absoluteFilePath());
    autosave_->discard();
    Q_EMIT saved(path);
    return true;
}

void DocumentFiles::saveAsAsked() {
    const QString path = askSceneFile(window_, tr("Save scene as"), document_->filePath());
    if (!path.isEmpty()) {
        saveAs(path);
    }
}

bool DocumentFiles::offerRecovery() {
    // Only a file whose window is gone, claimed by this one: no other window is offered it.
    std::optional<Autosave::Recovered> claimed = autosave_->claim();
    if (!claimed) {
        return false;
    }
    const QString name = claimed->originalPath.isEmpty() ? tr("an untitled scene")
                                                         : QFileInfo(claimed->originalPath).fileName();
    const QString question = tr("Overunder did not close properly. Restore the unsaved changes to %1, "
                                "autosaved at %2?")
                                 .arg(name, claimed->savedAt);
    const QMessageBox::StandardButton answer =
        recoveryHandler_ ? recoveryHandler_(question)
                         : QMessageBox::question(window_, tr("Restore unsaved changes"), question,
                                                 QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer != QMessageBox::Yes) {
        autosave_->releaseClaim();
        return false;
    }
    Q_EMIT aboutToReplace();
    document_->restore(std::move(claimed->scene), claimed->originalPath);
    // The restored work is this window's to protect now: its own recovery file first, then the claimed one
    // goes.
    autosave_->saveNow();
    autosave_->releaseClaim();
    Q_EMIT recovered(name);
    return true;
}

void DocumentFiles::closed() {
    autosave_->discard(); // a clean exit leaves nothing to recover
}

QStringList DocumentFiles::recentFiles() const {
    return QSettings().value("recentFiles").toStringList();
}

void DocumentFiles::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value("recentFiles").toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > maxRecentFiles) {
        files.removeLast();
    }
    settings.setValue("recentFiles", files);
    Q_EMIT recentFilesChanged();
}

} // namespace ou::ui

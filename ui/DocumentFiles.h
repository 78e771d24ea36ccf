#pragma once

// A window's document and its files, as Tiled's DocumentManager keeps them apart from the main window:
// opening a scene (or the ropes of a PLink projection or a 3D curve) off the UI thread, saving it, asking
// before unsaved changes are lost, the recent files, and the recovery of a window that did not end cleanly.
// The window shows what happens through the signals.

#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

namespace ou::ui {

class Autosave;
class BackgroundTask;
class Document;

class DocumentFiles : public QObject {
    Q_OBJECT
public:
    /// `window` is the parent of the dialogs asked; `tasks` runs the loads.
    DocumentFiles(Document* document, BackgroundTask* tasks, Autosave* autosave, QWidget* window);

    /// Load a scene off the UI thread into the document (after asking about unsaved changes): as its file,
    /// or (`asCopy`, and always for a PLink projection or a 3D curve) as an untitled copy. On failure
    /// `failed` says why and the open scene stays as it was.
    void load(const QString& path, bool asCopy);
    /// Save to the current file, or ask for one. Returns false when nothing was saved.
    bool save();
    bool saveAs(const QString& path);
    /// Save As: the file asked for (a name typed without a suffix takes `.ovu`), then saved.
    void saveAsAsked();
    /// Whether the document may be replaced: it has no unsaved changes, or they were saved or discarded.
    bool maybeSave();
    /// After a window that did not end cleanly: offer the scene its autosave kept (Autosave::claim).
    /// Returns true when it was restored.
    bool offerRecovery();
    /// A clean close: nothing left to recover.
    void closed();

    /// Most recent first, at most eight.
    QStringList recentFiles() const;

    /// The answer to "Save the unsaved changes?", or to the recovery question, without a dialog (tests).
    void setUnsavedChangesHandler(std::function<QMessageBox::StandardButton()> handler) {
        unsavedChangesHandler_ = std::move(handler);
    }
    void setRecoveryHandler(std::function<QMessageBox::StandardButton(const QString& question)> handler) {
        recoveryHandler_ = std::move(handler);
    }

Q_SIGNALS:
    /// The document is about to take another scene (loaded or restored): what was selected of it goes.
    void aboutToReplace();
    /// A file was loaded into the document (`asCopy`: as an untitled copy), with the loader's warnings.
    void loaded(const QString& path, bool asCopy, const QStringList& warnings);
    /// The document was saved as `path`.
    void saved(const QString& path);
    /// The autosaved scene of `name` (a file name, or "an untitled scene") was restored.
    void recovered(const QString& name);
    /// A load or a save failed, in words for the user.
    void failed(const QString& message);
    /// A load could not start: another task runs.
    void busy();
    void recentFilesChanged();

private:
    void addRecentFile(const QString& path);

    Document* document_;
    BackgroundTask* tasks_;
    Autosave* autosave_;
    QWidget* window_;
    std::function<QMessageBox::StandardButton()> unsavedChangesHandler_;
    std::function<QMessageBox::StandardButton(const QString&)> recoveryHandler_;
};

} // namespace ou::ui

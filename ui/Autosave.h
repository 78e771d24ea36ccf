#pragma once

// Nothing lost in the app: while the document has unsaved changes, it is written to a recovery file in the
// user's data folder every so often (through io::OutputFile, off the UI thread); after a crash or a kill the
// next window finds it and offers it back; a save or a clean exit removes it.
//
// Each window's recovery file is its own: recovery-<id>.ovu (and .path beside it, the file the scene came
// from), owned through a lock file recovery-<id>.lock that holds the owner's process id (QLockFile). A
// window never offers a live owner's file; one whose owner is gone (the process died, or the window was
// destroyed without a clean close) is claimed by taking its lock, which only one window can do, and is
// offered to that window once.

#include "Document.h"

#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <future>
#include <memory>
#include <optional>

namespace ou::ui {

class Autosave : public QObject {
    Q_OBJECT
public:
    /// `folder`: where the recovery files live (the app passes its data folder).
    Autosave(Document* document, const QString& folder, QObject* parent = nullptr);
    ~Autosave() override;

    /// Every this many milliseconds while there are unsaved changes (30 s by default).
    void setInterval(int milliseconds) { timer_.setInterval(milliseconds); }
    /// This window's recovery scene file (the file beside it, ".path", holds the path the scene came from).
    QString recoveryFile() const;
    /// Write the recovery file now if there is something unsaved (and wait for it).
    void saveNow();
    /// Remove this window's recovery file (after a save, or a clean exit).
    void discard();

    /// A recovery file left by a window that did not end cleanly: its scene and the file it came from.
    struct Recovered {
        Scene scene;
        QString originalPath;
        QString savedAt; ///< when it was written, for the question to the user
        QString file;    ///< the recovery file
    };
    /// Claim the newest recovery file whose owner is gone (no other window can claim it after this one) and
    /// read it; nullopt when there is none. A live window's file is never claimed, nor this window's own.
    std::optional<Recovered> claim();
    /// Remove the claimed recovery file and give up its lock: it has been offered (whatever the answer).
    void releaseClaim();

private:
    void tick();
    void waitForWrite();
    QString lockFileOf(const QString& recovery) const;

    Document* document_;
    QString folder_;
    QString id_;
    std::unique_ptr<QLockFile> lock_;    ///< this window's ownership of its recovery file
    std::unique_ptr<QLockFile> claimed_; ///< the lock of another's file taken by claim()
    QString claimedFile_;
    QTimer timer_;
    int lastIndex_ = -1;
    std::future<void> writing_;
};

} // namespace ou::ui

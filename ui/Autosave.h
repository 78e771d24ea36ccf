#pragma once

// Nothing lost in the app: while the document has unsaved changes, it is written to a recovery file in the
// user's data folder every so often (atomically, off the UI thread); after a crash or a kill the next start
// finds it and offers it back; a save or a clean exit removes it.

#include "Document.h"

#include <QObject>
#include <QString>
#include <QTimer>
#include <future>
#include <optional>

namespace ou::ui {

class Autosave : public QObject {
    Q_OBJECT
public:
    /// `folder`: where the recovery file lives (the app passes its data folder).
    Autosave(Document* document, const QString& folder, QObject* parent = nullptr);
    ~Autosave() override;

    /// Every this many milliseconds while there are unsaved changes (30 s by default).
    void setInterval(int milliseconds) { timer_.setInterval(milliseconds); }
    /// The recovery scene file, and the file beside it that holds the path the scene came from.
    QString recoveryFile() const;
    /// Write the recovery file now if there is something unsaved (and wait for it).
    void saveNow();
    /// Remove the recovery file (after a save, or a clean exit).
    void discard();

    /// A recovery file left by a session that did not end cleanly: its scene and the file it came from.
    struct Recovered {
        Scene scene;
        QString originalPath;
        QString savedAt; ///< when it was written, for the question to the user
    };
    std::optional<Recovered> pending() const;

private:
    void tick();
    void waitForWrite();

    Document* document_;
    QString folder_;
    QTimer timer_;
    int lastIndex_ = -1;
    std::future<void> writing_;
};

} // namespace ou::ui

#pragma once

// The knot name in the status bar: after the scene changes (and settles for a moment), the knot module
// identifies it on a worker thread; the newest result wins, stale ones are dropped.

#include "Document.h"
#include "LatestWorker.h"

#include <QObject>
#include <optional>
#include <vector>

namespace ou::ui {

class KnotStatus : public QObject {
    Q_OBJECT
public:
    explicit KnotStatus(Document* document, QObject* parent = nullptr);
    ~KnotStatus() override;

    QString text() const { return text_; }
    /// Name the knot of these objects (a tying step the view shows) instead of the scene's; nullopt: the
    /// scene's again. `label` goes before the name ("Step 2").
    void showObjects(const std::optional<std::vector<SceneObject>>& objects, const QString& label = {});
    /// Wait for a running identification and deliver it (tests).
    void wait();

Q_SIGNALS:
    void textChanged(const QString& text);

private:
    LatestWorker::Run prepareRun();

    Document* document_;
    std::optional<Scene> shown_;
    QString label_;
    QString text_;
    LatestWorker worker_;
};

} // namespace ou::ui

#pragma once

// Undo commands that replace the whole scene: a rope drawn, a layer swap, a drag. They keep the scenes
// from before and after (Scene::clone()), so undo restores the scene bit for bit.

#include "CommandIds.h"
#include "Document.h"

#include <QUndoCommand>

namespace ou::ui {

class ReplaceScene : public QUndoCommand {
public:
    /// `after` is the new scene; the current one is kept for undo. With a `dragSerial` >= 0, commands of
    /// the same drag merge into one entry.
    ReplaceScene(Document* document, const QString& text, Scene after, int dragSerial = -1);

    void undo() override;
    void redo() override;
    int id() const override { return dragSerial_ >= 0 ? int(DragSceneId) : -1; }
    bool mergeWith(const QUndoCommand* other) override;

    /// The drag this entry belongs to (−1: none).
    int dragSerial() const { return dragSerial_; }
    const Scene& before() const { return before_; }
    const Scene& after() const { return after_; }

private:
    Document* document_;
    Scene before_;
    Scene after_;
    int dragSerial_;
};

} // namespace ou::ui

#include "SceneCommands.h"

namespace ou::ui {

ReplaceScene::ReplaceScene(Document* document, const QString& text, Scene after, int dragSerial)
    : QUndoCommand(text), document_(document), before_(document->scene().clone()), after_(std::move(after)),
      dragSerial_(dragSerial) {}

void ReplaceScene::undo() {
    document_->replaceSceneForCommand(before_.clone());
}

void ReplaceScene::redo() {
    document_->replaceSceneForCommand(after_.clone());
}

bool ReplaceScene::mergeWith(const QUndoCommand* other) {
    const auto* replace = dynamic_cast<const ReplaceScene*>(other);
    if (replace == nullptr || replace->dragSerial_ != dragSerial_ || dragSerial_ < 0) {
        return false;
    }
    after_ = replace->after_.clone();
    return true;
}

} // namespace ou::ui

#pragma once

// Undo commands for the tying steps: add, remove, move, rename and replace. Each keeps the whole
// list of steps from before and after, so undo restores it exactly.

#include "CommandIds.h"
#include "Document.h"

#include <QUndoCommand>

namespace ou::ui {

class EditSteps : public QUndoCommand {
public:
    EditSteps(Document* document, const QString& text, std::vector<TyingStep> after,
              CommandId kind = CommandId(-1), int step = -1);

    void undo() override { document_->setStepsForCommand(before_); }
    void redo() override { document_->setStepsForCommand(after_); }
    int id() const override { return kind_; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* document_;
    std::vector<TyingStep> before_;
    std::vector<TyingStep> after_;
    int kind_;
    int step_;
};

/// The command for one edit of the steps, or nullptr when the edit is not possible or changes nothing.
/// Indices count from 0.
QUndoCommand* addStepCommand(Document* document, int index, const QString& caption);
QUndoCommand* removeStepCommand(Document* document, int index);
QUndoCommand* moveStepCommand(Document* document, int from, int to);
QUndoCommand* renameStepCommand(Document* document, int index, const QString& caption);
/// Replace step `index` by the current scene (keeping its caption).
QUndoCommand* replaceStepCommand(Document* document, int index);

} // namespace ou::ui

#include "StepCommands.h"

#include "steps/TyingSteps.h"

namespace ou::ui {

EditSteps::EditSteps(Document* document, const QString& text, std::vector<TyingStep> after, CommandId kind,
                     int step)
    : QUndoCommand(text), document_(document), before_(document->scene().steps), after_(std::move(after)),
      kind_(int(kind)), step_(step) {}

bool EditSteps::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const EditSteps*>(other);
    if (!next || next->kind_ != kind_ || next->step_ != step_ || kind_ < 0) {
        return false;
    }
    after_ = next->after_;
    return true;
}

namespace {
bool valid(const Document* document, int index) {
    return index >= 0 && index < int(document->scene().steps.size());
}
} // namespace

QUndoCommand* addStepCommand(Document* document, int index, const QString& caption) {
    std::vector<TyingStep> steps = document->scene().steps;
    index = std::clamp(index, 0, int(steps.size()));
    steps.insert(steps.begin() + index, steps::capture(document->scene(), caption.toStdString()));
    return new EditSteps(document, QObject::tr("Add step %1").arg(index + 1), std::move(steps));
}

QUndoCommand* removeStepCommand(Document* document, int index) {
    if (!valid(document, index)) {
        return nullptr;
    }
    std::vector<TyingStep> steps = document->scene().steps;
    steps.erase(steps.begin() + index);
    return new EditSteps(document, QObject::tr("Delete step %1").arg(index + 1), std::move(steps));
}

QUndoCommand* moveStepCommand(Document* document, int from, int to) {
    if (!valid(document, from) || !valid(document, to) || from == to) {
        return nullptr;
    }
    std::vector<TyingStep> steps = document->scene().steps;
    TyingStep moved = std::move(steps[std::size_t(from)]);
    steps.erase(steps.begin() + from);
    steps.insert(steps.begin() + to, std::move(moved));
    return new EditSteps(document, QObject::tr("Move step %1 to %2").arg(from + 1).arg(to + 1),
                         std::move(steps));
}

QUndoCommand* renameStepCommand(Document* document, int index, const QString& caption) {
    if (!valid(document, index) ||
        document->scene().steps[std::size_t(index)].caption == caption.toStdString()) {
        return nullptr;
    }
    std::vector<TyingStep> steps = document->scene().steps;
    steps[std::size_t(index)].caption = caption.toStdString();
    return new EditSteps(document, QObject::tr("Caption step %1").arg(index + 1), std::move(steps),
                         RenameStepId, index);
}

QUndoCommand* replaceStepCommand(Document* document, int index) {
    if (!valid(document, index)) {
        return nullptr;
    }
    std::vector<TyingStep> steps = document->scene().steps;
    TyingStep& step = steps[std::size_t(index)];
    if (step.objects == document->scene().objects) {
        return nullptr;
    }
    step = steps::capture(document->scene(), step.caption);
    return new EditSteps(document, QObject::tr("Replace step %1").arg(index + 1), std::move(steps));
}

} // namespace ou::ui

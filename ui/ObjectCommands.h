#pragma once

// Undo commands that change one object's name, flags, colour or size, and that add or remove objects.
// Each stores whole object states, so that undo restores the scene bit for bit.

#include "CommandIds.h"
#include "Document.h"

#include <QUndoCommand>
#include <memory>
#include <vector>

namespace ou::ui {

/// Replace one object (found by id) by an edited copy. Commands of the same kind on the same object merge
/// when `mergeable` (a spin box being turned).
class EditObject : public QUndoCommand {
public:
    EditObject(Document* document, const std::string& id, SceneObject after, CommandId kind,
               const QString& text, bool mergeable);

    void undo() override { apply(before_); }
    void redo() override { apply(after_); }
    int id() const override { return mergeable_ ? int(kind_) : -1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const SceneObject& state);

    Document* document_;
    std::string objectId_;
    SceneObject before_;
    SceneObject after_;
    CommandId kind_;
    bool mergeable_;
};

/// Rename, show or hide, activate, recolour, resize: the command for one edit of object `index`.
/// Returns nullptr when the edit would change nothing.
QUndoCommand* renameCommand(Document* document, std::size_t index, const std::string& name);
QUndoCommand* visibilityCommand(Document* document, std::size_t index, bool visible);
QUndoCommand* activityCommand(Document* document, std::size_t index, bool active);
QUndoCommand* colorCommand(Document* document, std::size_t index, const std::string& color);
QUndoCommand* radiusCommand(Document* document, std::size_t index, double radius);
QUndoCommand* thicknessCommand(Document* document, std::size_t index, double thickness);
/// A fixture's radius (a post's or rod's; a ring's, from its centre to its tube's, above its tube), and a
/// post's height or a ring's tube (below its radius); nullptr for a size the format would refuse.
QUndoCommand* fixtureRadiusCommand(Document* document, std::size_t index, double radius);
QUndoCommand* fixtureExtentCommand(Document* document, std::size_t index, double extent);

/// Remove objects; the command owns them until it is undone or destroyed.
class RemoveObjects : public QUndoCommand {
public:
    /// `indices` in any order.
    RemoveObjects(Document* document, std::vector<std::size_t> indices);
    void undo() override;
    void redo() override;

private:
    Document* document_;
    /// Ascending indices and the objects that were there.
    std::vector<std::size_t> indices_;
    std::vector<std::unique_ptr<SceneObject>> objects_;
};

} // namespace ou::ui

#pragma once

// Merge ids of the undo commands (QUndoCommand::id): commands with the same id may fold together.

namespace ou::ui {

enum CommandId {
    SetObjectNameId = 1,
    SetObjectVisibleId,
    SetObjectActiveId,
    SetObjectColorId,
    SetRopeRadiusId,
    SetClothThicknessId,
    SetFixtureRadiusId,
    /// A post's height or a ring's tube.
    SetFixtureExtentId,
    /// The moves of one drag fold into one entry.
    DragSceneId,
    /// Renaming one step (typing in its caption).
    RenameStepId,
};

} // namespace ou::ui

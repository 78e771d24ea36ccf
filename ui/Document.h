#pragma once

// The open scene, its file and its undo stack. Only undo commands change the scene (through the
// `...ForCommand` functions); everything else reads it and listens to the signals.

#include "model/Scene.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace ou::ui {

/// Whether two object lists hold the same objects (ids and kinds, in order), whatever their state.
bool sameObjects(const std::vector<SceneObject>& a, const std::vector<SceneObject>& b);

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const Scene& scene() const { return scene_; }
    QUndoStack* undoStack() { return &undoStack_; }

    /// The file the scene was loaded from or saved to; empty for a new scene.
    QString filePath() const { return filePath_; }
    /// True when the scene differs from the file (the undo stack is not at its clean index).
    bool isModified() const { return recovered_ || !undoStack_.isClean(); }

    /// Start over with `scene` from `filePath` (empty: untitled); clears the undo history.
    void reset(Scene scene, const QString& filePath);
    /// As reset, for a scene recovered after a crash: it stays modified until it is saved.
    void restore(Scene scene, const QString& filePath);
    /// Save through ou::saveScene (temporary file and rename). Returns an empty string or the message.
    QString saveAs(const QString& filePath);

    // For undo commands only.
    /// Make the scene `scene`. When it holds the same objects (the same ids and kinds, in order), only the
    /// objects that differ are replaced, each with objectChanged; otherwise everything, with
    /// structureChanged.
    void replaceSceneForCommand(Scene scene);
    /// Replace the objects at `indices` by `objects` (the same objects, changed), each with objectChanged.
    void setObjectsForCommand(const std::vector<std::size_t>& indices, std::vector<SceneObject> objects);
    SceneObject& objectForCommand(std::size_t index) { return scene_.objects[index]; }
    void objectChangedByCommand(std::size_t index, bool geometry);
    void insertObjectForCommand(std::size_t index, SceneObject object);
    SceneObject takeObjectForCommand(std::size_t index);
    void setStepsForCommand(std::vector<TyingStep> steps);

Q_SIGNALS:
    /// Another scene: a file opened, a new or a recovered scene (reset). Emitted first, before the scene's
    /// other signals; what belonged to the scene before (a selected step) belongs to it no more.
    void sceneReset();
    /// The objects were added, removed or replaced: anything indexed by object must be rebuilt.
    void structureChanged();
    /// One object changed: its name, flags or colour, and its shape when `geometry` is true.
    void objectChanged(int index, bool geometry);
    void filePathChanged(const QString& path);
    /// The tying steps changed (added, removed, moved, renamed, replaced, or a new scene).
    void stepsChanged();

private:
    Scene scene_;
    QString filePath_;
    QUndoStack undoStack_;
    bool recovered_ = false;
};

} // namespace ou::ui

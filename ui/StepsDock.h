#pragma once

// The Steps dock: the scene's tying steps as a numbered list with editable captions; add, replace,
// delete and reorder steps (all through the undo stack); record a step after every completed operation; and
// replay the steps as an animation with play/pause, speed and a slider. Selecting a step, or replaying, shows
// it in the view as a preview: the scene itself is not changed. The selection belongs to the document:
// another scene (a file opened, a new one) starts with none, and Replace and Delete act only on the step the
// list shows selected.

#include "Document.h"

#include <QTimer>
#include <QWidget>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QListWidget;
class QListWidgetItem;
class QSlider;
class QToolButton;

namespace ou::ui {

class StepsDock : public QWidget {
    Q_OBJECT
public:
    explicit StepsDock(Document* document, QWidget* parent = nullptr);

    bool autoRecord() const;
    void setAutoRecord(bool on);
    bool isPlaying() const { return timer_.isActive(); }
    /// Replay position in steps (0 = the first step, n − 1 = the last).
    double position() const { return position_; }
    /// The step the view shows (during a replay, the one being played: the transition to it), or −1 when
    /// the view shows the scene.
    int shownStep() const { return previewing_ ? shownStep_ : -1; }
    /// The text the list shows for step `row`: its number and caption ("2. Make a loop").
    QString displayedText(int row) const;
    /// The step selected in the list, or −1: what Replace and Delete act on.
    int selectedStep() const { return selectedRow(); }
    /// Select step `row` (−1: none), as a click on it does.
    void selectStep(int row);
    /// Seconds per transition at speed 1.
    static constexpr double secondsPerStep = 1.5;

public Q_SLOTS:
    void addStep();
    void replaceSelected();
    void deleteSelected();
    void moveSelected(int delta);
    void play();
    void pause();
    void setPosition(double steps);
    /// An operation (swap, drag, draw) has finished; records a step when auto-record is on.
    void operationFinished(const QString& label);
    /// Stop previewing and show the scene again.
    void clearPreview();

Q_SIGNALS:
    /// Show these objects in the view instead of the scene's.
    void previewRequested(const std::vector<SceneObject>& objects);
    void previewCleared();
    /// The step the view shows changed (shownStep()); −1: the view shows the scene again.
    void shownStepChanged(int step);

private:
    void rebuild();
    /// Another scene: no step of it is selected or shown.
    void forgetSelection();
    void selectionChanged();
    void itemEdited(QListWidgetItem* item);
    void tick();
    void updateButtons();
    int selectedRow() const;
    /// Highlight step `row` in the list as the one shown, without taking it for a click.
    void highlight(int row);
    void setShownStep(int step);

    Document* document_;
    QListWidget* list_;
    QToolButton* add_;
    QToolButton* replace_;
    QToolButton* delete_;
    QToolButton* up_;
    QToolButton* down_;
    QToolButton* play_;
    QComboBox* speed_;
    QSlider* slider_;
    QCheckBox* record_;
    QTimer timer_;
    double position_ = 0.0;
    bool rebuilding_ = false;
    bool previewing_ = false;
    int shownStep_ = -1;
};

} // namespace ou::ui

Q_DECLARE_METATYPE(std::vector<ou::SceneObject>)

#pragma once

// The main window: the view in the centre, the Outliner, History and Properties docks, menus, toolbar and
// status bar.

#include "BackgroundTask.h"
#include "Document.h"
#include "ExportDialogs.h"
#include "HelpDialogs.h"

#include <QMainWindow>
#include <QMessageBox>
#include <array>
#include <functional>

class QAction;
class QDockWidget;
class QActionGroup;
class QLabel;
class QToolBar;
class QMenu;
class QProgressBar;
class QPushButton;
class QTreeView;
class QUndoView;

namespace ou::ui {

class Autosave;
class DocumentFiles;
class DragTool;
class DrawRopeTool;
class InsertFixtureTool;
class LeadTool;
class KnotStatus;
class LayerMapOverlay;
class LayerIndex;
class OutlinerModel;
class PropertiesPanel;
class StepsDock;
class SwapTool;
class Tool;
class Viewport;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Open a scene file (after asking about unsaved changes). Loading runs off the UI thread; on failure
    /// the loader's message is shown (errorShown) and the open scene stays as it was.
    void openFile(const QString& path);
    /// File ▸ Open Example…: open an example as a new, untitled scene (saving asks for a file; the example
    /// stays as it is), its steps shown when it has any.
    void openExample(const QString& path);
    /// Save to the current file, or ask for one. Returns false when nothing was saved.
    bool save();
    bool saveAs(const QString& path);
    void newScene();
    /// Open `scene` as a new, untitled document (after asking about unsaved changes), as File ▸ New from
    /// Knot… does with the ropes it made. Returns false when the user kept the open scene.
    bool newSceneFrom(Scene scene);
    /// Edit ▸ Tidy Knot: the selected closed rope (or the only one) replaced by its knot's simplified
    /// diagram laid out anew (knot::tidyRope), centred where it was and renamed after its knot when its name
    /// was a knot's, as one undo entry, off the interface thread. Returns why it cannot start, or an empty
    /// string (a refusal found while tidying goes to the status bar); the scene is unchanged when it refuses.
    QString tidyKnot();
    /// Edit ▸ Tighten: the selected rope (or the only one) pulled tight; an empty string, or why not.
    QString tightenKnot();

    Document* document() { return document_; }
    Viewport* viewport() { return viewport_; }
    OutlinerModel* outlinerModel() { return outlinerModel_; }
    QTreeView* outliner() { return outliner_; }
    BackgroundTask* tasks() { return &tasks_; }
    SwapTool* swapTool() { return swapTool_; }
    DragTool* dragTool() { return dragTool_; }
    DrawRopeTool* drawRopeTool() { return drawRopeTool_; }
    LeadTool* leadTool() { return leadTool_; }
    /// Insert ▸ Post, Rail, Ring.
    InsertFixtureTool* insertTool(FixtureKind kind) { return insertTools_[std::size_t(kind)]; }
    StepsDock* stepsDock() { return steps_; }
    QAction* pinAction() { return pinAction_; }
    /// File > Export Steps: the step sheet (PDF) or one PNG or SVG per step. Returns an empty string or the
    /// message (also shown to the user).
    QString exportSteps(const QString& path);
    /// File > Export Steps with the dialog's choices.
    QString exportSteps(const StepsExport& choice);
    /// File > Export Diagram: the knot diagram of the scene as it is. Returns an empty string or the message
    /// (also shown to the user).
    QString exportDiagram(const DiagramExport& choice);
    /// Every shortcut of the window, as Help > Keyboard Shortcuts lists them: the menus' entries with their
    /// keys ("File ▸ Save", "Ctrl+S"), then what the mouse and the keys do in the view.
    QList<ShortcutEntry> shortcuts() const;
    /// The file name an export offers first: the scene's own, in its folder, with this suffix.
    QString defaultExportPath(const QString& suffix, const QString& addition = {}) const;
    void setTool(Tool* tool);

    /// The last error shown to the user (empty: none since the last successful open).
    QString lastError() const { return lastError_; }
    /// When set, used instead of the modal "unsaved changes" question (tests); returns Save, Discard or
    /// Cancel.
    void setUnsavedChangesHandler(std::function<QMessageBox::StandardButton()> handler);
    /// After a window that did not end cleanly (a crash, a kill): offer the scene its autosave kept (Restore
    /// or Discard, or what the recovery handler answers: Yes restores). Only a window that is gone is
    /// offered, and only to one window, once (Autosave::claim). Returns true when it was restored.
    bool offerRecovery();
    void setRecoveryHandler(std::function<QMessageBox::StandardButton(const QString& question)> handler);
    Autosave* autosave() { return autosave_; }
    /// When set, used instead of the question an export asks before it replaces files that exist (tests);
    /// Yes replaces them, any other answer leaves them as they are and exports nothing.
    void setReplaceHandler(std::function<QMessageBox::StandardButton(const QString& question)> handler) {
        replaceHandler_ = std::move(handler);
    }
    /// When false, errors are not shown in a message box, only emitted and written to the status bar.
    void setErrorDialogsEnabled(bool enabled) { errorDialogs_ = enabled; }

    QString statusToolText() const;
    QString statusModeText() const;
    QString statusLayersText() const;
    /// The knot name shown in the status bar (identified off the UI thread).
    KnotStatus* knotStatus() { return knotStatus_; }
    LayerMapOverlay* layerMap() { return layerMap_; }
    LayerIndex* layerIndex() { return layerIndex_; }
    QAction* showLayersAction() { return showLayersAction_; }
    /// The legend of View > Show layers as shown (rich text), or empty while it is hidden.
    QString layerLegendText() const;

Q_SIGNALS:
    void errorShown(const QString& message);
    void fileOpened(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// Load a scene off the UI thread into the document: as its file, or (`asCopy`) as an untitled copy.
    void load(const QString& path, bool asCopy);
    void createActions();
    QList<QAction*> createFileMenu();
    void createEditMenu();
    void addUndoButtons(QToolBar* toolbar);
    void createToolsMenu(QToolBar* toolbar);
    void createInsertMenu();
    void createViewMenu(QToolBar* toolbar);
    void createHelpMenu();
    /// File ▸ Open and Save As: the file asked for, then opened or saved.
    void openAsked();
    void saveAsAsked();
    void createDocks();
    void createStatusBar();
    bool maybeSave();
    /// Ask before an export replaces `files` that exist; true when none exists or the user says Yes.
    bool mayReplace(const std::vector<std::filesystem::path>& files);
    void showError(const QString& message);
    /// What the window shows of a file loaded into the document (DocumentFiles::loaded).
    void fileLoaded(const QString& path, bool asCopy, const QStringList& warnings);
    void updateRecentMenu();
    void updateTitle();
    void updateToolStatus();
    void setUnder(bool under);
    void deleteSelection();
    std::string selectedObjectId() const;
    void chooseColor(const std::string& id);
    void showShortcuts();
    void updateLayerLegend(int maxLayers);
    void placeLayerLegend();
    void updateExportSteps();

    Document* document_;
    Viewport* viewport_;
    OutlinerModel* outlinerModel_ = nullptr;
    QTreeView* outliner_ = nullptr;
    QUndoView* history_ = nullptr;
    PropertiesPanel* properties_ = nullptr;
    QDockWidget* stepsDockWidget_ = nullptr;
    QAction* pinAction_ = nullptr;
    QAction* exportStepsAction_ = nullptr;
    StepsDock* steps_ = nullptr;
    SwapTool* swapTool_ = nullptr;
    DragTool* dragTool_ = nullptr;
    DrawRopeTool* drawRopeTool_ = nullptr;
    LeadTool* leadTool_ = nullptr;
    std::array<InsertFixtureTool*, 3> insertTools_{};
    /// Every tool of the view.
    std::vector<Tool*> tools_;
    Tool* tool_ = nullptr;
    BackgroundTask tasks_;

    QActionGroup* toolActions_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QLabel* toolLabel_ = nullptr;
    QLabel* modeLabel_ = nullptr;
    QLabel* layersLabel_ = nullptr;
    QLabel* knotLabel_ = nullptr;
    KnotStatus* knotStatus_ = nullptr;
    LayerMapOverlay* layerMap_ = nullptr;
    LayerIndex* layerIndex_ = nullptr;
    QAction* showLayersAction_ = nullptr;
    QLabel* layerLegend_ = nullptr;
    QProgressBar* busyBar_ = nullptr;
    QPushButton* cancelButton_ = nullptr;

    bool under_ = false;
    /// The objects selected in the outliner, by id (kept through edits that reset its rows).
    std::vector<std::string> selectedIds_;
    bool restoringSelection_ = false;
    QString lastError_;
    bool errorDialogs_ = true;
    std::function<QMessageBox::StandardButton(const QString&)> replaceHandler_;
    Autosave* autosave_ = nullptr;
    DocumentFiles* files_ = nullptr;
};

} // namespace ou::ui

#include "MainWindow.h"

#include "Autosave.h"
#include "DocumentFiles.h"
#include "ExampleDialog.h"
#include "ExportDialogs.h"
#include "HelpDialogs.h"
#include "KnotStatus.h"
#include "LayerMap.h"
#include "LayerOperations.h"
#include "NewKnotDialog.h"
#include "ObjectCommands.h"
#include "OutlinerModel.h"
#include "PropertiesPanel.h"
#include "SceneCommands.h"
#include "StepsDock.h"
#include "Tools.h"
#include "Viewport.h"
#include "check/SceneCheck.h"
#include "io/RopeImport.h"
#include "io/SceneFormat.h"
#include "knot/KnotLayout.h"
#include "knot/Tidy.h"
#include "knot/TightenKnot.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QColorDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QTreeView>
#include <QUndoView>

namespace ou::ui {

namespace {

/// What File ▸ Open reads: scenes, and the ropes of PLink projections and 3D curves.
const char* const openFilter = QT_TRANSLATE_NOOP(
    "ou",
    "Overunder scenes (*.ovu);;PLink projections (*.lnk);;3D curves, KnotPlot or Geomview (*.xyz *.vect);;"
    "All files (*)");

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), document_(new Document(this)), viewport_(new Viewport(document_, this)) {
    setCentralWidget(viewport_);
    setAcceptDrops(true);
    resize(1400, 900);

    BackgroundRunner runner = [this](const QString& label, std::function<void(const std::atomic<bool>&)> work,
                                     std::function<void()> done) {
        const bool started = tasks_.run(label, std::move(work), std::move(done));
        if (!started) {
            statusBar()->showMessage(tr("Busy: wait for the running task or cancel it"), 4000);
        }
        return started;
    };
    swapTool_ = new SwapTool(document_, runner, this);
    dragTool_ = new DragTool(document_, runner, this);
    drawRopeTool_ = new DrawRopeTool(document_, runner, this);
    leadTool_ = new LeadTool(document_, runner, this);
    tools_ = {swapTool_, dragTool_, drawRopeTool_, leadTool_};
    for (const FixtureKind kind : {FixtureKind::Post, FixtureKind::Rod, FixtureKind::Ring}) {
        insertTools_[std::size_t(kind)] = new InsertFixtureTool(document_, kind, this);
        tools_.push_back(insertTools_[std::size_t(kind)]);
    }
    for (Tool* tool : tools_) {
        connect(tool, &Tool::hintChanged, this, &MainWindow::updateToolStatus);
        connect(tool, &Tool::message, this,
                [this](const QString& text) { statusBar()->showMessage(text, 6000); });
        connect(tool, &Tool::interimChanged, viewport_, &Viewport::setInterim);
    }
    connect(&tasks_, &BackgroundTask::finished, swapTool_, &SwapTool::runnerFinished);
    connect(viewport_, &Viewport::interimDrawn, swapTool_, &SwapTool::interimDrawn);

    autosave_ =
        new Autosave(document_, QStandardPaths::writableLocation(QStandardPaths::AppDataLocation), this);
    files_ = new DocumentFiles(document_, &tasks_, autosave_, this);
    connect(files_, &DocumentFiles::aboutToReplace, this, [this] { selectedIds_.clear(); });
    connect(files_, &DocumentFiles::loaded, this, &MainWindow::fileLoaded);
    connect(files_, &DocumentFiles::failed, this, &MainWindow::showError);
    connect(files_, &DocumentFiles::busy, this,
            [this] { statusBar()->showMessage(tr("Busy: wait for the running task or cancel it"), 4000); });
    connect(files_, &DocumentFiles::recentFilesChanged, this, &MainWindow::updateRecentMenu);
    connect(files_, &DocumentFiles::saved, this, [this](const QString& path) {
        updateTitle();
        statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    });
    connect(files_, &DocumentFiles::recovered, this, [this](const QString& name) {
        viewport_->viewTop();
        updateTitle();
        statusBar()->showMessage(tr("Restored the unsaved changes to %1; save them to keep them").arg(name),
                                 8000);
    });

    layerMap_ = new LayerMapOverlay(document_, this);
    layerIndex_ = new LayerIndex(document_, this);
    viewport_->setLayerIndex(layerIndex_);
    layerLegend_ = new QLabel(viewport_);
    layerLegend_->setObjectName("layerLegend");
    layerLegend_->setStyleSheet(QStringLiteral("QLabel { background: rgba(255, 255, 255, 225); border: 1px "
                                               "solid #999; border-radius: 4px; padding: 6px; }"));
    layerLegend_->hide();
    connect(layerMap_, &LayerMapOverlay::pictureReady, this, [this](const LayerMapPicture& picture) {
        viewport_->setLayerMap(picture.image, picture.area);
        updateLayerLegend(picture.maxLayers);
    });
    createDocks();
    createActions();
    createStatusBar();

    connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(document_, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(viewport_, &Viewport::hoverChanged, this,
            [this](int layers, int) { layersLabel_->setText(tr("Layers: %1").arg(layers)); });
    qApp->installEventFilter(this);
    setTool(swapTool_);
    updateTitle();
    connect(document_->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);
    // The window's size and its docks as the user left them.
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
    qApp->removeEventFilter(this);
    tasks_.cancel();
    tasks_.wait();
}

// --- Actions and docks ------------------------------------------------------------------------------------

void MainWindow::openAsked() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scene"), {}, tr(openFilter));
    if (!path.isEmpty()) {
        openFile(path);
    }
}

void MainWindow::saveAsAsked() {
    files_->saveAsAsked();
}

QList<ShortcutEntry> MainWindow::shortcuts() const {
    QList<ShortcutEntry> entries;
    const std::function<void(const QMenu*, const QString&)> walk = [&](const QMenu* menu,
                                                                       const QString& path) {
        for (QAction* action : menu->actions()) {
            const QString name = QString(action->text()).remove(QLatin1Char('&')).remove(QStringLiteral("…"));
            if (action->menu()) {
                walk(action->menu(), path + name + QStringLiteral(" ▸ "));
            } else if (!action->shortcut().isEmpty()) {
                entries.push_back({action->shortcut().toString(QKeySequence::NativeText), path + name});
            }
        }
    };
    for (QAction* top : menuBar()->actions()) {
        if (top->menu()) {
            walk(top->menu(), QString(top->text()).remove(QLatin1Char('&')) + QStringLiteral(" ▸ "));
        }
    }
    // What the view does with the mouse and the keys that are not menu entries.
    entries.push_back(
        {tr("Click"), tr("Swap tool: swap the two top layers; again: swap back (or the next result)")});
    entries.push_back({tr("Drag"), tr("Drag tool: drag the point, over what it meets")});
    entries.push_back({tr("Shift+Drag"), tr("Drag or Draw rope: pass under what it meets")});
    entries.push_back({tr("Ctrl+Drag"), tr("Drag tool: move the whole object")});
    entries.push_back({tr("Alt+Click"), tr("Drag tool: pin or let go the point")});
    entries.push_back({tr("Esc"), tr("Cancel the drag or the rope being drawn")});
    entries.push_back({tr("Right drag"), tr("Orbit the view")});
    entries.push_back({tr("Middle drag"), tr("Pan the view")});
    entries.push_back({tr("Wheel"), tr("Zoom towards the cursor")});
    return entries;
}

void MainWindow::showShortcuts() {
    auto* dialog = new ShortcutsDialog(shortcuts(), this);
    dialog->setObjectName("shortcutsDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

QString MainWindow::defaultExportPath(const QString& suffix, const QString& addition) const {
    const QString file = document_->filePath();
    const QFileInfo info(file);
    const QString dir = file.isEmpty() ? QDir::homePath() : info.absolutePath();
    const QString base = file.isEmpty() ? tr("untitled") : info.completeBaseName();
    return dir + QLatin1Char('/') + base + addition + QLatin1Char('.') + suffix;
}

void MainWindow::updateExportSteps() {
    const bool any = !document_->scene().steps.empty();
    exportStepsAction_->setEnabled(any);
    exportStepsAction_->setStatusTip(any ? QString()
                                         : tr("The scene has no tying steps (see the Steps dock)"));
}

QString MainWindow::exportDiagram(const DiagramExport& choice) {
    const std::unique_ptr<exporters::DiagramExporter> exporter =
        exporters::createDiagramExporter(choice.format);
    std::string message;
    if (!exporter) {
        message = "unknown format '" + choice.format + "'";
    } else if (choice.path.isEmpty()) {
        message = "choose a file to export to";
    } else if (!mayReplace({choice.path.toStdString()})) {
        return tr("Not exported: the existing files are kept");
    } else {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        if (!exporter->write(document_->scene(), choice.path.toStdString(), choice.options)) {
            message = exporter->errorString();
        }
        QApplication::restoreOverrideCursor();
    }
    if (!message.empty()) {
        const QString text = tr("Not exported: %1").arg(QString::fromStdString(message));
        showError(text);
        return text;
    }
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(choice.path)), 4000);
    return {};
}

void MainWindow::createDocks() {
    outlinerModel_ = new OutlinerModel(document_, this);
    outliner_ = new QTreeView;
    outliner_->setModel(outlinerModel_);
    outliner_->setRootIsDecorated(false);
    outliner_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    outliner_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    outliner_->header()->setStretchLastSection(false);
    outliner_->header()->setSectionResizeMode(OutlinerModel::NameColumn, QHeaderView::Stretch);
    outliner_->header()->setSectionResizeMode(OutlinerModel::VisibleColumn, QHeaderView::ResizeToContents);
    outliner_->header()->setSectionResizeMode(OutlinerModel::ActiveColumn, QHeaderView::ResizeToContents);
    auto* outlinerDock = new QDockWidget(tr("Outliner"), this);
    outlinerDock->setObjectName("outlinerDock");
    outlinerDock->setWidget(outliner_);
    addDockWidget(Qt::RightDockWidgetArea, outlinerDock);

    properties_ = new PropertiesPanel(document_);
    auto* propertiesDock = new QDockWidget(tr("Properties"), this);
    propertiesDock->setObjectName("propertiesDock");
    propertiesDock->setWidget(properties_);
    addDockWidget(Qt::RightDockWidgetArea, propertiesDock);

    history_ = new QUndoView(document_->undoStack());
    history_->setEmptyLabel(tr("<opened>"));
    auto* historyDock = new QDockWidget(tr("History"), this);
    historyDock->setObjectName("historyDock");
    historyDock->setWidget(history_);
    addDockWidget(Qt::RightDockWidgetArea, historyDock);

    steps_ = new StepsDock(document_);
    auto* stepsDock = new QDockWidget(tr("Steps"), this);
    stepsDock->setObjectName("stepsDock");
    stepsDock->setWidget(steps_);
    addDockWidget(Qt::RightDockWidgetArea, stepsDock);
    tabifyDockWidget(historyDock, stepsDock);
    historyDock->raise();
    stepsDockWidget_ = stepsDock;
    connect(steps_, &StepsDock::previewRequested, viewport_,
            [this](const std::vector<SceneObject>& objects) { viewport_->setStepPreview(objects); });
    connect(steps_, &StepsDock::previewCleared, viewport_,
            [this] { viewport_->setStepPreview(std::nullopt); });
    // Any edit of the scene shows the scene again.
    connect(document_, &Document::structureChanged, steps_, &StepsDock::clearPreview);
    connect(document_, &Document::objectChanged, steps_, &StepsDock::clearPreview);
    for (Tool* tool : tools_) {
        connect(tool, &Tool::operationFinished, steps_, &StepsDock::operationFinished);
    }

    // The selection is kept by id: an edit that adds or removes objects resets the outliner's rows, and
    // what was selected and is still there is selected again.
    connect(outliner_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (restoringSelection_) {
            return;
        }
        selectedIds_.clear();
        for (const QModelIndex& row : outliner_->selectionModel()->selectedRows(OutlinerModel::NameColumn)) {
            if (row.row() < int(document_->scene().objects.size())) {
                selectedIds_.push_back(document_->scene().objects[std::size_t(row.row())].id);
            }
        }
        properties_->setObject(selectedObjectId());
    });
    connect(outlinerModel_, &QAbstractItemModel::modelReset, this, [this] {
        restoringSelection_ = true;
        QItemSelection selection;
        for (const std::string& id : selectedIds_) {
            if (const auto index = document_->scene().indexOf(id)) {
                selection.select(outlinerModel_->index(int(*index), 0),
                                 outlinerModel_->index(int(*index), OutlinerModel::ColumnCount - 1));
            }
        }
        outliner_->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
        restoringSelection_ = false;
        properties_->setObject(selectedObjectId());
    });
    connect(properties_, &PropertiesPanel::colorRequested, this, &MainWindow::chooseColor);
    connect(properties_, &PropertiesPanel::newRopeRadiusChanged, this,
            [this](double r) { drawRopeTool_->setRadius(r); });
    drawRopeTool_->setRadius(properties_->newRopeRadius());
}

void MainWindow::createStatusBar() {
    toolLabel_ = new QLabel(this);
    modeLabel_ = new QLabel(this);
    layersLabel_ = new QLabel(tr("Layers: 0"), this);
    knotLabel_ = new QLabel(this);
    knotStatus_ = new KnotStatus(document_, this);
    connect(knotStatus_, &KnotStatus::textChanged, knotLabel_, &QLabel::setText);
    // While the Steps dock shows a step, the knot named is the step's.
    connect(steps_, &StepsDock::shownStepChanged, knotStatus_, [this](int step) {
        const auto& all = document_->scene().steps;
        if (step >= 0 && step < int(all.size())) {
            knotStatus_->showObjects(all[std::size_t(step)].objects, tr("Step %1").arg(step + 1));
        } else {
            knotStatus_->showObjects(std::nullopt);
        }
    });
    busyBar_ = new QProgressBar(this);
    busyBar_->setRange(0, 0);
    busyBar_->setMaximumWidth(160);
    busyBar_->hide();
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->hide();
    statusBar()->addWidget(toolLabel_, 1);
    statusBar()->addPermanentWidget(busyBar_);
    statusBar()->addPermanentWidget(cancelButton_);
    statusBar()->addPermanentWidget(modeLabel_);
    statusBar()->addPermanentWidget(layersLabel_);
    statusBar()->addPermanentWidget(knotLabel_);
    connect(cancelButton_, &QPushButton::clicked, &tasks_, &BackgroundTask::cancel);
    connect(&tasks_, &BackgroundTask::busyChanged, this, [this](bool busy, const QString& label) {
        busyBar_->setVisible(busy);
        busyBar_->setFormat(label);
        busyBar_->setToolTip(label);
        cancelButton_->setVisible(busy);
        if (busy) {
            statusBar()->showMessage(label + "…");
        } else {
            statusBar()->clearMessage();
        }
    });
    setUnder(false);
}

void MainWindow::setTool(Tool* tool) {
    tool_ = tool;
    viewport_->setTool(tool);
    for (QAction* action : toolActions_ ? toolActions_->actions() : QList<QAction*>{}) {
        action->setChecked(action->data().value<QObject*>() == tool);
    }
    updateToolStatus();
}

QString MainWindow::statusToolText() const {
    return toolLabel_->text();
}

QString MainWindow::statusModeText() const {
    return modeLabel_->text();
}

QString MainWindow::statusLayersText() const {
    return layersLabel_->text();
}

void MainWindow::updateToolStatus() {
    if (tool_ != nullptr && toolLabel_ != nullptr) {
        toolLabel_->setText(tr("%1: %2").arg(tool_->name(), tool_->hint()));
    }
}

void MainWindow::setUnder(bool under) {
    under_ = under;
    modeLabel_->setText(under ? tr("Mode: under") : tr("Mode: over"));
    dragTool_->setUnder(under);
    leadTool_->setUnder(under);
}

void MainWindow::updateLayerLegend(int maxLayers) {
    if (!showLayersAction_->isChecked() || maxLayers < 1) {
        layerLegend_->hide();
        return;
    }
    // Each tint as it looks over the ground (the tints are translucent).
    const QColor ground(226, 222, 212);
    QString rows;
    for (int n = 1; n <= maxLayers; ++n) {
        const QColor tint = layerTint(n);
        const double a = tint.alphaF();
        const QColor seen(int(a * tint.red() + (1 - a) * ground.red()),
                          int(a * tint.green() + (1 - a) * ground.green()),
                          int(a * tint.blue() + (1 - a) * ground.blue()));
        rows += QStringLiteral(
                    "<tr><td style=\"background:%1\">&nbsp;&nbsp;&nbsp;&nbsp;</td><td>&nbsp;%2</td></tr>")
                    .arg(seen.name(), n == 1 ? tr("1 layer") : tr("%1 layers").arg(n));
    }
    layerLegend_->setText(QStringLiteral("<b>%1</b><table cellspacing=\"2\">%2</table>%3")
                              .arg(tr("Layers"), rows, tr("Dark lines: region boundaries")));
    layerLegend_->adjustSize();
    placeLayerLegend();
    layerLegend_->show();
    layerLegend_->raise();
}

void MainWindow::placeLayerLegend() {
    constexpr int margin = 10;
    layerLegend_->move(margin, viewport_->height() - layerLegend_->height() - margin);
}

QString MainWindow::layerLegendText() const {
    return layerLegend_->isVisible() ? layerLegend_->text() : QString();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (watched == viewport_ && event->type() == QEvent::Resize && layerLegend_ != nullptr) {
        placeLayerLegend();
    }
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Shift && !key->isAutoRepeat()) {
            setUnder(event->type() == QEvent::KeyPress);
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

// --- Files ------------------------------------------------------------------------------------------------

void MainWindow::updateTitle() {
    const QString path = document_->filePath();
    const QString name = path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
    setWindowTitle(tr("%1[*] — Overunder").arg(name));
    setWindowModified(document_->isModified());
}

bool MainWindow::maybeSave() {
    return files_->maybeSave();
}

void MainWindow::newScene() {
    if (!maybeSave()) {
        return;
    }
    selectedIds_.clear(); // a new scene: nothing of the old one stays selected
    document_->reset(Scene{}, {});
    viewport_->viewTop();
}

bool MainWindow::newSceneFrom(Scene scene) {
    if (!maybeSave()) {
        return false;
    }
    selectedIds_.clear();
    document_->reset(std::move(scene), {});
    viewport_->viewTop();
    viewport_->viewFit();
    return true;
}

void MainWindow::openFile(const QString& path) {
    load(path, false);
}

void MainWindow::openExample(const QString& path) {
    load(path, true);
}

void MainWindow::load(const QString& path, bool asCopy) {
    files_->load(path, asCopy);
}

void MainWindow::fileLoaded(const QString& path, bool asCopy, const QStringList& warnings) {
    lastError_.clear();
    viewport_->viewTop();
    if (asCopy) {
        viewport_->viewFit();
    }
    if (!document_->scene().steps.empty()) {
        stepsDockWidget_->show(); // a tying sequence: show its steps, even if the dock was closed
        stepsDockWidget_->raise();
    }
    if (!warnings.empty()) {
        statusBar()->showMessage(warnings.front() + (warnings.size() > 1
                                                         ? tr(" (and %1 more)").arg(warnings.size() - 1)
                                                         : QString()),
                                 8000);
    }
    Q_EMIT fileOpened(path);
}

bool MainWindow::save() {
    return files_->save();
}

bool MainWindow::saveAs(const QString& path) {
    return files_->saveAs(path);
}

bool MainWindow::mayReplace(const std::vector<std::filesystem::path>& files) {
    QStringList existing;
    for (const std::filesystem::path& f : files) {
        if (QFileInfo::exists(QString::fromStdString(f.string()))) {
            existing.push_back(QFileInfo(QString::fromStdString(f.string())).fileName());
        }
    }
    if (existing.isEmpty()) {
        return true;
    }
    const QString question = existing.size() == 1 ? tr("%1 already exists. Replace it?").arg(existing.front())
                                                  : tr("%1 and %n other file(s) already exist. Replace them?",
                                                       nullptr, int(existing.size() - 1))
                                                        .arg(existing.front());
    const QMessageBox::StandardButton answer =
        replaceHandler_ ? replaceHandler_(question)
                        : QMessageBox::question(this, tr("Replace files"), question,
                                                QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    if (answer != QMessageBox::Yes) {
        statusBar()->showMessage(tr("Not exported: the existing files are kept"), 4000);
        return false;
    }
    return true;
}

void MainWindow::showError(const QString& message) {
    lastError_ = message;
    statusBar()->showMessage(message, 10000);
    Q_EMIT errorShown(message);
    if (errorDialogs_) {
        // Window-modal but not blocking: the event loop (and the tests) go on.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("Overunder"), message, QMessageBox::Ok, this);
        // Plain text: the message quotes the file, and a file's <h1> or <img> must be shown, not drawn.
        box->setTextFormat(Qt::PlainText);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = files_->recentFiles();
    for (const QString& file : files) {
        recentMenu_->addAction(QFileInfo(file).fileName(), this, [this, file] { openFile(file); })
            ->setToolTip(file);
    }
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::setUnsavedChangesHandler(std::function<QMessageBox::StandardButton()> handler) {
    files_->setUnsavedChangesHandler(std::move(handler));
}

void MainWindow::setRecoveryHandler(
    std::function<QMessageBox::StandardButton(const QString& question)> handler) {
    files_->setRecoveryHandler(std::move(handler));
}

bool MainWindow::offerRecovery() {
    return files_->offerRecovery();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (maybeSave()) {
        files_->closed();
        QSettings settings;
        settings.setValue("window/geometry", saveGeometry());
        settings.setValue("window/state", saveState());
        tasks_.cancel();
        event->accept();
    } else {
        event->ignore();
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() &&
        event->mimeData()->urls().first().isLocalFile()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile()) {
        event->acceptProposedAction();
        openFile(urls.first().toLocalFile());
    }
}

// --- Editing ----------------------------------------------------------------------------------------------

std::string MainWindow::selectedObjectId() const {
    const QModelIndexList rows = outliner_->selectionModel()->selectedRows(OutlinerModel::NameColumn);
    if (rows.isEmpty() || rows.first().row() >= int(document_->scene().objects.size())) {
        return {};
    }
    return document_->scene().objects[std::size_t(rows.first().row())].id;
}

QString MainWindow::tidyKnot() {
    const Scene& scene = document_->scene();
    std::optional<std::string> id;
    if (const std::string selected = selectedObjectId(); !selected.empty()) {
        id = selected;
    }
    // What is refused at once (no closed rope to tidy) is said at once; the tidy itself runs off the
    // interface thread (Regina's search may take seconds), one undo entry when it is done.
    const auto index = id ? scene.indexOf(*id) : std::nullopt;
    const bool anyClosed = std::any_of(scene.objects.begin(), scene.objects.end(),
                                       [](const SceneObject& o) { return o.isRope() && o.rope().closed; });
    if ((id && (!index || !scene.objects[*index].isRope() || !scene.objects[*index].rope().closed)) ||
        (!id && !anyClosed)) {
        return tr("Tidy Knot needs a closed rope: select one in the outliner");
    }
    auto before = std::make_shared<Scene>(scene.clone());
    auto tidied = std::make_shared<knot::TidyResult>();
    const int edits = document_->undoStack()->index();
    const bool started = tasks_.run(
        tr("Tidying the knot"),
        [before, tidied, id](const std::atomic<bool>&) { *tidied = knot::tidyRope(*before, id); },
        [this, tidied, edits] {
            if (document_->undoStack()->index() != edits) {
                return; // the scene changed meanwhile: the tidy was of the one before
            }
            if (!tidied->scene) {
                statusBar()->showMessage(tr("Not tidied: %1").arg(QString::fromStdString(tidied->error)),
                                         8000);
                return;
            }
            document_->undoStack()->push(
                new ReplaceScene(document_, tr("Tidy Knot"), std::move(*tidied->scene)));
            statusBar()->showMessage(tr("Tidied the knot: %1 crossings").arg(tidied->crossings), 4000);
        });
    return started ? QString() : tr("Busy: wait for the running task or cancel it");
}

QString MainWindow::tightenKnot() {
    const Scene& scene = document_->scene();
    // The ropes: the one selected, or every rope shown (a bend of two ropes pulls both).
    const std::string selected = selectedObjectId();
    std::string refused;
    const std::vector<std::size_t> which = knot::ropesToTighten(
        scene, selected.empty() ? std::vector<std::string>{} : std::vector{selected}, refused);
    if (which.empty()) {
        return tr("Tighten needs a rope: select one in the outliner");
    }
    std::vector<std::string> ids;
    for (const std::size_t k : which) {
        ids.push_back(scene.objects[k].id);
    }
    // Off the interface thread, shown as it goes (the rope drawn in place of the scene's, every tenth of a
    // second), cancellable with the busy bar's Cancel; one undo entry when it is done.
    auto before = std::make_shared<Scene>(scene.clone());
    auto tight = std::make_shared<knot::TightenKnotResult>();
    const int edits = document_->undoStack()->index();
    // The window outlives the work: its destructor cancels and waits for it.
    const bool started = tasks_.run(
        tr("Tightening"),
        [this, before, tight, ids, which](const std::atomic<bool>& cancel) {
            knot::TightenKnotOptions options;
            options.tighten.deadline = physics::deadlineAfter(60.0);
            auto shown = std::make_shared<QElapsedTimer>();
            shown->start();
            options.tighten.progress = [&, shown](const std::vector<std::vector<Vec3>>& ropes, double) {
                if (shown->elapsed() >= 100) {
                    shown->restart();
                    std::vector<SceneObject> objects = before->objects;
                    for (std::size_t k = 0; k < which.size() && k < ropes.size(); ++k) {
                        objects[which[k]].rope().points = ropes[k];
                    }
                    QMetaObject::invokeMethod(
                        this,
                        [this, objects = std::move(objects)] {
                            if (tasks_.isRunning()) {
                                viewport_->setInterim(objects);
                            }
                        },
                        Qt::QueuedConnection);
                }
                return !cancel.load();
            };
            *tight = knot::tightenRope(*before, ids, options);
        },
        [this, tight, edits] {
            viewport_->setInterim(std::nullopt);
            if (document_->undoStack()->index() != edits) {
                return; // the scene changed meanwhile: the tightening was of the one before
            }
            if (!tight->scene) {
                statusBar()->showMessage(tr("Not tightened: %1").arg(QString::fromStdString(tight->error)),
                                         8000);
                return;
            }
            document_->undoStack()->push(
                new ReplaceScene(document_, tr("Tighten"), std::move(*tight->scene)));
            const physics::TightenResult& d = tight->details;
            statusBar()->showMessage(tr("Pulled tight: L/D %1, %2 s%3")
                                         .arg(d.thickness.ropelength(), 0, 'f', 2)
                                         .arg(d.seconds, 0, 'f', 1)
                                         .arg(d.timedOut ? tr(" (stopped by the time limit)") : QString()),
                                     6000);
        });
    return started ? QString() : tr("Busy: wait for the running task or cancel it");
}

void MainWindow::deleteSelection() {
    std::vector<std::size_t> indices;
    for (const QModelIndex& index : outliner_->selectionModel()->selectedRows(OutlinerModel::NameColumn)) {
        indices.push_back(std::size_t(index.row()));
    }
    if (indices.empty()) {
        statusBar()->showMessage(tr("Select objects in the outliner to delete them"), 4000);
        return;
    }
    document_->undoStack()->push(new RemoveObjects(document_, std::move(indices)));
}

void MainWindow::chooseColor(const std::string& id) {
    const auto index = document_->scene().indexOf(id);
    if (!index) {
        return;
    }
    const QColor current(QString::fromStdString(document_->scene().objects[*index].color));
    const QColor color = QColorDialog::getColor(
        current, this,
        tr("Colour of %1").arg(QString::fromStdString(document_->scene().objects[*index].name)));
    if (color.isValid()) {
        outlinerModel_->setData(outlinerModel_->index(int(*index), OutlinerModel::NameColumn), color,
                                OutlinerModel::ColorRole);
    }
}

QString MainWindow::exportSteps(const QString& path) {
    StepsExport choice;
    choice.path = path;
    choice.format = QFileInfo(path).suffix().toLower().toStdString();
    return exportSteps(choice);
}

QString MainWindow::exportSteps(const StepsExport& choice) {
    const std::filesystem::path file = choice.path.toStdString();
    std::string message;
    const std::unique_ptr<exporters::StepsExporter> exporter = exporters::createStepsExporter(choice.format);
    if (document_->scene().steps.empty()) {
        message = "the scene has no tying steps: add them in the Steps dock";
    } else if (!exporter) {
        message =
            choice.path.toStdString() +
            ": choose a .pdf, .png or .svg file name for a step sheet, .gif for an animation or .html for "
            "a 3D page";
    } else if (!mayReplace(exporter->filesFor(file, document_->scene().steps.size()))) {
        return tr("Not exported: the existing files are kept");
    } else if (!exporter->write(document_->scene(), file, choice.options)) {
        message = exporter->errorString();
    }
    if (!message.empty()) {
        showError(QString::fromStdString(message));
        return QString::fromStdString(message);
    }
    statusBar()->showMessage(tr("Exported %n step(s)", nullptr, int(document_->scene().steps.size())), 4000);
    return {};
}

} // namespace ou::ui

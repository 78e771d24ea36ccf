#include "StepsDock.h"

#include "StepCommands.h"
#include "steps/TyingSteps.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QSlider>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace ou::ui {

namespace {
constexpr int sliderUnitsPerStep = 100;
constexpr int frameMilliseconds = 16;

QToolButton* button(QWidget* parent, const QString& text, const QString& tip, QStyle::StandardPixmap icon) {
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(tip);
    b->setIcon(parent->style()->standardIcon(icon));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setAutoRaise(true);
    return b;
}
/// Each step shown with its number ("2. Make a loop"); the caption alone is edited. A long caption wraps to
/// the list's width rather than being cut off.
class NumberedDelegate : public QStyledItemDelegate {
public:
    explicit NumberedDelegate(QListWidget* list) : QStyledItemDelegate(list), list_(list) {}

    /// The text the list shows for a row.
    QString shownText(const QModelIndex& index) const {
        QStyleOptionViewItem option;
        initStyleOption(&option, index);
        return option.text;
    }

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override {
        QStyleOptionViewItem o = option;
        initStyleOption(&o, index);
        // The text's own margins (the style's, about 3 px a side) and a little air between the steps.
        const int margin = list_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, list_) + 1;
        const int width = std::max(40, list_->viewport()->width() - 2 * margin - 4);
        const QRect text =
            o.fontMetrics.boundingRect(QRect(0, 0, width, 100000), Qt::TextWordWrap | Qt::AlignLeft, o.text);
        return {width, text.height() + 2 * margin + 2};
    }

protected:
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override {
        QStyledItemDelegate::initStyleOption(option, index);
        option->text = QStringLiteral("%1. %2").arg(index.row() + 1).arg(option->text);
        option->features |= QStyleOptionViewItem::WrapText;
        option->textElideMode = Qt::ElideNone;
    }

private:
    QListWidget* list_;
};

} // namespace

StepsDock::StepsDock(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    auto* edits = new QHBoxLayout;
    add_ = button(this, tr("Add step"), tr("Capture the scene as a new step after the selected one"),
                  QStyle::SP_FileDialogNewFolder);
    replace_ = button(this, tr("Replace"), tr("Replace the selected step by the scene as it is now"),
                      QStyle::SP_BrowserReload);
    delete_ = button(this, tr("Delete"), tr("Delete the selected step"), QStyle::SP_TrashIcon);
    up_ = button(this, QString(), tr("Move the selected step up"), QStyle::SP_ArrowUp);
    down_ = button(this, QString(), tr("Move the selected step down"), QStyle::SP_ArrowDown);
    for (QToolButton* b : {add_, replace_, delete_, up_, down_}) {
        edits->addWidget(b);
    }
    edits->addStretch();
    layout->addLayout(edits);

    list_ = new QListWidget(this);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    list_->setToolTip(tr("Double-click a step to edit its caption; select it to see it in the view"));
    list_->setItemDelegate(new NumberedDelegate(list_));
    // Captions wrap to the dock's width (and wrap anew when it is resized).
    list_->setWordWrap(true);
    list_->setTextElideMode(Qt::ElideNone);
    list_->setResizeMode(QListView::Adjust);
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(list_, 1);

    record_ = new QCheckBox(tr("Record a step after every operation"), this);
    record_->setToolTip(tr("Each completed swap, drag or drawn rope adds a step (prune them later)"));
    layout->addWidget(record_);

    auto* replay = new QHBoxLayout;
    play_ = button(this, tr("Play"), tr("Replay the steps as an animation"), QStyle::SP_MediaPlay);
    speed_ = new QComboBox(this);
    speed_->setToolTip(tr("Replay speed"));
    for (const auto& [label, factor] : {std::pair{"0.5×", 0.5}, {"1×", 1.0}, {"2×", 2.0}, {"4×", 4.0}}) {
        speed_->addItem(QString::fromUtf8(label), factor);
    }
    speed_->setCurrentIndex(1);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setToolTip(tr("Replay position"));
    replay->addWidget(play_);
    replay->addWidget(speed_);
    replay->addWidget(slider_, 1);
    layout->addLayout(replay);

    connect(add_, &QToolButton::clicked, this, &StepsDock::addStep);
    connect(replace_, &QToolButton::clicked, this, &StepsDock::replaceSelected);
    connect(delete_, &QToolButton::clicked, this, &StepsDock::deleteSelected);
    connect(up_, &QToolButton::clicked, this, [this] { moveSelected(-1); });
    connect(down_, &QToolButton::clicked, this, [this] { moveSelected(+1); });
    connect(play_, &QToolButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
    connect(slider_, &QSlider::valueChanged, this, [this](int value) {
        if (!rebuilding_ && !isPlaying()) {
            setPosition(double(value) / sliderUnitsPerStep);
        }
    });
    connect(list_, &QListWidget::itemSelectionChanged, this, &StepsDock::selectionChanged);
    connect(list_, &QListWidget::itemChanged, this, &StepsDock::itemEdited);
    connect(document_, &Document::sceneReset, this, &StepsDock::forgetSelection);
    connect(document_, &Document::stepsChanged, this, &StepsDock::rebuild);
    connect(document_, &Document::structureChanged, this, &StepsDock::updateButtons);
    timer_.setInterval(frameMilliseconds);
    connect(&timer_, &QTimer::timeout, this, &StepsDock::tick);
    rebuild();
}

bool StepsDock::autoRecord() const {
    return record_->isChecked();
}
void StepsDock::setAutoRecord(bool on) {
    record_->setChecked(on);
}

QString StepsDock::displayedText(int row) const {
    const auto* delegate = static_cast<const NumberedDelegate*>(list_->itemDelegate());
    return row >= 0 && row < list_->count() ? delegate->shownText(list_->model()->index(row, 0)) : QString();
}

int StepsDock::selectedRow() const {
    // Only a step the list shows selected, and only while the list is the document's steps.
    const auto items = list_->selectedItems();
    const int row = items.isEmpty() ? -1 : list_->row(items.first());
    return row >= 0 && std::size_t(list_->count()) == document_->scene().steps.size() ? row : -1;
}

void StepsDock::selectStep(int row) {
    if (row < 0 || row >= list_->count()) {
        list_->clearSelection();
        list_->setCurrentRow(-1);
        return;
    }
    list_->setCurrentRow(row);
    list_->scrollToItem(list_->item(row));
}

void StepsDock::forgetSelection() {
    clearPreview();
    rebuilding_ = true;
    list_->clear(); // the steps of the new scene follow (stepsChanged), none of them selected
    rebuilding_ = false;
    position_ = 0.0;
    updateButtons();
}

void StepsDock::rebuild() {
    // The row selected before the steps changed (the list is not the document's steps any more).
    const auto selected = list_->selectedItems();
    const int keep = selected.isEmpty() ? -1 : list_->row(selected.first());
    rebuilding_ = true;
    list_->clear();
    const auto& steps = document_->scene().steps;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        auto* item = new QListWidgetItem(QString::fromStdString(steps[i].caption), list_);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        item->setData(Qt::UserRole, int(i));
        item->setToolTip(tr("Step %1").arg(i + 1));
    }
    slider_->setRange(0, std::max(0, int(steps.size()) - 1) * sliderUnitsPerStep);
    if (keep >= 0 && keep < list_->count()) {
        list_->setCurrentRow(keep);
    }
    rebuilding_ = false;
    if (steps.size() < 2 && isPlaying()) {
        pause();
    }
    if (previewing_) {
        selectionChanged();
    }
    updateButtons();
}

void StepsDock::updateButtons() {
    const int row = selectedRow();
    const int count = list_->count();
    replace_->setEnabled(row >= 0);
    delete_->setEnabled(row >= 0);
    up_->setEnabled(row > 0);
    down_->setEnabled(row >= 0 && row + 1 < count);
    play_->setEnabled(count >= 2);
    slider_->setEnabled(count >= 2);
    play_->setText(isPlaying() ? tr("Pause") : tr("Play"));
    play_->setIcon(style()->standardIcon(isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void StepsDock::addStep() {
    const int row = selectedRow();
    const int index = row >= 0 ? row + 1 : list_->count();
    document_->undoStack()->push(addStepCommand(document_, index, tr("Step %1").arg(index + 1)));
    list_->setCurrentRow(index);
}

void StepsDock::replaceSelected() {
    if (QUndoCommand* c = replaceStepCommand(document_, selectedRow())) {
        document_->undoStack()->push(c);
    }
}

void StepsDock::deleteSelected() {
    const int row = selectedRow();
    if (QUndoCommand* c = removeStepCommand(document_, row)) {
        document_->undoStack()->push(c);
        if (list_->count() > 0) {
            list_->setCurrentRow(std::min(row, list_->count() - 1));
        }
    }
}

void StepsDock::moveSelected(int delta) {
    const int row = selectedRow();
    if (QUndoCommand* c = moveStepCommand(document_, row, row + delta)) {
        document_->undoStack()->push(c);
        list_->setCurrentRow(row + delta);
    }
}

void StepsDock::itemEdited(QListWidgetItem* item) {
    if (rebuilding_) {
        return;
    }
    const int row = list_->row(item);
    if (QUndoCommand* c = renameStepCommand(document_, row, item->text())) {
        document_->undoStack()->push(c);
    }
}

void StepsDock::selectionChanged() {
    if (rebuilding_) {
        return;
    }
    updateButtons();
    const int row = selectedRow();
    if (row < 0) {
        clearPreview();
        return;
    }
    // A step picked by the user, during a replay too: the replay stops there.
    if (isPlaying()) {
        pause();
    }
    position_ = row;
    rebuilding_ = true;
    slider_->setValue(row * sliderUnitsPerStep);
    rebuilding_ = false;
    previewing_ = true;
    Q_EMIT previewRequested(document_->scene().steps[std::size_t(row)].objects);
    setShownStep(row);
}

void StepsDock::highlight(int row) {
    if (row == selectedRow()) {
        return;
    }
    rebuilding_ = true;
    list_->setCurrentRow(row);
    list_->scrollToItem(list_->item(row));
    rebuilding_ = false;
    updateButtons();
}

void StepsDock::setShownStep(int step) {
    const int before = shownStep();
    shownStep_ = step;
    if (shownStep() != before) {
        Q_EMIT shownStepChanged(shownStep());
    }
}

void StepsDock::clearPreview() {
    if (isPlaying()) {
        pause();
    }
    if (previewing_) {
        previewing_ = false;
        Q_EMIT previewCleared();
        Q_EMIT shownStepChanged(-1);
    }
}

void StepsDock::play() {
    const int count = int(document_->scene().steps.size());
    if (count < 2) {
        return;
    }
    if (position_ >= count - 1) {
        position_ = 0.0;
    }
    timer_.start();
    updateButtons();
}

void StepsDock::pause() {
    timer_.stop();
    updateButtons();
}

void StepsDock::tick() {
    const int count = int(document_->scene().steps.size());
    const double speed = speed_->currentData().toDouble();
    double next = position_ + speed * frameMilliseconds / 1000.0 / secondsPerStep;
    if (next >= count - 1) {
        next = count - 1;
        pause();
    }
    setPosition(next);
}

void StepsDock::setPosition(double steps) {
    const auto& all = document_->scene().steps;
    if (all.empty() || !std::isfinite(steps)) {
        return;
    }
    position_ = std::clamp(steps, 0.0, double(all.size() - 1));
    const auto k = std::size_t(std::floor(position_));
    const double t = position_ - double(k);
    rebuilding_ = true;
    slider_->setValue(int(std::lround(position_ * sliderUnitsPerStep)));
    rebuilding_ = false;
    previewing_ = true;
    if (k + 1 < all.size() && t > 0) {
        Q_EMIT previewRequested(steps::interpolate(all[k], all[k + 1], t));
    } else {
        Q_EMIT previewRequested(all[k].objects);
    }
    // The step being played is the one the transition goes to.
    const int shown = int(t > 0 ? k + 1 : k);
    highlight(shown);
    setShownStep(shown);
}

void StepsDock::operationFinished(const QString& label) {
    if (!autoRecord()) {
        return;
    }
    const int index = list_->count();
    document_->undoStack()->push(addStepCommand(document_, index, label));
}

} // namespace ou::ui

#include "PropertiesPanel.h"

#include "ObjectCommands.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace ou::ui {

PropertiesPanel::PropertiesPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), title_(new QLabel(this)), sizeLabel_(new QLabel(this)),
      size_(new QDoubleSpinBox(this)), extentLabel_(new QLabel(this)), extent_(new QDoubleSpinBox(this)),
      color_(new QPushButton(tr("Colour…"), this)), newRadius_(new QDoubleSpinBox(this)) {
    auto* layout = new QVBoxLayout(this);
    auto* selected = new QFormLayout;
    selected->addRow(title_);
    size_->setDecimals(3);
    size_->setRange(0.001, 1000.0);
    size_->setSingleStep(0.05);
    size_->setSpecialValueText(QStringLiteral("—")); // shown at the minimum, i.e. when nothing is selected
    selected->addRow(sizeLabel_, size_);
    extent_->setDecimals(3);
    extent_->setRange(0.001, 1000.0);
    extent_->setSingleStep(0.1);
    selected->addRow(extentLabel_, extent_);
    selected->addRow(color_);
    layout->addLayout(selected);
    auto* drawing = new QFormLayout;
    newRadius_->setDecimals(3);
    newRadius_->setRange(0.01, 100.0);
    newRadius_->setSingleStep(0.05);
    newRadius_->setValue(0.5);
    newRadius_->setToolTip(tr("Sphere radius of the ropes the Draw rope tool lays, in scene units"));
    drawing->addRow(tr("New rope radius"), newRadius_);
    layout->addLayout(drawing);
    layout->addStretch(1);

    connect(size_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (refreshing_) {
            return;
        }
        const auto index = document_->scene().indexOf(id_);
        if (!index) {
            return;
        }
        const SceneObject& object = document_->scene().objects[*index];
        QUndoCommand* command = object.isFixed()  ? fixtureRadiusCommand(document_, *index, value)
                                : object.isRope() ? radiusCommand(document_, *index, value)
                                                  : thicknessCommand(document_, *index, value);
        if (command != nullptr) {
            document_->undoStack()->push(command);
        } else {
            refresh(); // a size the object cannot take (a ring's radius inside its tube): shown as it is
        }
    });
    connect(extent_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (refreshing_) {
            return;
        }
        if (const auto index = document_->scene().indexOf(id_)) {
            if (QUndoCommand* command = fixtureExtentCommand(document_, *index, value)) {
                document_->undoStack()->push(command);
            } else {
                refresh();
            }
        }
    });
    connect(color_, &QPushButton::clicked, this, [this] { Q_EMIT colorRequested(id_); });
    connect(newRadius_, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::newRopeRadiusChanged);
    connect(document_, &Document::structureChanged, this, &PropertiesPanel::refresh);
    connect(document_, &Document::objectChanged, this, &PropertiesPanel::refresh);
    refresh();
}

double PropertiesPanel::newRopeRadius() const {
    return newRadius_->value();
}

void PropertiesPanel::setObject(const std::string& id) {
    id_ = id;
    refresh();
}

void PropertiesPanel::refresh() {
    refreshing_ = true;
    const SceneObject* object = document_->scene().find(id_);
    size_->setEnabled(object != nullptr);
    const bool extent = object != nullptr && object->isFixed() && object->fixture().kind != FixtureKind::Rod;
    extentLabel_->setVisible(extent);
    extent_->setVisible(extent);
    color_->setEnabled(object != nullptr);
    if (object == nullptr) {
        title_->setText(tr("No object selected"));
        sizeLabel_->setText(tr("Size"));
        size_->setValue(size_->minimum());
    } else if (object->isFixed()) {
        const FixtureKind kind = object->fixture().kind;
        const QString kindName = kind == FixtureKind::Post  ? tr("Post")
                                 : kind == FixtureKind::Rod ? tr("Rod")
                                                            : tr("Ring");
        const QString name = QString::fromStdString(object->name);
        title_->setText(name == kindName ? tr("%1 (fixed)").arg(kindName)
                                         : tr("%1 %2 (fixed)").arg(kindName, name));
        sizeLabel_->setText(tr("Radius"));
        size_->setValue(object->fixture().radius);
        if (kind != FixtureKind::Rod) {
            extentLabel_->setText(kind == FixtureKind::Post ? tr("Height") : tr("Tube"));
            extent_->setValue(kind == FixtureKind::Post ? object->fixture().height : object->fixture().tube);
        }
    } else if (object->isRope()) {
        title_->setText(tr("Rope %1 (%2 spheres)")
                            .arg(QString::fromStdString(object->name))
                            .arg(object->fractionCount()));
        sizeLabel_->setText(tr("Radius"));
        size_->setValue(object->rope().radius);
    } else {
        title_->setText(
            tr("Cloth %1 (%2 faces)").arg(QString::fromStdString(object->name)).arg(object->fractionCount()));
        sizeLabel_->setText(tr("Thickness"));
        size_->setValue(object->cloth().thickness);
    }
    refreshing_ = false;
}

} // namespace ou::ui

#pragma once

// The Properties dock: the size of the selected object (rope radius, cloth thickness, a fixture's radius and
// height or tube), its colour, and the
// radius of the next rope drawn. Each edit pushes an undo command; turning a spin box merges into one.

#include "Document.h"

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace ou::ui {

class PropertiesPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(Document* document, QWidget* parent = nullptr);

    /// Show the object with this id (empty: none).
    void setObject(const std::string& id);
    double newRopeRadius() const;

    QDoubleSpinBox* sizeSpinBox() const { return size_; }
    /// A post's height or a ring's tube (hidden for other objects).
    QDoubleSpinBox* extentSpinBox() const { return extent_; }

Q_SIGNALS:
    void newRopeRadiusChanged(double radius);
    /// The user asked to pick a colour for the shown object.
    void colorRequested(const std::string& id);

private:
    void refresh();

    Document* document_;
    std::string id_;
    QLabel* title_;
    QLabel* sizeLabel_;
    QDoubleSpinBox* size_;
    QLabel* extentLabel_;
    QDoubleSpinBox* extent_;
    QPushButton* color_;
    QDoubleSpinBox* newRadius_;
    bool refreshing_ = false;
};

} // namespace ou::ui

#pragma once

// File ▸ New from Knot…: pick a knot or link from the table (a search over names, everyday names and
// crossing numbers, with its diagram beside the list) or paste a code; OK lays it out as ropes
// (knot::layOutKnot), and the main window opens the result as a new, untitled scene.

#include "model/Scene.h"

#include <QDialog>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;

namespace ou::ui {

class NewKnotDialog : public QDialog {
    Q_OBJECT
public:
    explicit NewKnotDialog(QWidget* parent = nullptr);

    QLineEdit* searchField() { return search_; }
    QListWidget* list() { return list_; }
    QLineEdit* codeField() { return code_; }
    QComboBox* codeKind() { return kind_; }
    /// The name of the knot selected in the list (empty when none).
    QString selectedName() const;
    /// What is wrong with the last OK (a bad code, a name that is not in the tables), shown in the dialog.
    QString errorText() const;
    /// The ropes made by the last successful OK.
    std::optional<Scene> takeScene() { return std::move(scene_); }

    void accept() override;

private:
    void filter(const QString& text);
    void showPreview();

    QLineEdit* search_ = nullptr;
    QListWidget* list_ = nullptr;
    QLabel* preview_ = nullptr;
    QComboBox* kind_ = nullptr;
    QLineEdit* code_ = nullptr;
    QLabel* error_ = nullptr;
    /// The entry for a name typed that the list does not hold but `new` takes (a census knot, 12n_242).
    QListWidgetItem* typed_ = nullptr;
    std::optional<Scene> scene_;
};

} // namespace ou::ui

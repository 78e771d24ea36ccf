#pragma once

// The outliner's model: one row per object (name with its colour, visible, active). setData never edits
// the scene: it pushes an undo command (ObjectCommands.h) on the document's stack.

#include "Document.h"

#include <QAbstractItemModel>

namespace ou::ui {

class OutlinerModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { NameColumn, VisibleColumn, ActiveColumn, ColumnCount };
    /// The object's colour as a QColor; settable (pushes a colour command).
    static constexpr int ColorRole = Qt::UserRole + 1;

    explicit OutlinerModel(Document* document, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    Document* document_;
};

} // namespace ou::ui

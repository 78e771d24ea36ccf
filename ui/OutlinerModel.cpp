#include "OutlinerModel.h"

#include "ObjectCommands.h"

#include <QColor>

namespace ou::ui {

OutlinerModel::OutlinerModel(Document* document, QObject* parent)
    : QAbstractItemModel(parent), document_(document) {
    connect(document_, &Document::structureChanged, this, [this] {
        beginResetModel();
        endResetModel();
    });
    connect(document_, &Document::objectChanged, this,
            [this](int row, bool) { Q_EMIT dataChanged(index(row, 0), index(row, ColumnCount - 1)); });
}

QModelIndex OutlinerModel::index(int row, int column, const QModelIndex& parent) const {
    if (parent.isValid() || row < 0 || row >= rowCount() || column < 0 || column >= ColumnCount) {
        return {};
    }
    return createIndex(row, column);
}

QModelIndex OutlinerModel::parent(const QModelIndex&) const {
    return {};
}

int OutlinerModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(document_->scene().objects.size());
}

int OutlinerModel::columnCount(const QModelIndex&) const {
    return ColumnCount;
}

QVariant OutlinerModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const SceneObject& object = document_->scene().objects[std::size_t(index.row())];
    switch (index.column()) {
    case NameColumn:
        if (role == Qt::DisplayRole || role == Qt::EditRole) {
            return QString::fromStdString(object.name);
        }
        if (role == Qt::DecorationRole || role == ColorRole) {
            return QColor(QString::fromStdString(object.color));
        }
        if (role == Qt::ToolTipRole && object.isFixed()) {
            const FixtureKind kind = object.fixture().kind;
            return tr("%1 \"%2\" (fixed: Ctrl-drag moves it)")
                .arg(kind == FixtureKind::Post  ? tr("Post")
                     : kind == FixtureKind::Rod ? tr("Rod")
                                                : tr("Ring"),
                     QString::fromStdString(object.id));
        }
        if (role == Qt::ToolTipRole) {
            return tr("%1 \"%2\": %3 %4")
                .arg(object.isRope() ? tr("Rope") : tr("Cloth"), QString::fromStdString(object.id))
                .arg(object.fractionCount())
                .arg(object.isRope() ? tr("spheres") : tr("faces"));
        }
        break;
    case VisibleColumn:
        if (role == Qt::CheckStateRole) {
            return object.visible ? Qt::Checked : Qt::Unchecked;
        }
        break;
    case ActiveColumn:
        if (role == Qt::CheckStateRole) {
            return object.active ? Qt::Checked : Qt::Unchecked;
        }
        break;
    default:
        break;
    }
    return {};
}

bool OutlinerModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.row() >= rowCount()) {
        return false;
    }
    const auto row = std::size_t(index.row());
    QUndoCommand* command = nullptr;
    if (index.column() == NameColumn && role == Qt::EditRole) {
        command = renameCommand(document_, row, value.toString().trimmed().toStdString());
    } else if (index.column() == NameColumn && role == ColorRole) {
        const QColor color = value.value<QColor>();
        if (color.isValid()) {
            command = colorCommand(document_, row, color.name(QColor::HexRgb).toStdString());
        }
    } else if (index.column() == VisibleColumn && role == Qt::CheckStateRole) {
        command = visibilityCommand(document_, row, value.toInt() == Qt::Checked);
    } else if (index.column() == ActiveColumn && role == Qt::CheckStateRole) {
        command = activityCommand(document_, row, value.toInt() == Qt::Checked);
    }
    if (command == nullptr) {
        return false;
    }
    document_->undoStack()->push(command);
    return true;
}

Qt::ItemFlags OutlinerModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == NameColumn) {
        f |= Qt::ItemIsEditable;
    } else {
        f |= Qt::ItemIsUserCheckable;
    }
    return f;
}

QVariant OutlinerModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
    case NameColumn:
        return tr("Object");
    case VisibleColumn:
        return tr("Visible");
    case ActiveColumn:
        return tr("Active");
    default:
        return {};
    }
}

} // namespace ou::ui

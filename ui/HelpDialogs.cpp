#include "HelpDialogs.h"

#include <Eigen/Core>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtGlobal>

namespace ou::ui {

ShortcutsDialog::ShortcutsDialog(const QList<ShortcutEntry>& entries, QWidget* parent)
    : QDialog(parent), table_(new QTableWidget(int(entries.size()), 2, this)) {
    setWindowTitle(tr("Keyboard Shortcuts"));
    table_->setHorizontalHeaderLabels({tr("Keys"), tr("Action")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    for (int row = 0; row < int(entries.size()); ++row) {
        table_->setItem(row, 0, new QTableWidgetItem(entries[row].keys));
        table_->setItem(row, 1, new QTableWidgetItem(entries[row].what));
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_);
    layout->addWidget(buttons);
    resize(560, 620);
}

QString aboutText() {
    return QObject::tr(
               "<h3>Overunder %1</h3>"
               "<p>Design knots, ropes and cloth in 3D from one top-down view: click a crossing to swap "
               "the layers there, drag a strand over or under another (Shift), and the rope stays "
               "physically whole.</p>"
               "<p>After the paper <i>Apparent Layer Operations for the Manipulation of Deformable "
               "Objects</i>.</p>"
               "<p>Built with Qt %2, CGAL (planar maps), Regina (knot invariants) and Eigen %3.</p>")
        .arg(QStringLiteral(OVERUNDER_VERSION), QString::fromLatin1(qVersion()),
             QStringLiteral("%1.%2.%3")
                 .arg(EIGEN_WORLD_VERSION)
                 .arg(EIGEN_MAJOR_VERSION)
                 .arg(EIGEN_MINOR_VERSION));
}

} // namespace ou::ui

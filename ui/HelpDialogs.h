#pragma once

// Help > Keyboard Shortcuts and Help > About.

#include <QDialog>
#include <QList>
#include <QString>

class QTableWidget;

namespace ou::ui {

/// One row of the shortcuts table: the keys (or mouse gesture) and what they do.
struct ShortcutEntry {
    QString keys;
    QString what;
};

/// Every shortcut of the window in a table, grouped as the menus are.
class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    ShortcutsDialog(const QList<ShortcutEntry>& entries, QWidget* parent = nullptr);
    QTableWidget* table() const { return table_; }

private:
    QTableWidget* table_;
};

/// The text of Help > About: what Overunder is, its version, and the libraries it is built on.
QString aboutText();

} // namespace ou::ui

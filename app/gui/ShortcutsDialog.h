#pragma once

#include <QDialog>

class QMenuBar;
class QTableWidget;

namespace ms {

// Help ▸ Keyboard Shortcuts: every menu command that has a shortcut, read from the menus
// themselves so the list cannot drift from them, and the keys of the canvas and the Motion
// Belt that work while they have focus.
class ShortcutsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit ShortcutsDialog(const QMenuBar *menus, QWidget *parent = nullptr);
    QTableWidget *table() const { return m_table; }

private:
    void addRow(const QString &where, const QString &command, const QString &keys);
    QTableWidget *m_table;
};

} // namespace ms

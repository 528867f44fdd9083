#include "gui/ShortcutsDialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QVBoxLayout>

namespace ms {

namespace {

QString plain(QString text)
{
    return text.remove(u'&').remove(u'…');
}

} // namespace

ShortcutsDialog::ShortcutsDialog(const QMenuBar *menus, QWidget *parent)
    : QDialog(parent), m_table(new QTableWidget(0, 3, this))
{
    setWindowTitle(tr("Keyboard Shortcuts"));
    m_table->setHorizontalHeaderLabels({tr("Where"), tr("Command"), tr("Keys")});
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    std::function<void(const QMenu *, const QString &)> visit = [&](const QMenu *menu,
                                                                    const QString &where) {
        for (const QAction *action : menu->actions()) {
            if (action->menu())
                visit(action->menu(), where + u" ▸ "_qs + plain(action->menu()->title()));
            else if (!action->shortcut().isEmpty())
                addRow(where, plain(action->text()),
                       action->shortcut().toString(QKeySequence::NativeText));
        }
    };
    for (const QAction *top : menus->actions())
        if (top->menu())
            visit(top->menu(), plain(top->menu()->title()));
    const QString canvas = tr("Sketch canvas");
    addRow(canvas, tr("Draw / erase / move joints"), tr("B / E / J"));
    addRow(canvas, tr("Left-limb pen"), tr("L"));
    addRow(canvas, tr("Erase a stroke"), tr("Right button"));
    const QString belt = tr("Motion Belt");
    addRow(belt, tr("Step the playhead"), tr("Left / Right"));
    addRow(belt, tr("Previous / next key pose"), tr("Ctrl+Left / Ctrl+Right"));
    addRow(belt, tr("Extend the selection"), tr("Shift+Left / Shift+Right"));
    addRow(belt, tr("Zoom in / out / fit"), tr("+ / - / 0"));
    addRow(belt, tr("Zoom around the cursor"), tr("Ctrl+Wheel"));
    const QString graph = tr("Node Graph");
    addRow(graph, tr("Zoom around the cursor"), tr("Wheel"));
    addRow(graph, tr("Pan"), tr("Middle button, Space+drag, touchpad scroll"));
    addRow(graph, tr("Frame all nodes"), tr("Home"));
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_table);
    layout->addWidget(buttons);
    resize(560, 480);
}

void ShortcutsDialog::addRow(const QString &where, const QString &command, const QString &keys)
{
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    m_table->setItem(row, 0, new QTableWidgetItem(where));
    m_table->setItem(row, 1, new QTableWidgetItem(command));
    m_table->setItem(row, 2, new QTableWidgetItem(keys));
}

} // namespace ms

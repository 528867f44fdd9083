#pragma once

#include <QObject>

#include <utility>
#include <vector>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace ms {

// The window's panels as docks: each with its title (in the current language, again after a
// switch), an entry with Ctrl+N in the View menu, and the layout as built (View ▸ Reset
// Layout), as the user left it (saved on close, restored at start).
class DockLayout : public QObject
{
    Q_OBJECT
public:
    explicit DockLayout(QMainWindow *window);

    // title: marked with QT_TRANSLATE_NOOP("ms::DockLayout", …), translated here.
    QDockWidget *add(const char *title, const QString &name, QWidget *widget,
                     Qt::DockWidgetArea area);
    // The dock holding widget, or null.
    QDockWidget *dockOf(const QWidget *widget) const;
    void retranslate();
    void addToggleActions(QMenu *view) const;

    // Once every dock is made: the layout as built is kept for reset(), then the user's last
    // one (and the window's size) comes back.
    void restore();
    void save() const;
    void reset();

private:
    QMainWindow *m_window;
    std::vector<std::pair<QDockWidget *, const char *>> m_docks; // with their source titles
    QByteArray m_built;
};

} // namespace ms

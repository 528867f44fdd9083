#include "gui/DockLayout.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QMainWindow>
#include <QMenu>
#include <QScreen>
#include <QSettings>

#include <algorithm>

namespace ms {

namespace {
const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");
} // namespace

DockLayout::DockLayout(QMainWindow *window) : QObject(window), m_window(window) {}

QDockWidget *DockLayout::add(const char *title, const QString &name, QWidget *widget,
                             Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(tr(title), m_window);
    dock->setObjectName(name);
    dock->setWidget(widget);
    m_window->addDockWidget(area, dock);
    m_docks.emplace_back(dock, title);
    return dock;
}

QDockWidget *DockLayout::dockOf(const QWidget *widget) const
{
    for (const auto &[dock, title] : m_docks)
        if (dock->widget() == widget)
            return dock;
    return nullptr;
}

void DockLayout::retranslate()
{
    for (const auto &[dock, title] : m_docks)
        dock->setWindowTitle(tr(title));
}

void DockLayout::addToggleActions(QMenu *view) const
{
    int number = 1;
    for (const auto &[dock, title] : m_docks) {
        QAction *toggle = dock->toggleViewAction();
        toggle->setShortcut(QKeySequence(tr("Ctrl+%1").arg(number++)));
        view->addAction(toggle);
    }
}

void DockLayout::restore()
{
    m_built = m_window->saveState();
    QSettings settings;
    if (!m_window->restoreGeometry(settings.value(kGeometry).toByteArray())) {
        // First start: most of the screen, and never more than a 1366 x 768 laptop's.
        const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
        m_window->resize(std::min(1280, screen.width() * 9 / 10),
                         std::min(800, screen.height() * 9 / 10));
    }
    m_window->restoreState(settings.value(kState).toByteArray());
}

void DockLayout::save() const
{
    QSettings settings;
    settings.setValue(kGeometry, m_window->saveGeometry());
    settings.setValue(kState, m_window->saveState());
}

void DockLayout::reset()
{
    m_window->restoreState(m_built);
    for (const auto &[dock, title] : m_docks) {
        dock->setFloating(false);
        dock->show();
    }
}

} // namespace ms

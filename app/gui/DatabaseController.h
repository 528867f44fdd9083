#pragma once

#include <QObject>
#include <QPointer>

#include <memory>

class QMenu;
class QWidget;

namespace ms {

class MotionDatabase;

// The motion database the window searches: a folder opened (indexed first where it is new or
// changed, with a progress dialog the user can cancel), the one of last time opened again at
// start, its clips labelled again, File ▸ Open Database and Recent Databases. It holds the
// database; the window hands each new one to what shows it (databaseChanged).
class DatabaseController : public QObject
{
    Q_OBJECT
public:
    // window: the parent of the dialogs.
    explicit DatabaseController(QWidget *window);

    const std::shared_ptr<const MotionDatabase> &database() const { return m_database; }
    // Indexes the folder and opens it; remembered for the next start and in Recent Databases.
    bool open(const QString &folder);
    // The database of last time, at start (soon after, once any question the user is
    // answering is done): opened without indexing when its index is there, indexed again when
    // an earlier version wrote it. Nothing when another was opened meanwhile.
    void reopenLast();
    // Labels the clips again with the label pattern (DatabaseLabels), indexing the folder again
    // only when it has to.
    bool relabel();
    // Whether no database was ever opened (the first start).
    static bool isFirstStart();

    // File ▸ Open Database… and Recent Databases, at the menu's end.
    void addActions(QMenu *file);
    QMenu *recentMenu() const { return m_recentMenu; }

signals:
    void databaseChanged(std::shared_ptr<const ms::MotionDatabase> database);
    void statusMessage(const QString &message, int timeout);

private:
    void reopen(const QString &folder);
    void set(std::shared_ptr<const MotionDatabase> database);
    void chooseFolder();
    void updateRecentMenu();

    QWidget *m_window;
    std::shared_ptr<const MotionDatabase> m_database;
    QPointer<QMenu> m_recentMenu; // made again with the menus on a language change
    bool m_chosen = false;        // the database of last time is not reopened over it
};

} // namespace ms

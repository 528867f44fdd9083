#include "gui/RecentDatabases.h"

#include <QDir>
#include <QSettings>

namespace ms {

namespace {

const QString kKey = QStringLiteral("database/recent");

// One spelling per folder, so that "data/" and "data" are one entry.
QString normalised(const QString &folder)
{
    return QDir::cleanPath(QDir(folder).absolutePath());
}

} // namespace

QStringList RecentDatabases::list()
{
    QStringList folders = QSettings().value(kKey).toStringList();
    while (folders.size() > kMax)
        folders.removeLast();
    return folders;
}

void RecentDatabases::add(const QString &folder)
{
    QStringList folders = list();
    folders.removeAll(normalised(folder));
    folders.prepend(normalised(folder));
    while (folders.size() > kMax)
        folders.removeLast();
    QSettings().setValue(kKey, folders);
}

void RecentDatabases::remove(const QString &folder)
{
    QStringList folders = list();
    folders.removeAll(normalised(folder));
    QSettings().setValue(kKey, folders);
}

void RecentDatabases::clear()
{
    QSettings().remove(kKey);
}

} // namespace ms

#include "gui/RecentDatabases.h"

namespace ms {

RecentList RecentDatabases::recent()
{
    return {QStringLiteral("database/recent"), kMax};
}

QStringList RecentDatabases::list()
{
    return recent().list();
}

void RecentDatabases::add(const QString &folder)
{
    recent().add(folder);
}

void RecentDatabases::remove(const QString &folder)
{
    recent().remove(folder);
}

void RecentDatabases::clear()
{
    recent().clear();
}

} // namespace ms

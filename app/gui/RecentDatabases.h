#pragma once

#include <QStringList>

namespace ms {

// The database folders opened last, newest first, at most kMax, kept in QSettings.
class RecentDatabases
{
public:
    static constexpr int kMax = 8;
    static QStringList list();
    static void add(const QString &folder);
    static void remove(const QString &folder);
    static void clear();
};

} // namespace ms

#pragma once

#include "gui/RecentList.h"

namespace ms {

// The database folders opened last, newest first, at most kMax, kept in QSettings.
class RecentDatabases
{
public:
    static constexpr int kMax = 8;
    static RecentList recent();
    static QStringList list();
    static void add(const QString &folder);
    static void remove(const QString &folder);
    static void clear();
};

} // namespace ms

#include "io/LibraryPath.h"

#include <QDir>

namespace ms {

bool LibraryPath::staysInside(const QString &relative)
{
    if (relative.isEmpty() || QDir::isAbsolutePath(relative) || relative.startsWith(u'\\'))
        return false;
    const QString clean = QDir::cleanPath(QDir::fromNativeSeparators(relative));
    return clean != u".." && !clean.startsWith(u"../");
}

bool LibraryPath::isPlain(const QString &absolute)
{
    if (!QDir::isAbsolutePath(absolute))
        return false;
    const QStringList parts = QDir::fromNativeSeparators(absolute).split(u'/');
    return !parts.contains(u".."_qs) && !parts.contains(u"."_qs);
}

} // namespace ms

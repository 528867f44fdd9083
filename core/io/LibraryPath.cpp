#include "io/LibraryPath.h"

#include <QDir>
#include <QFileInfo>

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

QString LibraryPath::placeInside(const QString &folder, const QString &path)
{
    const QFileInfo file(path);
    const QString parent = QFileInfo(file.absolutePath()).canonicalFilePath();
    const QString root = QFileInfo(folder).canonicalFilePath();
    if (parent.isEmpty() || root.isEmpty())
        return {};
    const QString relative = QDir(root).relativeFilePath(parent + u'/' + file.fileName());
    return staysInside(relative) ? relative : QString();
}

} // namespace ms

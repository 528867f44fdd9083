#pragma once

#include "Result.h"

#include <QByteArrayView>
#include <QString>

namespace ms {

// Writes data to path in one step (QSaveFile): all of it, or nothing and whatever was at path
// left as it was. A short write (a full disk) is caught by its count, which QSaveFile's commit()
// alone would not see: it would put the part that fit in place of the user's file. A symbolic
// link, a device, a pipe or a folder at path is refused, not written through.
Status writeWholeFile(const QString &path, QByteArrayView data);

} // namespace ms

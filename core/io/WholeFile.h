#pragma once

#include "Result.h"

#include <QByteArrayView>
#include <QString>

#include <memory>
#include <utility>
#include <vector>

namespace ms {

// Writes data to path in one step (QSaveFile): all of it, or nothing and whatever was at path
// left as it was. A short write (a full disk) is caught by its count, which QSaveFile's commit()
// alone would not see: it would put the part that fit in place of the user's file. A symbolic
// link, a device, a pipe or a folder at path is refused, not written through.
Status writeWholeFile(const QString &path, QByteArrayView data);

// The same for files that belong together (a .gltf and its .bin): every one is written in full
// before any is put in place, in the order given, so a full disk changes none of them. Putting
// them in place is one rename each: a rename that fails after another succeeded (a file locked
// meanwhile) leaves the pair mismatched, which is said.
Status writeWholeFiles(const std::vector<std::pair<QString, QByteArray>> &files);

} // namespace ms

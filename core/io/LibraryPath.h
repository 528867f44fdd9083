#pragma once

#include <QString>

namespace ms {

// What a file of the library may name: a catalog's clip, a glTF's buffer or image, a project's
// Clip node. A relative name must stay inside the folder it is relative to (a tampered catalog
// or a hostile glTF naming "../../etc/passwd" is refused), and an absolute one must say plainly
// where it is, with no "." or ".." parts, so that the path the user is shown is the one read.
struct LibraryPath
{
    static bool staysInside(const QString &relative);
    static bool isPlain(const QString &absolute);
};

} // namespace ms

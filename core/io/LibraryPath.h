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
    // Where path would be inside folder, symbolic links in both resolved (so a link to the
    // library is the library), relative to it; empty when outside, or when folder or path's
    // own folder does not exist. The file itself need not exist.
    static QString placeInside(const QString &folder, const QString &path);
};

} // namespace ms

#pragma once

#include "Result.h"

#include <QString>

namespace ms {

// The demo library on disk: one BVH per demo performance, with a sidecar JSON giving its
// label, made at build time (motionsketch-cli demo-library DIR) and shipped with the app, so
// that a new user reaches a first result without any data of their own.
class DemoLibrary
{
public:
    // Writes (or rewrites) every clip into folder.
    static Status write(const QString &folder);
    // Whether folder holds every clip of this version of the library.
    static bool isComplete(const QString &folder);
    // The library that came with the app (installed beside it, or the build tree's), else a
    // copy made now in the user's data folder; empty with error set when neither works.
    static QString find(QString *error = nullptr);
    static QString fileName(const QString &action, const QString &style);
};

} // namespace ms

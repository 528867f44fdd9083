#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QByteArray>
#include <QString>

namespace ms {

// A native BVH parser. assimp reads BVH too, but at about 23 MB/s per core; indexing a
// database of thousands of clips needs several times that (see benchmarks/bench_import).
// tests/test_bvh checks it against assimp on real files.
class BvhReader
{
public:
    static Result<Motion> readFile(const QString &path);
    // name is the file name: messages cite it and the Motion is named after it ("walk.bvh"
    // gives "walk").
    static Result<Motion> read(const QByteArray &text, const QString &name);
};

} // namespace ms

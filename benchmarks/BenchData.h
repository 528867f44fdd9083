#pragma once

#include "Result.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"

#include <QDir>
#include <QString>

#include <algorithm>
#include <vector>

// The unpacked ../shared/data folder for a benchmark: its first argument, else
// $MOTIONSKETCH_DATA, else ~/.cache/motionsketch-data.
inline QString benchDataRoot(int argc, char *argv[])
{
    QString root =
        argc > 1 ? QString::fromLocal8Bit(argv[1]) : qEnvironmentVariable("MOTIONSKETCH_DATA");
    if (root.isEmpty())
        root = QDir::homePath() + u"/.cache/motionsketch-data"_qs;
    return root;
}

// The Bandai Namco clips under `folder`, indexed into `catalog` (a benchmark's own file, so
// that the data folder's catalog is never touched) with the class label taken from the file
// name ("dataset-1_walk_normal_001.bvh" is a "walk"), and opened.
inline ms::Result<ms::MotionDatabase> indexedBandai(const QString &folder, const QString &catalog,
                                                    ms::IndexOptions options = {})
{
    options.catalogPath = catalog;
    options.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    if (const ms::Result<ms::IndexSummary> indexed = ms::MotionIndexer::index(folder, options);
        !indexed)
        return ms::Result<ms::MotionDatabase>::failure(indexed.error());
    return ms::MotionDatabase::open(folder, catalog);
}

namespace bench {

// The middle value (the upper one of an even count); 0 for none.
inline double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace bench

// Indexing the Bandai Namco data: cold index on one core and on all, the incremental run that
// finds nothing to do, and opening the indexed database. Prints a table.

#include "BenchData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>

#include <cstdio>
#include <unistd.h>

using namespace ms;

namespace {

// Drops the page cache where we may (root on Linux), so that "cold" includes the disk.
bool dropPageCache()
{
    QFile f(u"/proc/sys/vm/drop_caches"_qs);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    ::sync();
    return f.write("3\n") == 2;
}

void row(const char *what, const IndexSummary &s)
{
    std::printf("| %-40s | %5d | %5d | %7.2f | %7.1f | %6d | %5.2f |\n", what, s.files, s.read,
                s.seconds, s.seconds > 0 ? s.megabytes / s.seconds : 0.0, s.keyframes,
                s.keyframesPerMotion());
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString root = benchDataRoot(argc, argv);
    const QString folder = root + u"/bandai-namco"_qs;
    if (!QFileInfo(folder).isDir()) {
        std::fprintf(stderr, "bench_index: no %s (run ../shared/data/unpack.sh)\n",
                     qPrintable(folder));
        return 1;
    }
    QTemporaryDir dir;
    IndexOptions options;
    options.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    auto run = [&](const char *what, const QString &catalog, int threads) {
        options.catalogPath = dir.filePath(catalog);
        options.threads = threads;
        const Result<IndexSummary> s = MotionIndexer::index(folder, options);
        if (!s) {
            std::fprintf(stderr, "bench_index: %s\n", qPrintable(s.error()));
            std::exit(1);
        }
        row(what, *s);
        return *s;
    };
    const int cores = QThread::idealThreadCount();
    std::printf("Index benchmark: Bandai Namco datasets 1 and 2, %d cores\n\n", cores);
    std::printf("| %-40s | files |  read |       s |    MB/s | keyfr. | k/mot |\n", "run");
    std::printf("|%s|-------|-------|---------|---------|--------|-------|\n",
                std::string(42, '-').c_str());
    const bool dropped = dropPageCache();
    run(dropped ? "cold, page cache dropped, all cores" : "cold (page cache as found), all cores",
        u"a.sqlite"_qs, 0);
    run("cold catalog, warm files, 1 core", u"b.sqlite"_qs, 1);
    run("cold catalog, warm files, all cores", u"c.sqlite"_qs, 0);
    run("incremental, nothing changed", u"c.sqlite"_qs, 0);

    QElapsedTimer timer;
    timer.start();
    const Result<MotionDatabase> db = MotionDatabase::open(folder, dir.filePath(u"c.sqlite"_qs));
    const double openSeconds = timer.nsecsElapsed() * 1e-9;
    if (!db) {
        std::fprintf(stderr, "bench_index: %s\n", qPrintable(db.error()));
        return 1;
    }
    std::printf(
        "\nopen the indexed database: %.3f s (%d motions, %d keyframes, %.1f MB of features)\n",
        openSeconds, db->motionCount(), db->keyframeCount(),
        db->keyframeCount() * kFeatureCount * 4 / 1e6);
    std::printf("paper: 2227 motions, 18.6 keyframes per motion on average\n");
    return 0;
}

// Import speed on the real data: the native BVH reader against assimp's on the same files,
// one core and both cores, plus the ASF/AMC reader and the humanoid map. Prints a table.

#include "BenchData.h"
#include "analysis/MotionAnalysis.h"
#include "humanoid/HumanoidMap.h"
#include "io/AssimpImporter.h"
#include "io/BvhReader.h"
#include "io/MotionFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QThreadPool>
#include <QtConcurrent>

#include <atomic>
#include <cstdio>

using namespace ms;

namespace {

struct Row
{
    const char *what;
    int files = 0;
    double megabytes = 0;
    double seconds = 0;
    int failures = 0;
};

QStringList find(const QString &root, const QString &pattern)
{
    QStringList files;
    QDirIterator it(root, {pattern}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        files << it.next();
    files.sort();
    return files;
}

double megabytes(const QStringList &files)
{
    qint64 bytes = 0;
    for (const QString &f : files)
        bytes += QFileInfo(f).size();
    return bytes / 1e6;
}

template <typename Load>
Row measure(const char *what, const QStringList &files, int threads, Load load)
{
    Row row{what, int(files.size()), megabytes(files)};
    std::atomic<int> failures = 0;
    QThreadPool pool;
    pool.setMaxThreadCount(threads);
    QElapsedTimer timer;
    timer.start();
    QtConcurrent::blockingMap(&pool, files, [&](const QString &path) {
        if (!load(path))
            ++failures;
    });
    row.seconds = timer.nsecsElapsed() * 1e-9;
    row.failures = failures;
    return row;
}

void print(const Row &row, double baseline = 0)
{
    std::printf("| %-44s | %5d | %7.1f | %7.2f | %7.1f | %8s | %3d |\n", row.what, row.files,
                row.megabytes, row.seconds, row.megabytes / row.seconds,
                baseline > 0 ? qPrintable(QString::number(baseline / row.seconds, 'f', 1) + u'x')
                             : "",
                row.failures);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QString root = benchDataRoot(argc, argv);
    const QStringList bandai = find(root + u"/bandai-namco"_qs, u"*.bvh"_qs);
    const QStringList amc = find(root + u"/cmu-asfamc"_qs, u"*.amc"_qs);
    if (bandai.isEmpty()) {
        std::fprintf(
            stderr,
            "bench_import: no Bandai Namco BVH files under %s (run ../shared/data/unpack.sh)\n",
            qPrintable(root));
        return 1;
    }
    const int cores = QThread::idealThreadCount();
    std::printf("Import benchmark: %lld Bandai Namco BVH files, %lld CMU AMC files, %d cores\n\n",
                qlonglong(bandai.size()), qlonglong(amc.size()), cores);
    std::printf("| %-44s | %5s | %7s | %7s | %7s | %8s | %3s |\n", "reader", "files", "MB", "s",
                "MB/s", "vs assimp", "err");
    std::printf("|%s|-------|---------|---------|---------|----------|-----|\n",
                std::string(46, '-').c_str());

    auto native = [](const QString &p) { return BvhReader::readFile(p).ok(); };
    auto viaAssimp = [](const QString &p) { return AssimpImporter::readFile(p).ok(); };
    auto nativeAndMap = [](const QString &p) {
        const Result<Motion> m = BvhReader::readFile(p);
        return m.ok() && HumanoidMap::detect(*m).ok();
    };
    // Warm the page cache so that every reader sees the same (memory) speed.
    measure("warm-up", bandai, cores, native);
    const Row assimp1 = measure("assimp BVH, 1 core", bandai, 1, viaAssimp);
    print(assimp1);
    const Row native1 = measure("native BVH, 1 core", bandai, 1, native);
    print(native1, assimp1.seconds);
    const Row nativeN = measure("native BVH, all cores", bandai, cores, native);
    print(nativeN, assimp1.seconds);
    const Row mapped = measure("native BVH + humanoid map, all cores", bandai, cores, nativeAndMap);
    print(mapped, assimp1.seconds);
    auto analyzed = [](const QString &p) {
        const Result<Motion> m = BvhReader::readFile(p);
        return m.ok() && analyzeMotion(*m).ok();
    };
    print(measure("native BVH + keyframes + features, 1 core", bandai, 1, analyzed),
          assimp1.seconds);
    print(measure("native BVH + keyframes + features, all cores", bandai, cores, analyzed),
          assimp1.seconds);
    if (!amc.isEmpty()) {
        const Row asf = measure("native ASF/AMC (CMU 01-03), 1 core", amc, 1,
                                [](const QString &p) { return MotionFile::loadFirst(p).ok(); });
        print(asf);
    }
    return 0;
}

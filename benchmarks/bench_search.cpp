// Search latency: 1-, 3- and 6-keyframe queries over the Bandai Namco database and over a
// synthetic database of 1,000,000 keyframes, on one core and on all; beside each, the time to
// stream the feature matrix once from memory (the lower bound of any exhaustive search).

#include "BenchData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "database/SyntheticDatabase.h"
#include "search/SearchEngine.h"

#include <Eigen/Core>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QThread>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <thread>

using namespace ms;

namespace {

// The time to read every feature once, summing them so that the compiler cannot skip it.
double streamSeconds(const MotionDatabase &db, int threads)
{
    const size_t n = size_t(db.keyframeCount()) * kFeatureCount;
    std::vector<double> partial(threads);
    QElapsedTimer timer;
    double best = 1e300;
    for (int repeat = 0; repeat < 5; ++repeat) {
        timer.start();
        std::vector<std::thread> workers;
        for (int t = 0; t < threads; ++t)
            workers.emplace_back([&, t] {
                const float *f = db.features() + n * t / threads;
                const float *end = db.features() + n * (t + 1) / threads;
                // Eigen's sum is vectorised, so this runs at memory speed, not adder latency.
                partial[t] = double(Eigen::Map<const Eigen::ArrayXf>(f, end - f).sum());
            });
        for (std::thread &w : workers)
            w.join();
        best = std::min(best, timer.nsecsElapsed() * 1e-9);
    }
    volatile double sink = std::accumulate(partial.begin(), partial.end(), 0.0);
    (void)sink;
    return best;
}

Query randomQuery(const MotionDatabase &db, int keyframes, QRandomGenerator &rng)
{
    // Poses of a random motion's keyframes, de-normalised back to raw features.
    const DatabaseMotion &m = db.motion(int(rng.bounded(db.motionCount())));
    Query q;
    for (int k = 0; k < keyframes; ++k) {
        const int row = m.firstKeyframe + int(rng.bounded(int(m.keyframes.size())));
        FeatureVector raw;
        for (int f = 0; f < kFeatureCount; ++f)
            raw[f] =
                db.normalizer().low(f) +
                db.keyframeFeatures(row)[f] * (db.normalizer().high(f) - db.normalizer().low(f));
        q.keyframes.push_back({0.5 * k, {raw}, {}});
    }
    return q;
}

void measure(const char *name, const MotionDatabase &db, int threads, double stream)
{
    QRandomGenerator rng(1);
    for (int keyframes : {1, 3, 6}) {
        std::vector<double> ms;
        SearchOptions options;
        options.threads = threads;
        for (int repeat = 0; repeat < 21; ++repeat) {
            const Query q = randomQuery(db, keyframes, rng);
            QElapsedTimer timer;
            timer.start();
            SearchEngine::search(db, q, options);
            ms.push_back(timer.nsecsElapsed() * 1e-6);
        }
        std::sort(ms.begin(), ms.end());
        const double median = ms[ms.size() / 2], p90 = ms[ms.size() * 9 / 10];
        std::printf("| %-22s | %8d | %5d | %2d | %9.2f | %9.2f | %9.3f | %6.1fx |\n", name,
                    db.keyframeCount(), threads, keyframes, median, p90, stream * 1e3,
                    median / (stream * 1e3));
    }
}

// The distance kernels alone over the whole matrix, one core: what the search costs before
// any matching, and what the AVX2 kernel gains over the portable one.
void measureKernels(const MotionDatabase &db, double stream)
{
    QRandomGenerator rng(3);
    const Query q = randomQuery(db, 3, rng);
    std::vector<float> out(size_t(3) * db.keyframeCount());
    for (FeatureDistance::Kernel kernel :
         {FeatureDistance::Kernel::Portable, FeatureDistance::Kernel::Avx2}) {
        const Matcher matcher(q, db.normalizer(), {}, kernel);
        if (matcher.kernel() != kernel)
            continue;
        double best = 1e300;
        Matcher::Scratch scratch;
        for (int repeat = 0; repeat < 5; ++repeat) {
            QElapsedTimer timer;
            timer.start();
            // In runs of 512 rows, as the search computes them (the run stays in cache).
            for (int row = 0; row < db.keyframeCount(); row += 512) {
                const int rows = std::min(512, db.keyframeCount() - row);
                matcher.distances(db.keyframeFeatures(row), rows, out.data() + size_t(3) * row,
                                  size_t(rows), scratch);
            }
            best = std::min(best, timer.nsecsElapsed() * 1e-6);
        }
        std::printf("| %-22s | %8d | %5d | %2d | %9.2f | %9s | %9.3f | %6.1fx |\n",
                    (std::string("distances, ") + FeatureDistance::kernelName(kernel)).c_str(),
                    db.keyframeCount(), 1, 3, best, "", stream * 1e3, best / (stream * 1e3));
    }
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const int cores = QThread::idealThreadCount();
    std::printf("Search latency, %d cores; stream = reading the feature matrix once\n\n", cores);
    std::printf("| %-22s | %8s | %5s | %2s | %9s | %9s | %9s | %7s |\n", "database", "keyfr.",
                "cores", "q", "median ms", "p90 ms", "stream ms", "ratio");
    std::printf("|------------------------|----------|-------|----|-----------|-----------|--------"
                "---|---------|\n");

    const QString folder = benchDataRoot(argc, argv) + u"/bandai-namco"_qs;
    QTemporaryDir dir;
    IndexOptions index;
    index.catalogPath = dir.filePath(u"catalog.sqlite"_qs);
    if (MotionIndexer::index(folder, index)) {
        const Result<MotionDatabase> bandai = MotionDatabase::open(folder, index.catalogPath);
        if (bandai && bandai->motionCount() > 0) {
            measure("Bandai Namco", *bandai, 1, streamSeconds(*bandai, 1));
            measure("Bandai Namco", *bandai, cores, streamSeconds(*bandai, cores));
        }
    }
    const MotionDatabase big = syntheticDatabase(1'000'000);
    measureKernels(big, streamSeconds(big, 1));
    measure("synthetic", big, 1, streamSeconds(big, 1));
    measure("synthetic", big, cores, streamSeconds(big, cores));
    std::printf("\npaper: 2227 motions x 18.6 keyframes (41,422), 3 query keyframes: about 2000 ms "
                "(Athlon 64 X2 3800+)\n");
    return 0;
}

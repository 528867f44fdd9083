// Load: a thousand searches over a million keyframes with random queries, some cancelled from
// another thread mid-search and some superseded in a LiveSearch, must all end (results sorted,
// or nothing when cancelled) with no growth in memory once warm. Leaks are what the sanitizer
// build of this test (LeakSanitizer) reports at exit.

#include "database/SyntheticDatabase.h"
#include "search/LiveSearch.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTest>

#include <thread>
#include <unistd.h>

using namespace ms;

namespace {

// Resident memory in MB, or -1 where /proc is not there.
double residentMegabytes()
{
    QFile statm(u"/proc/self/statm"_qs);
    if (!statm.open(QIODevice::ReadOnly))
        return -1;
    const QList<QByteArray> fields = statm.readAll().split(' ');
    return fields.size() > 1 ? fields[1].toDouble() * double(sysconf(_SC_PAGESIZE)) / 1e6 : -1;
}

Query randomQuery(QRandomGenerator &rng)
{
    Query q;
    const int keyframes = 1 + int(rng.bounded(6));
    for (int k = 0; k < keyframes; ++k) {
        q.keyframes.push_back({0.3 * k + rng.generateDouble() * 0.4, {}, {}});
        for (int h = int(rng.bounded(3)); h >= 0; --h) {
            FeatureVector f;
            for (float &v : f)
                v = float(rng.generateDouble());
            q.keyframes.back().hypotheses.push_back(f);
        }
    }
    return q;
}

bool sorted(const std::vector<SearchResult> &r)
{
    for (size_t i = 1; i < r.size(); ++i)
        if (r[i].cost < r[i - 1].cost)
            return false;
    return true;
}

} // namespace

class TestSearchLoad : public QObject
{
    Q_OBJECT
private slots:
    void thousandSearchesWithCancellations();
};

void TestSearchLoad::thousandSearchesWithCancellations()
{
    const auto db = std::make_shared<const MotionDatabase>(syntheticDatabase(1'000'000));
    QRandomGenerator rng(42);
    double warm = -1;
    int completed = 0, canceled = 0;
    // Half of them straight through the engine, a sixth of those cancelled from within and
    // another sixth from another thread.
    for (int i = 0; i < 500; ++i) {
        if (i == 100)
            warm = residentMegabytes();
        const Query q = randomQuery(rng);
        SearchOptions options;
        options.top = 1 + int(rng.bounded(50));
        options.spansPerMotion = 1 + int(rng.bounded(2));
        std::atomic<bool> stop{false};
        std::thread canceller;
        std::atomic<int> scored{0};
        if (i % 6 == 0) {
            // Cancelled for certain, from inside the search, after a random number of motions.
            const int after = 1 + int(rng.bounded(50000));
            options.accept = [&scored, &stop, after](const DatabaseMotion &) {
                if (++scored == after)
                    stop = true;
                return true;
            };
        } else if (i % 3 == 0) {
            // Cancelled from another thread at a random moment, perhaps after it ended.
            const int delay = int(rng.bounded(8000));
            canceller = std::thread([&stop, delay] {
                std::this_thread::sleep_for(std::chrono::microseconds(delay));
                stop = true;
            });
        }
        const std::vector<SearchResult> r = SearchEngine::search(*db, q, options, &stop);
        if (canceller.joinable())
            canceller.join();
        QVERIFY(sorted(r));
        QVERIFY(int(r.size()) <= options.top);
        if (r.empty()) {
            QVERIFY(stop.load());
            ++canceled;
        } else {
            ++completed;
        }
    }
    // The other half as the window submits them: bursts where each query supersedes the one
    // before, only the newest delivered.
    LiveSearch live;
    live.setDatabase(db);
    // What was delivered, and whether it was still the newest query when it arrived.
    std::vector<std::pair<int, bool>> delivered;
    bool allSorted = true;
    connect(&live, &LiveSearch::finished, this,
            [&](int ticket, const std::vector<SearchResult> &results) {
                delivered.emplace_back(ticket, ticket == live.latestTicket());
                allSorted = allSorted && sorted(results);
            });
    for (int burst = 0; burst < 100; ++burst) {
        int ticket = 0;
        for (int k = 0; k < 5; ++k) {
            ticket = live.submit(randomQuery(rng));
            if (rng.bounded(2))
                QTest::qWait(int(rng.bounded(3)));
        }
        QTRY_VERIFY_WITH_TIMEOUT(!delivered.empty() && delivered.back().first == ticket, 60000);
    }
    for (size_t i = 0; i < delivered.size(); ++i) {
        QVERIFY2(delivered[i].second, "an older query's results arrived after a newer query");
        QVERIFY(i == 0 || delivered[i].first > delivered[i - 1].first);
    }
    QVERIFY(allSorted);
    const double end = residentMegabytes();
    qInfo("%d searches completed, %d cancelled mid-search, 500 live in 100 bursts; resident "
          "memory %.1f MB after 100 searches, %.1f MB at the end",
          completed, canceled, warm, end);
    QVERIFY(completed >= 333 && canceled >= 84); // every sixth is cancelled for certain
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed memory in quarantine (256 MB by default): resident memory
    // says nothing there, LeakSanitizer at exit does.
    Q_UNUSED(end);
#else
    if (warm > 0)
        QVERIFY2(end - warm < 16, qPrintable(QStringLiteral("grew by %1 MB").arg(end - warm)));
#endif
}

QTEST_GUILESS_MAIN(TestSearchLoad)
#include "test_searchload.moc"

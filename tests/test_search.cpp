// The search engine and live search over a real index: the source clip ranks first, excluded
// paths stay out, threads do not change the answer, a newer query cancels an older one.

#include "TestData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "io/BvhWriter.h"
#include "io/MotionFile.h"
#include "search/LiveSearch.h"
#include "search/SearchEngine.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QRandomGenerator>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;

class TestSearch : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void sourceRanksFirst();
    void excludedPathsStayOut();
    void threadsDoNotChangeTheAnswer();
    void canceledSearchReturnsNothing();
    void rescoringReordersTheBest();
    void newerQueryCancelsOlder();
    void cliSearchJson();
    void prunedSearchEqualsExhaustive_data();
    void prunedSearchEqualsExhaustive();
    void furtherSpansOfALongTake();

private:
    Query exampleQuery() const;
    QTemporaryDir m_dir;
    QString m_folder, m_source;
    std::shared_ptr<MotionDatabase> m_db;
};

void TestSearch::initTestCase()
{
    m_folder = m_dir.filePath(u"library"_qs);
    QVERIFY(QDir().mkpath(m_folder));
    const QStringList bandai = test::bandaiFiles();
    if (!bandai.isEmpty()) {
        for (int i = 0; i < bandai.size(); i += 25)
            QVERIFY(QFile::copy(bandai[i], m_folder + u'/' + QFileInfo(bandai[i]).fileName()));
    } else {
        for (int i = 0; i < 6; ++i)
            QVERIFY(BvhWriter::writeFile(test::syntheticWalk(60 + 20 * i, 30),
                                         m_folder + QStringLiteral("/walk_%1.bvh").arg(i))
                        .ok());
    }
    m_source = MotionIndexer::motionFiles(m_folder).at(3);
    const Result<IndexSummary> s = MotionIndexer::index(m_folder, {});
    QVERIFY2(s.ok(), qPrintable(s.error()));
    Result<MotionDatabase> db = MotionDatabase::open(m_folder);
    QVERIFY(db.ok());
    m_db = std::make_shared<MotionDatabase>(std::move(*db));
}

namespace {

// Motions of 0 to 40 keyframes: random poses, and every second one a noisy performance of the
// query's poses, so that the top of the list is contested and every bound
// of the search (nearest keyframe, timeless DP, shared K-th cost) prunes somewhere.
MotionDatabase contestedDatabase(const Query &q, QRandomGenerator &rng)
{
    std::vector<DatabaseMotion> motions;
    std::vector<float> features;
    for (int i = 0; i < 3000; ++i) {
        DatabaseMotion m;
        m.path = QStringLiteral("m%1.bvh").arg(i);
        m.fps = i % 3 ? 30 : 120;
        const int n = int(rng.bounded(41));
        // Every fourth is timed as the sketch, so that its cost is its bounds' and the top K
        // is decided by the distances alone: any bound above the true cost shows.
        const bool timedAsSketch = i % 4 == 0;
        int frame = 0;
        for (int k = 0; k < n; ++k) {
            m.keyframes.push_back(frame);
            const int next = (k + 1) % int(q.keyframes.size());
            frame += timedAsSketch && next > 0
                         ? int(std::lround((q.keyframes[next].time - q.keyframes[next - 1].time) *
                                           m.fps))
                         : 1 + int(rng.bounded(int(m.fps)));
            FeatureVector f;
            const FeatureVector &near = q.keyframes[k % q.keyframes.size()].hypotheses.front();
            for (int c = 0; c < kFeatureCount; ++c)
                f[c] = i % 2 == 0 ? near[c] + float(rng.generateDouble() * 0.2 - 0.1)
                                  : float(rng.generateDouble() * 1.2 - 0.1);
            features.insert(features.end(), f.begin(), f.end());
        }
        m.frames = frame;
        motions.push_back(std::move(m));
    }
    return MotionDatabase::fromMemory(std::move(motions), std::move(features), FeatureNormalizer());
}

} // namespace

void TestSearch::prunedSearchEqualsExhaustive_data()
{
    QTest::addColumn<int>("keyframes");
    QTest::addColumn<int>("hypotheses");
    QTest::addColumn<int>("kernel");
    QTest::addColumn<bool>("cheapSkips"); // skips priced near the distances, passing costs
    for (int kernel : {0, 1})
        for (int keyframes : {1, 3, 6})
            for (int hypotheses : {1, 3})
                for (bool cheapSkips : {false, true})
                    QTest::addRow("%d keyframes, %d hypotheses, %s%s", keyframes, hypotheses,
                                  FeatureDistance::kernelName(FeatureDistance::Kernel(kernel)),
                                  cheapSkips ? ", cheap skips" : "")
                        << keyframes << hypotheses << kernel << cheapSkips;
}

void TestSearch::prunedSearchEqualsExhaustive()
{
    // The search prunes most motions on lower bounds; its top K must be exactly what matching
    // every motion in full and sorting gives.
    QFETCH(int, keyframes);
    QFETCH(int, hypotheses);
    QFETCH(int, kernel);
    QFETCH(bool, cheapSkips);
    if (FeatureDistance::Kernel(kernel) != FeatureDistance::Kernel::Portable &&
        FeatureDistance::bestKernel() != FeatureDistance::Kernel(kernel))
        QSKIP("this CPU lacks the kernel's instruction set");
    QRandomGenerator rng(quint32(100 * keyframes + hypotheses));
    Query q;
    for (int k = 0; k < keyframes; ++k) {
        q.keyframes.push_back({0.4 * k + rng.generateDouble() * 0.3, {}, {}});
        for (int h = 0; h < hypotheses; ++h) {
            FeatureVector f;
            for (float &v : f)
                v = float(rng.generateDouble());
            q.keyframes.back().hypotheses.push_back(f);
        }
    }
    const MotionDatabase db = contestedDatabase(q, rng);
    SearchOptions options;
    options.top = 25;
    options.kernel = FeatureDistance::Kernel(kernel);
    options.exclude = {u"m5.bvh"_qs};
    if (cheapSkips) {
        options.costs.skipQuery = 0.3;
        options.costs.skipKeyframe = 0.05;
    }
    const std::vector<SearchResult> found = SearchEngine::search(db, q, options);

    const Matcher matcher(q, db.normalizer(), options.costs, options.kernel);
    std::vector<std::pair<double, int>> all;
    for (int i = 0; i < db.motionCount(); ++i) {
        const DatabaseMotion &m = db.motion(i);
        if (m.path == u"m5.bvh")
            continue;
        const Match match = matcher.match(db.keyframeFeatures(m.firstKeyframe), m.keyframes.data(),
                                          int(m.keyframes.size()), m.fps);
        all.emplace_back(match.cost, i);
    }
    std::sort(all.begin(), all.end());
    QCOMPARE(int(found.size()), options.top);
    for (int r = 0; r < options.top; ++r) {
        QVERIFY2(found[r].motion == all[r].second && std::abs(found[r].cost - all[r].first) < 1e-6,
                 qPrintable(QStringLiteral("rank %1: motion %2 (%3) instead of %4 (%5)")
                                .arg(r + 1)
                                .arg(found[r].motion)
                                .arg(found[r].cost)
                                .arg(all[r].second)
                                .arg(all[r].first)));
        const DatabaseMotion &m = db.motion(found[r].motion);
        const Match match = matcher.match(db.keyframeFeatures(m.firstKeyframe), m.keyframes.data(),
                                          int(m.keyframes.size()), m.fps);
        QCOMPARE(found[r].startFrame, m.keyframes[match.first]);
        QCOMPARE(found[r].endFrame, m.keyframes[match.last]);
    }
    // The planted performances are what it finds.
    QCOMPARE(found.front().motion % 2, 0);
}

void TestSearch::furtherSpansOfALongTake()
{
    // A long take performs the query twice (keyframes 10-12 and 30-32, among random poses);
    // with two spans per motion both places are results of their own, cheapest first.
    QRandomGenerator rng(5);
    auto randomPose = [&] {
        FeatureVector f;
        for (float &v : f)
            v = float(rng.generateDouble());
        return f;
    };
    Query q;
    for (int k = 0; k < 3; ++k)
        q.keyframes.push_back({0.5 * k, {randomPose()}, {}});
    std::vector<DatabaseMotion> motions;
    std::vector<float> features;
    for (int i = 0; i < 20; ++i) {
        DatabaseMotion m;
        m.path = QStringLiteral("take%1.bvh").arg(i);
        m.fps = 30;
        for (int k = 0; k < 40; ++k) {
            m.keyframes.push_back(15 * k);
            const bool performed = i == 7 && ((k >= 10 && k < 13) || (k >= 30 && k < 33));
            FeatureVector f = performed ? q.keyframes[k % 10].hypotheses.front() : randomPose();
            if (performed && k >= 30)
                f[0] += 0.05f; // the second performance is a little less exact
            features.insert(features.end(), f.begin(), f.end());
        }
        m.frames = 15 * 40;
        motions.push_back(std::move(m));
    }
    const MotionDatabase db =
        MotionDatabase::fromMemory(std::move(motions), std::move(features), FeatureNormalizer());
    SearchOptions options;
    options.top = 5;
    const std::vector<SearchResult> one = SearchEngine::search(db, q, options);
    QCOMPARE(one.front().motion, 7);
    QCOMPARE(one.front().startFrame, 150);
    QCOMPARE(one.front().endFrame, 180);
    QVERIFY(std::count_if(one.begin(), one.end(),
                          [](const SearchResult &r) { return r.motion == 7; }) == 1);
    options.spansPerMotion = 3;
    const std::vector<SearchResult> spans = SearchEngine::search(db, q, options);
    QCOMPARE(spans[0].motion, 7);
    QCOMPARE(spans[0].startFrame, 150);
    QCOMPARE(spans[1].motion, 7);
    QCOMPARE(spans[1].startFrame, 450);
    QCOMPARE(spans[1].endFrame, 480);
    QVERIFY(spans[1].cost > spans[0].cost);
    // Spans of one motion never overlap.
    for (const SearchResult &a : spans)
        for (const SearchResult &b : spans)
            if (&a != &b && a.motion == b.motion)
                QVERIFY(a.endFrame < b.startFrame || b.endFrame < a.startFrame);
}

Query TestSearch::exampleQuery() const
{
    const DatabaseMotion &m = m_db->motion(m_db->indexOf(m_source));
    const Result<Motion> motion = MotionFile::loadFirst(m_folder + u'/' + m_source);
    const int n = int(m.keyframes.size());
    const Result<Query> q = Query::fromMotion(
        *motion, {m.keyframes[n / 5], m.keyframes[n / 2], m.keyframes[std::min(n - 1, 4 * n / 5)]});
    return *q;
}

void TestSearch::sourceRanksFirst()
{
    SearchOptions options;
    options.top = 5;
    const std::vector<SearchResult> r = SearchEngine::search(*m_db, exampleQuery(), options);
    QCOMPARE(int(r.size()), std::min(5, m_db->motionCount()));
    QCOMPARE(m_db->motion(r.front().motion).path, m_source);
    QCOMPARE(int(r.front().matches.size()), 3);
    const DatabaseMotion &m = m_db->motion(r.front().motion);
    const int n = int(m.keyframes.size());
    // Same poses, same timing: all it pays is the keyframes passed over between the matches.
    const double passedOver = (std::min(n - 1, 4 * n / 5) - n / 5 - 2) * MatchCosts().skipKeyframe;
    QVERIFY2(std::abs(r.front().cost - passedOver) < 1e-3,
             qPrintable(QString::number(r.front().cost)));
    QCOMPARE(r.front().startFrame, m.keyframes[n / 5]);
    QCOMPARE(r.front().endFrame, m.keyframes[std::min(n - 1, 4 * n / 5)]);
    for (size_t i = 1; i < r.size(); ++i)
        QVERIFY(r[i - 1].cost <= r[i].cost);
}

void TestSearch::excludedPathsStayOut()
{
    SearchOptions options;
    options.exclude = {m_source};
    options.top = m_db->motionCount();
    const std::vector<SearchResult> r = SearchEngine::search(*m_db, exampleQuery(), options);
    QCOMPARE(int(r.size()), m_db->motionCount() - 1);
    for (const SearchResult &x : r)
        QVERIFY(m_db->motion(x.motion).path != m_source);
}

void TestSearch::threadsDoNotChangeTheAnswer()
{
    SearchOptions one, all;
    one.threads = 1;
    one.top = all.top = 20;
    const std::vector<SearchResult> a = SearchEngine::search(*m_db, exampleQuery(), one);
    const std::vector<SearchResult> b = SearchEngine::search(*m_db, exampleQuery(), all);
    QCOMPARE(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].motion, b[i].motion);
        QCOMPARE(a[i].cost, b[i].cost);
    }
}

// Query::rescore sees the best kRescoreDepth before the top are taken: what it demotes leaves
// the top, what was just below moves up, and the costs returned are the rescored ones.
void TestSearch::rescoringReordersTheBest()
{
    SearchOptions options;
    options.top = 3;
    const std::vector<SearchResult> plain = SearchEngine::search(*m_db, exampleQuery(), options);
    QCOMPARE(int(plain.size()), 3);
    options.top = 4;
    const std::vector<SearchResult> four = SearchEngine::search(*m_db, exampleQuery(), options);
    Query q = exampleQuery();
    int seen = 0;
    q.rescore = [&](const MotionDatabase &db, std::vector<SearchResult> &results) {
        QCOMPARE(&db, m_db.get());
        seen = int(results.size());
        for (SearchResult &r : results)
            if (r.motion == plain.front().motion)
                r.cost += 1000;
    };
    options.top = 3;
    const std::vector<SearchResult> rescored = SearchEngine::search(*m_db, q, options);
    QCOMPARE(seen, std::min(Query::kRescoreDepth, m_db->motionCount()));
    QCOMPARE(int(rescored.size()), 3);
    QCOMPARE(rescored[0].motion, plain[1].motion);
    QCOMPARE(rescored[1].motion, plain[2].motion);
    QCOMPARE(rescored[2].motion, four[3].motion);
    QCOMPARE(rescored[0].cost, plain[1].cost);
    for (const SearchResult &r : rescored)
        QVERIFY(r.motion != plain.front().motion);
}

void TestSearch::canceledSearchReturnsNothing()
{
    const std::atomic<bool> canceled = true;
    QVERIFY(SearchEngine::search(*m_db, exampleQuery(), {}, &canceled).empty());
}

void TestSearch::newerQueryCancelsOlder()
{
    LiveSearch live;
    live.setDatabase(m_db);
    QSignalSpy spy(&live, &LiveSearch::finished);
    const int first = live.submit(exampleQuery());
    const int second = live.submit(exampleQuery());
    QVERIFY(second > first);
    QTRY_VERIFY_WITH_TIMEOUT(!live.isRunning() && spy.count() >= 1, 10000);
    QTest::qWait(50);
    QCOMPARE(spy.count(), 1); // the older query's results never arrive
    QCOMPARE(spy.first().at(0).toInt(), second);
    const auto results = spy.first().at(1).value<std::vector<SearchResult>>();
    QVERIFY(!results.empty());
    QCOMPARE(m_db->motion(results.front().motion).path, m_source);
}

void TestSearch::cliSearchJson()
{
    const DatabaseMotion &m = m_db->motion(m_db->indexOf(m_source));
    const QString frames =
        QStringLiteral("%1,%2").arg(m.keyframes[1]).arg(m.keyframes[m.keyframes.size() - 2]);
    QProcess cli;
    cli.start(QStringLiteral(MOTIONSKETCH_CLI_PATH),
              {u"search"_qs, u"--db"_qs, m_folder, u"--example"_qs, m_folder + u'/' + m_source,
               u"--frames"_qs, frames, u"--top"_qs, u"3"_qs, u"--exclude"_qs, m_source,
               u"--json"_qs});
    QVERIFY(cli.waitForFinished(60000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    const QJsonObject o = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
    QVERIFY(o[u"elapsed_ms"_qs].toDouble() >= 0);
    const QJsonObject segment = o[u"segments"_qs].toArray().first().toObject();
    QCOMPARE(segment[u"keyframes"_qs].toArray().size(), 2);
    const QJsonArray results = segment[u"results"_qs].toArray();
    QCOMPARE(results.size(), std::min(3, m_db->motionCount() - 1));
    const QJsonObject best = results.first().toObject();
    QCOMPARE(best[u"rank"_qs].toInt(), 1);
    QVERIFY(best[u"path"_qs].toString() != m_source);
    QVERIFY(best[u"end_frame"_qs].toInt() >= best[u"start_frame"_qs].toInt());
    QVERIFY(best[u"fps"_qs].toDouble() > 0);
    QCOMPARE(best[u"matches"_qs].toArray().size(), 2);
    // Two segments, two ranked lists.
    const QString two = frames + u'/' + QString::number(m.keyframes[0]);
    cli.start(QStringLiteral(MOTIONSKETCH_CLI_PATH),
              {u"search"_qs, u"--db"_qs, m_folder, u"--example"_qs, m_folder + u'/' + m_source,
               u"--frames"_qs, two, u"--json"_qs});
    QVERIFY(cli.waitForFinished(60000));
    const QJsonArray segments =
        QJsonDocument::fromJson(cli.readAllStandardOutput()).object()[u"segments"_qs].toArray();
    QCOMPARE(segments.size(), 2);
    QCOMPARE(segments[1].toObject()[u"keyframes"_qs].toArray().size(), 1);
    QVERIFY(!segments[1].toObject()[u"results"_qs].toArray().isEmpty());
    // A bad frame is a user error with one line.
    cli.start(QStringLiteral(MOTIONSKETCH_CLI_PATH),
              {u"search"_qs, u"--db"_qs, m_folder, u"--example"_qs, m_folder + u'/' + m_source,
               u"--frames"_qs, u"99999"_qs});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 1);
    QVERIFY(cli.readAllStandardError().contains("outside"));
}

QTEST_GUILESS_MAIN(TestSearch)
#include "test_search.moc"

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
    void cancelledSearchReturnsNothing();
    void newerQueryCancelsOlder();
    void cliSearchJson();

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

void TestSearch::cancelledSearchReturnsNothing()
{
    const std::atomic<bool> cancelled = true;
    QVERIFY(SearchEngine::search(*m_db, exampleQuery(), {}, &cancelled).empty());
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

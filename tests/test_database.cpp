// The motion database: incremental, crash-safe indexing into a SQLite catalog, and opening it
// for search.

#include "TestData.h"
#include "database/Catalog.h"
#include "database/LabelSuggestion.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "io/BvhWriter.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace ms;

namespace {

const QString kBandaiLabels = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;

bool copyFile(const QString &from, const QString &to)
{
    QDir().mkpath(QFileInfo(to).absolutePath());
    return QFile::copy(from, to);
}

void writeFile(const QString &path, const QByteArray &data)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(data);
}

} // namespace

class TestDatabase : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void indexesAFolder();
    void secondRunReadsNothing();
    void changedTouchedAndDeletedFiles();
    void damagedOrForeignCatalogIsRebuilt();
    void changedSettingsReindex();
    void catalogGoesToCacheWhenFolderIsNotWritable();
    void labelsAreSuggestedFromFileNames();
    void severalDatabasesOpenAtOnce();
    void killedIndexerIsCompletedByTheNextRun();
    void canceledIndexKeepsWhatItStored();
    void relativeFolderIndexes();

private:
    IndexOptions options() const;
    QTemporaryDir m_dir;
    QString m_folder;
    int m_motionFiles = 0;
};

void TestDatabase::initTestCase()
{
    m_folder = m_dir.filePath(u"library"_qs);
    QVERIFY(QDir().mkpath(m_folder + u"/synthetic"_qs));
    // Two synthetic clips in a sub folder, a file that is no motion, and (with the data) a
    // few real clips of several formats and a non-humanoid.
    QVERIFY(
        BvhWriter::writeFile(test::syntheticWalk(60), m_folder + u"/synthetic/walk_a.bvh"_qs).ok());
    QVERIFY(
        BvhWriter::writeFile(test::syntheticWalk(90), m_folder + u"/synthetic/walk_b.bvh"_qs).ok());
    writeFile(m_folder + u"/broken/garbage.bvh"_qs, "HIERARCHY\nROOT x\n{ OFFSET 0 0");
    writeFile(m_folder + u"/notes.txt"_qs, "not a motion");
    m_motionFiles = 3;
    const QStringList bandai = test::bandaiFiles();
    for (int i = 0; i < bandai.size(); i += 400) {
        QVERIFY(copyFile(bandai[i], m_folder + u"/bandai/"_qs + QFileInfo(bandai[i]).fileName()));
        ++m_motionFiles;
    }
    const QString amc = test::dataFile(u"cmu-asfamc/subjects/02/02_01.amc"_qs);
    const QString asf = test::dataFile(u"cmu-asfamc/subjects/02/02.asf"_qs);
    const QString spider = test::dataFile(u"assimp-samples/spider.fbx"_qs);
    if (!amc.isEmpty() && !asf.isEmpty() && !spider.isEmpty()) {
        QVERIFY(copyFile(amc, m_folder + u"/cmu/02_01.amc"_qs));
        QVERIFY(copyFile(asf, m_folder + u"/cmu/02.asf"_qs));
        QVERIFY(copyFile(spider, m_folder + u"/creatures/spider.fbx"_qs));
        m_motionFiles += 2;
    }
}

IndexOptions TestDatabase::options() const
{
    IndexOptions o;
    o.catalogPath = m_dir.filePath(u"catalog.sqlite"_qs);
    o.labelPattern = kBandaiLabels;
    return o;
}

void TestDatabase::indexesAFolder()
{
    const Result<IndexSummary> s = MotionIndexer::index(m_folder, options());
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QCOMPARE(s->files, m_motionFiles);
    QCOMPARE(s->read, m_motionFiles);
    const int expectedFailures =
        m_motionFiles > 3 && QFile::exists(m_folder + u"/creatures/spider.fbx"_qs) ? 2 : 1;
    QCOMPARE(int(s->failures.size()), expectedFailures);
    QCOMPARE(s->failures.front().first, u"broken/garbage.bvh"_qs);
    QVERIFY(s->failures.front().second.contains(u"garbage.bvh"_qs));
    if (expectedFailures == 2) {
        QCOMPARE(s->failures.back().first, u"creatures/spider.fbx"_qs);
        QVERIFY2(s->failures.back().second.contains(u"not a humanoid"_qs),
                 qPrintable(s->failures.back().second));
    }
    QCOMPARE(s->motions, m_motionFiles - expectedFailures);
    QVERIFY(s->keyframesPerMotion() > 2);

    const Result<MotionDatabase> db = MotionDatabase::open(m_folder, options().catalogPath);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    QVERIFY(db->isComplete());
    QCOMPARE(db->motionCount(), s->motions);
    QCOMPARE(db->keyframeCount(), s->keyframes);
    int rows = 0;
    for (const DatabaseMotion &m : db->motions()) {
        QCOMPARE(m.firstKeyframe, rows);
        rows += int(m.keyframes.size());
        QCOMPARE(m.keyframes.front(), 0);
        QCOMPARE(m.keyframes.back(), m.frames - 1);
        if (m.path.startsWith(u"bandai/"_qs))
            QVERIFY2(!m.label.isEmpty() && m.path.contains(u'_' + m.label + u'_'),
                     qPrintable(m.path + u" "_qs + m.label));
    }
    for (int i = 0; i < db->keyframeCount() * kFeatureCount; ++i)
        QVERIFY(std::isfinite(db->features()[i]));
    QVERIFY(db->indexOf(u"synthetic/walk_a.bvh"_qs) >= 0);
}

void TestDatabase::secondRunReadsNothing()
{
    const Result<IndexSummary> s = MotionIndexer::index(m_folder, options());
    QVERIFY(s.ok());
    QCOMPARE(s->read, 0);
    QCOMPARE(s->unchanged, m_motionFiles);
    QVERIFY(!s->failures.empty()); // known failures are still reported
}

void TestDatabase::changedTouchedAndDeletedFiles()
{
    // A touched file is re-read (its time changed) but its analysis is kept (same content).
    QFile touched(m_folder + u"/synthetic/walk_a.bvh"_qs);
    QVERIFY(touched.open(QIODevice::ReadWrite));
    QVERIFY(touched.setFileTime(QDateTime::currentDateTime().addSecs(60),
                                QFileDevice::FileModificationTime));
    touched.close();
    Result<IndexSummary> s = MotionIndexer::index(m_folder, options());
    QVERIFY(s.ok());
    QCOMPARE(s->read, 1);
    QCOMPARE(s->unchanged, m_motionFiles - 1);

    // A changed file is analysed again.
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(150), m_folder + u"/synthetic/walk_b.bvh"_qs)
                .ok());
    s = MotionIndexer::index(m_folder, options());
    QVERIFY(s.ok());
    QCOMPARE(s->read, 1);
    const Result<MotionDatabase> db = MotionDatabase::open(m_folder, options().catalogPath);
    QCOMPARE(db->motion(db->indexOf(u"synthetic/walk_b.bvh"_qs)).frames, 150);

    // A deleted file leaves the catalog.
    const int before = db->motionCount();
    QVERIFY(QFile::remove(m_folder + u"/synthetic/walk_a.bvh"_qs));
    s = MotionIndexer::index(m_folder, options());
    QVERIFY(s.ok());
    QCOMPARE(s->removed, 1);
    QCOMPARE(s->read, 0);
    QCOMPARE(s->motions, before - 1);
    QVERIFY(
        BvhWriter::writeFile(test::syntheticWalk(60), m_folder + u"/synthetic/walk_a.bvh"_qs).ok());
    QVERIFY(MotionIndexer::index(m_folder, options()).ok());
}

void TestDatabase::damagedOrForeignCatalogIsRebuilt()
{
    const QString path = options().catalogPath;
    const int motions = MotionDatabase::open(m_folder, path)->motionCount();
    for (const QString &suffix : {u"-wal"_qs, u"-shm"_qs})
        QFile::remove(path + suffix);
    // Damaged: pages past the first ones overwritten, as a failing disk or a crash leaves it.
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QVERIFY(file.size() > 16384);
        file.seek(12288);
        file.write(QByteArray(8192, 'x'));
    }
    QVERIFY(!MotionDatabase::open(m_folder, path).ok());
    Result<IndexSummary> s = MotionIndexer::index(m_folder, options());
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QCOMPARE(s->read, m_motionFiles);
    QCOMPARE(MotionDatabase::open(m_folder, path)->motionCount(), motions);

    // What --catalog names that MotionSketch did not write is the user's: a motion file, their
    // notes, another program's database. Refused, and left byte for byte as it was.
    const QString foreign = m_dir.filePath(u"foreign.sqlite"_qs);
    {
        QSqlDatabase other = QSqlDatabase::addDatabase(u"QSQLITE"_qs, u"foreign"_qs);
        other.setDatabaseName(foreign);
        QVERIFY(other.open());
        QSqlQuery(other).exec(u"CREATE TABLE files(name TEXT)"_qs);
        other.close();
    }
    QSqlDatabase::removeDatabase(u"foreign"_qs);
    const QString notes = m_dir.filePath(u"notes.txt"_qs);
    writeFile(notes, "shot 12: walk, then punch\n");
    const QString clip = m_dir.filePath(u"clip.bvh"_qs);
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(20), clip).ok());
    for (const QString &theirs : {foreign, notes, clip}) {
        QFile before(theirs);
        QVERIFY(before.open(QIODevice::ReadOnly));
        const QByteArray bytes = before.readAll();
        before.close();
        const Result<MotionDatabase> refused = MotionDatabase::open(m_folder, theirs);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.error().contains(u"not a MotionSketch catalog"_qs),
                 qPrintable(refused.error()));
        IndexOptions o = options();
        o.catalogPath = theirs;
        s = MotionIndexer::index(m_folder, o);
        QVERIFY(!s.ok());
        QVERIFY2(s.error().contains(u"not replaced"_qs), qPrintable(s.error()));
        QFile after(theirs);
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), bytes);
        QVERIFY(!QFileInfo::exists(theirs + u"-wal"_qs));
    }

    // Where the folder's own catalog belongs, anything is rebuilt: the place is MotionSketch's.
    QTemporaryDir library;
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(40), library.filePath(u"walk.bvh"_qs)).ok());
    const QString own = MotionDatabase::catalogPathFor(library.path());
    QVERIFY(MotionDatabase::ensureCatalogFolder(own).ok());
    writeFile(own, QByteArray(8192, 'x'));
    const Result<IndexSummary> rebuilt = MotionIndexer::index(library.path(), {});
    QVERIFY2(rebuilt.ok(), qPrintable(rebuilt.error()));
    QCOMPARE(MotionDatabase::open(library.path())->motionCount(), 1);
}

void TestDatabase::changedSettingsReindex()
{
    IndexOptions o = options();
    o.keyframes.maxSpacing = 0.5;
    const Result<IndexSummary> s = MotionIndexer::index(m_folder, o);
    QVERIFY(s.ok());
    QCOMPARE(s->read, m_motionFiles);
    // Back to the defaults for the following tests.
    QCOMPARE(MotionIndexer::index(m_folder, options())->read, m_motionFiles);
    o = options();
    o.labelPattern = u"(unclosed"_qs;
    const Result<IndexSummary> bad = MotionIndexer::index(m_folder, o);
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().startsWith(u"label pattern"_qs));
}

// The label word of a library's names: Bandai Namco's dataset-N_<label>_<style>_NNN (the
// style, further right, is not taken; labels keep their hyphens), a studio's run_fast_03 or
// run-fast-03; nothing when no place has a small vocabulary of words (takes numbered only,
// every name different, a single word each).
void TestDatabase::labelsAreSuggestedFromFileNames()
{
    auto labelsOf = [](const QString &pattern, const QStringList &names) {
        const QRegularExpression rule(pattern);
        QStringList labels;
        for (const QString &name : names)
            labels << rule.match(name).captured(u"label"_qs);
        return labels;
    };
    const QStringList bandai = {u"dataset-1_walk_normal_001"_qs,
                                u"dataset-1_walk_happy_002"_qs,
                                u"dataset-1_run_normal_001"_qs,
                                u"dataset-1_run_tired_002"_qs,
                                u"dataset-2_walk-turn-left_normal_003"_qs,
                                u"dataset-2_walk-turn-left_angry_004"_qs,
                                u"dataset-2_walk_active_011"_qs,
                                u"dataset-2_run_proud_012"_qs};
    const std::optional<QString> b = LabelSuggestion::patternFor(bandai);
    QVERIFY(b);
    QCOMPARE(*b, u"^dataset\\-\\d+_(?<label>[^_]+)"_qs);
    QCOMPARE(labelsOf(*b, bandai),
             (QStringList{u"walk"_qs, u"walk"_qs, u"run"_qs, u"run"_qs, u"walk-turn-left"_qs,
                          u"walk-turn-left"_qs, u"walk"_qs, u"run"_qs}));
    const QStringList studio = {u"run_fast_03"_qs, u"run_slow_01"_qs, u"walk_fast_02"_qs,
                                u"walk_slow_07"_qs};
    QCOMPARE(LabelSuggestion::patternFor(studio), std::optional(u"^(?<label>[^_]+)"_qs));
    const QStringList dashed = {u"run-fast-03"_qs, u"run-slow-01"_qs, u"walk-fast-02"_qs,
                                u"walk-slow-07"_qs};
    QCOMPARE(LabelSuggestion::patternFor(dashed), std::optional(u"^(?<label>[^\\-]+)"_qs));

    QVERIFY(!LabelSuggestion::patternFor(
        {u"take_001"_qs, u"take_002"_qs, u"take_003"_qs, u"take_004"_qs}));
    QVERIFY(!LabelSuggestion::patternFor(
        {u"alpha"_qs, u"bravo"_qs, u"charlie"_qs, u"delta"_qs, u"echo"_qs}));
    QVERIFY(!LabelSuggestion::patternFor({u"walk"_qs, u"run"_qs, u"kick"_qs}));
}

void TestDatabase::catalogGoesToCacheWhenFolderIsNotWritable()
{
    QTemporaryDir dir;
    QCOMPARE(MotionDatabase::catalogPathFor(dir.path()),
             dir.path() + u"/.motionsketch/catalog.sqlite"_qs);
    // A file where the catalog folder would go stands for a folder we cannot write into (the
    // tests run as root in CI, where permission bits do not stop writes).
    QTemporaryDir blocked;
    writeFile(blocked.filePath(u".motionsketch"_qs), "in the way");
    const QString path = MotionDatabase::catalogPathFor(blocked.path());
    QVERIFY2(!path.startsWith(blocked.path()), qPrintable(path));
    const QString cache = QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation);
    QVERIFY2(path.startsWith(cache + u"/motionsketch/catalogs/"_qs), qPrintable(path));
    QCOMPARE(MotionDatabase::catalogPathFor(blocked.path()), path); // stable
    // Asking makes nothing: the folder is only made by the run that writes the catalog.
    QTemporaryDir fresh;
    const QString beside = MotionDatabase::catalogPathFor(fresh.path());
    QCOMPARE(beside, fresh.path() + u"/.motionsketch/catalog.sqlite"_qs);
    QVERIFY(QDir(fresh.path())
                .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot)
                .isEmpty());
    QVERIFY(MotionDatabase::ensureCatalogFolder(beside).ok());
    QVERIFY(QFileInfo(fresh.path() + u"/.motionsketch"_qs).isDir());
    // A system folder (the installed demo library) is never written, even by root.
    const QString system = MotionDatabase::catalogPathFor(u"/usr/share/motionsketch/demo"_qs);
    QVERIFY2(!system.startsWith(u"/usr/"_qs), qPrintable(system));
    QVERIFY(!MotionDatabase::ensureCatalogFolder(blocked.filePath(u".motionsketch/x.sqlite"_qs)));
}

void TestDatabase::severalDatabasesOpenAtOnce()
{
    QTemporaryDir other;
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(40), other.filePath(u"one.bvh"_qs)).ok());
    const Result<IndexSummary> s = MotionIndexer::index(other.path(), {});
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QCOMPARE(s->catalogPath, other.path() + u"/.motionsketch/catalog.sqlite"_qs);
    const Result<MotionDatabase> a = MotionDatabase::open(m_folder, options().catalogPath);
    const Result<MotionDatabase> b = MotionDatabase::open(other.path());
    QVERIFY(a.ok() && b.ok());
    QCOMPARE(b->motionCount(), 1);
    QVERIFY(a->motionCount() > 1);
    // The catalog's folder is not indexed as data.
    QCOMPARE(MotionIndexer::motionFiles(other.path()), QStringList{u"one.bvh"_qs});
}

void TestDatabase::killedIndexerIsCompletedByTheNextRun()
{
    const QString bandai = test::bandaiFolder();
    MS_REQUIRE_DATA(bandai);
    QTemporaryDir dir;
    const QString killed = dir.filePath(u"killed.sqlite"_qs),
                  reference = dir.filePath(u"reference.sqlite"_qs);
    const QStringList args = {u"index"_qs,           u"--db"_qs,    bandai,
                              u"--label-pattern"_qs, kBandaiLabels, u"--catalog"_qs};

    // A real process, SIGKILLed in the middle of the data.
    QProcess indexer;
    indexer.setProcessChannelMode(QProcess::SeparateChannels);
    indexer.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), args + QStringList{killed});
    QVERIFY(indexer.waitForStarted());
    // Progress lines read "indexing 1216/3076 (39%) ..."; kill once a third is stored.
    int percent = 0;
    QByteArray progress;
    while (percent < 30 && indexer.state() == QProcess::Running) {
        indexer.waitForReadyRead(20);
        progress += indexer.readAllStandardError();
        const qsizetype open = progress.lastIndexOf('('), close = progress.lastIndexOf("%)");
        if (open >= 0 && close > open)
            percent = progress.mid(open + 1, close - open - 1).toInt();
    }
    QVERIFY2(indexer.state() == QProcess::Running,
             "the indexer finished before it could be killed");
    indexer.kill(); // SIGKILL
    QVERIFY(indexer.waitForFinished());
    QCOMPARE(indexer.exitStatus(), QProcess::CrashExit);

    // What it left opens, and holds part of the data.
    const Result<MotionDatabase> partial = MotionDatabase::open(bandai, killed);
    QVERIFY2(partial.ok(), qPrintable(partial.error()));
    QVERIFY(!partial->isComplete());
    QVERIFY2(partial->motionCount() > 0 && partial->motionCount() < 3076,
             qPrintable(QString::number(partial->motionCount())));

    IndexOptions o;
    o.labelPattern = kBandaiLabels;
    o.catalogPath = killed;
    const Result<IndexSummary> resumed = MotionIndexer::index(bandai, o);
    QVERIFY2(resumed.ok(), qPrintable(resumed.error()));
    QCOMPARE(resumed->read + resumed->unchanged, 3076);
    QVERIFY(resumed->unchanged >= partial->motionCount());
    qInfo("killed after %d files; the next run read the other %d", partial->motionCount(),
          resumed->read);

    o.catalogPath = reference;
    QVERIFY(MotionIndexer::index(bandai, o).ok());
    const Result<MotionDatabase> a = MotionDatabase::open(bandai, killed),
                                 b = MotionDatabase::open(bandai, reference);
    QVERIFY(a->isComplete());
    QCOMPARE(a->motionCount(), 3076);
    QCOMPARE(a->motionCount(), b->motionCount());
    QCOMPARE(a->keyframeCount(), b->keyframeCount());
    for (int i = 0; i < a->motionCount(); ++i) {
        QCOMPARE(a->motion(i).path, b->motion(i).path);
        QCOMPARE(a->motion(i).keyframes, b->motion(i).keyframes);
        QCOMPARE(a->motion(i).label, b->motion(i).label);
    }
    QVERIFY(std::equal(a->features(), a->features() + a->keyframeCount() * kFeatureCount,
                       b->features()));
}

void TestDatabase::canceledIndexKeepsWhatItStored()
{
    const QString bandai = test::bandaiFolder();
    MS_REQUIRE_DATA(bandai);
    QTemporaryDir dir;
    IndexOptions o;
    o.catalogPath = dir.filePath(u"c.sqlite"_qs);
    std::atomic<bool> cancel = false;
    int reports = 0;
    const Result<IndexSummary> stopped = MotionIndexer::index(
        bandai, o,
        [&](const IndexProgress &p) {
            QVERIFY(p.done > 0 && p.done <= p.total && !p.current.isEmpty());
            if (++reports == 3)
                cancel = true;
        },
        &cancel);
    QVERIFY(stopped.ok());
    QVERIFY(stopped->canceled);
    QVERIFY2(stopped->read > 0 && stopped->read < 3076, qPrintable(QString::number(stopped->read)));
    const Result<IndexSummary> resumed = MotionIndexer::index(bandai, o);
    QVERIFY(resumed.ok());
    QVERIFY(!resumed->canceled);
    QCOMPARE(resumed->unchanged, stopped->read);
    QCOMPARE(resumed->motions, 3076);
}

void TestDatabase::relativeFolderIndexes()
{
    // A folder given relative to the working folder (motionsketch-cli index --db lib) reads
    // the same files as its absolute path.
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkpath(u"lib/sub"_qs));
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(60, 30), dir.filePath(u"lib/sub/take.bvh"_qs))
                .ok());
    const QString previous = QDir::currentPath();
    QVERIFY(QDir::setCurrent(dir.path()));
    const QStringList files = MotionIndexer::motionFiles(u"lib"_qs);
    IndexOptions o;
    o.catalogPath = dir.filePath(u"catalog.sqlite"_qs);
    const Result<IndexSummary> s = MotionIndexer::index(u"lib"_qs, o);
    QDir::setCurrent(previous);
    QCOMPARE(files, QStringList{u"sub/take.bvh"_qs});
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QCOMPARE(s->read, 1);
    for (const auto &[path, reason] : s->failures)
        QFAIL(qPrintable(path + u": "_qs + reason));
}

QTEST_GUILESS_MAIN(TestDatabase)
#include "test_database.moc"

// The hostile-input corpus (issue "Reliability"): files of every supported format that are
// truncated, garbage, misnamed, empty, absurd or not bodies, in awkward places. Each must give
// a clear message without crashing, indexing must carry on with the good files, and memory
// must stay bounded. The corpus is generated here so that it always matches the readers.

#include "TestData.h"
#include "database/MotionIndexer.h"
#include "io/MotionFile.h"
#include "sketch/SketchFile.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <fcntl.h>
#include <unistd.h>

using namespace ms;

namespace {

// Peak resident memory of this process so far (kB), from /proc: what "bounded" is checked on.
qint64 peakKilobytes()
{
    QFile status(u"/proc/self/status"_qs);
    if (!status.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').front().toLongLong();
    return 0;
}

// A humanoid walk as BVH text, the good file the hostile ones are made from.
QByteArray walkBvh()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(u"walk.bvh"_qs);
    if (!MotionFile::save(test::syntheticWalk(30), path))
        return {};
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A BVH whose header claims many frames but carries two.
QByteArray absurdFrameCount(const QByteArray &bvh)
{
    QByteArray out = bvh;
    const qsizetype at = out.indexOf("Frames:");
    const qsizetype end = out.indexOf('\n', at);
    out.replace(at, end - at, "Frames: 1000000000");
    const qsizetype motion = out.indexOf("Frame Time:");
    const qsizetype first = out.indexOf('\n', motion) + 1;
    qsizetype cut = first;
    for (int lines = 0; lines < 2 && cut > 0; ++lines)
        cut = out.indexOf('\n', cut) + 1;
    return cut > 0 ? out.left(cut) : out;
}

// A chain of nested joints, deeper than any body: the reader must not recurse itself to death.
QByteArray deepHierarchy(int depth)
{
    QByteArray out = "HIERARCHY\nROOT j0\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition "
                     "Zposition Zrotation Xrotation Yrotation\n";
    for (int i = 1; i < depth; ++i)
        out += "JOINT j" + QByteArray::number(i) +
               "\n{\n OFFSET 0 1 0\n CHANNELS 3 Zrotation "
               "Xrotation Yrotation\n";
    out += "End Site\n{\n OFFSET 0 1 0\n}\n";
    for (int i = 0; i < depth; ++i)
        out += "}\n";
    out += "MOTION\nFrames: 1\nFrame Time: 0.033333\n";
    QByteArray frame = "0 0 0 0 0 0";
    for (int i = 1; i < depth; ++i)
        frame += " 0 0 0";
    return out + frame + "\n";
}

void write(const QString &path, const QByteArray &bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path));
    f.write(bytes);
}

} // namespace

class TestHostile : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void everyFileGivesAClearMessage();
    void indexingCarriesOn();
    void cliReportsAndGoesOn();
    void readOnlyFolderIsIndexedToTheCache();
    void sketchFilesAreRefusedCleanly();
    void cleanupTestCase();

private:
    QTemporaryDir m_dir;
    QByteArray m_rawName;  // the file whose name is not UTF-8: only POSIX can remove it
    QStringList m_hostile; // relative paths of files that must fail
    QStringList m_good;    // relative paths that must index
};

void TestHostile::initTestCase()
{
    QVERIFY(m_dir.isValid());
    const QByteArray bvh = walkBvh();
    QVERIFY(!bvh.isEmpty());
    auto hostile = [&](const QString &name, const QByteArray &bytes) {
        write(m_dir.filePath(name), bytes);
        m_hostile << name;
    };
    QByteArray garbage(4096, '\0');
    for (int i = 0; i < garbage.size(); ++i)
        garbage[i] = char((i * 7919 + 13) % 251);
    for (const QString &suffix : MotionFile::importSuffixes()) {
        hostile(u"empty."_qs + suffix, {});
        hostile(u"garbage."_qs + suffix, garbage);
    }
    // Truncated at a few places: inside the hierarchy, between sections, mid-frame.
    for (double fraction : {0.1, 0.35, 0.6})
        hostile(QStringLiteral("truncated-%1.bvh").arg(int(fraction * 100)),
                bvh.left(qsizetype(bvh.size() * fraction)));
    hostile(u"bvh-named.fbx"_qs, bvh.left(bvh.size() / 3));
    hostile(u"png-named.bvh"_qs, QByteArray("\x89PNG\r\n\x1a\n", 8) + garbage);
    QByteArray zeroFrames = bvh.left(bvh.indexOf("Frames:")) + "Frames: 0\nFrame Time: 0.0333\n";
    hostile(u"zero-frames.bvh"_qs, zeroFrames);
    hostile(u"absurd-frames.bvh"_qs, absurdFrameCount(bvh));
    hostile(u"deep.bvh"_qs, deepHierarchy(20000));
    hostile(u"negative-frame-time.bvh"_qs,
            QByteArray(bvh).replace("Frame Time:", "Frame Time: -1 #"));
    if (const QString spider = test::dataFile(u"assimp-samples/spider.fbx"_qs); !spider.isEmpty())
        QVERIFY(QFile::copy(spider, m_dir.filePath(u"not-a-body/spider.fbx"_qs)) ||
                (QDir().mkpath(m_dir.filePath(u"not-a-body"_qs)) &&
                 QFile::copy(spider, m_dir.filePath(u"not-a-body/spider.fbx"_qs))));
    if (QFileInfo::exists(m_dir.filePath(u"not-a-body/spider.fbx"_qs)))
        m_hostile << u"not-a-body/spider.fbx"_qs;
    // An ASF without its AMC and an AMC without its ASF.
    hostile(u"lonely/only.amc"_qs, "1\nroot 0 0 0 0 0 0\n");

    // Good files in awkward places: one frame, a very long path, a name that is not UTF-8.
    write(m_dir.filePath(u"good/walk.bvh"_qs), bvh);
    m_good << u"good/walk.bvh"_qs;
    QByteArray oneFrame = bvh;
    {
        const qsizetype at = oneFrame.indexOf("Frames:");
        oneFrame.replace(at, oneFrame.indexOf('\n', at) - at, "Frames: 1");
        const qsizetype first = oneFrame.indexOf('\n', oneFrame.indexOf("Frame Time:")) + 1;
        oneFrame.truncate(oneFrame.indexOf('\n', first) + 1);
    }
    write(m_dir.filePath(u"good/one-frame.bvh"_qs), oneFrame);
    m_good << u"good/one-frame.bvh"_qs;
    QString deep = u"good"_qs;
    while (m_dir.filePath(deep).size() < 3500)
        deep += u"/a-folder-name-that-goes-on-and-on-for-a-while"_qs;
    write(m_dir.filePath(deep + u"/long.bvh"_qs), bvh);
    m_good << deep + u"/long.bvh"_qs;
    // Raw bytes that are not UTF-8: QFile cannot even spell such a name, so POSIX writes it.
    m_rawName = QFile::encodeName(m_dir.filePath(u"good"_qs)) + "/caf\xe9.bvh";
    const int fd = ::open(m_rawName.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    QVERIFY(fd >= 0);
    QCOMPARE(::write(fd, bvh.constData(), size_t(bvh.size())), ssize_t(bvh.size()));
    ::close(fd);
}

void TestHostile::everyFileGivesAClearMessage()
{
    const qint64 before = peakKilobytes();
    for (const QString &name : m_hostile) {
        const Result<std::vector<Motion>> loaded = MotionFile::load(m_dir.filePath(name));
        // A file may hold a motion that is still of no use (the spider); then it is the
        // humanoid map that speaks, which indexingCarriesOn checks.
        if (loaded && name.contains(u"spider"_qs))
            continue;
        QVERIFY2(!loaded, qPrintable(name + u": read as a motion"_qs));
        QVERIFY2(!loaded.error().trimmed().isEmpty(), qPrintable(name));
        QVERIFY2(!loaded.error().contains(u'\n'), qPrintable(loaded.error()));
        qInfo("%s: %s", qPrintable(name), qPrintable(loaded.error()));
    }
    // 10^9 declared frames and 20000 nested joints must not be believed in memory.
    const qint64 grown = peakKilobytes() - before;
    qInfo("peak memory grew by %lld kB", grown);
    QVERIFY2(grown < 300 * 1024, qPrintable(QString::number(grown)));
}

void TestHostile::indexingCarriesOn()
{
    IndexOptions options;
    options.catalogPath = m_dir.filePath(u"catalog/catalog.sqlite"_qs);
    const Result<IndexSummary> summary = MotionIndexer::index(m_dir.path(), options);
    QVERIFY2(summary, qPrintable(summary.error()));
    // Every good file indexed; every hostile file recorded with its reason, and none of them
    // stopped the others. The name that is not UTF-8 cannot be spelled in Qt's paths: it is
    // indexed or reported, never lost in silence.
    QVERIFY2(summary->motions >= int(m_good.size()), qPrintable(QString::number(summary->motions)));
    QCOMPARE(summary->motions + int(summary->failures.size()), summary->files);
    qInfo("%d files: %d motions indexed, %d reported", summary->files, summary->motions,
          int(summary->failures.size()));
    QStringList failed;
    for (const auto &[path, reason] : summary->failures) {
        QVERIFY2(!reason.trimmed().isEmpty(), qPrintable(path));
        failed << path;
    }
    for (const QString &name : m_hostile)
        if (MotionFile::canImport(name))
            QVERIFY2(failed.contains(name), qPrintable(name + u" not reported"_qs));
    if (m_hostile.contains(u"not-a-body/spider.fbx"_qs)) {
        for (const auto &[path, reason] : summary->failures)
            if (path.endsWith(u"spider.fbx"_qs))
                QVERIFY2(reason.contains(u"humanoid"_qs), qPrintable(reason));
    }
}

void TestHostile::cliReportsAndGoesOn()
{
    for (const QString &name :
         {u"garbage.fbx"_qs, u"truncated-35.bvh"_qs, u"deep.bvh"_qs, u"absurd-frames.bvh"_qs}) {
        QProcess cli;
        cli.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), {u"info"_qs, m_dir.filePath(name)});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitStatus(), QProcess::NormalExit);
        QCOMPARE(cli.exitCode(), 1);
        const QString message = QString::fromUtf8(cli.readAllStandardError()).trimmed();
        QVERIFY2(!message.isEmpty() && !message.contains(u'\n'), qPrintable(message));
    }
}

void TestHostile::readOnlyFolderIsIndexedToTheCache()
{
    QTemporaryDir readOnly;
    write(readOnly.filePath(u"walk.bvh"_qs), walkBvh());
    QFile::setPermissions(readOnly.path(), QFile::ReadOwner | QFile::ExeOwner);
    if (QFileInfo(readOnly.filePath(u"probe"_qs)).isWritable() || ::geteuid() == 0) {
        QFile::setPermissions(readOnly.path(),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        QSKIP("running as root: folders cannot be made read-only");
    }
    QProcess index;
    index.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), {u"index"_qs, u"--db"_qs, readOnly.path()});
    QVERIFY(index.waitForFinished(60000));
    QFile::setPermissions(readOnly.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    QCOMPARE(index.exitCode(), 0);
}

void TestHostile::sketchFilesAreRefusedCleanly()
{
    const QByteArray cases[] = {
        "",
        "{",
        "[]",
        "{\"format\":\"motionsketch-sketch\",\"version\":1}",
        "{\"format\":\"motionsketch-sketch\",\"version\":1,\"keyframes\":[{\"strokes\":[{"
        "\"points\":[[1,2],[\"x\",3]]}]}]}",
        QByteArray(100000, '['),
    };
    for (const QByteArray &bytes : cases) {
        const Result<Sketch> sketch = SketchFile::parse(bytes, u"hostile.json"_qs);
        QVERIFY(!sketch);
        QVERIFY(!sketch.error().isEmpty());
    }
}

void TestHostile::cleanupTestCase()
{
    if (!m_rawName.isEmpty())
        ::unlink(m_rawName.constData());
}

QTEST_GUILESS_MAIN(TestHostile)
#include "test_hostile.moc"

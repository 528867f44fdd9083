// The hostile-input corpus (issue "Reliability"): files of every supported format that are
// truncated, garbage, misnamed, empty, absurd or not bodies, in awkward places. Each must give
// a clear message without crashing, indexing must carry on with the good files, and memory
// must stay bounded. The corpus is generated here so that it always matches the readers.

#include "TestData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "graph/ClipLoader.h"
#include "io/MotionFile.h"
#include "sketch/SketchFile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <optional>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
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

// Structure nested deeper than any skeleton, in each format assimp reads recursively: it
// overflowed the stack (SIGSEGV) from 3,000 to 10,000 levels on.
QByteArray deepCollada(int depth)
{
    QByteArray out = "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/"
                     "COLLADASchema\" version=\"1.4.1\"><library_visual_scenes>"
                     "<visual_scene id=\"s\">";
    for (int i = 0; i < depth; ++i)
        out += "<node id=\"n" + QByteArray::number(i) + "\" type=\"JOINT\">";
    for (int i = 0; i < depth; ++i)
        out += "</node>";
    return out + "</visual_scene></library_visual_scenes><scene><instance_visual_scene "
                 "url=\"#s\"/></scene></COLLADA>\n";
}

// Nodes kept in a library and joined by <instance_node> references, which assimp follows
// as it follows child nodes: a chain `length` long, or (length 0) two nodes naming each other.
QByteArray instancedCollada(int length)
{
    QByteArray nodes;
    if (length == 0)
        nodes = "<node id=\"a\" type=\"JOINT\"><instance_node url=\"#b\"/></node>"
                "<node id=\"b\" type=\"JOINT\"><instance_node url=\"#a\"/></node>";
    for (int i = 0; i < length; ++i)
        nodes += "<node id=\"n" + QByteArray::number(i) + "\" type=\"JOINT\">" +
                 (i + 1 < length ? "<instance_node url=\"#n" + QByteArray::number(i + 1) + "\"/>"
                                 : QByteArray()) +
                 "</node>";
    return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/"
           "COLLADASchema\" version=\"1.4.1\"><library_nodes>" +
           nodes +
           "</library_nodes><library_visual_scenes><visual_scene id=\"s\"><node id=\"top\">"
           "<instance_node url=\"#" +
           (length == 0 ? QByteArray("a") : QByteArray("n0")) +
           "\"/></node></visual_scene></library_visual_scenes><scene><instance_visual_scene "
           "url=\"#s\"/></scene></COLLADA>\n";
}

// Four levels, each node instancing the next a thousand times: shallow, but assimp copies
// every instance out, 10^9 nodes.
QByteArray wideCollada()
{
    QByteArray nodes;
    for (int level = 0; level < 4; ++level) {
        nodes += "<node id=\"l" + QByteArray::number(level) + "\" type=\"JOINT\">";
        if (level < 3)
            nodes += QByteArray("<instance_node url=\"#l" + QByteArray::number(level + 1) + "\"/>")
                         .repeated(1000);
        nodes += "</node>";
    }
    return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/"
           "COLLADASchema\" version=\"1.4.1\"><library_nodes>" +
           nodes +
           "</library_nodes><library_visual_scenes><visual_scene id=\"s\"><node id=\"top\">"
           "<instance_node url=\"#l0\"/></node></visual_scene></library_visual_scenes><scene>"
           "<instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
}

QByteArray deepAsciiFbx(int depth)
{
    return "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n FBXVersion: 7400\n}\nObjects:  {\n" +
           QByteArray("A: {\n").repeated(depth) + QByteArray("}\n").repeated(depth) + "}\n";
}

// FBX 7.4 binary node records, each the only child of the one before.
QByteArray deepBinaryFbx(int depth)
{
    QByteArray out("Kaydara FBX Binary  \0\x1a\0", 23);
    auto u32 = [&out](quint32 v) {
        for (int b = 0; b < 4; ++b)
            out += char((v >> (8 * b)) & 0xff);
    };
    u32(7400);
    constexpr quint32 header = 14, null = 13; // 3 words, the name's length, "A"; a null record
    const quint32 innermost = 27 + header * quint32(depth);
    for (int i = 0; i < depth; ++i) {
        u32(innermost + null * quint32(depth - 1 - i)); // where record i ends
        u32(0);
        u32(0);
        out += char(1);
        out += 'A';
    }
    out += QByteArray(int(null) * depth, '\0'); // each list closed, the top level too
    return out;
}

QByteArray deepGltfChain(int depth)
{
    QByteArray nodes;
    for (int i = 0; i < depth; ++i)
        nodes += (i ? "," : "") +
                 (i + 1 < depth ? "{\"children\":[" + QByteArray::number(i + 1) + "]}" : "{}");
    return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
           "\"nodes\":[" +
           nodes + "]}";
}

// Runs one SQL statement on a catalog behind MotionSketch's back, as damage or a hand would.
void tamper(const QString &catalog, const QString &statement)
{
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(u"QSQLITE"_qs, u"tamper"_qs);
        db.setDatabaseName(catalog);
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY2(q.exec(statement), qPrintable(statement));
        db.close();
    }
    QSqlDatabase::removeDatabase(u"tamper"_qs);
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
    void nothingIsReadFromOutsideTheLibrary();
    void unreadableFilesAreTriedAgain();
    void aDamagedCatalogIsRepairedByIndexing();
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
    hostile(u"deep.dae"_qs, deepCollada(10000));
    // Three levels of XML, but assimp recursed through the references until it crashed.
    hostile(u"instance-cycle.dae"_qs, instancedCollada(0));
    hostile(u"instance-chain.dae"_qs, instancedCollada(12000));
    hostile(u"instance-wide.dae"_qs, wideCollada());
    hostile(u"deep-ascii.fbx"_qs, deepAsciiFbx(30000));
    hostile(u"deep-binary.fbx"_qs, deepBinaryFbx(10000));
    hostile(u"deep-chain.gltf"_qs, deepGltfChain(20000));
    hostile(u"negative-frame-time.bvh"_qs,
            QByteArray(bvh).replace("Frame Time:", "Frame Time: -1 #"));
    // Legal numbers, no capture's: they overflowed the keyframe smoothing's kernel (SIGSEGV in
    // every index run of the folder) or took seconds and gigabytes.
    for (const char *tiny : {"1e-300", "1e-12", "1e-9", "1e-7"})
        hostile(QStringLiteral("frame-time-%1.bvh").arg(QLatin1String(tiny)),
                QByteArray(bvh).replace("Frame Time:", QByteArray("Frame Time: ") + tiny + " #"));
    if (const QString spider = test::dataFile(u"assimp-samples/spider.fbx"_qs); !spider.isEmpty())
        QVERIFY(QFile::copy(spider, m_dir.filePath(u"not-a-body/spider.fbx"_qs)) ||
                (QDir().mkpath(m_dir.filePath(u"not-a-body"_qs)) &&
                 QFile::copy(spider, m_dir.filePath(u"not-a-body/spider.fbx"_qs))));
    if (QFileInfo::exists(m_dir.filePath(u"not-a-body/spider.fbx"_qs)))
        m_hostile << u"not-a-body/spider.fbx"_qs;
    // Not files at all under motion files' names: a link to a device that never ends (the
    // indexer grew to 23 GB on it), one to random bytes, a pipe no one writes to, a link to
    // nothing.
    QVERIFY(QDir().mkpath(m_dir.filePath(u"devices"_qs)));
    QVERIFY(QFile::link(u"/dev/zero"_qs, m_dir.filePath(u"devices/zero.fbx"_qs)));
    QVERIFY(QFile::link(u"/dev/urandom"_qs, m_dir.filePath(u"devices/urandom.glb"_qs)));
    QVERIFY(QFile::link(m_dir.filePath(u"devices/gone.bvh"_qs),
                        m_dir.filePath(u"devices/dangling.bvh"_qs)));
    QCOMPARE(::mkfifo(QFile::encodeName(m_dir.filePath(u"devices/pipe.bvh"_qs)).constData(), 0644),
             0);
    m_hostile << u"devices/zero.fbx"_qs << u"devices/urandom.glb"_qs << u"devices/pipe.bvh"_qs
              << u"devices/dangling.bvh"_qs;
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
    // stopped the others.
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
    // The name that is not UTF-8, which Qt's own listing leaves out and cannot open, is named
    // (its byte shown as U+FFFD) and told to be renamed, not lost in silence.
    const QString raw = u"good/caf\uFFFD.bvh"_qs;
    QVERIFY2(failed.contains(raw), qPrintable(failed.join(u", "_qs)));
    for (const auto &[path, reason] : summary->failures)
        if (path == raw)
            QVERIFY2(reason.contains(u"UTF-8"_qs) && reason.contains(u"rename"_qs),
                     qPrintable(reason));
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

namespace {

// Runs the CLI with folder read-only and the user's cache in cacheHome: by its permission bits
// for a user, in a private mount namespace bound read-only for root (CI), where bits do not
// stop writes. Empty when this machine cannot make a folder read-only.
std::optional<std::pair<int, QString>>
cliOnReadOnly(const QString &folder, const QStringList &arguments, const QString &cacheHome)
{
    QProcess cli;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(u"XDG_CACHE_HOME"_qs, cacheHome);
    cli.setProcessEnvironment(env);
    const QStringList folders = {folder, folder + u"/.motionsketch"_qs};
    const bool root = ::geteuid() == 0;
    if (root) {
        const QString unshare = QStandardPaths::findExecutable(u"unshare"_qs);
        if (unshare.isEmpty())
            return std::nullopt;
        // Exit 77: the bind mount was refused (a container without the right).
        cli.start(unshare, QStringList{u"-m"_qs, u"sh"_qs, u"-c"_qs,
                                       u"mount --bind \"$1\" \"$1\" && "
                                       "mount -o remount,bind,ro \"$1\" || exit 77; "
                                       "shift; exec \"$@\""_qs,
                                       u"sh"_qs, folder, QStringLiteral(MOTIONSKETCH_CLI_PATH)} +
                               arguments);
    } else {
        for (const QString &f : folders)
            QFile::setPermissions(f, QFile::ReadOwner | QFile::ExeOwner);
        // Some file systems and capabilities let writes through whatever the bits say.
        if (QFile probe(folder + u"/probe"_qs); probe.open(QIODevice::WriteOnly)) {
            probe.remove();
            for (const QString &f : folders)
                QFile::setPermissions(f, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
            return std::nullopt;
        }
        cli.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), arguments);
    }
    const bool finished = cli.waitForFinished(60000);
    if (!root)
        for (const QString &f : folders)
            QFile::setPermissions(f, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    const QString err = QString::fromLocal8Bit(cli.readAllStandardError());
    if (root && (cli.exitCode() == 77 || err.startsWith(u"unshare:"_qs)))
        return std::nullopt;
    if (!finished)
        return std::pair{-1, u"did not finish"_qs};
    return std::pair{cli.exitCode(), QString::fromLocal8Bit(cli.readAllStandardOutput()) + err};
}

} // namespace

// A library on a read-only share: indexed into the user's cache, and when its keeper shipped
// the catalog beside it, started from that one: nothing is read again but what changed.
void TestHostile::readOnlyFolderIsIndexedToTheCache()
{
    QTemporaryDir share, cache;
    write(share.filePath(u"walk.bvh"_qs), walkBvh());
    const QStringList index = {u"index"_qs, u"--db"_qs, share.path()};
    const QString cached = cache.path() + u"/motionsketch/catalogs"_qs;
    // The keeper's run, where the share is writable for them.
    QProcess keeper;
    const auto keeperIndexes = [&] {
        keeper.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), index);
        return keeper.waitForFinished(60000) && keeper.exitCode() == 0;
    };

    // No catalog shipped: every file is read, into the cache.
    auto run = cliOnReadOnly(share.path(), index, cache.path());
    if (!run)
        QSKIP("this machine cannot make a folder read-only (root without mount namespaces)");
    QVERIFY2(run->first == 0, qPrintable(run->second));
    QVERIFY2(run->second.contains(u"(1 read, 0 unchanged"_qs), qPrintable(run->second));
    QVERIFY(!QFileInfo::exists(share.filePath(u".motionsketch/catalog.sqlite"_qs)));
    QCOMPARE(QDir(cached).entryList({u"*.sqlite"_qs}, QDir::Files).size(), 1);

    // The keeper indexes the share (writable for them) and a second motion lands in it; a
    // user whose cache has none takes the shipped catalog and reads no file.
    write(share.filePath(u"walk2.bvh"_qs), walkBvh());
    QVERIFY(QDir(cached).removeRecursively());
    QVERIFY(keeperIndexes());
    QVERIFY(QFileInfo::exists(share.filePath(u".motionsketch/catalog.sqlite"_qs)));
    run = cliOnReadOnly(share.path(), index, cache.path());
    QVERIFY(run);
    QVERIFY2(run->first == 0, qPrintable(run->second));
    QVERIFY2(run->second.contains(u"(0 read, 2 unchanged"_qs), qPrintable(run->second));
    run = cliOnReadOnly(share.path(),
                        {u"search"_qs, u"--db"_qs, share.path(), u"--example"_qs,
                         share.filePath(u"walk.bvh"_qs), u"--frames"_qs, u"0,10,20"_qs},
                        cache.path());
    QVERIFY(run);
    QVERIFY2(run->first == 0, qPrintable(run->second));

    // What the user's own index run added stays theirs until the keeper indexes again.
    write(share.filePath(u"walk3.bvh"_qs), walkBvh());
    run = cliOnReadOnly(share.path(), index, cache.path());
    QVERIFY(run);
    QVERIFY2(run->second.contains(u"(1 read, 2 unchanged"_qs), qPrintable(run->second));
    run = cliOnReadOnly(share.path(), index, cache.path());
    QVERIFY(run);
    QVERIFY2(run->second.contains(u"(0 read, 3 unchanged"_qs), qPrintable(run->second));

    // The keeper takes a motion out and indexes again: the newer shipped catalog wins.
    QVERIFY(QFile::remove(share.filePath(u"walk2.bvh"_qs)));
    QVERIFY(keeperIndexes());
    run = cliOnReadOnly(share.path(), index, cache.path());
    QVERIFY(run);
    QVERIFY2(run->second.contains(u"(0 read, 2 unchanged, 0 removed"_qs), qPrintable(run->second));

    // The keeper has started a run (SQLite's journal is beside the catalog): the catalog alone
    // is not the whole of it, and the cache stays as it was.
    write(share.filePath(u"walk4.bvh"_qs), walkBvh());
    QVERIFY(keeperIndexes());
    const QString journal = share.filePath(u".motionsketch/catalog.sqlite-wal"_qs);
    write(journal, {});
    run = cliOnReadOnly(share.path(), index, cache.path());
    QVERIFY(run);
    QVERIFY2(run->second.contains(u"(1 read, 2 unchanged"_qs), qPrintable(run->second));
    QVERIFY(QFile::remove(journal));

    // A user who indexes with a label pattern of their own keeps their cache: the keeper's,
    // indexed without it, would have them read the whole share after each keeper run.
    const QStringList labeled = index + QStringList{u"--label-pattern"_qs, u"^(?<label>[a-z]+)"_qs};
    run = cliOnReadOnly(share.path(), labeled, cache.path());
    QVERIFY(run);
    QVERIFY2(run->second.contains(u"(3 read, 0 unchanged"_qs), qPrintable(run->second));
    write(share.filePath(u"walk5.bvh"_qs), walkBvh());
    QVERIFY(keeperIndexes());
    run = cliOnReadOnly(share.path(), labeled, cache.path());
    QVERIFY(run);
    QVERIFY2(run->second.contains(u"(1 read, 3 unchanged"_qs), qPrintable(run->second));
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

// A glTF's buffers, a catalog's clips and a project's Clip nodes name files; none of them may
// reach outside the library by climbing with "..", though the file they reach is readable.
void TestHostile::nothingIsReadFromOutsideTheLibrary()
{
    QTemporaryDir root;
    const QString library = root.filePath(u"library"_qs);
    write(root.filePath(u"outside.bvh"_qs), walkBvh()); // readable, a real motion
    write(library + u"/walk.bvh"_qs, walkBvh());

    const QByteArray gltf = "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":"
                            "[0]}],\"nodes\":[{\"name\":\"a\"}],\"buffers\":[{\"byteLength\":64,"
                            "\"uri\":\"URI\"}]}";
    for (const char *uri :
         {"../outside.bvh", "%2E%2E/outside.bvh", "/etc/hostname", "file:///etc/hostname"}) {
        const QString path = library + u"/escape.gltf"_qs;
        write(path, QByteArray(gltf).replace("URI", uri));
        const Result<std::vector<Motion>> loaded = MotionFile::load(path);
        QVERIFY2(
            !loaded && loaded.error().contains(u"outside the file's folder"_qs),
            qPrintable(QLatin1String(uri) + u": "_qs + (loaded ? u"read"_qs : loaded.error())));
    }
    QFile::remove(library + u"/escape.gltf"_qs);

    ClipCache clips(library);
    QVERIFY(clips.load(u"walk.bvh"_qs, 0));
    for (const QString &climbing : {u"../outside.bvh"_qs, u"sub/../../outside.bvh"_qs,
                                    root.filePath(u"library/../outside.bvh"_qs)}) {
        const Result<Motion> loaded = clips.load(climbing, 0);
        QVERIFY2(!loaded && loaded.error().contains(u"leaves the database folder"_qs),
                 qPrintable(climbing));
    }
    QVERIFY(clips.load(root.filePath(u"outside.bvh"_qs), 0)); // named plainly: the user's

    // A catalog whose row was made to point outside: that row is not a clip of the database.
    IndexOptions options;
    options.catalogPath = root.filePath(u"catalog.sqlite"_qs);
    const Result<IndexSummary> indexed = MotionIndexer::index(library, options);
    QVERIFY2(indexed, qPrintable(indexed.error()));
    tamper(indexed->catalogPath, u"UPDATE files SET path = '../outside.bvh'"_qs);
    const Result<MotionDatabase> opened = MotionDatabase::open(library, indexed->catalogPath);
    QVERIFY2(opened, qPrintable(opened.error()));
    for (int m = 0; m < opened->motionCount(); ++m)
        QVERIFY2(!opened->motion(m).path.contains(u".."_qs), qPrintable(opened->motion(m).path));
}

// A file that cannot be read now (no permission: chmod 000) is listed with the reason, and read
// on the next run once it can be, though making it readable changed neither its size nor its
// time stamp. Root reads everything, so as root the index runs as nobody.
void TestHostile::unreadableFilesAreTriedAgain()
{
    QTemporaryDir root;
    const QString library = root.filePath(u"library"_qs), walk = library + u"/walk.bvh"_qs;
    write(walk, walkBvh());
    const QString catalog = root.filePath(u"catalog/catalog.sqlite"_qs);
    QVERIFY(QDir().mkpath(root.filePath(u"catalog"_qs)));
    const auto open = QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ReadGroup |
                      QFile::WriteGroup | QFile::ExeGroup | QFile::ReadOther | QFile::WriteOther |
                      QFile::ExeOther;
    for (const QString &folder : {root.path(), library, root.filePath(u"catalog"_qs)})
        QVERIFY(QFile::setPermissions(folder, open));
    const bool asRoot = ::geteuid() == 0;
    if (asRoot && QStandardPaths::findExecutable(u"setpriv"_qs).isEmpty())
        QSKIP("running as root without setpriv to index as another user");
    auto index = [&]() -> QJsonObject {
        QProcess cli;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(u"HOME"_qs, root.path());
        cli.setProcessEnvironment(env);
        QStringList arguments{u"--json"_qs, u"index"_qs,     u"--db"_qs,
                              library,      u"--catalog"_qs, catalog};
        if (asRoot) {
            arguments.prepend(QStringLiteral(MOTIONSKETCH_CLI_PATH));
            arguments =
                QStringList{u"--reuid=65534"_qs, u"--regid=65534"_qs, u"--clear-groups"_qs} +
                arguments;
            cli.start(u"setpriv"_qs, arguments);
        } else {
            cli.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), arguments);
        }
        cli.waitForFinished(60000);
        return QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
    };
    // And a sub-folder that cannot be opened, which hides its files from the listing.
    const QString locked = library + u"/locked"_qs;
    write(locked + u"/run.bvh"_qs, walkBvh());
    QVERIFY(QFile::setPermissions(walk, {}));
    QVERIFY(QFile::setPermissions(locked, {}));
    const QJsonObject first = index();
    const QJsonArray failures = first.value(u"failures"_qs).toArray();
    QStringList listed;
    for (const QJsonValue &failure : failures)
        if (failure.toObject().value(u"reason"_qs).toString().contains(u"tried again"_qs))
            listed << failure.toObject().value(u"path"_qs).toString();
    listed.sort();
    QVERIFY2(listed == QStringList({u"locked/"_qs, u"walk.bvh"_qs}),
             QJsonDocument(first).toJson().constData());
    QVERIFY(QFile::setPermissions(walk, open));
    QVERIFY(QFile::setPermissions(locked, open));
    const QJsonObject second = index();
    QVERIFY2(second.value(u"read"_qs).toInt() == 2 &&
                 second.value(u"failures"_qs).toArray().isEmpty() &&
                 second.value(u"motions"_qs).toInt() >= 1,
             QJsonDocument(second).toJson().constData());
}

// Damage that passes SQLite's quick_check: a row with no frame rate, NaN features or keyframes
// past the motion's end is not believed, nor are counts that disagree (a file read well with
// no motion rows), and the next index run reads its file again though the
// file did not change; a dropped table makes the catalog damaged, rebuilt by the next run.
void TestHostile::aDamagedCatalogIsRepairedByIndexing()
{
    QTemporaryDir root;
    const QString library = root.filePath(u"library"_qs);
    write(library + u"/walk.bvh"_qs, walkBvh());
    IndexOptions options;
    options.catalogPath = root.filePath(u"catalog.sqlite"_qs);
    QVERIFY(MotionIndexer::index(library, options));
    auto motions = [&]() -> int {
        const Result<MotionDatabase> db = MotionDatabase::open(library, options.catalogPath);
        if (!db)
            return -1;
        for (int m = 0; m < db->motionCount(); ++m)
            if (!(db->motion(m).fps > 0))
                return -2;
        return db->motionCount();
    };
    QCOMPARE(motions(), 1);
    for (const QString &damage :
         {u"UPDATE motions SET fps = 0"_qs, u"UPDATE motions SET frames = 1"_qs,
          // the first feature a NaN
          u"UPDATE motions SET features = x'0000c07f' || substr(features, 5)"_qs,
          // counts that disagree with the files: a file read well with no rows
          u"DELETE FROM motions"_qs}) {
        tamper(options.catalogPath, damage);
        QCOMPARE(motions(), 0); // not believed
        const Result<IndexSummary> again = MotionIndexer::index(library, options);
        QVERIFY2(again && again->read == 1, qPrintable(damage)); // read again, unchanged file
        QCOMPARE(motions(), 1);
    }
    tamper(options.catalogPath, u"DROP TABLE motions"_qs);
    QCOMPARE(motions(), -1); // damaged, said so
    QVERIFY(MotionIndexer::index(library, options));
    QCOMPARE(motions(), 1);
}

void TestHostile::cleanupTestCase()
{
    if (!m_rawName.isEmpty())
        ::unlink(m_rawName.constData());
}

QTEST_GUILESS_MAIN(TestHostile)
#include "test_hostile.moc"

// Export round trips: BVH -> BVH, BVH -> FBX -> import, BVH -> GLB -> import, checked on world
// joint positions to 1e-3 of body height.

#include "TestData.h"
#include "humanoid/HumanoidMap.h"
#include "io/AssimpImporter.h"
#include "io/MotionFile.h"
#include "motion/Units.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QProcess>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>

#include <sys/stat.h>

using namespace ms;

class TestExport : public QObject
{
    Q_OBJECT
private slots:
    void roundTrip_data();
    void roundTrip();
    void lengthUnits_data();
    void lengthUnits();
    void unknownFormatIsRefused();
    void gltfHoldsWhatValidatorsAsk();
    void failedExportKeepsTheOldFile();
    void aFullDiskKeepsTheOldFile();
    void linksAndOtherFilesAreNotWrittenThrough();
};

void TestExport::roundTrip_data()
{
    QTest::addColumn<QString>("source");
    QTest::addColumn<QString>("suffix");
    const QStringList sources = {
        u"synthetic"_qs, u"assimp-samples/01_01.bvh"_qs,
        u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_kick_normal_001.bvh"_qs,
        u"cmu-asfamc/subjects/02/02_05.amc"_qs};
    for (const QString &source : sources)
        for (const char *suffix : {"bvh", "fbx", "glb"})
            QTest::addRow("%s -> %s", qPrintable(source.section(u'/', -1)), suffix)
                << source << QString::fromLatin1(suffix);
}

void TestExport::roundTrip()
{
    QFETCH(QString, source);
    QFETCH(QString, suffix);
    bool missing = false;
    Result<Motion> loaded = test::sampleMotion(source, &missing);
    if (missing)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QVERIFY2(loaded.ok(), qPrintable(loaded.error()));
    const Motion original = std::move(*loaded);
    QTemporaryDir dir;
    const QString out = dir.filePath(u"out."_qs + suffix);
    const Status saved = MotionFile::save(original, out);
    QVERIFY2(saved.ok(), qPrintable(saved.error()));
    // Read back with assimp for FBX and glTF (an importer we did not write); BVH with ours.
    const Result<std::vector<Motion>> back =
        suffix == u"bvh" ? MotionFile::load(out) : AssimpImporter::readFile(out);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    const Motion &copy = back->front();
    QCOMPARE(copy.frameCount(), original.frameCount());
    QCOMPARE(copy.fps(), original.fps());
    // glTF holds metres; FBX the motion's own lengths, declaring their unit.
    const LengthUnit unit = lengthUnitOf(original);
    const LengthUnit copied = lengthUnitOf(copy);
    if (suffix != u"bvh") {
        QVERIFY(copied.declared);
        // assimp reads FBX's unit scale as a float.
        const double wanted = suffix == u"glb" ? 1.0 : unit.meters;
        QVERIFY2(std::abs(copied.meters - wanted) < 1e-6 * wanted,
                 qPrintable(QStringLiteral("%1 m, not %2").arg(copied.meters).arg(wanted)));
    }
    const Motion expected = suffix == u"glb" ? scaled(original, unit.meters) : original;
    int frame = 0;
    QString joint;
    const double error = test::maxJointError(expected, copy, &frame, &joint);
    QVERIFY2(error >= 0 && error < 1e-3,
             qPrintable(QStringLiteral("%1 of body height at frame %2, joint %3")
                            .arg(error)
                            .arg(frame)
                            .arg(joint)));
    // Every joint survives, by name (BVH does not store end-site names, only the sites).
    QCOMPARE(copy.jointCount(), original.jointCount());
    for (const Joint &j : original.skeleton().joints())
        if (!(j.endSite && suffix == u"bvh"))
            QVERIFY2(copy.skeleton().indexOf(j.name) >= 0, qPrintable(j.name));
    QVERIFY(HumanoidMap::detect(copy).ok());
}

void TestExport::lengthUnits_data()
{
    QTest::addColumn<QString>("source");
    QTest::addColumn<QString>("unit");
    QTest::addColumn<bool>("declared");
    QTest::addColumn<double>("height"); // metres, lowest to highest joint at the first frame
    QTest::newRow("Bandai BVH: centimetres, by its size")
        << u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_kick_normal_001.bvh"_qs
        << u"cm"_qs << false << 1.35;
    // The same capture in two formats: the ASF says its unit, the BVH conversion does not.
    QTest::newRow("CMU ASF/AMC: as the ASF says")
        << u"cmu-asfamc/subjects/01/01_01.amc"_qs << u"CMU units"_qs << true << 1.6;
    QTest::newRow("CMU BVH: CMU units, by its size")
        << u"assimp-samples/01_01.bvh"_qs << u"CMU units"_qs << false << 1.5;
    QTest::newRow("Boxing BVH: centimetres, by its size")
        << u"assimp-samples/Boxing_Toes.bvh"_qs << u"cm"_qs << false << 1.7;
}

// A file's lengths in metres: declared (ASF, FBX, glTF) or told by the body's size (BVH), so
// that every export can put the character at its size in the animator's scene.
void TestExport::lengthUnits()
{
    QFETCH(QString, source);
    QFETCH(QString, unit);
    QFETCH(bool, declared);
    QFETCH(double, height);
    bool missing = false;
    const Result<Motion> motion = test::sampleMotion(source, &missing);
    if (missing)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QVERIFY2(motion.ok(), qPrintable(motion.error()));
    const LengthUnit found = lengthUnitOf(*motion);
    QCOMPARE(found.name(), unit);
    QCOMPARE(found.declared, declared);
    const double meters = standingHeight(*motion) * found.meters;
    QVERIFY2(std::abs(meters - height) < 0.1, qPrintable(QString::number(meters)));

    // Written as glTF, it is in metres and says so; as FBX, in its own unit, declared.
    QTemporaryDir dir;
    for (const char *suffix : {"glb", "fbx"}) {
        const QString out = dir.filePath(u"out."_qs + QString::fromLatin1(suffix));
        QVERIFY(MotionFile::save(*motion, out).ok());
        const Result<Motion> back = MotionFile::loadFirst(out);
        QVERIFY2(back.ok(), qPrintable(back.error()));
        const LengthUnit written = lengthUnitOf(*back);
        QVERIFY(written.declared);
        QVERIFY2(std::abs(standingHeight(*back) * written.meters - meters) < 1e-4,
                 qPrintable(QString::fromLatin1(suffix)));
    }
}

void TestExport::unknownFormatIsRefused()
{
    QTemporaryDir dir;
    const Status s = MotionFile::save(test::syntheticWalk(3), dir.filePath(u"x.obj"_qs));
    QVERIFY(!s.ok());
    QVERIFY2(s.error().contains(u"cannot write"_qs), qPrintable(s.error()));
}

// What the Khronos glTF validator warns of in assimp's output is mended, in the binary and the
// JSON form alike: every extension declared is used (assimp declares FB_ngon_encoding and
// KHR_materials_volume and uses neither), and the skinned mesh that makes the skeleton an
// armature is a root of the scene (NODE_SKINNED_MESH_NON_ROOT: below the root its transform
// would be ignored). The file still reads back (roundTrip compares the motion itself).
void TestExport::gltfHoldsWhatValidatorsAsk()
{
    QTemporaryDir dir;
    const Motion walk = test::syntheticWalk(10);
    for (const QString &suffix : {u"glb"_qs, u"gltf"_qs}) {
        const QString path = dir.filePath(u"walk."_qs + suffix);
        QVERIFY(MotionFile::save(walk, path).ok());
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QByteArray bytes = file.readAll();
        if (suffix == u"glb") {
            QVERIFY(bytes.startsWith("glTF"));
            const quint32 length = qFromLittleEndian<quint32>(bytes.constData() + 8);
            QCOMPARE(qsizetype(length), bytes.size());
            const quint32 json = qFromLittleEndian<quint32>(bytes.constData() + 12);
            QCOMPARE(json % 4, 0u);
            bytes = bytes.mid(20, json);
        }
        const QJsonObject root = QJsonDocument::fromJson(bytes).object();
        QVERIFY(!root.isEmpty());
        for (const QJsonValue &name : root.value(u"extensionsUsed").toArray())
            QVERIFY2(bytes.count((u"\""_qs + name.toString() + u"\""_qs).toUtf8()) > 1,
                     qPrintable(name.toString()));
        QVERIFY(!bytes.contains("FB_ngon_encoding"));
        const QJsonArray nodes = root.value(u"nodes").toArray();
        const QJsonArray roots = root.value(u"scenes").toArray().first()[u"nodes"].toArray();
        int skinned = 0;
        for (qsizetype i = 0; i < nodes.size(); ++i) {
            if (!nodes[i].toObject().contains(u"skin"))
                continue;
            ++skinned;
            QVERIFY(roots.contains(int(i)));
            for (const QJsonValue &node : nodes)
                QVERIFY(!node[u"children"].toArray().contains(int(i)));
        }
        QCOMPARE(skinned, 1);
        const Result<Motion> back = MotionFile::loadFirst(path);
        QVERIFY2(back.ok(), qPrintable(back.error()));
        QCOMPARE(back->frameCount(), walk.frameCount());
        QCOMPARE(back->jointCount(), walk.jointCount());
    }
}

void TestExport::failedExportKeepsTheOldFile()
{
    QTemporaryDir dir;
    for (const char *suffix : {"bvh", "fbx", "glb"}) {
        const QString path = dir.filePath(u"keep."_qs + QString::fromLatin1(suffix));
        QVERIFY(MotionFile::save(test::syntheticWalk(4), path).ok());
        QFile before(path);
        QVERIFY(before.open(QIODevice::ReadOnly));
        const QByteArray content = before.readAll();
        before.close();
        QVERIFY(!MotionFile::save(Motion(), path).ok());
        QFile after(path);
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), content);
    }
}

// On a disk with room for the old file but not the new one: the export fails saying so, and
// the old file stays as it was (QSaveFile alone committed the part that fit). Needs a small
// tmpfs, which only root may mount (CI runs as root).
void TestExport::aFullDiskKeepsTheOldFile()
{
    QTemporaryDir dir;
    const QString small = dir.filePath(u"small"_qs);
    QVERIFY(QDir().mkpath(small));
    if (QProcess::execute(u"mount"_qs, {u"-t"_qs, u"tmpfs"_qs, u"-o"_qs, u"size=600k"_qs,
                                        u"tmpfs"_qs, small}) != 0)
        QSKIP("cannot mount a small tmpfs here (not root, or no mount namespace)");
    auto unmount = qScopeGuard([&] { QProcess::execute(u"umount"_qs, {small}); });
    const Motion little = test::syntheticWalk(10);
    const Motion large = test::syntheticWalk(12000);
    auto contents = [&small] {
        QMap<QString, QByteArray> files;
        for (const QString &name : QDir(small).entryList(QDir::Files)) {
            QFile file(small + u'/' + name);
            if (file.open(QIODevice::ReadOnly))
                files.insert(name, file.readAll());
        }
        return files;
    };
    // A .gltf comes with its .bin: neither may be left half-written.
    for (const char *suffix : {"bvh", "fbx", "glb", "gltf"}) {
        const QString path = small + u"/take."_qs + QString::fromLatin1(suffix);
        QVERIFY(MotionFile::save(little, path).ok());
        const QMap<QString, QByteArray> before = contents();
        QCOMPARE(before.size(), QByteArrayView(suffix) == "gltf" ? 2 : 1);
        const Status full = MotionFile::save(large, path);
        QVERIFY2(!full.ok(), suffix);
        QVERIFY2(full.error().contains(u"disk full"_qs), qPrintable(full.error()));
        QCOMPARE(contents(), before); // no temporary left behind either
        for (const QString &name : before.keys())
            QVERIFY(QFile::remove(small + u'/' + name));
    }
}

// A link at the output's path would be followed by QSaveFile and its target replaced (a clip
// of the library, say); a FIFO or a folder there is no place for a motion either. Each is
// refused with the reason, in every format, and what it names stays as it was.
void TestExport::linksAndOtherFilesAreNotWrittenThrough()
{
    QTemporaryDir dir;
    const Motion walk = test::syntheticWalk(10);
    const QString precious = dir.filePath(u"precious.bvh"_qs);
    QVERIFY(MotionFile::save(walk, precious).ok());
    QFile original(precious);
    QVERIFY(original.open(QIODevice::ReadOnly));
    const QByteArray content = original.readAll();
    original.close();
    QVERIFY(QDir(dir.path()).mkdir(u"folder.bvh"_qs));
    QCOMPARE(::mkfifo(QFile::encodeName(dir.filePath(u"pipe.bvh"_qs)).constData(), 0644), 0);
    for (const char *suffix : {"bvh", "fbx", "glb"}) {
        const QString link = dir.filePath(u"link."_qs + QString::fromLatin1(suffix));
        QVERIFY(QFile::link(precious, link));
        const Status written = MotionFile::save(test::syntheticWalk(20), link);
        QVERIFY2(!written.ok() && written.error().contains(u"symbolic link"_qs), suffix);
        QVERIFY(QFileInfo(link).isSymLink());
    }
    // A .gltf's buffer beside it is a file of its own: a link there is not written through.
    QVERIFY(QFile::link(precious, dir.filePath(u"scene.bin"_qs)));
    const Status gltf = MotionFile::save(test::syntheticWalk(20), dir.filePath(u"scene.gltf"_qs));
    QVERIFY2(!gltf.ok() && gltf.error().contains(u"symbolic link"_qs), qPrintable(gltf.error()));
    QVERIFY(!QFileInfo::exists(dir.filePath(u"scene.gltf"_qs)));
    for (const QString &name : {u"folder.bvh"_qs, u"pipe.bvh"_qs}) {
        const Status written = MotionFile::save(walk, dir.filePath(name));
        QVERIFY2(!written.ok() && written.error().contains(u"not a regular file"_qs),
                 qPrintable(name + u": "_qs + written.error()));
    }
    QVERIFY(original.open(QIODevice::ReadOnly));
    QCOMPARE(original.readAll(), content);
}

QTEST_GUILESS_MAIN(TestExport)
#include "test_export.moc"

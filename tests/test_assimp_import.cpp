// Import through assimp: the animated FBX samples, a non-humanoid, Collada, and bad files.

#include "TestData.h"
#include "humanoid/HumanoidMap.h"
#include "io/AssimpImporter.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QTemporaryDir>
#include <QTest>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

using namespace ms;

class TestAssimpImport : public QObject
{
    Q_OBJECT
private slots:
    void animatedFbxSamples_data();
    void animatedFbxSamples();
    void spiderIsNotAHumanoid();
    void colladaMatchesItsSource();
    void badFilesGiveClearErrors_data();
    void badFilesGiveClearErrors();
};

void TestAssimpImport::animatedFbxSamples_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("animation_with_skeleton") << u"assimp-samples/animation_with_skeleton.fbx"_qs;
    QTest::newRow("huesitos") << u"assimp-samples/huesitos.fbx"_qs;
}

void TestAssimpImport::animatedFbxSamples()
{
    QFETCH(QString, file);
    const QString path = test::dataFile(file);
    MS_REQUIRE_DATA(path);
    const Result<std::vector<Motion>> motions = MotionFile::load(path);
    QVERIFY2(motions.ok(), qPrintable(motions.error()));
    for (const Motion &m : *motions) {
        QVERIFY(m.jointCount() > 1);
        QVERIFY2(m.frameCount() > 1, qPrintable(m.name()));
        QVERIFY(m.fps() > 0);
        // The animation really moves something.
        const auto first = worldPositions(m, 0), last = worldPositions(m, m.frameCount() / 2);
        double moved = 0;
        for (size_t j = 0; j < first.size(); ++j)
            moved = std::max(moved, (first[j] - last[j]).norm());
        QVERIFY2(moved > 0, qPrintable(m.name()));
        for (const auto &p : first)
            QVERIFY(p.allFinite());
        qInfo("%s: %d joints, %d frames at %g fps", qPrintable(m.name()), m.jointCount(), m.frameCount(), m.fps());
    }
}

void TestAssimpImport::spiderIsNotAHumanoid()
{
    const QString path = test::dataFile(u"assimp-samples/spider.fbx"_qs);
    MS_REQUIRE_DATA(path);
    const Result<std::vector<Motion>> motions = MotionFile::load(path);
    if (!motions.ok()) {
        // A file with no rig at all is also a clear answer.
        QVERIFY2(motions.error().contains(u"neither an animation nor a skeleton"_qs), qPrintable(motions.error()));
        return;
    }
    const Result<HumanoidMap> map = HumanoidMap::detect(motions->front());
    QVERIFY(!map.ok());
    QVERIFY2(map.error().startsWith(u"not a humanoid"_qs), qPrintable(map.error()));
}

void TestAssimpImport::colladaMatchesItsSource()
{
    // assimp reads a BVH and writes it as Collada; our import of that .dae must give the
    // BVH's joint positions.
    const QString path = test::dataFile(u"assimp-samples/Boxing_Toes.bvh"_qs);
    MS_REQUIRE_DATA(path);
    Assimp::Importer importer;
    const aiScene *scene = importer.ReadFile(path.toStdString(), 0);
    QVERIFY(scene);
    QTemporaryDir dir;
    const QString dae = dir.filePath(u"boxing.dae"_qs);
    Assimp::Exporter exporter;
    QCOMPARE(exporter.Export(scene, "collada", dae.toStdString()), AI_SUCCESS);
    const Result<Motion> fromDae = MotionFile::loadFirst(dae);
    QVERIFY2(fromDae.ok(), qPrintable(fromDae.error()));
    const Result<Motion> fromBvh = MotionFile::loadFirst(path);
    QVERIFY(fromBvh.ok());
    QCOMPARE(fromDae->frameCount(), fromBvh->frameCount());
    const double error = test::maxJointError(*fromBvh, *fromDae);
    QVERIFY2(error >= 0 && error < 1e-3, qPrintable(QString::number(error)));
    QVERIFY(HumanoidMap::detect(*fromDae).ok());
}

void TestAssimpImport::badFilesGiveClearErrors_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("empty fbx") << u"empty.fbx"_qs << QByteArray();
    QTest::newRow("garbage fbx") << u"garbage.fbx"_qs << QByteArray(4096, '\x7f');
    QTest::newRow("truncated binary fbx") << u"cut.fbx"_qs << QByteArray("Kaydara FBX Binary  \x00\x1a\x00", 23);
    QTest::newRow("glb garbage") << u"bad.glb"_qs << QByteArray("glTF\x02\x00\x00\x00garbage", 15);
    QTest::newRow("gltf bad json") << u"bad.gltf"_qs << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [");
    QTest::newRow("wrong extension") << u"text.dae"_qs << QByteArray("this is not collada");
}

void TestAssimpImport::badFilesGiveClearErrors()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, content);
    QTemporaryDir dir;
    QFile f(dir.filePath(name));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    const Result<std::vector<Motion>> motions = MotionFile::load(f.fileName());
    QVERIFY(!motions.ok());
    QVERIFY2(motions.error().startsWith(name), qPrintable(motions.error()));
    qInfo("%s", qPrintable(motions.error()));
}

QTEST_GUILESS_MAIN(TestAssimpImport)
#include "test_assimp_import.moc"

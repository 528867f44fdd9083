// Import through assimp: the animated FBX samples, a non-humanoid, Collada, and bad files.

#include "TestData.h"
#include "humanoid/HumanoidMap.h"
#include "io/AssimpImporter.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>

#include <functional>

using namespace ms;

class TestAssimpImport : public QObject
{
    Q_OBJECT
private slots:
    void animatedFbxSamples_data();
    void animatedFbxSamples();
    void spiderIsNotAHumanoid();
    void colladaMatchesItsSource();
    void fuzzFindingsAreRefused_data();
    void fuzzFindingsAreRefused();
    void notANumberIsRefused();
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
        qInfo("%s: %d joints, %d frames at %g fps", qPrintable(m.name()), m.jointCount(),
              m.frameCount(), m.fps());
    }
}

void TestAssimpImport::spiderIsNotAHumanoid()
{
    const QString path = test::dataFile(u"assimp-samples/spider.fbx"_qs);
    MS_REQUIRE_DATA(path);
    const Result<std::vector<Motion>> motions = MotionFile::load(path);
    if (!motions.ok()) {
        // A file with no rig at all is also a clear answer.
        QVERIFY2(motions.error().contains(u"neither an animation nor a skeleton"_qs),
                 qPrintable(motions.error()));
        return;
    }
    const Result<HumanoidMap> map = HumanoidMap::detect(motions->front());
    QVERIFY(!map.ok());
    QVERIFY2(map.error().startsWith(u"not a humanoid"_qs), qPrintable(map.error()));
}

namespace {

// A Collada document of the motion with one matrix animation per joint, written here because
// assimp's own Collada exporter leaves out the animation sources its importer then asks for.
QByteArray colladaOf(const Motion &m)
{
    QByteArray animations, nodes;
    const Skeleton &s = m.skeleton();
    auto matrix = [](const Eigen::Vector3d &t, const Eigen::Quaterniond &r) {
        Eigen::Matrix4d x = Eigen::Matrix4d::Identity();
        x.topLeftCorner<3, 3>() = r.toRotationMatrix();
        x.topRightCorner<3, 1>() = t;
        QByteArray text;
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col)
                text += QByteArray::number(x(row, col), 'g', 17) + ' ';
        return text;
    };
    for (int j = 0; j < s.jointCount(); ++j) {
        const QByteArray id = s.joint(j).name.toUtf8();
        QByteArray times, values;
        for (int f = 0; f < m.frameCount(); ++f) {
            times += QByteArray::number(f / m.fps(), 'g', 17) + ' ';
            values += matrix(m.translation(f, j), m.rotation(f, j));
        }
        const QByteArray n = QByteArray::number(m.frameCount());
        animations +=
            "<animation id=\"" + id + "-anim\"><source id=\"" + id + "-in\"><float_array id=\"" +
            id + "-in-a\" count=\"" + n + "\">" + times +
            "</float_array><technique_common><accessor source=\"#" + id + "-in-a\" count=\"" + n +
            "\" stride=\"1\"><param name=\"TIME\" type=\"float\"/></accessor>"
            "</technique_common></source><source id=\"" +
            id + "-out\"><float_array id=\"" + id + "-out-a\" count=\"" +
            QByteArray::number(16 * m.frameCount()) + "\">" + values +
            "</float_array><technique_common><accessor source=\"#" + id + "-out-a\" count=\"" + n +
            "\" stride=\"16\"><param name=\"TRANSFORM\" "
            "type=\"float4x4\"/></accessor></technique_common>"
            "</source><sampler id=\"" +
            id + "-s\"><input semantic=\"INPUT\" source=\"#" + id +
            "-in\"/><input semantic=\"OUTPUT\" source=\"#" + id +
            "-out\"/></sampler><channel source=\"#" + id + "-s\" target=\"" + id +
            "/matrix\"/></animation>\n";
    }
    // Nested nodes, depth first (joint order is parent-first but not depth-first).
    std::function<void(int)> writeNode = [&](int j) {
        const QByteArray name = s.joint(j).name.toUtf8();
        nodes += "<node id=\"" + name + "\" sid=\"" + name + "\" name=\"" + name +
                 "\" type=\"JOINT\"><matrix sid=\"matrix\">" +
                 matrix(s.joint(j).offset, s.joint(j).restRotation) + "</matrix>";
        for (int c : s.children(j))
            writeNode(c);
        nodes += "</node>";
    };
    writeNode(0);
    return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<COLLADA "
           "xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
           "version=\"1.4.1\"><asset><up_axis>Y_UP</up_axis></asset><library_animations>" +
           animations + "</library_animations><library_visual_scenes><visual_scene id=\"Scene\">" +
           nodes +
           "</visual_scene></library_visual_scenes><scene><instance_visual_scene "
           "url=\"#Scene\"/></scene></COLLADA>\n";
}

} // namespace

void TestAssimpImport::colladaMatchesItsSource()
{
    Motion source = test::syntheticWalk(48, 24);
    QTemporaryDir dir;
    QFile dae(dir.filePath(u"walk.dae"_qs));
    QVERIFY(dae.open(QIODevice::WriteOnly));
    dae.write(colladaOf(source));
    dae.close();
    const Result<Motion> fromDae = MotionFile::loadFirst(dae.fileName());
    QVERIFY2(fromDae.ok(), qPrintable(fromDae.error()));
    QCOMPARE(fromDae->frameCount(), source.frameCount());
    QCOMPARE(fromDae->fps(), 24.0);
    int frame = 0;
    QString joint;
    const double error = test::maxJointError(source, *fromDae, &frame, &joint);
    QVERIFY2(error >= 0 && error < 1e-4,
             qPrintable(QStringLiteral("%1 at frame %2, %3").arg(error).arg(frame).arg(joint)));
    QCOMPARE(fromDae->jointCount(), source.jointCount());
    const Result<HumanoidMap> map = HumanoidMap::detect(*fromDae);
    QVERIFY2(map.ok(), qPrintable(map.error()));
}

void TestAssimpImport::badFilesGiveClearErrors_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("empty fbx") << u"empty.fbx"_qs << QByteArray();
    QTest::newRow("garbage fbx") << u"garbage.fbx"_qs << QByteArray(4096, '\x7f');
    QTest::newRow("truncated binary fbx")
        << u"cut.fbx"_qs << QByteArray("Kaydara FBX Binary  \x00\x1a\x00", 23);
    QTest::newRow("glb garbage") << u"bad.glb"_qs << QByteArray("glTF\x02\x00\x00\x00garbage", 15);
    // Lengths that the container claims and the file does not have (assimp would allocate them).
    const auto le32 = [](quint32 v) {
        QByteArray bytes(4, '\0');
        qToLittleEndian(v, bytes.data());
        return bytes;
    };
    QTest::newRow("glb chunk longer than the file")
        << u"chunk.glb"_qs
        << QByteArray("glTF") + le32(2) + le32(28) + le32(2063602020) + "JSON" + "{}      ";
    QTest::newRow("glb longer than the file")
        << u"length.glb"_qs
        << QByteArray("glTF") + le32(2) + le32(1u << 30) + le32(8) + "JSON" + "{}      ";
    QTest::newRow("glb version 7")
        << u"version.glb"_qs
        << QByteArray("glTF") + le32(7) + le32(28) + le32(8) + "JSON" + "{}      ";
    QTest::newRow("glb bad json") << u"json.glb"_qs
                                  << QByteArray("glTF") + le32(2) + le32(28) + le32(8) + "JSON" +
                                         "{\"a\":   ";
    QTest::newRow("gltf bad json")
        << u"bad.gltf"_qs << QByteArray("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [");
    QTest::newRow("wrong extension") << u"text.dae"_qs << QByteArray("this is not collada");
}

// Files fuzz_assimp found, each refused with its reason (and before assimp reads it, where
// assimp itself would crash or run away).
void TestAssimpImport::fuzzFindingsAreRefused_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    // Key times that make a 3.8-million-frame take.
    QTest::newRow("absurd duration") << u"absurd-duration.glb"_qs << u"hours"_qs;
    // 10 KB whose JSON chunk claims 2 GB: assimp 5.2.5 allocated and cleared it for a minute.
    QTest::newRow("huge chunk") << u"huge-chunk.glb"_qs << u"claims"_qs;
    // A skin without inverseBindMatrices (optional in glTF 2.0): assimp 5.2.5 dereferenced
    // the missing accessor and killed the process.
    QTest::newRow("skin without bind matrices")
        << u"skin-without-bind-matrices.glb"_qs << u"inverse bind matrices"_qs;
    // 48 bytes named .glb that are no glTF: assimp tried its other importers on them and one
    // read past its buffer.
    QTest::newRow("content not what the name says")
        << u"not-glb-named.glb"_qs << u"not a binary glTF"_qs;
}

void TestAssimpImport::fuzzFindingsAreRefused()
{
    QFETCH(QString, file);
    QFETCH(QString, reason);
    const Result<std::vector<Motion>> motions =
        MotionFile::load(QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/hostile/") + file);
    QVERIFY(!motions.ok());
    QVERIFY2(motions.error().contains(reason), qPrintable(motions.error()));
}

// Found by fuzz_assimp: an accessor whose componentType key is garbled makes assimp read its
// bytes as floats, and NaN reached the motion. Refused instead of passed on.
void TestAssimpImport::notANumberIsRefused()
{
    const QString path =
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/hostile/garbled-accessor-type.glb");
    const Result<std::vector<Motion>> motions = MotionFile::load(path);
    if (motions.ok())
        for (const Motion &m : *motions)
            for (int f = 0; f < m.frameCount(); ++f)
                for (int j = 0; j < m.jointCount(); ++j)
                    QVERIFY(m.translation(f, j).allFinite() &&
                            m.rotation(f, j).coeffs().allFinite());
    else
        // What the garbled bytes read as varies with the memory behind them: values that are
        // not numbers, key times that are not finite, or key times hours apart.
        QVERIFY2(motions.error().contains(u"not numbers"_qs) ||
                     motions.error().contains(u"not finite"_qs) ||
                     motions.error().contains(u"would last"_qs),
                 qPrintable(motions.error()));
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

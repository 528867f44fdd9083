// Exported files opened by an independent reader: Blender, as animators have it. Runs when
// `blender` is installed (scripts/setup.sh --interop, which CI uses) and skips otherwise.

#include "CliRun.h"
#include "TestData.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"
#include "motion/Units.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {

// The paper's scenario as motionsketch-cli composes it: a walk, then a punch, from the Bandai
// data, through an index of this test's own.
Result<Motion> composedWalkThenPunch(const QString &folder, bool *missing)
{
    const QString bandai = test::bandaiFolder();
    *missing = bandai.isEmpty();
    if (*missing)
        return Result<Motion>::failure(u"no data"_qs);
    const QString catalog = folder + u"/bandai.sqlite"_qs, out = folder + u"/composed.bvh"_qs;
    const test::CliRun index =
        test::runCli({u"index"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog,
                      u"--label-pattern"_qs, u"^dataset-\\d+_(?<label>[^_]+)_"_qs});
    const test::CliRun composed = test::runCli(
        {u"compose"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog, u"--sketch"_qs,
         QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json"),
         u"--out"_qs, out});
    if (index.status != 0 || composed.status != 0)
        return Result<Motion>::failure(QString::fromUtf8(index.err + composed.err));
    return MotionFile::loadFirst(out);
}

} // namespace

class TestBlenderInterop : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void opensInBlender_data();
    void opensInBlender();

private:
    QString m_blender;
};

void TestBlenderInterop::initTestCase()
{
    m_blender = QStandardPaths::findExecutable(u"blender"_qs);
    if (m_blender.isEmpty())
        QSKIP("blender is not installed (scripts/setup.sh --interop installs it)");
}

void TestBlenderInterop::opensInBlender_data()
{
    QTest::addColumn<QString>("source");
    QTest::addColumn<QString>("suffix");
    for (const char *suffix : {"fbx", "glb", "bvh"}) {
        QTest::addRow("synthetic -> %s", suffix) << u"synthetic"_qs << QString::fromLatin1(suffix);
        QTest::addRow("01_01 -> %s", suffix)
            << u"assimp-samples/01_01.bvh"_qs << QString::fromLatin1(suffix);
        QTest::addRow("bandai -> %s", suffix)
            << u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh"_qs
            << QString::fromLatin1(suffix);
    }
    QTest::addRow("walk then punch composed -> bvh") << u"composed"_qs << u"bvh"_qs;
}

void TestBlenderInterop::opensInBlender()
{
    QFETCH(QString, source);
    QFETCH(QString, suffix);
    bool missing = false;
    QTemporaryDir sources;
    Result<Motion> loaded = source == u"composed" ? composedWalkThenPunch(sources.path(), &missing)
                                                  : test::sampleMotion(source, &missing);
    if (missing)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QVERIFY2(loaded.ok(), qPrintable(loaded.error()));
    const Motion motion = std::move(*loaded);
    QTemporaryDir dir;
    const QString out = dir.filePath(u"export."_qs + suffix);
    const Status saved = MotionFile::save(motion, out);
    QVERIFY2(saved.ok(), qPrintable(saved.error()));

    QProcess blender;
    blender.setWorkingDirectory(dir.path());
    const QString script = QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/blender/check_import.py");
    blender.start(m_blender,
                  {u"-b"_qs, u"--factory-startup"_qs, u"--python-exit-code"_qs, u"1"_qs,
                   u"--python"_qs, script, u"--"_qs, out, QString::number(motion.fps())});
    QVERIFY(blender.waitForFinished(300000));
    const QByteArray output = blender.readAllStandardOutput();
    QVERIFY2(blender.exitCode() == 0,
             (output.right(2000) + blender.readAllStandardError().right(2000)).constData());
    QJsonObject report;
    for (const QByteArray &line : output.split('\n'))
        if (line.startsWith('{'))
            report = QJsonDocument::fromJson(line).object();
    QVERIFY2(!report.isEmpty(), output.right(2000).constData());

    // Blender's BVH importer folds end sites into bone tails; FBX and glTF keep every joint.
    int expectedBones = motion.jointCount();
    if (suffix == u"bvh")
        for (const Joint &j : motion.skeleton().joints())
            expectedBones -= j.endSite;
    QCOMPARE(report[u"bones"_qs].toInt(), expectedBones);
    QCOMPARE(report[u"frames"_qs].toInt(), motion.frameCount());

    // Where Blender puts the bones at the middle frame: ours turned to Blender's Z up
    // (x, -z, y), in metres for FBX (which declares the motion's unit) and glTF (written in
    // metres), as they are for BVH (which has no unit: Blender takes one as a metre).
    const int frame =
        report[u"middle_frame"_qs].toInt() - int(report[u"frame_start"_qs].toDouble());
    const double scale = suffix == u"bvh" ? 1.0 : lengthUnitOf(motion).metres;
    const std::vector<Eigen::Vector3d> ours = worldPositions(motion, frame);
    const QJsonObject theirs = report[u"positions"_qs].toObject();
    const double height = test::motionBodyHeight(motion);
    double worst = 0;
    int compared = 0;
    for (int j = 0; j < motion.jointCount(); ++j) {
        const QJsonArray p = theirs[motion.skeleton().joint(j).name].toArray();
        if (p.size() != 3)
            continue;
        const Eigen::Vector3d expected =
            scale * Eigen::Vector3d(ours[j].x(), -ours[j].z(), ours[j].y());
        const Eigen::Vector3d got(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
        worst = std::max(worst, (expected - got).norm() / (scale * height));
        ++compared;
    }
    QVERIFY2(compared >= expectedBones - 1, qPrintable(QString::number(compared)));
    QVERIFY2(worst < 1e-3,
             qPrintable(QStringLiteral("%1 of body height at frame %2").arg(worst).arg(frame)));
    qInfo("%s: %d bones, frames %g-%g, positions at frame %d within %.1e of body height",
          qPrintable(out.section(u'/', -1)), report[u"bones"_qs].toInt(),
          report[u"frame_start"_qs].toDouble(), report[u"frame_end"_qs].toDouble(), frame, worst);
}

QTEST_GUILESS_MAIN(TestBlenderInterop)
#include "test_blender_interop.moc"

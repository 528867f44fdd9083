// Exported files opened by an independent reader: Blender, as animators have it. Runs when
// `blender` is installed (scripts/setup.sh --interop, which CI uses) and skips otherwise.

#include "CliRun.h"
#include "TestData.h"
#include "analysis/BodyFrame.h"
#include "compose/Character.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"
#include "motion/Resample.h"
#include "motion/Units.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <limits>
#include <numbers>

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

// What Blender made of a file: one JSON line of check_import.py, or why not.
Result<QJsonObject> importedByBlender(const QString &blender, const QString &file, double fps,
                                      bool allFrames)
{
    QProcess process;
    process.setWorkingDirectory(QFileInfo(file).absolutePath());
    const QString script = QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/blender/check_import.py");
    QStringList args = {u"-b"_qs,
                        u"--factory-startup"_qs,
                        u"--python-exit-code"_qs,
                        u"1"_qs,
                        u"--python"_qs,
                        script,
                        u"--"_qs,
                        file,
                        QString::number(fps)};
    if (allFrames)
        args << u"--all-frames"_qs;
    process.start(blender, args);
    if (!process.waitForFinished(300000))
        return Result<QJsonObject>::failure(u"blender did not finish"_qs);
    const QByteArray output = process.readAllStandardOutput();
    if (process.exitCode() != 0)
        return Result<QJsonObject>::failure(
            QString::fromUtf8(output.right(2000) + process.readAllStandardError().right(2000)));
    for (const QByteArray &line : output.split('\n'))
        if (line.startsWith('{'))
            return QJsonDocument::fromJson(line).object();
    return Result<QJsonObject>::failure(QString::fromUtf8(output.right(2000)));
}

// Blender's Z-up world (x, -z, y of ours) back in our Y-up frame.
Eigen::Vector3d fromBlender(const QJsonValue &p)
{
    const QJsonArray a = p.toArray();
    return {a[0].toDouble(), a[2].toDouble(), -a[1].toDouble()};
}

// The stick figure of one of Blender's frames, through the rig's humanoid map.
StickPose stickFromBlender(const QJsonObject &frame, const Skeleton &rig, const HumanoidMap &map)
{
    StickPose pose;
    for (int i = 0; i < kStickJointCount; ++i)
        pose[size_t(i)] = fromBlender(frame[rig.joint(map.joint(StickJoint(i))).name]);
    return pose;
}

// The limbs whose directions retargeting carries over: upper arm, forearm, thigh, shin.
constexpr std::pair<StickJoint, StickJoint> kLimbs[] = {
    {StickJoint::LeftShoulder, StickJoint::LeftElbow},
    {StickJoint::LeftElbow, StickJoint::LeftWrist},
    {StickJoint::RightShoulder, StickJoint::RightElbow},
    {StickJoint::RightElbow, StickJoint::RightWrist},
    {StickJoint::LeftHip, StickJoint::LeftKnee},
    {StickJoint::LeftKnee, StickJoint::LeftAnkle},
    {StickJoint::RightHip, StickJoint::RightKnee},
    {StickJoint::RightKnee, StickJoint::RightAnkle}};

double limbAngle(const StickPose &a, const StickPose &b, std::pair<StickJoint, StickJoint> limb)
{
    const Eigen::Vector3d u = a[toIndex(limb.second)] - a[toIndex(limb.first)];
    const Eigen::Vector3d v = b[toIndex(limb.second)] - b[toIndex(limb.first)];
    return std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

double lowerAnkle(const StickPose &p)
{
    return std::min(p[toIndex(StickJoint::LeftAnkle)].y(), p[toIndex(StickJoint::RightAnkle)].y());
}

} // namespace

class TestBlenderInterop : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void opensInBlender_data();
    void opensInBlender();
    void keyReducedTakeReadsAsAuthored_data();
    void keyReducedTakeReadsAsAuthored();
    void referencePosesOfBlenderRigs();
    void characterMadeInBlender_data();
    void characterMadeInBlender();

private:
    QString m_blender;
    QTemporaryDir m_rigs;
    QString m_rigError;
};

void TestBlenderInterop::initTestCase()
{
    m_blender = QStandardPaths::findExecutable(u"blender"_qs);
    if (m_blender.isEmpty())
        QSKIP("blender is not installed (scripts/setup.sh --interop installs it)");
    // The characters, made by Blender's own tools (Rigify's metarig) and bone by bone with the
    // names Mixamo, Unreal and VRoid give.
    QProcess make;
    make.start(m_blender, {u"-b"_qs, u"--factory-startup"_qs, u"--python-exit-code"_qs, u"1"_qs,
                           u"--python"_qs,
                           QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/blender/make_rigs.py"),
                           u"--"_qs, m_rigs.path()});
    if (!make.waitForFinished(300000) || make.exitCode() != 0)
        m_rigError = QString::fromUtf8(make.readAllStandardOutput().right(2000) +
                                       make.readAllStandardError().right(2000));
}

// Blender's FBX of a 24 fps take with stepped keys 9 frames apart keeps keys only where a curve
// changes (0, 8, 9, 17, 18, 26, 27): it reads at the file's own rate and length, not at the 3
// fps its key spacing would say.
void TestBlenderInterop::keyReducedTakeReadsAsAuthored_data()
{
    QTest::addColumn<QString>("file");
    // FBX says its rate (its time mode); glTF does not: it is where the keys fall.
    QTest::newRow("fbx, simplified") << u"keyed_24fps.fbx"_qs;
    QTest::newRow("glb, stepped keys") << u"keyed_24fps.glb"_qs;
}

void TestBlenderInterop::keyReducedTakeReadsAsAuthored()
{
    QFETCH(QString, file);
    QVERIFY2(m_rigError.isEmpty(), qPrintable(m_rigError));
    const Result<Motion> take = MotionFile::loadFirst(m_rigs.filePath(file));
    QVERIFY2(take.ok(), qPrintable(take.error()));
    QCOMPARE(take->fps(), 24.0);
    QCOMPARE(take->frameCount(), 28);
    // Every bone of the rig, the ones no key moves as well (Blender's FBX adds the armature
    // and bone tails as nodes; its glTF does not).
    const Result<Motion> rig = MotionFile::loadFirst(m_rigs.filePath(u"mixamo_rig.fbx"_qs));
    QVERIFY2(rig.ok(), qPrintable(rig.error()));
    for (const Joint &j : rig->skeleton().joints())
        if (j.name != u"Armature" && !j.name.endsWith(u"_end"))
            QVERIFY2(take->skeleton().indexOf(j.name) >= 0, qPrintable(j.name));
    // The hips step 0.5 m forward at frames 9, 18 and 27 (from 0) and hold between.
    const HumanoidMap map = *HumanoidMap::detect(*take);
    const double meters = lengthUnitOf(*take).meters;
    auto hips = [&](int frame) -> Eigen::Vector3d {
        return worldPositions(*take, frame)[map.joint(StickJoint::Pelvis)] * meters;
    };
    QVERIFY((hips(8) - hips(0)).norm() < 1e-4);
    QVERIFY(std::abs((hips(9) - hips(0)).norm() - 0.5) < 1e-3);
    QVERIFY(std::abs((hips(27) - hips(0)).norm() - 1.5) < 1e-3);
}

// Each rig is made in its rest pose: Mixamo's and VRoid's in a T-pose, Rigify's metarig and
// the Unreal mannequin with their arms down and out.
void TestBlenderInterop::referencePosesOfBlenderRigs()
{
    QVERIFY2(m_rigError.isEmpty(), qPrintable(m_rigError));
    const std::pair<const char *, const char *> rigs[] = {{"mixamo_rig.fbx", "T-pose"},
                                                          {"vroid_rig.glb", "T-pose"},
                                                          {"rigify_metarig.fbx", "A-pose"},
                                                          {"unreal_rig.fbx", "A-pose"},
                                                          {"keyed_24fps.fbx", "T-pose"}};
    for (const auto &[rig, pose] : rigs) {
        const Result<Character> character =
            Character::load(m_rigs.filePath(QString::fromLatin1(rig)));
        QVERIFY2(character.ok(), qPrintable(character.error()));
        QVERIFY2(
            character->referenceDescription().startsWith(QLatin1String(pose)),
            qPrintable(QString::fromLatin1(rig) + u": "_qs + character->referenceDescription()));
    }
}

void TestBlenderInterop::characterMadeInBlender_data()
{
    QTest::addColumn<QString>("rig");
    QTest::addColumn<QString>("suffix");
    QTest::addColumn<QString>("root");
    QTest::addColumn<double>("fps");
    // The VRoid rig is kept out of all tuning: its figures are the held-out ones.
    for (const char *rig :
         {"mixamo_rig.fbx", "rigify_metarig.fbx", "unreal_rig.fbx", "vroid_rig.glb"}) {
        QTest::addRow("%s -> fbx, 24 fps", rig)
            << QString::fromLatin1(rig) << u"fbx"_qs << u"keep"_qs << 24.0;
        QTest::addRow("%s -> glb, in place", rig)
            << QString::fromLatin1(rig) << u"glb"_qs << u"in-place"_qs << 30.0;
    }
    QTest::addRow("unreal_rig.fbx -> bvh, from the origin")
        << u"unreal_rig.fbx"_qs << u"bvh"_qs << u"origin"_qs << 30.0;
}

// The composed walk then punch put on a character made in Blender, written, and opened in
// Blender: the character's bones and size, the source's limb directions, feet on the ground,
// the source's duration, and the root option doing what it says.
void TestBlenderInterop::characterMadeInBlender()
{
    QFETCH(QString, rig);
    QFETCH(QString, suffix);
    QFETCH(QString, root);
    QFETCH(double, fps);
    QVERIFY2(m_rigError.isEmpty(), qPrintable(m_rigError));
    const QString bandai = test::bandaiFolder();
    if (bandai.isEmpty())
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QTemporaryDir dir;
    const QString rigPath = m_rigs.filePath(rig);
    const QString catalog = dir.filePath(u"bandai.sqlite"_qs);
    const QString sketch =
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json");
    QCOMPARE(test::runCli({u"index"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog}).status, 0);
    const QString plainPath = dir.filePath(u"plain.bvh"_qs);
    const QString out = dir.filePath(u"on-rig."_qs + suffix);
    // The clips' own poses (no pose warp), so that what is compared is the retargeting: a
    // warp bends each skeleton towards the drawings in its own proportions.
    const QStringList compose = {u"compose"_qs, u"--db"_qs,     bandai, u"--catalog"_qs,
                                 catalog,       u"--sketch"_qs, sketch, u"--follow-drawing"_qs,
                                 u"0"_qs};
    const test::CliRun plainRun = test::runCli(compose + QStringList{u"--out"_qs, plainPath});
    QVERIFY2(plainRun.status == 0, plainRun.err.constData());
    const test::CliRun onRig =
        test::runCli(compose + QStringList{u"--out"_qs, out, u"--rig"_qs, rigPath, u"--root"_qs,
                                           root, u"--fps"_qs, QString::number(fps)});
    QVERIFY2(onRig.status == 0, onRig.err.constData());

    const Result<Motion> character = MotionFile::loadFirst(rigPath);
    QVERIFY2(character.ok(), qPrintable(character.error()));
    const HumanoidMap map = *HumanoidMap::detect(*character);
    const Motion source = resampled(*MotionFile::loadFirst(plainPath), fps);
    const HumanoidMap sourceMap = *HumanoidMap::detect(source);

    const Result<QJsonObject> report = importedByBlender(m_blender, out, fps, true);
    QVERIFY2(report.ok(), qPrintable(report.error()));
    const QJsonArray frames = (*report)[u"frame_positions"_qs].toArray();

    // The rig's bones, by its own names (BVH folds the rig's leaf joints into bone tails).
    const QJsonObject first = frames.first().toObject();
    for (const Joint &j : character->skeleton().joints())
        if (!(suffix == u"bvh" &&
              character->skeleton().children(character->skeleton().indexOf(j.name)).empty()))
            QVERIFY2(first.contains(j.name), qPrintable(j.name));
    // The source's duration at the chosen rate.
    QCOMPARE(frames.size(), source.frameCount());

    // BVH has no unit: Blender reads it as metres, so it is written in metres to compare.
    const double toMeters =
        suffix == u"bvh" ? lengthUnitOf(*MotionFile::loadFirst(out)).meters : 1.0;
    const double rigMeters = lengthUnitOf(*character).meters;
    const StickPose rigPose = map.stickPose(worldPositions(*character, 0));
    const double rigBody = bodyHeight(rigPose) * rigMeters;
    // The rig's ankle above its lowest joint (a toe or the floor), standing.
    double rigFloor = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d &p : worldPositions(*character, 0))
        rigFloor = std::min(rigFloor, p.y());
    const double rigAnkle = (lowerAnkle(rigPose) - rigFloor) * rigMeters;

    // Each hand's first child, for how far the wrist bends from the rig's own pose.
    struct Hand
    {
        StickJoint elbow, wrist;
        int child = -1;
        double rigBend = 0;
    };
    Hand hands[] = {{StickJoint::LeftElbow, StickJoint::LeftWrist},
                    {StickJoint::RightElbow, StickJoint::RightWrist}};
    auto bend = [](const Eigen::Vector3d &elbow, const Eigen::Vector3d &wrist,
                   const Eigen::Vector3d &hand) {
        return std::acos(std::clamp((wrist - elbow).normalized().dot((hand - wrist).normalized()),
                                    -1.0, 1.0)) *
               180 / std::numbers::pi;
    };
    const std::vector<Eigen::Vector3d> rigRest = worldPositions(*character, 0);
    for (Hand &h : hands) {
        for (const int c : character->skeleton().children(map.joint(h.wrist)))
            if (first.contains(character->skeleton().joint(c).name))
                h.child = c;
        if (h.child >= 0)
            h.rigBend =
                bend(rigRest[map.joint(h.elbow)], rigRest[map.joint(h.wrist)], rigRest[h.child]);
    }
    double wristSum = 0;
    int wrists = 0;

    double angleSum = 0, worstBody = 0, worstFloor = 0, travel = 0;
    int angles = 0;
    Eigen::Vector3d startPelvis = Eigen::Vector3d::Zero();
    for (qsizetype f = 0; f < frames.size(); ++f) {
        StickPose pose = stickFromBlender(frames[f].toObject(), character->skeleton(), map);
        for (Eigen::Vector3d &p : pose)
            p *= toMeters;
        const StickPose theirs = toBodyFrame(pose, 1.0);
        const StickPose ours =
            toBodyFrame(sourceMap.stickPose(worldPositions(source, int(f))), 1.0);
        for (const auto &limb : kLimbs) {
            angleSum += limbAngle(theirs, ours, limb);
            ++angles;
        }
        for (const Hand &h : hands) {
            if (h.child < 0)
                continue;
            const QJsonObject at = frames[f].toObject();
            auto joint = [&](int j) {
                return fromBlender(at[character->skeleton().joint(j).name]);
            };
            wristSum += std::abs(
                bend(joint(map.joint(h.elbow)), joint(map.joint(h.wrist)), joint(h.child)) -
                h.rigBend);
            ++wrists;
        }
        worstBody = std::max(worstBody, std::abs(bodyHeight(pose) - rigBody) / rigBody);
        worstFloor = std::max(worstFloor, std::abs(lowerAnkle(pose) - rigAnkle));
        const Eigen::Vector3d pelvis = pose[toIndex(StickJoint::Pelvis)];
        if (f == 0)
            startPelvis = pelvis;
        travel = std::max(travel,
                          std::hypot(pelvis.x() - startPelvis.x(), pelvis.z() - startPelvis.z()));
    }
    const double meanAngle = angleSum / angles;
    const double wristBend = wrists ? wristSum / wrists : 0;
    qInfo("%s on %s: %lld frames, limbs %.1f deg from the source's on average, wrists bent "
          "%.1f deg from the rig's own, body within %.1f%% of the rig's %.2f m, lower ankle within "
          "%.1f cm of the rig's %.1f cm, hips travel %.2f m",
          qPrintable(suffix), qPrintable(rig), qlonglong(frames.size()), meanAngle, wristBend,
          100 * worstBody, rigBody, 100 * worstFloor, 100 * rigAnkle, travel);
    QVERIFY2(meanAngle < 10, qPrintable(QString::number(meanAngle)));
    // Hands sit on their forearms as the source's do (they bend a few degrees as they swing),
    // whatever pose the rig was made in: a T-posed rig's hands do not keep pointing sideways.
    // (VRoid's sample rig ends its arms at the hands.)
    QVERIFY(wrists > 0 || rig.startsWith(u"vroid"));
    QVERIFY2(wristBend < 20, qPrintable(QString::number(wristBend)));
    // The character keeps its proportions (bodyHeight() sums bones, so poses do not change it).
    QVERIFY2(worstBody < 0.02, qPrintable(QString::number(worstBody)));
    QVERIFY2(worstFloor < 0.05, qPrintable(QString::number(worstFloor)));
    if (root == u"in-place")
        QVERIFY2(travel < 0.01, qPrintable(QString::number(travel)));
    else
        QVERIFY2(travel > 1.0, qPrintable(QString::number(travel)));
    if (root == u"origin")
        QVERIFY(std::hypot(startPelvis.x(), startPelvis.z()) < 0.01);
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
    const double scale = suffix == u"bvh" ? 1.0 : lengthUnitOf(motion).meters;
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

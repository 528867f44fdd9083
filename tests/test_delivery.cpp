// Delivering a motion as the animator's scene expects it (ExportOptions): root motion kept,
// from the origin or in place (with or without a root bone), units, FBX's up axis, frame
// rate and range; each written to a file and read back with assimp.

#include "TestData.h"
#include "analysis/BodyFrame.h"
#include "compose/Character.h"
#include "compose/MotionAlign.h"
#include "compose/RootMotion.h"
#include "compose/TransitionQuality.h"
#include "humanoid/HumanoidMap.h"
#include "io/AssimpImporter.h"
#include "io/ExportOptions.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"
#include "motion/Units.h"

#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {

// A Bandai walk (2.5 m of travel, starting away from the origin and facing its own way), or
// the synthetic walk when the data is absent.
Motion walk()
{
    bool missing = false;
    Result<Motion> m = test::sampleMotion(
        u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh"_qs,
        &missing);
    return m ? std::move(*m) : test::syntheticWalk(90);
}

Eigen::Vector3d pelvisAt(const Motion &m, int frame)
{
    const HumanoidMap map = *HumanoidMap::detect(m);
    return worldPositions(m, frame)[map.joint(StickJoint::Pelvis)];
}

double horizontalTravel(const Motion &m)
{
    const Eigen::Vector3d start = pelvisAt(m, 0);
    double most = 0;
    for (int f = 0; f < m.frameCount(); ++f) {
        Eigen::Vector3d d = pelvisAt(m, f) - start;
        d.y() = 0;
        most = std::max(most, d.norm());
    }
    return most;
}

double heading(const Motion &m, int frame)
{
    const HumanoidMap map = *HumanoidMap::detect(m);
    return bodyHeading(map.stickPose(worldPositions(m, frame)));
}

// The largest difference between two motions' joint positions, each taken relative to its
// own pelvis and b's turned back by the two first frames' difference in heading: what the
// body does, wherever it is and whichever way it set off.
double poseDifference(const Motion &a, const Motion &b)
{
    const Eigen::Quaterniond back(
        Eigen::AngleAxisd(heading(a, 0) - heading(b, 0), Eigen::Vector3d::UnitY()));
    // Joints above the body (a root at the floor) are where root motion goes: not the body.
    const int firstOfBody = PlacementReader(a).bodyRoot();
    double most = 0;
    for (int f = 0; f < a.frameCount(); ++f) {
        const std::vector<Eigen::Vector3d> pa = worldPositions(a, f), pb = worldPositions(b, f);
        const Eigen::Vector3d ra = pelvisAt(a, f), rb = pelvisAt(b, f);
        for (int j = firstOfBody; j < a.jointCount(); ++j) {
            const int k = b.skeleton().indexOf(a.skeleton().joint(j).name);
            most = std::max(most, ((pa[j] - ra) - back * (pb[k] - rb)).norm());
        }
    }
    return most;
}

} // namespace

class TestDelivery : public QObject
{
    Q_OBJECT
private slots:
    void startsAtTheOrigin();
    void inPlace();
    void inPlaceOnARootBone();
    void fbxUnitsAndUpAxis();
    void frameRateAndRange();
    void gltfIsInMetersWhateverTheCase();
    void retargetingAddsNoSliding();
    void optionsAsJson();
    void badRangeIsRefused();
};

void TestDelivery::startsAtTheOrigin()
{
    const Motion source = walk();
    const double meters = lengthUnitOf(source).meters;
    const Motion out = startingAtOrigin(source);
    Eigen::Vector3d start = pelvisAt(out, 0);
    QVERIFY2(std::hypot(start.x(), start.z()) * meters < 1e-6, "the first frame is off the origin");
    QVERIFY2(std::abs(heading(out, 0)) < 1e-6, "the first frame does not face +Z");
    QCOMPARE(pelvisAt(out, 0).y(), pelvisAt(source, 0).y());
    QVERIFY(poseDifference(source, out) * meters < 1e-6);
    // The path turns with it: as far travelled, the same turn made.
    QVERIFY(std::abs(horizontalTravel(out) - horizontalTravel(source)) * meters < 1e-6);
    const int last = source.frameCount() - 1;
    QVERIFY(std::abs(std::remainder(heading(out, last) - heading(out, 0) -
                                        (heading(source, last) - heading(source, 0)),
                                    2 * M_PI)) < 1e-6);
}

void TestDelivery::inPlace()
{
    const Motion source = walk();
    const double meters = lengthUnitOf(source).meters;
    QVERIFY2(horizontalTravel(source) * meters > 1.0, "the walk should travel");
    const Motion out = ms::inPlace(source);
    QCOMPARE(out.jointCount(), source.jointCount());
    QVERIFY2(horizontalTravel(out) * meters < 0.01,
             qPrintable(QString::number(horizontalTravel(out) * meters)));
    // The bob and the body's own motion stay.
    for (int f = 0; f < source.frameCount(); ++f)
        QVERIFY(std::abs(pelvisAt(out, f).y() - pelvisAt(source, f).y()) * meters < 1e-6);
    QVERIFY(poseDifference(source, out) * meters < 1e-6);
    // A root joint above the hips (Bandai's joint_Root) stays where it started too: an engine
    // that reads root motion from it must not see the character walk backwards.
    const int root = 0;
    if (PlacementReader(out).bodyRoot() != root) {
        const Eigen::Vector3d first = worldPositions(out, 0)[root];
        for (int f = 0; f < out.frameCount(); ++f) {
            const Eigen::Vector3d d = worldPositions(out, f)[root] - first;
            QVERIFY2(std::hypot(d.x(), d.z()) * meters < 0.01, qPrintable(QString::number(f)));
        }
    }

    // Written and read back by assimp, as a game engine would.
    QTemporaryDir dir;
    const QString path = dir.filePath(u"in-place.glb"_qs);
    ExportOptions options;
    options.root = RootMotion::InPlace;
    QVERIFY(MotionFile::save(source, path, options).ok());
    const Result<std::vector<Motion>> back = AssimpImporter::readFile(path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QVERIFY(horizontalTravel(back->front()) < 0.01); // metres: glTF's unit
}

void TestDelivery::inPlaceOnARootBone()
{
    const Motion source = walk();
    const double meters = lengthUnitOf(source).meters;
    const Motion origin = startingAtOrigin(source);
    const Motion out = ms::inPlace(source, true);
    // The Bandai rig has a root above its hips, which takes the travel; the synthetic walk's
    // hips are its root, so a root joint is added above them.
    const bool added = source.skeleton().joint(PlacementReader(source).bodyRoot()).parent < 0;
    QCOMPARE(out.jointCount(), source.jointCount() + (added ? 1 : 0));
    const int root = 0;
    if (added)
        QCOMPARE(out.skeleton().joint(root).name, u"root"_qs);
    // In the world, nothing but the root moves differently from the motion started at the
    // origin...
    for (int f = 0; f < out.frameCount(); f += 7) {
        const std::vector<Eigen::Vector3d> a = worldPositions(origin, f),
                                           b = worldPositions(out, f);
        for (int j = added ? 0 : 1; j < origin.jointCount(); ++j)
            QVERIFY2((a[j] - b[j + (added ? 1 : 0)]).norm() * meters < 1e-6,
                     qPrintable(QStringLiteral("%1 at frame %2: %3 m")
                                    .arg(origin.skeleton().joint(j).name)
                                    .arg(f)
                                    .arg((a[j] - b[j + (added ? 1 : 0)]).norm() * meters)));
    }
    // ...but the hips stand still over the root, which carries the travel along the floor.
    double drift = 0;
    for (int f = 0; f < out.frameCount(); ++f) {
        const std::vector<Eigen::Vector3d> p = worldPositions(out, f);
        Eigen::Vector3d d =
            (pelvisAt(out, f) - p[root]) - (pelvisAt(out, 0) - worldPositions(out, 0)[root]);
        d.y() = 0;
        drift = std::max(drift, d.norm());
    }
    QVERIFY2(drift * meters < 0.01, qPrintable(QString::number(drift * meters)));
}

void TestDelivery::fbxUnitsAndUpAxis()
{
    const Motion source = walk();
    const double meters = lengthUnitOf(source).meters;
    QTemporaryDir dir;
    const QString path = dir.filePath(u"z-up.fbx"_qs);
    ExportOptions options;
    options.units = ExportOptions::Units::Meters;
    options.up = ExportOptions::UpAxis::Z;
    QVERIFY(MotionFile::save(source, path, options).ok());
    const Result<std::vector<Motion>> back = AssimpImporter::readFile(path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    const Motion &read = back->front();
    const LengthUnit unit = lengthUnitOf(read);
    QVERIFY(unit.declared);
    QVERIFY(std::abs(unit.meters - 1.0) < 1e-6);
    // assimp gives the file's own axes: ours turned to Z up, (x, y, z) -> (x, -z, y), in metres.
    for (int f = 0; f < source.frameCount(); f += 13) {
        const std::vector<Eigen::Vector3d> a = worldPositions(source, f),
                                           b = worldPositions(read, f);
        for (int j = 0; j < source.jointCount(); ++j) {
            const Eigen::Vector3d expected =
                meters * Eigen::Vector3d(a[j].x(), -a[j].z(), a[j].y());
            QVERIFY2((expected - b[j]).norm() < 1e-4, qPrintable(source.skeleton().joint(j).name));
        }
    }
}

void TestDelivery::frameRateAndRange()
{
    const Motion source = walk();
    QTemporaryDir dir;
    const QString path = dir.filePath(u"range.bvh"_qs);
    ExportOptions options;
    options.firstFrame = 10;
    options.lastFrame = 70;
    options.fps = 24;
    options.units = ExportOptions::Units::Centimeters;
    QVERIFY(MotionFile::save(source, path, options).ok());
    const Result<Motion> read = MotionFile::loadFirst(path);
    QVERIFY2(read.ok(), qPrintable(read.error()));
    QCOMPARE(read->fps(), 24.0);
    // 60 frames at 30 fps are 2 s: 49 frames at 24 fps.
    QCOMPARE(read->frameCount(), 49);
    QVERIFY(std::abs(read->duration() - 60 / source.fps()) < 1e-9);
    // The first frame written is frame 10, the last frame 70, in centimetres.
    const double toCm = lengthUnitOf(source).meters / 0.01;
    QVERIFY((toCm * pelvisAt(source, 10) - pelvisAt(*read, 0)).norm() < 1e-3);
    QVERIFY((toCm * pelvisAt(source, 70) - pelvisAt(*read, 48)).norm() < 1e-3);
}

// A file named "SHOT.GLB" is glTF too: its unit is the metre whatever --units says, and it has
// no up axis to declare.
void TestDelivery::gltfIsInMetersWhateverTheCase()
{
    const Motion source = walk();
    ExportOptions options;
    options.units = ExportOptions::Units::Centimeters;
    for (const QString &suffix : {u"glb"_qs, u"GLB"_qs, u"gltf"_qs}) {
        const Result<PreparedMotion> prepared = preparedForExport(source, options, suffix);
        QVERIFY2(prepared.ok(), qPrintable(prepared.error()));
        QCOMPARE(prepared->motion.skeleton().metersPerUnit(), 1.0);
        QVERIFY(!ExportOptions::unitsApplyTo(suffix));
        QVERIFY(!ExportOptions::upAxisAppliesTo(suffix));
    }
    QCOMPARE(preparedForExport(source, options, u"BVH"_qs)->motion.skeleton().metersPerUnit(),
             0.01);
    QVERIFY(ExportOptions::upAxisAppliesTo(u"FBX"_qs));
}

// Planted feet stay planted on a rig of other proportions: the feet slide no more than the
// source's own (scaled to the new legs) while planted.
void TestDelivery::retargetingAddsNoSliding()
{
    bool missing = false;
    const Result<Motion> rig = test::sampleMotion(u"assimp-samples/01_01.bvh"_qs, &missing);
    if (missing)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const Motion source = walk();
    const Result<Character> character = Character::fromMotion(*rig, u"01_01.bvh"_qs);
    QVERIFY2(character.ok(), qPrintable(character.error()));
    const Result<Motion> out = character->playing(source);
    QVERIFY2(out.ok(), qPrintable(out.error()));
    const double toMeters = lengthUnitOf(source).meters, outMeters = lengthUnitOf(*out).meters;
    const TransitionQuality before = measureTransition(source, 0, source.frameCount() - 1);
    const TransitionQuality after = measureTransition(*out, 0, out->frameCount() - 1);
    const double scale =
        (test::motionBodyHeight(*out) * outMeters) / (test::motionBodyHeight(source) * toMeters);
    const double sourceMm = 1000 * before.footSlidingPerFrame * toMeters * scale;
    const double outMm = 1000 * after.footSlidingPerFrame * outMeters;
    qInfo("planted feet slide %.2f mm per frame on the rig, %.2f mm in the source (scaled); "
          "%d and %d planted steps",
          outMm, sourceMm, after.contactSteps, before.contactSteps);
    QVERIFY(after.contactSteps > 0.5 * before.contactSteps);
    QVERIFY2(outMm <= 1.25 * sourceMm + 0.5, qPrintable(QString::number(outMm)));
}

void TestDelivery::optionsAsJson()
{
    ExportOptions o;
    o.fps = 60;
    o.firstFrame = 5;
    o.lastFrame = 50;
    o.units = ExportOptions::Units::Meters;
    o.up = ExportOptions::UpAxis::Z;
    o.root = RootMotion::InPlace;
    o.rootBone = true;
    const Result<ExportOptions> back = ExportOptions::fromJson(o.toJson());
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QVERIFY(*back == o);
    QVERIFY(*ExportOptions::fromJson({}) == ExportOptions());
    QVERIFY(!ExportOptions::fromJson({{u"root"_qs, u"sideways"_qs}}).ok());
    QVERIFY(!ExportOptions::fromJson({{u"fps"_qs, -3}}).ok());
}

void TestDelivery::badRangeIsRefused()
{
    const Motion source = test::syntheticWalk(40);
    QTemporaryDir dir;
    ExportOptions options;
    options.firstFrame = 30;
    options.lastFrame = 99;
    const Status saved = MotionFile::save(source, dir.filePath(u"x.bvh"_qs), options);
    QVERIFY(!saved.ok());
    QVERIFY2(saved.error().contains(u"outside"_qs), qPrintable(saved.error()));
    QVERIFY(!QFile::exists(dir.filePath(u"x.bvh"_qs)));
}

QTEST_GUILESS_MAIN(TestDelivery)
#include "test_delivery.moc"

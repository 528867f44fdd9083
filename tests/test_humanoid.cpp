// The humanoid map: names of every major rig convention, the topology fallback, and refusal
// of skeletons that are not bodies.

#include "TestData.h"
#include "compose/Character.h"
#include "humanoid/HumanoidMap.h"
#include "humanoid/HumanoidMapFile.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;
using S = StickJoint;

namespace {

// A skeleton with the walk's shape and the names given (in the syntheticWalk joint order).
Motion renamed(const Motion &source, const QStringList &names)
{
    Motion m = source;
    for (int j = 0; j < m.jointCount() && j < names.size(); ++j)
        m.skeleton().joint(j).name = names[j];
    return m;
}

// syntheticWalk's joint order: Hips Spine Neck Head Head_End, then per side (left, right):
// Arm ForeArm Hand UpLeg Leg Foot Toe_End.
QStringList namesFor(const QString &center, const QStringList &left, const QStringList &right)
{
    QStringList names = center.split(u',');
    for (const QStringList *side : {&left, &right})
        names << *side;
    return names;
}

} // namespace

class TestHumanoid : public QObject
{
    Q_OBJECT
private slots:
    void conventions_data();
    void conventions();
    void topologyFindsAnonymousRig();
    void topologyMatchesNamesOnRealRigs_data();
    void topologyMatchesNamesOnRealRigs();
    void twistSegmentsAndHelperBones();
    void pelvisBelowTheBodyRoot();
    void userOverride();
    void handMadeMapFile();
    void refusesNonHumanoids();
    void mirroredAndHeight();
};

void TestHumanoid::conventions_data()
{
    QTest::addColumn<QStringList>("names");
    QTest::newRow("CMU BVH / HumanIK")
        << namesFor(u"Hips,Spine,Neck,Head,Head_End"_qs,
                    {u"LeftArm"_qs, u"LeftForeArm"_qs, u"LeftHand"_qs, u"LeftUpLeg"_qs,
                     u"LeftLeg"_qs, u"LeftFoot"_qs, u"LeftToe_End"_qs},
                    {u"RightArm"_qs, u"RightForeArm"_qs, u"RightHand"_qs, u"RightUpLeg"_qs,
                     u"RightLeg"_qs, u"RightFoot"_qs, u"RightToe_End"_qs});
    QTest::newRow("Mixamo") << namesFor(
        u"mixamorig:Hips,mixamorig:Spine,mixamorig:Neck,mixamorig:Head,mixamorig:HeadTop_End"_qs,
        {u"mixamorig:LeftArm"_qs, u"mixamorig:LeftForeArm"_qs, u"mixamorig:LeftHand"_qs,
         u"mixamorig:LeftUpLeg"_qs, u"mixamorig:LeftLeg"_qs, u"mixamorig:LeftFoot"_qs,
         u"mixamorig:LeftToe_End"_qs},
        {u"mixamorig:RightArm"_qs, u"mixamorig:RightForeArm"_qs, u"mixamorig:RightHand"_qs,
         u"mixamorig:RightUpLeg"_qs, u"mixamorig:RightLeg"_qs, u"mixamorig:RightFoot"_qs,
         u"mixamorig:RightToe_End"_qs});
    QTest::newRow("3ds Max Biped") << namesFor(
        u"Bip01 Pelvis,Bip01 Spine,Bip01 Neck,Bip01 Head,Bip01 HeadNub"_qs,
        {u"Bip01 L UpperArm"_qs, u"Bip01 L Forearm"_qs, u"Bip01 L Hand"_qs, u"Bip01 L Thigh"_qs,
         u"Bip01 L Calf"_qs, u"Bip01 L Foot"_qs, u"Bip01 L Toe0Nub"_qs},
        {u"Bip01 R UpperArm"_qs, u"Bip01 R Forearm"_qs, u"Bip01 R Hand"_qs, u"Bip01 R Thigh"_qs,
         u"Bip01 R Calf"_qs, u"Bip01 R Foot"_qs, u"Bip01 R Toe0Nub"_qs});
    QTest::newRow("Unreal mannequin")
        << namesFor(u"pelvis,spine_01,neck_01,head,head_end"_qs,
                    {u"upperarm_l"_qs, u"lowerarm_l"_qs, u"hand_l"_qs, u"thigh_l"_qs, u"calf_l"_qs,
                     u"foot_l"_qs, u"ball_l"_qs},
                    {u"upperarm_r"_qs, u"lowerarm_r"_qs, u"hand_r"_qs, u"thigh_r"_qs, u"calf_r"_qs,
                     u"foot_r"_qs, u"ball_r"_qs});
    QTest::newRow("Bandai Namco") << namesFor(
        u"Hips,Spine,Neck,Head,Head_End"_qs,
        {u"UpperArm_L"_qs, u"LowerArm_L"_qs, u"Hand_L"_qs, u"UpperLeg_L"_qs, u"LowerLeg_L"_qs,
         u"Foot_L"_qs, u"Toes_L"_qs},
        {u"UpperArm_R"_qs, u"LowerArm_R"_qs, u"Hand_R"_qs, u"UpperLeg_R"_qs, u"LowerLeg_R"_qs,
         u"Foot_R"_qs, u"Toes_R"_qs});
    QTest::newRow("CMU ASF") << namesFor(u"root,lowerback,lowerneck,head,head_end"_qs,
                                         {u"lhumerus"_qs, u"lradius"_qs, u"lwrist"_qs, u"lfemur"_qs,
                                          u"ltibia"_qs, u"lfoot"_qs, u"ltoes"_qs},
                                         {u"rhumerus"_qs, u"rradius"_qs, u"rwrist"_qs, u"rfemur"_qs,
                                          u"rtibia"_qs, u"rfoot"_qs, u"rtoes"_qs});
    // Rigify's metarig: the spine is one numbered chain (hips, ..., neck .004, head .006).
    QTest::newRow("Rigify metarig")
        << namesFor(u"spine,spine.001,spine.004,spine.006,spine.006_end"_qs,
                    {u"upper_arm.L"_qs, u"forearm.L"_qs, u"hand.L"_qs, u"thigh.L"_qs, u"shin.L"_qs,
                     u"foot.L"_qs, u"toe.L"_qs},
                    {u"upper_arm.R"_qs, u"forearm.R"_qs, u"hand.R"_qs, u"thigh.R"_qs, u"shin.R"_qs,
                     u"foot.R"_qs, u"toe.R"_qs});
    QTest::newRow("Rigify deform bones")
        << namesFor(u"DEF-spine,DEF-spine.001,DEF-spine.004,DEF-spine.006,DEF-spine.006_end"_qs,
                    {u"DEF-upper_arm.L"_qs, u"DEF-forearm.L"_qs, u"DEF-hand.L"_qs,
                     u"DEF-thigh.L"_qs, u"DEF-shin.L"_qs, u"DEF-foot.L"_qs, u"DEF-toe.L"_qs},
                    {u"DEF-upper_arm.R"_qs, u"DEF-forearm.R"_qs, u"DEF-hand.R"_qs,
                     u"DEF-thigh.R"_qs, u"DEF-shin.R"_qs, u"DEF-foot.R"_qs, u"DEF-toe.R"_qs});
    QTest::newRow("VRM / VRoid") << namesFor(
        u"J_Bip_C_Hips,J_Bip_C_Spine,J_Bip_C_Neck,J_Bip_C_Head,J_Bip_C_Head_end"_qs,
        {u"J_Bip_L_UpperArm"_qs, u"J_Bip_L_LowerArm"_qs, u"J_Bip_L_Hand"_qs, u"J_Bip_L_UpperLeg"_qs,
         u"J_Bip_L_LowerLeg"_qs, u"J_Bip_L_Foot"_qs, u"J_Bip_L_ToeBase"_qs},
        {u"J_Bip_R_UpperArm"_qs, u"J_Bip_R_LowerArm"_qs, u"J_Bip_R_Hand"_qs, u"J_Bip_R_UpperLeg"_qs,
         u"J_Bip_R_LowerLeg"_qs, u"J_Bip_R_Foot"_qs, u"J_Bip_R_ToeBase"_qs});
    QTest::newRow("Character Creator") << namesFor(
        u"CC_Base_Hip,CC_Base_Waist,CC_Base_NeckTwist01,CC_Base_Head,CC_Base_Head_end"_qs,
        {u"CC_Base_L_Upperarm"_qs, u"CC_Base_L_Forearm"_qs, u"CC_Base_L_Hand"_qs,
         u"CC_Base_L_Thigh"_qs, u"CC_Base_L_Calf"_qs, u"CC_Base_L_Foot"_qs,
         u"CC_Base_L_ToeBase"_qs},
        {u"CC_Base_R_Upperarm"_qs, u"CC_Base_R_Forearm"_qs, u"CC_Base_R_Hand"_qs,
         u"CC_Base_R_Thigh"_qs, u"CC_Base_R_Calf"_qs, u"CC_Base_R_Foot"_qs,
         u"CC_Base_R_ToeBase"_qs});
    QTest::newRow("Daz Genesis") << namesFor(
        u"hip,abdomenLower,neckLower,head,head_end"_qs,
        {u"lShldrBend"_qs, u"lForearmBend"_qs, u"lHand"_qs, u"lThighBend"_qs, u"lShin"_qs,
         u"lFoot"_qs, u"lToe"_qs},
        {u"rShldrBend"_qs, u"rForearmBend"_qs, u"rHand"_qs, u"rThighBend"_qs, u"rShin"_qs,
         u"rFoot"_qs, u"rToe"_qs});
    QTest::newRow("HumanIK with a character prefix") << namesFor(
        u"Character1_Hips,Character1_Spine,Character1_Neck,Character1_Head,Character1_HeadEnd"_qs,
        {u"Character1_LeftArm"_qs, u"Character1_LeftForeArm"_qs, u"Character1_LeftHand"_qs,
         u"Character1_LeftUpLeg"_qs, u"Character1_LeftLeg"_qs, u"Character1_LeftFoot"_qs,
         u"Character1_LeftToeBase"_qs},
        {u"Character1_RightArm"_qs, u"Character1_RightForeArm"_qs, u"Character1_RightHand"_qs,
         u"Character1_RightUpLeg"_qs, u"Character1_RightLeg"_qs, u"Character1_RightFoot"_qs,
         u"Character1_RightToeBase"_qs});
}

void TestHumanoid::conventions()
{
    QFETCH(QStringList, names);
    const Motion m = renamed(test::syntheticWalk(2), names);
    const Result<HumanoidMap> map = HumanoidMap::detect(m);
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QCOMPARE(map->source(), HumanoidMap::Source::Names);
    // The walk's joint indices: 0 Hips, 2 Neck, 3 Head, left 5.. right 12..
    const int expected[kStickJointCount] = {3, 2, 0, 5, 12, 6, 13, 7, 14, 8, 15, 9, 16, 10, 17};
    for (int i = 0; i < kStickJointCount; ++i)
        QVERIFY2(map->joint(StickJoint(i)) == expected[i],
                 qPrintable(stickJointName(StickJoint(i)) + u" -> "_qs +
                            m.skeleton().joint(map->joint(StickJoint(i))).name));
}

void TestHumanoid::topologyFindsAnonymousRig()
{
    Motion m = test::syntheticWalk(2);
    for (int j = 0; j < m.jointCount(); ++j)
        m.skeleton().joint(j).name = QStringLiteral("joint%1").arg(j);
    const Result<HumanoidMap> map = HumanoidMap::detect(m);
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QCOMPARE(map->source(), HumanoidMap::Source::Topology);
    for (int i = 0; i < kStickJointCount; ++i)
        qInfo("%s -> %d", qPrintable(stickJointName(StickJoint(i))), map->joint(StickJoint(i)));
    QCOMPARE(map->joint(S::Pelvis), 0);
    QCOMPARE(map->joint(S::Neck), 2);
    QCOMPARE(map->joint(S::Head), 3);
    QCOMPARE(map->joint(S::LeftWrist), 7);
    QCOMPARE(map->joint(S::RightAnkle), 17);
    QCOMPARE(map->joint(S::LeftKnee), 9);
}

void TestHumanoid::topologyMatchesNamesOnRealRigs_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("CMU BVH") << u"assimp-samples/01_01.bvh"_qs;
    QTest::newRow("Boxing") << u"assimp-samples/Boxing_Toes.bvh"_qs;
    QTest::newRow("Bandai")
        << u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_walk_normal_001.bvh"_qs;
    QTest::newRow("CMU ASF") << u"cmu-asfamc/subjects/02/02_01.amc"_qs;
}

void TestHumanoid::topologyMatchesNamesOnRealRigs()
{
    QFETCH(QString, file);
    const QString path = test::dataFile(file);
    MS_REQUIRE_DATA(path);
    Result<Motion> m = MotionFile::loadFirst(path);
    QVERIFY2(m.ok(), qPrintable(m.error()));
    const Result<HumanoidMap> byName = HumanoidMap::detect(*m);
    QVERIFY2(byName.ok(), qPrintable(byName.error()));
    const StickPose named = byName->stickPose(worldPositions(*m, 0));
    const QStringList originalNames = byName->jointNames(m->skeleton());
    QStringList all;
    for (const Joint &joint : m->skeleton().joints())
        all << joint.name;
    for (int j = 0; j < m->jointCount(); ++j)
        m->skeleton().joint(j).name = QStringLiteral("j%1").arg(j);
    const Result<HumanoidMap> byShape = HumanoidMap::detect(*m);
    QVERIFY2(byShape.ok(), qPrintable(byShape.error()));
    QCOMPARE(byShape->source(), HumanoidMap::Source::Topology);
    const StickPose shaped = byShape->stickPose(worldPositions(*m, 0));
    // Rigs differ in where helper joints sit (a clavicle, a zero-length hip joint): the stick
    // joints found by shape must lie within a few percent of body height of those found by name.
    const double height = bodyHeight(named);
    for (int i = 0; i < kStickJointCount; ++i) {
        const double error = (named[i] - shaped[i]).norm() / height;
        QVERIFY2(error < 0.06,
                 qPrintable(QStringLiteral("%1: %2 of body height (%3 by name, %4 by shape)")
                                .arg(stickJointName(StickJoint(i)))
                                .arg(error)
                                .arg(originalNames[i], all[byShape->joint(StickJoint(i))])));
    }
}

// Limbs of three or more bones: the twist segment after a limb's first bone, Rigify's ORG-
// copies and MCH- helpers beside its DEF- bones, Unreal's twist leaves. The limb's first bone
// is the joint, never its twist segment or a copy.
void TestHumanoid::twistSegmentsAndHelperBones()
{
    Motion m = renamed(test::syntheticWalk(2),
                       namesFor(u"DEF-spine,DEF-spine.001,DEF-spine.004,DEF-spine.006,x"_qs,
                                {u"DEF-upper_arm.L"_qs, u"DEF-forearm.L"_qs, u"DEF-hand.L"_qs,
                                 u"DEF-thigh.L"_qs, u"DEF-shin.L"_qs, u"DEF-foot.L"_qs, u"y"_qs},
                                {u"DEF-upper_arm.R"_qs, u"DEF-forearm.R"_qs, u"DEF-hand.R"_qs,
                                 u"DEF-thigh.R"_qs, u"DEF-shin.R"_qs, u"DEF-foot.R"_qs, u"z"_qs}));
    Skeleton &s = m.skeleton();
    const int upperArm = s.indexOf(u"DEF-upper_arm.L"_qs);
    // Deeper than the bones they shadow, as in a generated rig: ORG- and MCH- under the hips.
    Joint twist{u"DEF-upper_arm.L.001"_qs, upperArm, {0, 0, 0}};
    Joint copy{u"ORG-upper_arm.L"_qs, 0, {0, 0, 0}};
    Joint helper{u"MCH-upper_arm_parent.L"_qs, 0, {0, 0, 0}};
    Joint unrealTwist{u"upperarm_twist_01_l"_qs, upperArm, {0, 0, 0}};
    for (const Joint &j : {twist, copy, helper, unrealTwist})
        s.addJoint(j);
    Motion grown(s, m.fps(), m.frameCount());
    const Result<HumanoidMap> map = HumanoidMap::detect(grown);
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QCOMPARE(s.joint(map->joint(S::LeftShoulder)).name, u"DEF-upper_arm.L"_qs);
    QCOMPARE(s.joint(map->joint(S::Pelvis)).name, u"DEF-spine"_qs);
    QCOMPARE(s.joint(map->joint(S::Neck)).name, u"DEF-spine.004"_qs);
}

// Character Creator and Daz hang the legs from a "pelvis" below a "hip" that also carries the
// spine: the body's root is the joint both hang from, so turning it turns the whole body.
void TestHumanoid::pelvisBelowTheBodyRoot()
{
    Skeleton s;
    const int hip = s.addJoint({u"CC_Base_Hip"_qs, -1, {0, 100, 0}});
    const int pelvis = s.addJoint({u"CC_Base_Pelvis"_qs, hip, {0, -2, 0}});
    int spine = s.addJoint({u"CC_Base_Waist"_qs, hip, {0, 10, 0}});
    spine = s.addJoint({u"CC_Base_Spine02"_qs, spine, {0, 30, 0}});
    const int neck = s.addJoint({u"CC_Base_NeckTwist01"_qs, spine, {0, 15, 0}});
    s.addJoint({u"CC_Base_Head"_qs, neck, {0, 10, 0}});
    for (const char *side : {"L", "R"}) {
        const double x = side[0] == 'L' ? 1 : -1;
        auto name = [&](const char *bone) {
            return QStringLiteral("CC_Base_%1_%2").arg(QLatin1String(side), QLatin1String(bone));
        };
        int j = s.addJoint({name("Upperarm"), spine, {x * 18, 12, 0}});
        j = s.addJoint({name("Forearm"), j, {x * 28, 0, 0}});
        s.addJoint({name("Hand"), j, {x * 25, 0, 0}});
        j = s.addJoint({name("Thigh"), pelvis, {x * 9, -5, 0}});
        j = s.addJoint({name("Calf"), j, {0, -42, 0}});
        s.addJoint({name("Foot"), j, {0, -40, 0}});
    }
    const Result<HumanoidMap> map = HumanoidMap::detect(s, s.restPositions());
    QVERIFY2(map.ok(), qPrintable(map.error()));
    QCOMPARE(s.joint(map->joint(S::Pelvis)).name, u"CC_Base_Hip"_qs);
    QCOMPARE(s.joint(map->joint(S::LeftHip)).name, u"CC_Base_L_Thigh"_qs);
}

void TestHumanoid::userOverride()
{
    const Motion m = test::syntheticWalk(2);
    QStringList names = HumanoidMap::detect(m)->jointNames(m.skeleton());
    QCOMPARE(names.size(), kStickJointCount);
    names[toIndex(S::Head)] = u"Head_End"_qs;
    const Result<HumanoidMap> user = HumanoidMap::fromJointNames(m.skeleton(), names);
    QVERIFY2(user.ok(), qPrintable(user.error()));
    QCOMPARE(user->source(), HumanoidMap::Source::User);
    QCOMPARE(user->joint(S::Head), 4);
    names[toIndex(S::Head)] = u"NoSuchJoint"_qs;
    QVERIFY(!HumanoidMap::fromJointNames(m.skeleton(), names).ok());
    // A swapped arm chain is refused: the elbow must be below the shoulder.
    names = HumanoidMap::detect(m)->jointNames(m.skeleton());
    names.swapItemsAt(toIndex(S::LeftShoulder), toIndex(S::LeftWrist));
    const Result<HumanoidMap> wrong = HumanoidMap::fromJointNames(m.skeleton(), names);
    QVERIFY(!wrong.ok());
    QVERIFY2(wrong.error().contains(u"not below"_qs), qPrintable(wrong.error()));
}

// A map file beside the rig completes or corrects what names and shape say; Character::load
// reads it, and its problems are named.
void TestHumanoid::handMadeMapFile()
{
    QTemporaryDir dir;
    const Motion walk = test::syntheticWalk(2);
    const QString rig = dir.filePath(u"hero.bvh"_qs);
    QVERIFY(MotionFile::save(walk, rig).ok());
    const QString mapPath = Character::mapFileFor(rig);
    auto writeMap = [&](const QByteArray &json) {
        QFile f(mapPath);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(json);
    };
    // One joint corrected, the rest as detected.
    writeMap(R"({"format": "motionsketch-humanoid-map", "version": 1,
                 "joints": {"Neck": "Spine"}})");
    const Result<Character> corrected = Character::load(rig);
    QVERIFY2(corrected.ok(), qPrintable(corrected.error()));
    QCOMPARE(corrected->humanoid().source(), HumanoidMap::Source::User);
    const Skeleton &s = corrected->rig().skeleton();
    QCOMPARE(s.joint(corrected->humanoid().joint(S::Neck)).name, u"Spine"_qs);
    QCOMPARE(s.joint(corrected->humanoid().joint(S::LeftKnee)).name, u"LeftLeg"_qs);

    // Written whole and read back: the same joints.
    QVERIFY(HumanoidMapFile::write(mapPath, corrected->humanoid(), s).ok());
    const Result<HumanoidMap> again = HumanoidMapFile::read(mapPath, corrected->rig());
    QVERIFY2(again.ok(), qPrintable(again.error()));
    QCOMPARE(again->jointNames(s), corrected->humanoid().jointNames(s));

    const std::pair<QByteArray, QString> bad[] = {
        {R"({"format": "motionsketch-humanoid-map", "joints": {"Tail": "Hips"}})", u"Tail"_qs},
        {R"({"format": "motionsketch-humanoid-map", "joints": {"Head": "Antenna"}})",
         u"Antenna"_qs},
        {R"({"format": "something-else", "joints": {}})", u"not a humanoid map"_qs},
        {"{not json", u"not JSON"_qs}};
    for (const auto &[json, message] : bad) {
        writeMap(json);
        const Result<Character> refused = Character::load(rig);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.error().contains(message), qPrintable(refused.error()));
    }
}

void TestHumanoid::refusesNonHumanoids()
{
    // A chain, a star of eight legs (a spider), a single joint.
    Skeleton chain;
    chain.addJoint({u"a"_qs, -1, {0, 0, 0}});
    for (int i = 1; i < 20; ++i)
        chain.addJoint({QStringLiteral("c%1").arg(i), i - 1, {0, 5, 0}});
    const Result<HumanoidMap> c = HumanoidMap::detect(chain, chain.restPositions());
    QVERIFY(!c.ok());
    QVERIFY2(c.error().startsWith(u"not a humanoid"_qs), qPrintable(c.error()));

    Skeleton spider;
    spider.addJoint({u"body"_qs, -1, {0, 10, 0}});
    for (int leg = 0; leg < 8; ++leg) {
        const double a = leg * 0.785;
        int parent = spider.addJoint(
            {QStringLiteral("leg%1_a").arg(leg), 0, {std::cos(a) * 3, 0, std::sin(a) * 3}});
        parent = spider.addJoint(
            {QStringLiteral("leg%1_b").arg(leg), parent, {std::cos(a) * 8, 4, std::sin(a) * 8}});
        spider.addJoint(
            {QStringLiteral("leg%1_c").arg(leg), parent, {std::cos(a) * 6, -12, std::sin(a) * 6}});
    }
    const Result<HumanoidMap> s = HumanoidMap::detect(spider, spider.restPositions());
    QVERIFY(!s.ok());
    QVERIFY2(s.error().contains(u"8 long limbs"_qs), qPrintable(s.error()));
}

void TestHumanoid::mirroredAndHeight()
{
    QCOMPARE(mirrored(S::LeftElbow), S::RightElbow);
    QCOMPARE(mirrored(S::RightAnkle), S::LeftAnkle);
    QCOMPARE(mirrored(S::Neck), S::Neck);
    for (int i = 0; i < kStickJointCount; ++i)
        QCOMPARE(mirrored(mirrored(StickJoint(i))), StickJoint(i));
    const Motion m = test::syntheticWalk(1);
    // Legs 42 + 42, trunk 50 (spine 20 + neck 30), neck to head 10.
    QVERIFY(std::abs(test::motionBodyHeight(m) - (84 + 50 + 10)) < 1e-9);
}

QTEST_GUILESS_MAIN(TestHumanoid)
#include "test_humanoid.moc"

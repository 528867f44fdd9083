#include "humanoid/HumanoidMap.h"

#include "humanoid/HumanoidDetection.h"
#include "motion/ForwardKinematics.h"
#include "motion/Motion.h"

#include <QCoreApplication>
#include <QHash>
#include <QMutex>

namespace ms {

namespace {
bool isAncestor(const Skeleton &s, int ancestor, int joint)
{
    for (int p = s.joint(joint).parent; p >= 0; p = s.joint(p).parent)
        if (p == ancestor)
            return true;
    return false;
}
// Some rigs hang the legs from a "pelvis" and the spine from a "hip" above it (Character
// Creator, Daz Genesis): the body's root is where both meet, so that turning it turns the trunk.
void rootPelvisAboveTheSpine(const Skeleton &s, detail::StickJointIndices &j)
{
    int &pelvis = j[toIndex(StickJoint::Pelvis)];
    const int neck = j[toIndex(StickJoint::Neck)];
    if (pelvis < 0 || neck < 0)
        return;
    int common = pelvis;
    while (common >= 0 && common != neck && !isAncestor(s, common, neck))
        common = s.joint(common).parent;
    if (common >= 0 && common != neck)
        pelvis = common;
}

} // namespace

QString HumanoidMap::checkStructure(const Skeleton &s, const std::array<int, kStickJointCount> &j)
{
    for (int i = 0; i < kStickJointCount; ++i) {
        if (j[i] < 0 || j[i] >= s.jointCount())
            return QCoreApplication::translate("HumanoidMap", "no joint for %1")
                .arg(stickJointName(static_cast<StickJoint>(i)));
    }
    using S = StickJoint;
    const std::pair<S, S> chains[] = {
        {S::LeftShoulder, S::LeftElbow},   {S::LeftElbow, S::LeftWrist},
        {S::RightShoulder, S::RightElbow}, {S::RightElbow, S::RightWrist},
        {S::LeftHip, S::LeftKnee},         {S::LeftKnee, S::LeftAnkle},
        {S::RightHip, S::RightKnee},       {S::RightKnee, S::RightAnkle},
    };
    for (auto [upper, lower] : chains) {
        if (!isAncestor(s, j[toIndex(upper)], j[toIndex(lower)]))
            return QCoreApplication::translate("HumanoidMap", "%1 (%2) is not below %3 (%4)")
                .arg(stickJointName(lower), s.joint(j[toIndex(lower)]).name, stickJointName(upper),
                     s.joint(j[toIndex(upper)]).name);
    }
    if (j[toIndex(S::LeftWrist)] == j[toIndex(S::RightWrist)] ||
        j[toIndex(S::LeftAnkle)] == j[toIndex(S::RightAnkle)])
        return QCoreApplication::translate("HumanoidMap",
                                           "left and right limbs are the same joints");
    return {};
}

namespace {

// The maps users gave, by the skeleton's signature (joint names and hierarchy).
struct GivenMaps
{
    QMutex lock;
    QHash<QString, HumanoidMap> bySkeleton;
};

GivenMaps &givenMaps()
{
    static GivenMaps maps;
    return maps;
}

} // namespace

void HumanoidMap::rememberGiven(const Skeleton &skeleton, const HumanoidMap &map)
{
    const QString signature = skeleton.signature();
    GivenMaps &given = givenMaps();
    const QMutexLocker locked(&given.lock);
    given.bySkeleton.insert(signature, map);
}

Result<HumanoidMap> HumanoidMap::detect(const Skeleton &skeleton,
                                        const std::vector<Eigen::Vector3d> &referencePose)
{
    {
        GivenMaps &given = givenMaps();
        const QMutexLocker locked(&given.lock);
        if (!given.bySkeleton.isEmpty())
            if (const auto it = given.bySkeleton.constFind(skeleton.signature());
                it != given.bySkeleton.cend())
                return *it;
    }
    detail::StickJointIndices byName = detail::matchJointNames(skeleton);
    rootPelvisAboveTheSpine(skeleton, byName);
    if (checkStructure(skeleton, byName).isEmpty())
        return HumanoidMap(byName, Source::Names);
    QString why;
    if (auto byShape = detail::matchTopology(skeleton, referencePose, &why)) {
        if (checkStructure(skeleton, *byShape).isEmpty())
            return HumanoidMap(*byShape, Source::Topology);
    }
    return Result<HumanoidMap>::failure(
        QCoreApplication::translate("HumanoidMap", "not a humanoid: %1").arg(why));
}

Result<HumanoidMap> HumanoidMap::detect(const Motion &motion)
{
    if (motion.frameCount() == 0)
        return detect(motion.skeleton(), motion.skeleton().restPositions());
    return detect(motion.skeleton(), worldPositions(motion, 0));
}

Result<HumanoidMap> HumanoidMap::fromJointNames(const Skeleton &skeleton, const QStringList &names)
{
    if (names.size() != kStickJointCount)
        return Result<HumanoidMap>::failure(
            QCoreApplication::translate("HumanoidMap", "a humanoid map names %1 joints, not %2")
                .arg(kStickJointCount)
                .arg(names.size()));
    std::array<int, kStickJointCount> joints{};
    for (int i = 0; i < kStickJointCount; ++i) {
        joints[i] = skeleton.indexOf(names[i]);
        if (joints[i] < 0)
            return Result<HumanoidMap>::failure(
                QCoreApplication::translate("HumanoidMap", "the skeleton has no joint \"%1\"")
                    .arg(names[i]));
    }
    const QString problem = checkStructure(skeleton, joints);
    if (!problem.isEmpty())
        return Result<HumanoidMap>::failure(problem);
    return HumanoidMap(joints, Source::User);
}

QString HumanoidMap::sourceName() const
{
    switch (m_source) {
    case Source::Names:
        return QStringLiteral("names");
    case Source::Topology:
        return QStringLiteral("topology");
    case Source::User:
        return QStringLiteral("user");
    }
    return {};
}

QStringList HumanoidMap::jointNames(const Skeleton &skeleton) const
{
    QStringList names;
    for (int j : m_joints)
        names << skeleton.joint(j).name;
    return names;
}

StickPose HumanoidMap::stickPose(const std::vector<Eigen::Vector3d> &worldPositions) const
{
    StickPose pose;
    for (int i = 0; i < kStickJointCount; ++i)
        pose[i] = worldPositions[m_joints[i]];
    return pose;
}

} // namespace ms

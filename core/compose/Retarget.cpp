#include "compose/Retarget.h"

#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>

namespace ms {

namespace {

using S = StickJoint;
using Quaternion = Eigen::Quaterniond;
using Vector = Eigen::Vector3d;

struct Bone
{
    S from;
    S to;
};

constexpr std::array<Bone, 10> kBones = {{{S::Pelvis, S::Neck},
                                          {S::Neck, S::Head},
                                          {S::LeftShoulder, S::LeftElbow},
                                          {S::LeftElbow, S::LeftWrist},
                                          {S::RightShoulder, S::RightElbow},
                                          {S::RightElbow, S::RightWrist},
                                          {S::LeftHip, S::LeftKnee},
                                          {S::LeftKnee, S::LeftAnkle},
                                          {S::RightHip, S::RightKnee},
                                          {S::RightKnee, S::RightAnkle}}};

// Hands and feet, each with the joint its limb's lower bone starts at.
constexpr std::array<Bone, 4> kEnds = {{{S::LeftElbow, S::LeftWrist},
                                        {S::RightElbow, S::RightWrist},
                                        {S::LeftKnee, S::LeftAnkle},
                                        {S::RightKnee, S::RightAnkle}}};

Vector at(const std::vector<Vector> &positions, const HumanoidMap &map, S joint)
{
    return positions[map.joint(joint)];
}

// The body's orientation: x to the left (hip line), y up the spine.
Quaternion bodyBasis(const std::vector<Vector> &p, const HumanoidMap &map)
{
    const Vector up = (at(p, map, S::Neck) - at(p, map, S::Pelvis)).normalized();
    Vector left = at(p, map, S::LeftHip) - at(p, map, S::RightHip);
    left = (left - left.dot(up) * up).normalized();
    Eigen::Matrix3d basis;
    basis.col(0) = left;
    basis.col(1) = up;
    basis.col(2) = left.cross(up);
    return Quaternion(basis);
}

double legLength(const std::vector<Vector> &p, const HumanoidMap &map)
{
    auto leg = [&](S hip, S knee, S ankle) {
        return (at(p, map, hip) - at(p, map, knee)).norm() +
               (at(p, map, knee) - at(p, map, ankle)).norm();
    };
    return 0.5 * (leg(S::LeftHip, S::LeftKnee, S::LeftAnkle) +
                  leg(S::RightHip, S::RightKnee, S::RightAnkle));
}

Vector hipCentre(const std::vector<Vector> &p, const HumanoidMap &map)
{
    return 0.5 * (at(p, map, S::LeftHip) + at(p, map, S::RightHip));
}

double lowerAnkle(const std::vector<Vector> &p, const HumanoidMap &map)
{
    return std::min(at(p, map, S::LeftAnkle).y(), at(p, map, S::RightAnkle).y());
}

bool isAncestor(const Skeleton &skeleton, int ancestor, int joint)
{
    for (int j = joint; j >= 0; j = skeleton.joint(j).parent)
        if (j == ancestor)
            return true;
    return false;
}

// The child of `ancestor` on the way down to `joint`.
int childTowards(const Skeleton &skeleton, int ancestor, int joint)
{
    int j = joint;
    while (j >= 0 && skeleton.joint(j).parent != ancestor)
        j = skeleton.joint(j).parent;
    return j;
}

} // namespace

Result<Motion> retargeted(const Motion &source, const Motion &target,
                          const HumanoidMap *givenTargetMap)
{
    using R = Result<Motion>;
    if (source.frameCount() == 0 || target.frameCount() == 0)
        return R::failure(
            QCoreApplication::translate("Retarget", "cannot retarget: a clip has no frames"));
    const Result<HumanoidMap> sourceMap = HumanoidMap::detect(source);
    if (!sourceMap)
        return R::failure(
            QCoreApplication::translate("Retarget", "cannot retarget \"%1\": it is %2")
                .arg(source.name(), sourceMap.error()));
    const Result<HumanoidMap> targetMap =
        givenTargetMap ? Result<HumanoidMap>(*givenTargetMap) : HumanoidMap::detect(target);
    if (!targetMap)
        return R::failure(QCoreApplication::translate(
                              "Retarget", "cannot retarget onto the rig of \"%1\": it is %2")
                              .arg(target.name(), targetMap.error()));
    const Skeleton &rig = target.skeleton();
    const int n = rig.jointCount();

    WorldPose reference;
    computeWorldPose(target, 0, reference);
    WorldPose sourceStart;
    computeWorldPose(source, 0, sourceStart);
    const double sourceLegs = legLength(sourceStart.positions, *sourceMap);
    if (sourceLegs <= 0)
        return R::failure(QCoreApplication::translate(
                              "Retarget", "cannot retarget \"%1\": its legs have no length")
                              .arg(source.name()));
    const double scale = legLength(reference.positions, *targetMap) / sourceLegs;
    // Ankles sit at different heights above the sole on different rigs (and capture setups put
    // the floor in different places): the first frames' standing feet say where each floor is.
    const double sourceFloor = lowerAnkle(sourceStart.positions, *sourceMap);
    const double targetFloor = lowerAnkle(reference.positions, *targetMap);

    // Which target joint turns to follow each canonical bone, and that bone in the joint's frame.
    std::vector<int> follows(n, -1);
    std::vector<Vector> boneInJoint(n, Vector::Zero());
    for (size_t b = 0; b < kBones.size(); ++b) {
        const int from = targetMap->joint(kBones[b].from);
        const int to = targetMap->joint(kBones[b].to);
        const int turning = kBones[b].from == S::Pelvis ? childTowards(rig, from, to) : from;
        if (turning < 0 || !isAncestor(rig, turning, to))
            continue;
        const Vector bone = reference.rotations[turning].conjugate() *
                            (reference.positions[to] - reference.positions[turning]);
        if (bone.norm() < 1e-9)
            continue;
        follows[turning] = int(b);
        boneInJoint[turning] = bone;
    }
    // Hands and feet take the source's world orientation, with the offset between the two rigs'
    // hand (foot) frames that their reference poses show once the forearms (shins) of those
    // poses are made to point the same way: so a rig in a T-pose and a clip that starts with its
    // arms down still agree on where the palm faces.
    const Quaternion targetBody = bodyBasis(reference.positions, *targetMap);
    const Quaternion sourceToTarget =
        targetBody * bodyBasis(sourceStart.positions, *sourceMap).conjugate();
    std::vector<int> end(n, -1);
    std::vector<Quaternion> endOffset(n, Quaternion::Identity());
    for (const Bone &e : kEnds) {
        const int j = targetMap->joint(e.to);
        end[j] = sourceMap->joint(e.to);
        const Vector sourceBone = sourceToTarget * (at(sourceStart.positions, *sourceMap, e.to) -
                                                    at(sourceStart.positions, *sourceMap, e.from));
        const Vector targetBone =
            at(reference.positions, *targetMap, e.to) - at(reference.positions, *targetMap, e.from);
        const Quaternion aligned = Quaternion::FromTwoVectors(sourceBone, targetBone);
        endOffset[j] = (aligned * sourceToTarget * sourceStart.rotations[end[j]]).conjugate() *
                       reference.rotations[j];
    }
    const int pelvis = targetMap->joint(S::Pelvis);
    const Vector hipsInPelvis =
        reference.rotations[pelvis].conjugate() *
        (hipCentre(reference.positions, *targetMap) - reference.positions[pelvis]);

    Motion out(rig, source.fps(), source.frameCount());
    out.setName(source.name());
    WorldPose pose;
    std::vector<Quaternion> rotation(n);
    std::vector<Vector> position(n);
    for (int f = 0; f < source.frameCount(); ++f) {
        computeWorldPose(source, f, pose);
        for (int j = 0; j < n; ++j) {
            const int parent = rig.joint(j).parent;
            if (j == pelvis) {
                rotation[j] = bodyBasis(pose.positions, *sourceMap) * targetBody.conjugate() *
                              reference.rotations[j];
                // The legs hang from the hips, so it is the hips that follow the scaled path.
                position[j] =
                    scale * hipCentre(pose.positions, *sourceMap) - rotation[j] * hipsInPelvis;
                position[j].y() += targetFloor - scale * sourceFloor;
            } else if (parent < 0) {
                rotation[j] = target.rotation(0, j);
                position[j] = target.translation(0, j);
            } else {
                rotation[j] = rotation[parent] * target.rotation(0, j);
                position[j] = position[parent] + rotation[parent] * target.translation(0, j);
            }
            if (end[j] >= 0) {
                rotation[j] = pose.rotations[end[j]] * endOffset[j];
            } else if (follows[j] >= 0) {
                const Bone &bone = kBones[follows[j]];
                const Vector wanted = at(pose.positions, *sourceMap, bone.to) -
                                      at(pose.positions, *sourceMap, bone.from);
                const Vector now = rotation[j] * boneInJoint[j];
                if (wanted.norm() > 1e-9)
                    rotation[j] = Quaternion::FromTwoVectors(now, wanted) * rotation[j];
            }
            rotation[j].normalize();
            if (parent < 0) {
                out.rotation(f, j) = rotation[j];
                out.translation(f, j) = position[j];
            } else {
                out.rotation(f, j) = rotation[parent].conjugate() * rotation[j];
                out.translation(f, j) =
                    rotation[parent].conjugate() * (position[j] - position[parent]);
            }
        }
    }
    return out;
}

} // namespace ms

#include "compose/Retarget.h"

#include "compose/LegIk.h"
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

struct Arm
{
    S shoulder;
    S elbow;
    S wrist;
};
constexpr std::array<Arm, 2> kArms = {{{S::LeftShoulder, S::LeftElbow, S::LeftWrist},
                                       {S::RightShoulder, S::RightElbow, S::RightWrist}}};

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

double armLength(const std::vector<Vector> &p, const HumanoidMap &map)
{
    double length = 0;
    for (const Arm &arm : kArms)
        length += (at(p, map, arm.elbow) - at(p, map, arm.shoulder)).norm() +
                  (at(p, map, arm.wrist) - at(p, map, arm.elbow)).norm();
    return 0.5 * length;
}

Vector chest(const std::vector<Vector> &p, const HumanoidMap &map)
{
    return 0.5 * (at(p, map, S::LeftShoulder) + at(p, map, S::RightShoulder));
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

Vector hipCenter(const std::vector<Vector> &p, const HumanoidMap &map)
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

// Bends one arm of frame f of `out` (whose world rotations and positions are given) so that
// its wrist goes to `wanted`, the hand keeping its world orientation. Joints between shoulder
// and elbow, and between elbow and wrist (twist bones), turn with the bone they lie on.
void reachWithArm(Motion &out, int f, const std::vector<Quaternion> &rotation,
                  const std::vector<Vector> &position, const HumanoidMap &map, const Arm &arm,
                  const Vector &wanted)
{
    const Skeleton &rig = out.skeleton();
    const int shoulder = map.joint(arm.shoulder), elbow = map.joint(arm.elbow),
              wrist = map.joint(arm.wrist);
    const TwoBoneIk ik =
        solveTwoBone(position[shoulder], position[elbow], position[wrist], wanted, position[elbow]);
    const int aboveShoulder = rig.joint(shoulder).parent;
    const int aboveElbow = rig.joint(elbow).parent;
    const int aboveWrist = rig.joint(wrist).parent;
    const Quaternion upper = ik.hip;
    const Quaternion lower = ik.knee * ik.hip;
    out.rotation(f, shoulder) =
        ((aboveShoulder < 0 ? Quaternion::Identity() : rotation[aboveShoulder]).conjugate() *
         upper * rotation[shoulder])
            .normalized();
    out.rotation(f, elbow) =
        ((upper * rotation[aboveElbow]).conjugate() * lower * rotation[elbow]).normalized();
    out.rotation(f, wrist) =
        ((lower * rotation[aboveWrist]).conjugate() * rotation[wrist]).normalized();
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
    // Hands reach for where the source's are about its chest, scaled by arm length: hands that
    // meet (a clap, a two-handed grip) or touch the chest still do on other proportions, as far
    // as the character's arms reach.
    const double sourceArms = armLength(sourceStart.positions, *sourceMap);
    const double armScale =
        sourceArms > 0 ? armLength(reference.positions, *targetMap) / sourceArms : 1.0;
    const int pelvis = targetMap->joint(S::Pelvis);
    const Vector hipsInPelvis =
        reference.rotations[pelvis].conjugate() *
        (hipCenter(reference.positions, *targetMap) - reference.positions[pelvis]);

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
                    scale * hipCenter(pose.positions, *sourceMap) - rotation[j] * hipsInPelvis;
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
        const Vector sourceChest = chest(pose.positions, *sourceMap);
        const Vector targetChest = chest(position, *targetMap);
        for (const Arm &arm : kArms) {
            const Vector sourceShoulder = at(pose.positions, *sourceMap, arm.shoulder);
            const Vector sourceHand = at(pose.positions, *sourceMap, arm.wrist);
            // Out at the side, the arm keeps the source's directions; towards the body's middle,
            // where hands meet each other and the body, it reaches for the place about the
            // chest. Rigs place their shoulder joints differently (CMU's are twice as far apart
            // for their arms' length as Bandai's), so the chest alone would pull hanging arms in.
            const Vector side = sourceShoulder - sourceChest;
            const double across = side.squaredNorm() > 1e-18
                                      ? (sourceHand - sourceChest).dot(side) / side.squaredNorm()
                                      : 1.0;
            // Wholly about the chest within a quarter of the way out to the shoulder.
            const double t = std::clamp((1 - across) / 0.75, 0.0, 1.0);
            const double towardsMiddle = t * t * (3 - 2 * t);
            if (towardsMiddle <= 0)
                continue;
            const Vector asCopied = at(position, *targetMap, arm.wrist);
            const Vector fromChest = targetChest + armScale * (sourceHand - sourceChest);
            reachWithArm(out, f, rotation, position, *targetMap, arm,
                         asCopied + towardsMiddle * (fromChest - asCopied));
        }
    }
    return out;
}

} // namespace ms

#include "compose/LegIk.h"

#include "motion/ForwardKinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ms {

TwoBoneIk solveTwoBone(const Eigen::Vector3d &hip, const Eigen::Vector3d &knee,
                       const Eigen::Vector3d &ankle, const Eigen::Vector3d &target,
                       const Eigen::Vector3d &pole)
{
    TwoBoneIk ik;
    ik.kneePosition = knee;
    ik.anklePosition = ankle;
    const double upper = (knee - hip).norm();
    const double lower = (ankle - knee).norm();
    const Eigen::Vector3d toTarget = target - hip;
    if (upper < 1e-9 || lower < 1e-9 || toTarget.norm() < 1e-9)
        return ik;
    const Eigen::Vector3d along = toTarget.normalized();
    // Never quite straight nor quite folded, so the bend plane stays defined.
    const double reach = std::clamp(toTarget.norm(), std::abs(upper - lower) + 1e-6 * upper,
                                    (upper + lower) * (1 - 1e-9));
    // The knee's side: the pole's offset from the hip-target line, else the bend plane's.
    Eigen::Vector3d side = (pole - hip) - (pole - hip).dot(along) * along;
    if (side.norm() < 1e-9 * upper) {
        const Eigen::Vector3d normal = (knee - hip).cross(ankle - hip);
        side = normal.norm() > 1e-12 ? normal.cross(along) : along.unitOrthogonal();
    }
    side.normalize();
    // Law of cosines: the angle at the hip between the thigh and the hip-target line.
    const double cosHip = std::clamp(
        (upper * upper + reach * reach - lower * lower) / (2 * upper * reach), -1.0, 1.0);
    const double sinHip = std::sqrt(1 - cosHip * cosHip);
    ik.kneePosition = hip + upper * (cosHip * along + sinHip * side);
    ik.anklePosition = hip + reach * along;
    ik.hip = Eigen::Quaterniond::FromTwoVectors(knee - hip, ik.kneePosition - hip);
    ik.knee = Eigen::Quaterniond::FromTwoVectors(ik.hip * (ankle - knee),
                                                 ik.anklePosition - ik.kneePosition);
    return ik;
}

TwoBoneIk bendTwoBone(const Eigen::Vector3d &hip, const Eigen::Vector3d &knee,
                      const Eigen::Vector3d &ankle, const Eigen::Vector3d &target,
                      const Eigen::Vector3d &pole)
{
    TwoBoneIk ik;
    ik.kneePosition = knee;
    ik.anklePosition = ankle;
    const Eigen::Vector3d thigh = knee - hip, shin = ankle - knee;
    const double upper = thigh.norm(), lower = shin.norm();
    const Eigen::Vector3d toTarget = target - hip;
    if (upper < 1e-6 * lower || lower < 1e-6 * upper || toTarget.norm() < 1e-9)
        return ik;
    const double reach = std::clamp(toTarget.norm(), std::abs(upper - lower) + 1e-6 * upper,
                                    (upper + lower) * (1 - 1e-9));
    // The way the shin leaves the thigh's line as the knee bends: the way it does now, or, where
    // the limb is within a degree of straight or folded and has no way of its own, away from the
    // pole (a knee bent towards the pole sends the shin the other way). A target where the end
    // already is then changes nothing, however folded the limb.
    const Eigen::Vector3d u = thigh / upper, v = shin / lower;
    Eigen::Vector3d forward = (pole - hip) - (pole - hip).dot(u) * u;
    if (forward.norm() > 1e-9 * upper)
        forward.normalize();
    else
        forward.setZero();
    constexpr double kOwnWay = 0.02; // the sine of about a degree
    Eigen::Vector3d away = v - v.dot(u) * u;
    away -= std::max(0.0, kOwnWay - away.norm()) * forward;
    away = away.norm() > 1e-12 ? away.normalized() : u.unitOrthogonal();
    // The bend the reach needs (law of cosines), in that plane.
    const double bent = std::acos(std::clamp(
        (reach * reach - upper * upper - lower * lower) / (2 * upper * lower), -1.0, 1.0));
    const Eigen::Vector3d along = std::cos(bent) * u + std::sin(bent) * away;
    const Eigen::Quaterniond bend = Eigen::Quaterniond::FromTwoVectors(v, along);
    const Eigen::Vector3d end = thigh + bend * shin; // from the hip
    ik.hip = Eigen::Quaterniond::FromTwoVectors(end, toTarget);
    ik.knee = ik.hip * bend * ik.hip.conjugate();
    ik.kneePosition = hip + ik.hip * thigh;
    ik.anklePosition = hip + ik.hip * end;
    return ik;
}

Eigen::Vector3d reachWithLeg(Motion &motion, int frame, const LegJoints &leg,
                             const Eigen::Vector3d &target, const Eigen::Vector3d &kneeBend)
{
    const Skeleton &skeleton = motion.skeleton();
    WorldPose pose;
    computeWorldPose(motion, frame, pose);
    const Eigen::Quaterniond ankleWorld = pose.rotations[size_t(leg.ankle)];
    const Eigen::Vector3d hipNow = pose.positions[size_t(leg.hip)];
    const Eigen::Vector3d kneeNow = pose.positions[size_t(leg.knee)];
    // A pole a thigh's length out in front of the knee: the knee's own offset still counts,
    // so a bent leg keeps its plane, but it can no longer change sides.
    const Eigen::Vector3d pole =
        kneeNow + (kneeNow - hipNow).norm() * (pose.rotations[size_t(leg.hip)] * kneeBend);
    const TwoBoneIk ik =
        bendTwoBone(hipNow, kneeNow, pose.positions[size_t(leg.ankle)], target, pole);
    auto parentRotation = [&](int joint) {
        const int parent = skeleton.joint(joint).parent;
        return parent < 0 ? Eigen::Quaterniond::Identity() : pose.rotations[size_t(parent)];
    };
    const Eigen::Quaterniond hipWorld = ik.hip * pose.rotations[size_t(leg.hip)];
    motion.rotation(frame, leg.hip) = (parentRotation(leg.hip).conjugate() * hipWorld).normalized();
    computeWorldPose(motion, frame, pose);
    const Eigen::Quaterniond kneeWorld = ik.knee * pose.rotations[size_t(leg.knee)];
    motion.rotation(frame, leg.knee) =
        (parentRotation(leg.knee).conjugate() * kneeWorld).normalized();
    computeWorldPose(motion, frame, pose);
    motion.rotation(frame, leg.ankle) =
        (parentRotation(leg.ankle).conjugate() * ankleWorld).normalized();
    return pose.positions[size_t(leg.ankle)];
}

namespace {

// A hinge at one frame: the thigh's and shin's directions, the axis a bend towards `bend`
// turns the shin about, and the bend about it (radians from straight, negative backwards).
struct Hinge
{
    WorldPose pose;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    double angle = std::numeric_limits<double>::quiet_NaN();
};

Hinge hingeOf(const Motion &motion, int frame, const LegJoints &limb, const Eigen::Vector3d &bend)
{
    Hinge h;
    computeWorldPose(motion, frame, h.pose);
    const Eigen::Vector3d hip = h.pose.positions[size_t(limb.hip)];
    const Eigen::Vector3d knee = h.pose.positions[size_t(limb.knee)];
    const Eigen::Vector3d ankle = h.pose.positions[size_t(limb.ankle)];
    if (bend.isZero() || (knee - hip).norm() < 1e-9 || (ankle - knee).norm() < 1e-9)
        return h;
    const Eigen::Vector3d u = (knee - hip).normalized(), v = (ankle - knee).normalized();
    Eigen::Vector3d forward = h.pose.rotations[size_t(limb.hip)] * bend;
    forward -= forward.dot(u) * u;
    if (forward.norm() < 1e-3)
        return h;
    h.axis = forward.normalized().cross(u);
    h.angle = std::atan2(u.cross(v).dot(h.axis), u.dot(v));
    return h;
}

} // namespace

double hingeAngle(const Motion &motion, int frame, const LegJoints &limb,
                  const Eigen::Vector3d &bend)
{
    return hingeOf(motion, frame, limb, bend).angle;
}

void keepHingeBendingForward(Motion &motion, int frame, const LegJoints &limb,
                             const Eigen::Vector3d &bend, double from, double softness, double near)
{
    if (softness <= 0)
        return;
    const Hinge h = hingeOf(motion, frame, limb, bend);
    if (std::isnan(h.angle))
        return;
    // The turn nearest `near`: a limb folded up past itself reads as bent backwards by nearly
    // a half turn, and one that comes to it bending forwards is still folded.
    double angle = h.angle;
    if (std::isfinite(near))
        angle += 2 * std::numbers::pi * std::round((near - angle) / (2 * std::numbers::pi));
    if (angle >= from)
        return;
    // Below `from` the bend eases towards from - softness (C1 at `from`, never reaching it).
    const double eased = from - softness + softness * std::exp((angle - from) / softness);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(eased - angle, h.axis));
    const int parent = motion.skeleton().joint(limb.knee).parent;
    const Eigen::Quaterniond above =
        parent < 0 ? Eigen::Quaterniond::Identity() : h.pose.rotations[size_t(parent)];
    motion.rotation(frame, limb.knee) =
        (above.conjugate() * turn * h.pose.rotations[size_t(limb.knee)]).normalized();
}

std::array<LegJoints, 2> legsOf(const HumanoidMap &map)
{
    return {LegJoints{map.joint(StickJoint::LeftHip), map.joint(StickJoint::LeftKnee),
                      map.joint(StickJoint::LeftAnkle)},
            LegJoints{map.joint(StickJoint::RightHip), map.joint(StickJoint::RightKnee),
                      map.joint(StickJoint::RightAnkle)}};
}

std::array<Eigen::Vector3d, 2> kneeBendsOf(const Motion &motion,
                                           const std::array<LegJoints, 2> &legs)
{
    std::array<Eigen::Vector3d, 2> bends{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::array<double, 2> most{0, 0};
    WorldPose pose;
    for (int f = 0; f < motion.frameCount(); ++f) {
        computeWorldPose(motion, f, pose);
        for (size_t side = 0; side < 2; ++side) {
            const LegJoints &leg = legs[side];
            const Eigen::Vector3d hip = pose.positions[size_t(leg.hip)];
            const Eigen::Vector3d knee = pose.positions[size_t(leg.knee)];
            const Eigen::Vector3d ankle = pose.positions[size_t(leg.ankle)];
            if ((knee - hip).norm() < 1e-9 || (ankle - knee).norm() < 1e-9)
                continue;
            // The knee points against where the shin leaves the thigh's line: so at every bend,
            // where the knee's offset from the hip-ankle line turns over past a right angle at
            // the hip (a deep fold on a shin longer than the thigh).
            const Eigen::Vector3d u = (knee - hip).normalized(), v = (ankle - knee).normalized();
            const Eigen::Vector3d out = -(v - v.dot(u) * u);
            if (out.norm() > most[side]) {
                most[side] = out.norm();
                bends[side] = pose.rotations[size_t(leg.hip)].conjugate() * out.normalized();
            }
        }
    }
    return bends;
}

} // namespace ms

#include "compose/MotionAlign.h"

#include "analysis/BodyFrame.h"
#include "motion/ForwardKinematics.h"

#include <cmath>
#include <numbers>

namespace ms {

namespace {

double wrapAngle(double a)
{
    return std::remainder(a, 2 * std::numbers::pi);
}

Eigen::Vector3d onGround(Eigen::Vector3d p)
{
    p.y() = 0;
    return p;
}

} // namespace

Eigen::Quaterniond Placement::facing() const
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitY()));
}

Eigen::Vector3d Placement::toLocal(const Eigen::Vector3d &world) const
{
    return facing().conjugate() * (world - position);
}

Eigen::Vector3d Placement::toWorld(const Eigen::Vector3d &local) const
{
    return position + facing() * local;
}

Placement Placement::advanced(const Placement &step) const
{
    return {toWorld(step.position), wrapAngle(heading + step.heading)};
}

Placement Placement::stepTo(const Placement &next) const
{
    return {toLocal(next.position), wrapAngle(next.heading - heading)};
}

PlacementReader::PlacementReader(const Motion &motion)
{
    Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (map) {
        m_map = *map;
        m_bodyRoot = m_map->joint(StickJoint::Pelvis);
    }
}

Placement PlacementReader::at(const Motion &motion, int frame) const
{
    WorldPose pose;
    computeWorldPose(motion, frame, pose);
    Eigen::Vector3d forward;
    if (m_map) {
        forward = bodyForward(m_map->stickPose(pose.positions));
    } else {
        forward = onGround(pose.rotations[0] * Eigen::Vector3d::UnitZ());
        if (forward.norm() < 1e-9)
            forward = Eigen::Vector3d::UnitZ();
    }
    return {onGround(pose.positions[m_bodyRoot]), std::atan2(forward.x(), forward.z())};
}

void moveOnGround(Motion &motion, const Placement &from, const Placement &to)
{
    const Eigen::Quaterniond turn =
        Eigen::Quaterniond(Eigen::AngleAxisd(to.heading - from.heading, Eigen::Vector3d::UnitY()));
    for (int j = 0; j < motion.jointCount(); ++j) {
        if (motion.skeleton().joint(j).parent >= 0)
            continue;
        for (int f = 0; f < motion.frameCount(); ++f) {
            motion.rotation(f, j) = (turn * motion.rotation(f, j)).normalized();
            motion.translation(f, j) =
                to.position + turn * (motion.translation(f, j) - from.position);
        }
    }
}

Motion aligned(const Motion &clip, int frame, const Placement &to)
{
    Motion out = clip;
    if (clip.frameCount() > 0)
        moveOnGround(out, PlacementReader(clip).at(clip, frame), to);
    return out;
}

Motion alignedAfter(const Motion &previous, const Motion &clip)
{
    if (previous.frameCount() == 0)
        return clip;
    return aligned(clip, 0, PlacementReader(previous).at(previous, previous.frameCount() - 1));
}

} // namespace ms

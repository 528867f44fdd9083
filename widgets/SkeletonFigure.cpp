#include "SkeletonFigure.h"

#include "BodySides.h"
#include "MotionBounds.h"
#include "analysis/BodyFrame.h"
#include "motion/Motion.h"

#include <algorithm>
#include <cmath>

namespace ms {

namespace {
// Proportions of the limbs against the body height: thick enough to read as a body at a
// glance, thin enough that crossing limbs stay apart.
constexpr double kTrunkRadius = 0.036, kLimbRadius = 0.03;
// A foot this close to the floor (body heights) is standing on it.
constexpr double kContactHeight = 0.04;
} // namespace

void SkeletonFigure::analyze(const Motion *motion)
{
    m_map.reset();
    m_bones.clear();
    m_feet = {};
    m_head = -1;
    m_side.clear();
    if (!motion || motion->frameCount() == 0)
        return;
    const Skeleton &skeleton = motion->skeleton();
    if (Result<HumanoidMap> map = HumanoidMap::detect(*motion))
        m_map = *map;
    m_side = bodySides(skeleton, m_map ? &*m_map : nullptr);

    const std::vector<Eigen::Vector3d> rest = worldPositions(*motion, 0);
    const Eigen::AlignedBox3d bounds = motionBounds(*motion, 120);
    const Eigen::Vector3d low = bounds.min(), high = bounds.max();
    m_floor = low.y();
    m_bodyHeight = m_map ? ms::bodyHeight(m_map->stickPose(rest)) : high.y() - low.y();
    m_bodyHeight = std::max(m_bodyHeight, 1e-3);
    m_extentCenter =
        Eigen::Vector3d(0.5 * (low.x() + high.x()), m_floor, 0.5 * (low.z() + high.z()));
    m_extent = std::max(4 * m_bodyHeight, 0.5 * std::hypot(high.x() - low.x(), high.z() - low.z()) +
                                              2 * m_bodyHeight);

    // A root with a single child is a placement node (a ground projection such as Bandai
    // Namco's joint_Root), not a body part: its "bone" would be a line down to the floor.
    const bool placementRoot = skeleton.children(0).size() == 1;
    m_head = m_map ? m_map->joint(StickJoint::Head) : -1;
    m_skullTop = -1;
    for (int child : m_head >= 0 ? skeleton.children(m_head) : std::vector<int>())
        if (m_skullTop < 0 || (rest[size_t(child)] - rest[size_t(m_head)]).norm() >
                                  (rest[size_t(m_skullTop)] - rest[size_t(m_head)]).norm())
            m_skullTop = child;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int parent = skeleton.joint(j).parent;
        // The head sphere stands for the bones inside the skull.
        if (parent < 0 || (parent == 0 && placementRoot) || (parent == m_head && m_head >= 0))
            continue;
        const double length = (rest[size_t(j)] - rest[size_t(parent)]).norm();
        const double base = (m_side[size_t(j)] == 0 ? kTrunkRadius : kLimbRadius) * m_bodyHeight;
        // Short bones (fingers, toes, the rig's helpers) get thinner than the limbs.
        m_bones.push_back({j, parent, float(std::min(base, 0.45 * length))});
    }
    if (m_map) {
        const StickJoint ankles[2] = {StickJoint::LeftAnkle, StickJoint::RightAnkle};
        for (int side = 0; side < 2; ++side) {
            std::vector<bool> in(size_t(skeleton.jointCount()), false);
            in[size_t(m_map->joint(ankles[side]))] = true;
            for (int j = 0; j < skeleton.jointCount(); ++j) {
                const int parent = skeleton.joint(j).parent;
                if (parent >= 0 && in[size_t(parent)])
                    in[size_t(j)] = true;
                if (in[size_t(j)])
                    m_feet[size_t(side)].push_back(j);
            }
        }
    }
}

void SkeletonFigure::poseAt(const Motion &motion, int frame)
{
    computeWorldPose(motion, frame, m_pose);
    updateContacts();
}

void SkeletonFigure::updateContacts()
{
    for (size_t side = 0; side < 2; ++side) {
        double lowest = 1e300;
        for (int j : m_feet[side])
            lowest = std::min(lowest, m_pose.positions[size_t(j)].y());
        m_contacts[side] =
            !m_feet[side].empty() && lowest - m_floor < kContactHeight * m_bodyHeight;
    }
}

Eigen::Vector3d SkeletonFigure::rootPosition() const
{
    if (m_pose.positions.empty())
        return Eigen::Vector3d::Zero();
    const int pelvis = m_map ? m_map->joint(StickJoint::Pelvis) : 0;
    return m_pose.positions[size_t(pelvis)];
}

Eigen::Vector3d SkeletonFigure::skullCenter() const
{
    const Eigen::Vector3d head = m_pose.positions[size_t(m_head)];
    if (m_skullTop >= 0) // a head end site: the skull lies between it and the head joint
        return head + 0.55 * (m_pose.positions[size_t(m_skullTop)] - head);
    const Eigen::Vector3d neck = m_pose.positions[size_t(m_map->joint(StickJoint::Neck))];
    const Eigen::Vector3d up = (head - neck).norm() > 1e-9
                                   ? Eigen::Vector3d((head - neck).normalized())
                                   : Eigen::Vector3d::UnitY();
    return head + up * 0.5 * kHeadRadius * m_bodyHeight;
}

} // namespace ms

#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <vector>

namespace ms {

class Motion;

// A motion's skeleton as the OpenGL viewport draws it: its bones as tapered limbs (each with
// its radius at the parent end), every joint's side of the body, the feet, the head and the
// top of the skull, the floor it stands on, its height, and the patch of ground it travels
// over; then the pose at one frame and which feet stand on the floor in it.
class SkeletonFigure
{
public:
    static constexpr double kHeadRadius = 0.068; // body heights

    struct Bone
    {
        int joint, parent;
        float radius; // at the parent end; the child end tapers
    };

    // Reads the skeleton of motion; a null or empty motion leaves no bones, feet or head.
    void analyze(const Motion *motion);
    // The pose at frame of the motion analysed, and its foot contacts.
    void poseAt(const Motion &motion, int frame);

    const WorldPose &pose() const { return m_pose; }
    const std::optional<HumanoidMap> &map() const { return m_map; }
    const std::vector<Bone> &bones() const { return m_bones; }
    // The side of the body joint is on (BodySides): 1 left, -1 right, 0 centre.
    int side(int joint) const { return m_side.empty() ? 0 : m_side[size_t(joint)]; }
    // Left, right: the ankle and the joints below it.
    const std::array<std::vector<int>, 2> &feet() const { return m_feet; }
    std::array<bool, 2> contacts() const { return m_contacts; }
    int head() const { return m_head; }
    // Where the head sphere sits in the pose; only with a head.
    Eigen::Vector3d skullCenter() const;
    // The pelvis (the root without a humanoid map) in the pose.
    Eigen::Vector3d rootPosition() const;

    double floor() const { return m_floor; }
    double bodyHeight() const { return m_bodyHeight; }
    // The middle of the ground the whole motion covers, and its horizontal radius.
    const Eigen::Vector3d &extentCenter() const { return m_extentCenter; }
    double extent() const { return m_extent; }

private:
    void updateContacts();

    std::optional<HumanoidMap> m_map;
    WorldPose m_pose;
    std::vector<int> m_side;
    std::vector<Bone> m_bones;
    std::array<std::vector<int>, 2> m_feet;
    std::array<bool, 2> m_contacts{false, false};
    int m_head = -1;
    int m_skullTop = -1; // the head's farthest child (an end site), or -1
    double m_floor = 0;
    double m_bodyHeight = 170;
    Eigen::Vector3d m_extentCenter = Eigen::Vector3d::Zero();
    double m_extent = 500;
};

} // namespace ms

#pragma once

#include "motion/Motion.h"

#include <array>

namespace ms {

// A pose of the demo library's puppet, told as an animator would: which way the body faces,
// how the trunk and head lean, and where each bone of the limbs points. Angles are degrees.
// A limb bone's direction starts hanging straight down; flex swings it toward the front
// (90: forward, 180: straight up, negative: behind), abd away from the body's midline.
// All values are plain numbers in one array so that poses can be blended and interpolated.
struct PuppetPose
{
    enum Value {
        Yaw,      // facing, about the vertical (0: +Z)
        Lean,     // trunk forward from upright (negative: back)
        SideLean, // trunk toward the puppet's left
        Twist,    // shoulders turned toward the left about the trunk
        Nod,      // head forward, on top of the trunk's lean
        LeftArmFlex,
        LeftArmAbd,
        LeftForearmFlex,
        LeftForearmAbd,
        RightArmFlex,
        RightArmAbd,
        RightForearmFlex,
        RightForearmAbd,
        LeftThighFlex,
        LeftThighAbd,
        LeftShinFlex,
        LeftShinAbd,
        RightThighFlex,
        RightThighAbd,
        RightShinFlex,
        RightShinAbd,
        LeftToesUp, // the foot's pitch from flat
        RightToesUp,
        Lift, // cm of the lowest foot above the ground (a jump's flight)
        Count
    };
    std::array<double, Count> values{};

    double &operator[](Value v) { return values[v]; }
    double operator[](Value v) const { return values[v]; }

    // Standing at ease: arms hanging a little away from the body, knees almost straight.
    static PuppetPose standing();
    // sum of weights[i] * poses[i], value by value (interpolation and style exaggeration).
    static PuppetPose combination(std::initializer_list<std::pair<double, const PuppetPose *>>);
};

// A 172 cm humanoid rig with BVH-style joint names (Hips, Spine, LeftArm, LeftUpLeg, ...), Y up,
// facing +Z in its rest T-pose, posed from PuppetPose values. The feet stay on the ground:
// each frame is raised or lowered so that the lowest point of the feet touches it (plus Lift).
class Puppet
{
public:
    Puppet();

    const Skeleton &skeleton() const { return m_skeleton; }
    // Poses frame of motion (which must have this skeleton) with the pelvis above the ground
    // point (x, z).
    void pose(const PuppetPose &pose, double x, double z, Motion &motion, int frame) const;
    // Where the feet's joints would be for a pose, relative to the pelvis on the ground plane
    // (used to move the pelvis so that a planted foot does not slide).
    Eigen::Vector3d footRelativeToPelvis(const PuppetPose &pose, int side) const;
    // The lowest point of a foot (ankle, ball or toe tip) below the pelvis, in cm.
    double soleBelowPelvis(const PuppetPose &pose, int side) const;

private:
    std::vector<Eigen::Quaterniond> worldRotations(const PuppetPose &pose) const;

    Skeleton m_skeleton;
    int m_hips, m_spine, m_chest, m_neck, m_head, m_headEnd;
    std::array<int, 2> m_shoulder, m_arm, m_forearm, m_hand, m_thigh, m_shin, m_foot, m_toes;
    std::vector<int> m_feetJoints; // whose lowest point touches the ground, left foot's first
};

} // namespace ms

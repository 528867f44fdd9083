#include "demo/Puppet.h"

#include "motion/ForwardKinematics.h"

#include <cmath>
#include <numbers>

namespace ms {

namespace {

constexpr double kDegree = std::numbers::pi / 180;

Eigen::Vector3d rotatedX(const Eigen::Vector3d &v, double degrees)
{
    return Eigen::AngleAxisd(degrees * kDegree, Eigen::Vector3d::UnitX()) * v;
}

Eigen::Vector3d rotatedZ(const Eigen::Vector3d &v, double degrees)
{
    return Eigen::AngleAxisd(degrees * kDegree, Eigen::Vector3d::UnitZ()) * v;
}

// A limb bone's direction in the body's frame (left is +X): down, swung forward by flex and
// outward (toward side: +1 left, -1 right) by abd.
Eigen::Vector3d limbDirection(double flex, double abd, double side)
{
    return rotatedZ(rotatedX(-Eigen::Vector3d::UnitY(), -flex), side * abd);
}

// The trunk's direction: up, leaned forward and toward the left.
Eigen::Vector3d trunkDirection(double lean, double sideLean)
{
    return rotatedZ(rotatedX(Eigen::Vector3d::UnitY(), lean), -sideLean);
}

} // namespace

PuppetPose PuppetPose::standing()
{
    PuppetPose p;
    for (int side = 0; side < 2; ++side) {
        const int arm = side == 0 ? LeftArmFlex : RightArmFlex;
        const int leg = side == 0 ? LeftThighFlex : RightThighFlex;
        p.values[arm + 1] = 8;  // abd
        p.values[arm + 2] = 8;  // forearm a little forward
        p.values[arm + 3] = 6;  // and out
        p.values[leg] = 3;      // thigh
        p.values[leg + 1] = 4;  // feet a little apart
        p.values[leg + 2] = -1; // shin: knee almost straight
        p.values[leg + 3] = 4;
    }
    return p;
}

PuppetPose
PuppetPose::combination(std::initializer_list<std::pair<double, const PuppetPose *>> terms)
{
    PuppetPose p;
    for (const auto &[weight, pose] : terms)
        for (int v = 0; v < Count; ++v)
            p.values[v] += weight * pose->values[v];
    return p;
}

Puppet::Puppet()
{
    auto add = [&](const QString &name, int parent, Eigen::Vector3d offset, bool end = false) {
        Joint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset;
        j.endSite = end;
        return m_skeleton.addJoint(j);
    };
    m_hips = add(u"Hips"_qs, -1, {0, 97, 0});
    m_spine = add(u"Spine"_qs, m_hips, {0, 10, 0});
    m_chest = add(u"Spine1"_qs, m_spine, {0, 18, 0});
    m_neck = add(u"Neck"_qs, m_chest, {0, 20, 0});
    m_head = add(u"Head"_qs, m_neck, {0, 9, 0});
    m_headEnd = add(u"Head_End"_qs, m_head, {0, 18, 0}, true);
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1 : -1;
        const QString s = side == 0 ? u"Left"_qs : u"Right"_qs;
        m_shoulder[side] = add(s + u"Shoulder"_qs, m_chest, {4 * x, 17, 0});
        m_arm[side] = add(s + u"Arm"_qs, m_shoulder[side], {13 * x, 0, 0});
        m_forearm[side] = add(s + u"ForeArm"_qs, m_arm[side], {27 * x, 0, 0});
        m_hand[side] = add(s + u"Hand"_qs, m_forearm[side], {24 * x, 0, 0});
        add(s + u"Hand_End"_qs, m_hand[side], {9 * x, 0, 0}, true);
    }
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1 : -1;
        const QString s = side == 0 ? u"Left"_qs : u"Right"_qs;
        m_thigh[side] = add(s + u"UpLeg"_qs, m_hips, {9 * x, -5, 0});
        m_shin[side] = add(s + u"Leg"_qs, m_thigh[side], {0, -43, 0});
        m_foot[side] = add(s + u"Foot"_qs, m_shin[side], {0, -42, 0});
        m_toes[side] = add(s + u"ToeBase"_qs, m_foot[side], {0, -7, 13});
        const int end = add(s + u"Toe_End"_qs, m_toes[side], {0, 0, 6}, true);
        m_feetJoints.insert(m_feetJoints.end(), {m_foot[side], m_toes[side], end});
    }
}

std::vector<Eigen::Quaterniond> Puppet::worldRotations(const PuppetPose &p) const
{
    using V = PuppetPose::Value;
    const Eigen::Quaterniond facing(
        Eigen::AngleAxisd(p[V::Yaw] * kDegree, Eigen::Vector3d::UnitY()));
    std::vector<Eigen::Quaterniond> world(m_skeleton.jointCount(), facing);
    // Each bone turns from where its parent carries it to where the pose points it, by the
    // smallest rotation: no twist is invented.
    auto aim = [&](int joint, int child, const Eigen::Vector3d &bodyDirection) {
        const Joint &j = m_skeleton.joint(joint);
        const Eigen::Quaterniond &parent = world[j.parent];
        const Eigen::Vector3d carried = parent * m_skeleton.joint(child).offset.normalized();
        world[joint] = Eigen::Quaterniond::FromTwoVectors(carried, facing * bodyDirection) * parent;
    };
    const double lean = p[V::Lean], side = p[V::SideLean];
    aim(m_spine, m_chest, trunkDirection(lean / 2, side / 2));
    aim(m_chest, m_neck, trunkDirection(lean, side));
    world[m_chest] =
        Eigen::AngleAxisd(p[V::Twist] * kDegree, world[m_chest] * Eigen::Vector3d::UnitY()) *
        world[m_chest];
    aim(m_neck, m_head, trunkDirection(lean + p[V::Nod] / 2, side));
    aim(m_head, m_headEnd, trunkDirection(lean + p[V::Nod], side));
    for (int s = 0; s < 2; ++s) {
        const double outward = s == 0 ? 1 : -1;
        const int arm = s == 0 ? V::LeftArmFlex : V::RightArmFlex;
        const int leg = s == 0 ? V::LeftThighFlex : V::RightThighFlex;
        world[m_shoulder[s]] = world[m_chest];
        aim(m_arm[s], m_forearm[s], limbDirection(p.values[arm], p.values[arm + 1], outward));
        aim(m_forearm[s], m_hand[s], limbDirection(p.values[arm + 2], p.values[arm + 3], outward));
        world[m_hand[s]] = world[m_forearm[s]];
        aim(m_thigh[s], m_shin[s], limbDirection(p.values[leg], p.values[leg + 1], outward));
        aim(m_shin[s], m_foot[s], limbDirection(p.values[leg + 2], p.values[leg + 3], outward));
        const double toesUp = p[s == 0 ? V::LeftToesUp : V::RightToesUp];
        aim(m_foot[s], m_toes[s], rotatedX(m_skeleton.joint(m_toes[s]).offset, -toesUp));
        world[m_toes[s]] = world[m_foot[s]];
    }
    return world;
}

void Puppet::pose(const PuppetPose &p, double x, double z, Motion &motion, int frame) const
{
    const std::vector<Eigen::Quaterniond> world = worldRotations(p);
    for (int j = 0; j < m_skeleton.jointCount(); ++j) {
        const int parent = m_skeleton.joint(j).parent;
        motion.rotation(frame, j) =
            (parent < 0 ? world[j] : world[parent].conjugate() * world[j]).normalized();
        motion.translation(frame, j) = m_skeleton.joint(j).offset;
    }
    motion.rootTranslation(frame) = Eigen::Vector3d(x, 0, z);
    const std::vector<Eigen::Vector3d> at = worldPositions(motion, frame);
    double lowest = 1e300;
    for (int j : m_feetJoints)
        lowest = std::min(lowest, at[j].y());
    motion.rootTranslation(frame).y() = -lowest + p[PuppetPose::Lift];
}

double Puppet::soleBelowPelvis(const PuppetPose &p, int side) const
{
    Motion one(m_skeleton, 30, 1);
    pose(p, 0, 0, one, 0);
    const std::vector<Eigen::Vector3d> at = worldPositions(one, 0);
    double lowest = 1e300;
    for (size_t k = 0; k < 3; ++k)
        lowest = std::min(lowest, at[m_feetJoints[3 * side + k]].y());
    return at[m_hips].y() - lowest;
}

Eigen::Vector3d Puppet::footRelativeToPelvis(const PuppetPose &p, int side) const
{
    Motion one(m_skeleton, 30, 1);
    pose(p, 0, 0, one, 0);
    const std::vector<Eigen::Vector3d> at = worldPositions(one, 0);
    return at[m_foot[side]] - at[m_hips];
}

} // namespace ms

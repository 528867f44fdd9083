#pragma once

#include <Eigen/Geometry>
#include <QString>

#include <vector>

namespace ms {

struct Joint
{
    QString name;
    int parent = -1;
    // Local translation from the parent in the rest pose (a BVH OFFSET).
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    // Local rotation in the rest pose (identity for BVH; the node rotation of FBX/glTF rigs).
    Eigen::Quaterniond restRotation = Eigen::Quaterniond::Identity();
    // A BVH "End Site": a leaf that carries geometry (head top, finger tip) but no channels.
    bool endSite = false;
};

// The joint hierarchy of a motion. Joints are stored so that a parent always comes before its
// children, which lets forward kinematics run as one pass over the array.
class Skeleton
{
public:
    // Returns the new joint's index. The parent must already exist (or be -1 for a root).
    int addJoint(Joint joint);

    int jointCount() const { return static_cast<int>(m_joints.size()); }
    const Joint &joint(int index) const { return m_joints[index]; }
    Joint &joint(int index) { return m_joints[index]; }
    const std::vector<Joint> &joints() const { return m_joints; }

    int indexOf(const QString &name) const;
    std::vector<int> children(int index) const;
    int depth(int index) const;

    // World positions of the rest pose.
    std::vector<Eigen::Vector3d> restPositions() const;

    // Names and parent structure, hashed: identifies "the same rig" across files so that a user's
    // humanoid-map override can be saved once and found again.
    QString signature() const;

    // How long the skeleton's length unit is in metres, where the file says (glTF's metre, an
    // ASF's length unit, FBX's unit scale); 0 where it does not (BVH). Kept on the skeleton so
    // that every motion cut, blended or retargeted from it keeps it; see lengthUnitOf().
    double metersPerUnit() const { return m_metersPerUnit; }
    void setMetersPerUnit(double meters) { m_metersPerUnit = meters; }

private:
    std::vector<Joint> m_joints;
    double m_metersPerUnit = 0;
};

} // namespace ms

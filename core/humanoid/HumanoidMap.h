#pragma once

#include "Result.h"
#include "humanoid/StickFigure.h"
#include "motion/Skeleton.h"

#include <QStringList>

#include <array>
#include <vector>

namespace ms {

class Motion;

// Which skeleton joint plays each canonical stick joint.
class HumanoidMap
{
public:
    enum class Source { Names, Topology, User };

    // Names first (CMU BVH and ASF, Bandai Namco, Mixamo, 3ds Max Biped, HumanIK, Unreal), then
    // topology and geometry of the reference pose when names fail. A skeleton that has no
    // humanoid shape is an error ("not a humanoid: ..."), never a guess.
    static Result<HumanoidMap> detect(const Skeleton &skeleton,
                                      const std::vector<Eigen::Vector3d> &referencePose);
    // For motions: the reference pose is the first frame (rest poses of some rigs are folded).
    static Result<HumanoidMap> detect(const Motion &motion);
    // A user's choice: one skeleton joint name per stick joint, in StickJoint order.
    static Result<HumanoidMap> fromJointNames(const Skeleton &skeleton, const QStringList &names);
    // A map the user gave for a skeleton (a rig's joints mapped by hand): from then on, in
    // this process, detect() gives it for every motion on that skeleton, before names or
    // shape. A character's motions are retargeted onto its rig and then mirrored, blended and
    // bent towards drawings (PoseWarp) on it: none of that may fail on a rig whose names say
    // nothing, once its user has said which joint is which.
    static void rememberGiven(const Skeleton &skeleton, const HumanoidMap &map);

    int joint(StickJoint j) const { return m_joints[toIndex(j)]; }
    Source source() const { return m_source; }
    QString sourceName() const;
    // Joint names in StickJoint order, the form user overrides are saved in.
    QStringList jointNames(const Skeleton &skeleton) const;

    StickPose stickPose(const std::vector<Eigen::Vector3d> &worldPositions) const;

    // Checks that the limbs are chains in the hierarchy (elbow below shoulder, ...).
    static QString checkStructure(const Skeleton &skeleton,
                                  const std::array<int, kStickJointCount> &j);

private:
    HumanoidMap(std::array<int, kStickJointCount> joints, Source source)
        : m_joints(joints), m_source(source)
    {
    }

    std::array<int, kStickJointCount> m_joints{};
    Source m_source = Source::Names;
};

} // namespace ms

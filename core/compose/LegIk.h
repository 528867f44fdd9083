#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <Eigen/Geometry>

#include <array>
#include <limits>

namespace ms {

// The world rotations that bend a two-bone limb (hip, knee, ankle positions) so that its end
// reaches `target`: `hip` turns the thigh about the hip, then `knee` turns the shin about the
// bent knee (apply it after `hip`: the shin's world rotation becomes knee * hip * old). The knee
// stays in the plane of the limb's current bend, on the side of `pole` (the knee itself unless
// the leg is straight). Bone lengths are kept; a target out of reach is clamped to the nearest
// reachable point on the line from the hip, so the leg straightens (or folds) towards it.
struct TwoBoneIk
{
    Eigen::Quaterniond hip = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond knee = Eigen::Quaterniond::Identity();
    Eigen::Vector3d kneePosition = Eigen::Vector3d::Zero();
    Eigen::Vector3d anklePosition = Eigen::Vector3d::Zero();
};

TwoBoneIk solveTwoBone(const Eigen::Vector3d &hip, const Eigen::Vector3d &knee,
                       const Eigen::Vector3d &ankle, const Eigen::Vector3d &target,
                       const Eigen::Vector3d &pole);

// The same reach by the smallest change of the limb as it is: the knee opens or closes about
// its own hinge until hip and end are as far apart as hip and target, then the whole limb turns
// about the hip onto the target. A target where the end already is changes nothing, and one
// that moves a little moves the knee a little, however bent or straight the limb: solveTwoBone
// builds the knee afresh from the hip-target line, which spins it about that line when the end
// comes close to the hip. Where the limb is within a degree of straight or folded and has no
// bend of its own, it bends away from `pole` (the way the knee points).
TwoBoneIk bendTwoBone(const Eigen::Vector3d &hip, const Eigen::Vector3d &knee,
                      const Eigen::Vector3d &ankle, const Eigen::Vector3d &target,
                      const Eigen::Vector3d &pole);

// The joints of one leg: the knee below the hip, the ankle below the knee (joints between them,
// such as twist bones, are carried along).
struct LegJoints
{
    int hip = -1;
    int knee = -1;
    int ankle = -1;
};

// A humanoid's legs, left then right.
std::array<LegJoints, 2> legsOf(const HumanoidMap &map);

// Bends one leg of `frame` of `motion` so that its ankle reaches `target` (world space), writing
// the hip's and knee's local rotations; the ankle's local rotation is changed so the foot keeps
// its world orientation. Returns where the ankle ends up (the target when it is in reach).
// kneeBend, when not zero, is the way the knee points in the hip joint's own frame (see
// kneeBendsOf): a leg held nearly straight has no bend plane of its own, and taking the knee's
// tiny offset from the hip-target line for one lets the knee flip to the back from one frame
// to the next.
Eigen::Vector3d reachWithLeg(Motion &motion, int frame, const LegJoints &leg,
                             const Eigen::Vector3d &target,
                             const Eigen::Vector3d &kneeBend = Eigen::Vector3d::Zero());

// The bend of a hinge (knee, elbow) at `frame` of `motion`: radians from straight, positive
// the way `bend` (as from kneeBendsOf) says it bends, negative backwards; NaN where it says
// nothing (no bend known, a bone of no length).
double hingeAngle(const Motion &motion, int frame, const LegJoints &limb,
                  const Eigen::Vector3d &bend);

// Keeps a hinge bending the way it bends: where its bend (hingeAngle, taken the turn nearest
// `near`, so that a limb folded up past itself stays folded) is below `from`, the shin turns
// about the hinge so that the bend eases smoothly towards from - softness and never gets
// there. Offsets that a warp adds to a clip's rotations are right at the keys but, added to the
// clip's own bend between them, can bend a knee backwards.
void keepHingeBendingForward(Motion &motion, int frame, const LegJoints &limb,
                             const Eigen::Vector3d &bend, double from, double softness,
                             double near = std::numeric_limits<double>::quiet_NaN());

// The way each knee points, in its hip joint's own frame, at the frame of `motion` where that
// leg is nearest a right-angle bend (a hinge bends one way, so this holds for every frame);
// zero for a leg that is never bent.
std::array<Eigen::Vector3d, 2> kneeBendsOf(const Motion &motion,
                                           const std::array<LegJoints, 2> &legs);

} // namespace ms

#include "compose/MotionMirror.h"

#include "analysis/BodyFrame.h"
#include "motion/ForwardKinematics.h"

#include <QCoreApplication>

namespace ms {

namespace {

using Matrix = Eigen::Matrix3d;

Matrix reflection(const Eigen::Vector3d &unitNormal)
{
    return Matrix::Identity() - 2 * unitNormal * unitNormal.transpose();
}

// Per joint, the reflection S (in the joint's own frame) that relates its partner's frame to its
// own: a joint's mirrored world rotation is M * R(partner) * S. Positions come out exact with any
// S, since bone offsets are mirrored along; S decides that the mirrored rig keeps the rig's own
// offsets and bone axes. Where a child's direction differs much from its partner's (a left bone
// along +x, the right along -x) the reflection mapping one onto the other is unique. Elsewhere a
// side joint relates to its partner as its parent does, through the rest rotations; a centre
// joint (the root first) takes the mirror plane as its first frame sees it, turned to keep its
// centre child on it. A pose-based guess is only used on the centre line because a walk's first
// frame has the two feet in different poses. Each choice makes S(partner) the inverse of S, also
// for the mirrored rig, hence mirroring twice is the identity.
std::vector<Matrix> partnerReflections(const Motion &motion, const std::vector<int> &partner,
                                       const MirrorPlane &plane)
{
    const Skeleton &skeleton = motion.skeleton();
    WorldPose first;
    computeWorldPose(motion, 0, first);
    std::vector<Matrix> s(skeleton.jointCount(), Matrix::Identity());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int m = partner[j];
        Eigen::Vector3d mapped = Eigen::Vector3d::Zero();
        Eigen::Vector3d center = Eigen::Vector3d::Zero();
        for (const int c : skeleton.children(j)) {
            const Eigen::Vector3d &own = skeleton.joint(c).offset;
            const Eigen::Vector3d &other = skeleton.joint(partner[c]).offset;
            if (own.norm() < 1e-9 || other.norm() < 1e-9)
                continue;
            // Directions, not offsets: a rig's sides may differ a little in length.
            const Eigen::Vector3d d = own.normalized() - other.normalized();
            if (d.norm() > 0.5 && d.norm() > mapped.norm())
                mapped = d;
            if (partner[c] == c && own.norm() > center.norm())
                center = own;
        }
        if (mapped.norm() > 0) {
            s[j] = reflection(mapped.normalized());
        } else if (m == j) {
            Eigen::Vector3d normal = first.rotations[j].conjugate() * plane.normal;
            if (center.norm() > 0) {
                const Eigen::Vector3d along = center.normalized();
                const Eigen::Vector3d across = normal - normal.dot(along) * along;
                if (across.norm() > 1e-6)
                    normal = across;
            }
            s[j] = reflection(normal.normalized());
        } else {
            const Matrix qj = skeleton.joint(j).restRotation.toRotationMatrix();
            const Matrix qm = skeleton.joint(m).restRotation.toRotationMatrix();
            s[j] = qj.transpose() * s[skeleton.joint(j).parent] * qm;
        }
    }
    return s;
}

} // namespace

Eigen::Vector3d MirrorPlane::reflect(const Eigen::Vector3d &p) const
{
    return p - 2 * (p - point).dot(normal) * normal;
}

Eigen::Matrix3d MirrorPlane::linear() const
{
    return reflection(normal);
}

Result<MirrorPlane> sagittalPlane(const Motion &motion, int frame)
{
    if (frame < 0 || frame >= motion.frameCount())
        return Result<MirrorPlane>::failure(
            QCoreApplication::translate("MotionMirror", "no frame %1 to mirror about").arg(frame));
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return Result<MirrorPlane>::failure(
            QCoreApplication::translate("MotionMirror", "cannot find the body's left and right: ") +
            map.error());
    const StickPose pose = map->stickPose(worldPositions(motion, frame));
    const Eigen::Vector3d forward = bodyForward(pose);
    MirrorPlane plane;
    plane.point = pose[toIndex(StickJoint::Pelvis)];
    plane.normal = Eigen::Vector3d::UnitY().cross(forward).normalized();
    return plane;
}

Result<std::vector<int>> leftRightPartners(const Skeleton &skeleton, const HumanoidMap &map)
{
    using R = Result<std::vector<int>>;
    std::vector<int> partner(skeleton.jointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j)
        partner[j] = j;
    std::vector<std::pair<int, int>> pairs;
    auto link = [&](int a, int b) {
        if ((partner[a] != a && partner[a] != b) || (partner[b] != b && partner[b] != a))
            return false;
        if (partner[a] == a)
            pairs.emplace_back(a, b);
        partner[a] = b;
        partner[b] = a;
        return true;
    };
    const auto asymmetric = [&](int a, int b) {
        return R::failure(
            QCoreApplication::translate(
                "MotionMirror", "the skeleton's sides do not match (%1 against %2): cannot mirror")
                .arg(skeleton.joint(a).name, skeleton.joint(b).name));
    };
    using S = StickJoint;
    const std::pair<S, S> limbs[] = {
        {S::LeftShoulder, S::RightShoulder}, {S::LeftElbow, S::RightElbow},
        {S::LeftWrist, S::RightWrist},       {S::LeftHip, S::RightHip},
        {S::LeftKnee, S::RightKnee},         {S::LeftAnkle, S::RightAnkle}};
    for (const auto &[left, right] : limbs) {
        int a = map.joint(left);
        int b = map.joint(right);
        // Both sides must meet in one joint (the chest, the pelvis) before the root.
        while (a != b || a < 0) {
            if (a < 0 || b < 0 || skeleton.depth(a) != skeleton.depth(b) || !link(a, b))
                return asymmetric(map.joint(left), map.joint(right));
            a = skeleton.joint(a).parent;
            b = skeleton.joint(b).parent;
        }
    }
    for (size_t i = 0; i < pairs.size(); ++i) {
        const auto [a, b] = pairs[i];
        const std::vector<int> ca = skeleton.children(a);
        const std::vector<int> cb = skeleton.children(b);
        if (ca.size() != cb.size())
            return asymmetric(a, b);
        for (size_t k = 0; k < ca.size(); ++k)
            if (!link(ca[k], cb[k]))
                return asymmetric(ca[k], cb[k]);
    }
    return partner;
}

Result<Motion> mirrored(const Motion &motion)
{
    const Result<MirrorPlane> plane = sagittalPlane(motion);
    if (!plane)
        return Result<Motion>::failure(plane.error());
    return mirrored(motion, *plane);
}

Result<Motion> mirrored(const Motion &motion, const MirrorPlane &plane)
{
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return Result<Motion>::failure(
            QCoreApplication::translate("MotionMirror", "cannot find the body's left and right: ") +
            map.error());
    const Result<std::vector<int>> partners = leftRightPartners(motion.skeleton(), *map);
    if (!partners)
        return Result<Motion>::failure(partners.error());
    const std::vector<int> &partner = *partners;
    const Matrix mirror = plane.linear();
    const std::vector<Matrix> s = partnerReflections(motion, partner, plane);

    Motion out = motion;
    out.setName(motion.name() + u" (mirrored)"_qs);
    // The mirrored rig: a left bone gets the right one's offset, seen through the reflection. Rest
    // rotations stay, so that the mirrored rig's reflections are the same and mirroring it back
    // gives the original.
    for (int j = 0; j < motion.jointCount(); ++j) {
        const int parent = motion.skeleton().joint(j).parent;
        if (parent >= 0)
            out.skeleton().joint(j).offset =
                s[parent].transpose() * motion.skeleton().joint(partner[j]).offset;
    }
    for (int f = 0; f < motion.frameCount(); ++f) {
        for (int j = 0; j < motion.jointCount(); ++j) {
            const int m = partner[j];
            const int parent = motion.skeleton().joint(j).parent;
            const Matrix r = motion.rotation(f, m).toRotationMatrix();
            if (parent < 0) {
                out.rotation(f, j) = Eigen::Quaterniond(Matrix(mirror * r * s[j])).normalized();
                out.translation(f, j) = plane.reflect(motion.translation(f, m));
            } else {
                const Matrix sp = s[parent].transpose();
                out.rotation(f, j) = Eigen::Quaterniond(Matrix(sp * r * s[j])).normalized();
                out.translation(f, j) = sp * motion.translation(f, m);
            }
        }
    }
    return out;
}

} // namespace ms

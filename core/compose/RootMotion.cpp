#include "compose/RootMotion.h"

#include "compose/MotionAlign.h"
#include "motion/ForwardKinematics.h"

namespace ms {

namespace {

// The skeleton with a new root joint above the old one, at the floor under it.
Motion withNewRoot(const Motion &motion)
{
    Skeleton skeleton;
    Joint root;
    root.name = motion.skeleton().indexOf(u"root"_qs) < 0 ? u"root"_qs : u"motion_root"_qs;
    skeleton.addJoint(root);
    for (Joint joint : motion.skeleton().joints()) {
        joint.parent += 1; // a root's -1 becomes the new root
        skeleton.addJoint(joint);
    }
    skeleton.setMetersPerUnit(motion.skeleton().metersPerUnit());
    Motion out(skeleton, motion.fps(), motion.frameCount());
    out.setName(motion.name());
    for (int f = 0; f < motion.frameCount(); ++f)
        for (int j = 0; j < motion.jointCount(); ++j) {
            out.rotation(f, j + 1) = motion.rotation(f, j);
            out.translation(f, j + 1) = motion.translation(f, j);
        }
    return out;
}

} // namespace

Motion startingAtOrigin(const Motion &motion)
{
    if (motion.frameCount() == 0)
        return motion;
    return aligned(motion, 0, Placement{});
}

Motion inPlace(const Motion &motion, bool onRootBone)
{
    Motion out = startingAtOrigin(motion);
    if (out.frameCount() == 0)
        return out;
    int body = PlacementReader(out).bodyRoot();
    if (onRootBone && out.skeleton().joint(body).parent < 0) {
        out = withNewRoot(out);
        body += 1;
    }
    // The topmost joint moves everything; with a root bone, the joint under it on the way down
    // to the hips hands the travel back, so the hips keep their world path but stand still
    // over the root.
    int top = body, below = body;
    while (out.skeleton().joint(top).parent >= 0) {
        below = top;
        top = out.skeleton().joint(top).parent;
    }
    WorldPose pose;
    computeWorldPose(out, 0, pose);
    const Eigen::Vector3d start = pose.positions[body];
    const Eigen::Vector3d rootStart = pose.positions[top];
    for (int f = 0; f < out.frameCount(); ++f) {
        computeWorldPose(out, f, pose);
        Eigen::Vector3d travel = pose.positions[body] - start;
        travel.y() = 0;
        // Where the hips go over the floor: nowhere, or (with a root bone) where they went.
        const Eigen::Vector3d hipsShift =
            onRootBone ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-travel);
        if (top == body) {
            out.translation(f, top) += hipsShift;
            continue;
        }
        // A root above the hips stays where it started, or carries the travel: it goes there,
        // and the joint under it hands back the difference, so the hips move by hipsShift.
        Eigen::Vector3d rootShift =
            rootStart + (onRootBone ? travel : Eigen::Vector3d::Zero()) - pose.positions[top];
        rootShift.y() = 0;
        out.translation(f, top) += rootShift;
        out.translation(f, below) += out.rotation(f, top).conjugate() * (hipsShift - rootShift);
    }
    return out;
}

Motion withRootMotion(const Motion &motion, RootMotion root, bool onRootBone)
{
    switch (root) {
    case RootMotion::Keep:
        return motion;
    case RootMotion::Origin:
        return startingAtOrigin(motion);
    case RootMotion::InPlace:
        return inPlace(motion, onRootBone);
    }
    return motion;
}

} // namespace ms

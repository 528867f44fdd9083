#pragma once

#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <Eigen/Geometry>

#include <optional>

namespace ms {

// Where a pose stands on the ground and which way it faces (world Y up): the body root's
// ground projection and the heading about +Y, in radians, 0 facing +Z, positive turning +Z
// towards +X.
struct Placement
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); // y is always 0
    double heading = 0;

    // The rotation about world up that turns +Z to this heading.
    Eigen::Quaterniond facing() const;
    // A point of the world in this placement's own frame, and back.
    Eigen::Vector3d toLocal(const Eigen::Vector3d &world) const;
    Eigen::Vector3d toWorld(const Eigen::Vector3d &local) const;
    // This placement moved by a step expressed in its own frame (a frame-to-frame delta).
    Placement advanced(const Placement &step) const;
    // The step from this placement to next, in this placement's frame.
    Placement stepTo(const Placement &next) const;
};

// Reads placements of one motion's frames. Humanoids stand where their pelvis is and face
// where their hip line says (BodyFrame's forward), so clips from rigs that point their root
// joint elsewhere (Bandai's folded rest pose) line up by the body, not by the rig; a motion
// with no humanoid shape falls back to its root joint.
class PlacementReader
{
public:
    explicit PlacementReader(const Motion &motion);
    Placement at(const Motion &motion, int frame) const;
    // The joint whose world transform carries the motion's path: the pelvis of a humanoid,
    // else the root. Joints above it (a Bandai "joint_Root") only hold it up.
    int bodyRoot() const { return m_bodyRoot; }
    const std::optional<HumanoidMap> &humanoid() const { return m_map; }

private:
    std::optional<HumanoidMap> m_map;
    int m_bodyRoot = 0;
};

// The rigid motion of the whole clip that takes the placement `from` to `to`: a turn about the
// world up axis and a slide along the ground, applied to the root joint, so heights and the
// pose itself are untouched.
void moveOnGround(Motion &motion, const Placement &from, const Placement &to);

// The clip moved so that its frame `frame` stands at `to`.
Motion aligned(const Motion &clip, int frame, const Placement &to);
// The clip moved so that its first frame stands where `previous` ends and faces the same way.
Motion alignedAfter(const Motion &previous, const Motion &clip);

} // namespace ms

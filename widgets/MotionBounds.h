#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace ms {

class HumanoidMap;
class Motion;

// The box every joint stays in over a motion, from about `samples` frames spread over it
// (enough for framing a view and placing its floor; an empty box for an empty motion).
Eigen::AlignedBox3d motionBounds(const Motion &motion, int samples);

// The joints of about `samples` frames spread over the motion, a frame's joints after another's
// (jointCount() each). With `at`, each pose is moved along the floor so that its joint `root`
// stands there: the room the body takes as a camera follows it, its reach and not its path, so
// that a walk over metres is framed at a body's size (joints not under `root` are then put at
// the root, keeping the count).
std::vector<Eigen::Vector3d> motionPoints(const Motion &motion, int samples, int root,
                                          const std::optional<Eigen::Vector3d> &at);

// The yaw (degrees, OrbitCamera's convention) of a camera looking at the body's front at a
// frame: the views start from the body's heading, so that a clip whichever way it faces is
// first seen from the front-ish three-quarter.
double motionHeading(const Motion &motion, const HumanoidMap &map, int frame);

} // namespace ms

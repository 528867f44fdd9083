#pragma once

#include <Eigen/Geometry>

namespace ms {

class Motion;

// The box every joint stays in over a motion, from about `samples` frames spread over it
// (enough for framing a view and placing its floor; an empty box for an empty motion).
Eigen::AlignedBox3d motionBounds(const Motion &motion, int samples);

} // namespace ms

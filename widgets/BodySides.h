#pragma once

#include <vector>

namespace ms {

class HumanoidMap;
class Skeleton;

// Which side of the body each joint is on, for the animators' colours (left blue, right red,
// centre light): 1 left, -1 right, 0 centre. The limbs below the humanoid map's shoulders and
// hips take their side; a skeleton without a map (not a humanoid) is all centre.
std::vector<int> bodySides(const Skeleton &skeleton, const HumanoidMap *map);

} // namespace ms

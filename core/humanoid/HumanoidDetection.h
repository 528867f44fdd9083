#pragma once

// Internal to HumanoidMap: the two ways of finding the stick joints in a skeleton.

#include "humanoid/StickFigure.h"
#include "motion/Skeleton.h"

#include <array>
#include <optional>
#include <vector>

namespace ms::detail {

using StickJointIndices = std::array<int, kStickJointCount>;

// -1 for every stick joint whose name was not recognised.
StickJointIndices matchJointNames(const Skeleton &skeleton);

// Finds pelvis, chest, limbs by the shape of the hierarchy and the reference pose; on failure
// returns nothing and says why.
std::optional<StickJointIndices>
matchTopology(const Skeleton &skeleton, const std::vector<Eigen::Vector3d> &pose, QString *why);

} // namespace ms::detail

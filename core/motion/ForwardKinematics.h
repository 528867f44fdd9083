#pragma once

#include "motion/Motion.h"

#include <Eigen/Geometry>

#include <vector>

namespace ms {

// World-space transforms of every joint at one frame.
struct WorldPose
{
    std::vector<Eigen::Vector3d> positions;
    std::vector<Eigen::Quaterniond> rotations;
};

// Fills pose with the world transforms of frame; reuses pose's storage across calls so that
// per-frame loops over long clips do not allocate.
void computeWorldPose(const Motion &motion, int frame, WorldPose &pose);

std::vector<Eigen::Vector3d> worldPositions(const Motion &motion, int frame);

} // namespace ms

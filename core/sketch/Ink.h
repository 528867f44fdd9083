#pragma once

#include <Eigen/Core>

#include <vector>

namespace ms {

// Geometry of drawn ink (polylines in pixels), shared by the stroke graph, the recogniser and
// the canvas's eraser.
namespace ink {
// Points evenly spaced along a polyline (spacing in pixels), then lightly smoothed so that
// hand tremor does not read as corners.
std::vector<Eigen::Vector2d> resampled(const std::vector<Eigen::Vector2d> &points, double spacing);
double length(const std::vector<Eigen::Vector2d> &points);
// The arc length at each point, 0 at the first.
std::vector<double> arcLengths(const std::vector<Eigen::Vector2d> &points);
// The squared distance of p from the segment a-b.
double squaredDistanceToSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a,
                                const Eigen::Vector2d &b);
// Ramer-Douglas-Peucker: indices of the points kept.
std::vector<int> simplified(const std::vector<Eigen::Vector2d> &points, double tolerance);
} // namespace ink

} // namespace ms

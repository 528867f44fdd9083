#pragma once

#include <Eigen/Geometry>
#include <QString>

namespace ms {

// Euler angles in the convention of BVH and AMC files: the axes are listed in the order the
// channels appear, and the rotation is R(axis0) * R(axis1) * R(axis2) (intrinsic order).
struct EulerOrder
{
    int axes[3] = {2, 0, 1}; // ZXY, the most common BVH order

    // Parses "ZXY", "xyz", ...; returns false for anything that is not a permutation of XYZ.
    static bool parse(const QString &text, EulerOrder &order);
    QString toString() const;
};

Eigen::Quaterniond quaternionFromEulerDegrees(const EulerOrder &order, const Eigen::Vector3d &deg);

// Degrees for q in the given order. Of the two equivalent solutions (and their 360° wraps) it
// returns the one nearest to previous, so that curves stay continuous in an animator's graph
// editor instead of flipping by 180°.
Eigen::Vector3d eulerDegreesFromQuaternion(const EulerOrder &order, const Eigen::Quaterniond &q,
                                           const Eigen::Vector3d *previous = nullptr);

} // namespace ms

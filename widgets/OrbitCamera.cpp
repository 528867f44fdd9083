#include "OrbitCamera.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

namespace {
double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}
} // namespace

Eigen::Matrix3d OrbitCamera::rotation() const
{
    const double y = radians(yaw), p = radians(pitch);
    const Eigen::Vector3d back(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
    const Eigen::Vector3d right(std::cos(y), 0, -std::sin(y));
    Eigen::Matrix3d r;
    r.row(0) = right;
    r.row(1) = back.cross(right);
    r.row(2) = back;
    return r;
}

Eigen::Vector3d OrbitCamera::eye() const
{
    return target + distance * rotation().row(2).transpose();
}

Eigen::Vector3d OrbitCamera::toCamera(const Eigen::Vector3d &world) const
{
    return rotation() * (world - eye());
}

double OrbitCamera::nearPlane() const
{
    return std::max(1e-4, distance * 0.02);
}

double OrbitCamera::farPlane() const
{
    return distance * 50 + 1;
}

Eigen::Matrix4f OrbitCamera::viewMatrix() const
{
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    const Eigen::Matrix3d r = rotation();
    view.topLeftCorner<3, 3>() = r;
    view.topRightCorner<3, 1>() = -r * eye();
    return view.cast<float>();
}

Eigen::Matrix4f OrbitCamera::projectionMatrix(double aspect) const
{
    const double f = 1.0 / std::tan(radians(fieldOfView) / 2);
    const double n = nearPlane(), fa = farPlane();
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = f / std::max(1e-6, aspect);
    m(1, 1) = f;
    m(2, 2) = (fa + n) / (n - fa);
    m(2, 3) = 2 * fa * n / (n - fa);
    m(3, 2) = -1;
    return m.cast<float>();
}

QPointF OrbitCamera::project(const Eigen::Vector3d &world, const QSizeF &viewport) const
{
    const Eigen::Vector3d c = toCamera(world);
    const double focal = 0.5 * viewport.height() / std::tan(radians(fieldOfView) / 2);
    const double depth = std::max(1e-9, -c.z());
    return {0.5 * viewport.width() + focal * c.x() / depth,
            0.5 * viewport.height() - focal * c.y() / depth};
}

void OrbitCamera::fit(const std::vector<Eigen::Vector3d> &points, double aspect, double fill)
{
    if (points.empty())
        return;
    Eigen::Vector3d low = points.front(), high = points.front();
    for (const Eigen::Vector3d &p : points) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    target = 0.5 * (low + high);
    const Eigen::Matrix3d r = rotation();
    const double ty = std::tan(radians(fieldOfView) / 2) * fill;
    const double tx = ty * std::max(1e-6, aspect);
    // A point at camera-space (x, y, z) relative to the target is seen at x / (d - z): the
    // smallest d that keeps every point within the field is the largest of these bounds.
    const auto fitDistance = [&] {
        double needed = 1e-6;
        for (const Eigen::Vector3d &p : points) {
            const Eigen::Vector3d q = r * (p - target);
            needed = std::max({needed, q.z() + std::abs(q.x()) / tx, q.z() + std::abs(q.y()) / ty});
        }
        return needed;
    };
    // Perspective shifts the picture of a box off the middle of the view: re-centre on what
    // is seen and fit again, which settles in a few rounds.
    for (int round = 0; round < 4; ++round) {
        distance = fitDistance();
        Eigen::Vector2d seenLow(1e300, 1e300), seenHigh = -seenLow;
        for (const Eigen::Vector3d &p : points) {
            const Eigen::Vector3d q = r * (p - target);
            const Eigen::Vector2d seen =
                Eigen::Vector2d(q.x(), q.y()) / std::max(1e-9, distance - q.z());
            seenLow = seenLow.cwiseMin(seen);
            seenHigh = seenHigh.cwiseMax(seen);
        }
        const Eigen::Vector2d middle = 0.5 * (seenLow + seenHigh) * distance;
        target += middle.x() * r.row(0).transpose() + middle.y() * r.row(1).transpose();
    }
    distance = fitDistance();
}

void OrbitCamera::orbit(double dx, double dy)
{
    yaw = std::remainder(yaw - dx * kDegreesPerPixel, 360.0);
    pitch = std::clamp(pitch + dy * kDegreesPerPixel, -89.0, 89.0);
}

void OrbitCamera::pan(double dx, double dy, double viewportHeight)
{
    const double perPixel =
        2 * distance * std::tan(radians(fieldOfView) / 2) / std::max(1.0, viewportHeight);
    const Eigen::Matrix3d r = rotation();
    target += (-dx * r.row(0).transpose() + dy * r.row(1).transpose()) * perPixel;
}

void OrbitCamera::zoom(double wheelDelta)
{
    distance = std::clamp(distance * std::pow(0.999, wheelDelta), 1e-3, 1e7);
}

void OrbitCamera::follow(const Eigen::Vector3d &position)
{
    if (subject) {
        target.x() += position.x() - subject->x();
        target.z() += position.z() - subject->z();
    }
    subject = position;
}

} // namespace ms

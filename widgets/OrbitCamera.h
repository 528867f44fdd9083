#pragma once

#include <Eigen/Core>
#include <QPointF>
#include <QSizeF>

#include <optional>
#include <vector>

namespace ms {

// A perspective camera orbiting a target, as in Maya or Blender. yaw and pitch (degrees) give
// the direction from the target to the eye: (cos p sin y, sin p, cos p cos y), world y up,
// which is SketchCamera's convention (yaw 0 looks along -z, pitch > 0 from above), so a
// sketch's reading can be turned into this camera. Widget coordinates have y down.
class OrbitCamera
{
public:
    double yaw = 35, pitch = 15; // degrees
    double distance = 400;
    double fieldOfView = 40; // degrees, vertical
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    // Where the body the camera follows stood when the target was last placed; a saved camera
    // carries it, so that put back over another frame it keeps its place beside the body.
    std::optional<Eigen::Vector3d> subject;

    Eigen::Vector3d eye() const;
    // Rows: the camera's right, up and back (towards the eye) axes in world coordinates.
    Eigen::Matrix3d rotation() const;
    Eigen::Vector3d toCamera(const Eigen::Vector3d &world) const; // camera looks down -z

    // Column-major 4x4 matrices for OpenGL; near and far follow the distance.
    Eigen::Matrix4f viewMatrix() const;
    Eigen::Matrix4f projectionMatrix(double aspect) const;
    double nearPlane() const;
    double farPlane() const;

    QPointF project(const Eigen::Vector3d &world, const QSizeF &viewport) const;

    // Target and distance that put every point inside `fill` of the view (both axes) from
    // the current direction: the tightest fit, not a bounding sphere, so a standing figure
    // fills the height of the view instead of sitting small in its middle.
    void fit(const std::vector<Eigen::Vector3d> &points, double aspect, double fill = 0.8);

    // Mouse gestures, in pixels: orbit by 0.4 degrees a pixel (drag right turns the scene
    // right, drag down looks from higher up), pan so the point under the cursor follows it,
    // zoom by wheel eighths of a degree.
    void orbit(double dx, double dy);
    void pan(double dx, double dy, double viewportHeight);
    void zoom(double wheelDelta);

    // Moves the target with the subject, on the floor's plane only (a jump is seen rising,
    // not chased), keeping the direction and the distance, so the user's orbit and zoom stay
    // as a travelling body is followed: Maya's and MotionBuilder's follow.
    void follow(const Eigen::Vector3d &position);

    static constexpr double kDegreesPerPixel = 0.4;
};

} // namespace ms

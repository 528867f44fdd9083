#pragma once

#include "OrbitCamera.h"
#include "SketchComparison.h"

#include <Eigen/Core>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QAction;

namespace ms {

class Motion;

// What the main window asks of a 3D view of a motion, whichever draws it: the OpenGL viewport
// where a GL context can be had, the QPainter SkeletonView where not (SkeletonViewFactory
// chooses). One frame of one motion, seen from an orbiting camera.
class SkeletonViewport : public QWidget
{
    Q_OBJECT
public:
    using QWidget::QWidget;

    // The view keeps a shared reference; the motion must not change while shown.
    virtual void setMotion(std::shared_ptr<const Motion> motion) = 0;
    virtual const Motion *motion() const = 0;
    virtual int frame() const = 0;
    // The camera's heading and elevation in degrees (each view documents its convention).
    virtual double yaw() const = 0;
    virtual double pitch() const = 0;
    // Where a world point lands in widget coordinates (for tests and overlays).
    virtual QPointF project(const Eigen::Vector3d &world) const = 0;
    // The user's camera, to be put back after a passing look at another motion (a hover
    // preview) instead of framing the motion afresh.
    virtual OrbitCamera camera() const = 0;
    virtual void setCamera(const OrbitCamera &camera) = 0;

    // Paths drawn on the floor under the shown motion, x and z in its own units: the route it
    // is to walk and where its pelvis goes (cleared by setMotion). Views that cannot draw them
    // ignore them.
    virtual void setFloorPaths(std::vector<Eigen::Vector2d> route,
                               std::vector<Eigen::Vector2d> walked)
    {
        (void)route;
        (void)walked;
    }

    // Side by side with a keyframe sketch; views that cannot show it ignore it.
    virtual bool supportsComparison() const { return false; }
    virtual void setComparison(std::optional<SketchComparison> comparison) { (void)comparison; }
    // The checkable action that switches side-by-side on and off (for a View menu), enabled
    // while there is a comparison; null for views that cannot show one.
    virtual QAction *sideBySideAction() const { return nullptr; }

public slots:
    virtual void setFrame(int frame) = 0;
    // Frames the figure at a readable size (the camera then follows it).
    virtual void frameMotion() = 0;
};

} // namespace ms

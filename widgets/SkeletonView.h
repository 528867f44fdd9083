#pragma once

#include "OrbitCamera.h"
#include "SkeletonViewport.h"
#include "motion/ForwardKinematics.h"
#include "motion/Motion.h"

#include <memory>
#include <optional>

namespace ms {

// Shows one frame of a motion from an orbiting camera: bones as shaded limbs over a ground
// grid, with a shadow so that contacts read. Drawn with QPainter so it also works where there
// is no OpenGL (the offscreen platform of the tests, remote desktops).
// Mouse: left drag orbits, right or middle drag pans, wheel zooms; F frames the figure. A new
// motion is first seen from a three-quarter view of the body's front, and the camera follows
// the body as it travels, as the OpenGL view's does, keeping orbit and zoom.
// The OpenGL viewport (GlSkeletonView) replaces it where a GL context can be had.
class SkeletonView : public SkeletonViewport
{
    Q_OBJECT
public:
    explicit SkeletonView(QWidget *parent = nullptr);

    // The view keeps a shared reference; the motion must not change while shown.
    void setMotion(std::shared_ptr<const Motion> motion) override;
    const Motion *motion() const override { return m_motion.get(); }
    int frame() const override { return m_frame; }

    // OrbitCamera's convention.
    double yaw() const override { return m_camera.yaw; }
    double pitch() const override { return m_camera.pitch; }
    QPointF project(const Eigen::Vector3d &world) const override;
    OrbitCamera camera() const override { return m_camera; }
    void setCamera(const OrbitCamera &camera) override;

    QSize sizeHint() const override { return {640, 480}; }

public slots:
    void setFrame(int frame) override;
    void frameMotion() override;

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    Eigen::Vector3d toCamera(const Eigen::Vector3d &world) const;
    Eigen::Vector3d rootPosition() const;
    void drawGrid(QPainter &painter) const;
    QColor boneColor(int joint) const;

    std::shared_ptr<const Motion> m_motion;
    WorldPose m_pose;
    std::vector<int> m_side; // -1 right, 0 centre, 1 left, by joint name
    int m_pelvis = 0;        // the joint the camera follows
    int m_frame = 0;
    double m_floor = 0;
    OrbitCamera m_camera;
    QPoint m_lastMouse;
};

} // namespace ms

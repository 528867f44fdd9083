#pragma once

#include "SkeletonViewport.h"
#include "motion/ForwardKinematics.h"
#include "motion/Motion.h"

#include <memory>
#include <optional>

namespace ms {

// Shows one frame of a motion from an orbiting camera: bones as shaded limbs over a ground
// grid, with a shadow so that contacts read. Drawn with QPainter so it also works where there
// is no OpenGL (the offscreen platform of the tests, remote desktops).
// Mouse: left drag orbits, right or middle drag pans, wheel zooms; F frames the motion.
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

    double yaw() const override { return m_yaw; }
    double pitch() const override { return m_pitch; }
    QPointF project(const Eigen::Vector3d &world) const override;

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
    void drawGrid(QPainter &painter) const;
    QColor boneColor(int joint) const;

    std::shared_ptr<const Motion> m_motion;
    WorldPose m_pose;
    std::vector<int> m_side; // -1 right, 0 centre, 1 left, by joint name
    int m_frame = 0;
    double m_floor = 0;
    double m_yaw = 30, m_pitch = 15, m_distance = 400;
    Eigen::Vector3d m_target = Eigen::Vector3d::Zero();
    QPoint m_lastMouse;
};

} // namespace ms

#pragma once

#include "GlSkeletonRenderer.h"
#include "OrbitCamera.h"
#include "SkeletonFigure.h"
#include "motion/Motion.h"

#include <QOpenGLFunctions>
#include <QOpenGLWidget>

#include <array>
#include <memory>

namespace ms {

// The OpenGL 3D viewport: one frame of a motion with bones as shaded tapered limbs (left
// blue, right red, centre light grey, as SkeletonView and the Motion Belts draw them), joints
// as spheres, a ground grid, a soft shadow under the body and a ring under each foot that
// is on the ground. The camera orbits (left drag), pans (middle drag or Shift+left drag) and
// zooms (wheel); a new motion is framed at the body's size and the camera follows the root as
// it travels, keeping the user's orbit and zoom (Follow Root off frames the whole path instead).
// Right click offers the view's actions. SkeletonFigure reads the motion into the body drawn;
// GlSkeletonRenderer holds the GL resources and draws it.
class GlSkeletonView : public QOpenGLWidget, protected QOpenGLFunctions
{
    Q_OBJECT
public:
    explicit GlSkeletonView(QWidget *parent = nullptr);
    ~GlSkeletonView() override;

    // What the view asks of the driver: OpenGL 3.3 core, depth buffer, 4x multisampling.
    static QSurfaceFormat surfaceFormat();

    void setMotion(std::shared_ptr<const Motion> motion);
    const Motion *motion() const { return m_motion.get(); }
    int frame() const { return m_frame; }
    const WorldPose &pose() const { return m_figure.pose(); }

    const OrbitCamera &camera() const { return m_camera; }
    void setCamera(const OrbitCamera &camera);
    double yaw() const { return m_camera.yaw; }
    double pitch() const { return m_camera.pitch; }
    QPointF project(const Eigen::Vector3d &world) const;

    bool followRoot() const { return m_follow; }
    bool gridVisible() const { return m_showGrid; }
    // The route and the pelvis's path on the floor (SkeletonViewport::setFloorPaths).
    void setFloorPaths(std::vector<Eigen::Vector2d> route, std::vector<Eigen::Vector2d> walked);
    const std::vector<Eigen::Vector2d> &floorRoute() const { return m_route; }
    void setGridVisible(bool visible);
    double floorHeight() const { return m_figure.floor(); }
    double bodyHeight() const { return m_figure.bodyHeight(); }
    // Whether the left and the right foot touch the ground at the shown frame.
    std::array<bool, 2> footContacts() const { return m_figure.contacts(); }
    // The body's heading at a frame: the angle (degrees, the camera's yaw convention) of its
    // forward direction; 0 when the motion is not a humanoid.
    double headingAt(int frame) const;

    // Looks at a frame's pose from the view a sketch was read from (SketchCamera yaw and
    // pitch in radians, relative to the body's front), through a narrow lens so that the
    // picture is close to the orthographic drawing.
    void viewFromSketch(double yaw, double pitch, int frame);

    // The GL_RENDERER string once initialised ("llvmpipe (LLVM 15.0.6, 256 bits)").
    QString renderer() const { return m_renderer; }

public slots:
    void setFrame(int frame);
    void frameMotion();
    // The default camera (a three-quarter view of the body's front, a little from above),
    // framing the clip.
    void resetView();
    void setFollowRoot(bool follow);

signals:
    void cameraChanged();

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    std::vector<Eigen::Vector3d> framingPoints() const;
    void cameraMoved();
    void drawOverlay();
    // `text` untranslated (QT_TR_NOOP), so that a language change can name it again.
    QAction *addViewAction(const char *text, const QKeySequence &key);

    std::shared_ptr<const Motion> m_motion;
    SkeletonFigure m_figure;
    int m_frame = 0;

    std::vector<std::pair<QAction *, const char *>> m_viewActions;
    OrbitCamera m_camera;
    // On by default: a clip is framed at the body's size and the camera travels with it, as an
    // animator looks at a walk, instead of the whole path seen from afar with a tiny figure.
    bool m_follow = true;
    bool m_autoFramed = true; // the user has not moved the camera since it was framed
    bool m_showGrid = true;
    std::vector<Eigen::Vector2d> m_route, m_walked;
    QPoint m_lastMouse;
    QAction *m_followAction = nullptr;

    QString m_renderer;
    GlSkeletonRenderer m_glRenderer;
    Eigen::Matrix4f m_viewProjection = Eigen::Matrix4f::Identity();
};

} // namespace ms

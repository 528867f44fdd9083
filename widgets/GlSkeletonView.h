#pragma once

#include "OrbitCamera.h"
#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"
#include "motion/Motion.h"

#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>

#include <array>
#include <memory>
#include <optional>

namespace ms {

// The OpenGL 3D viewport: one frame of a motion with bones as shaded tapered limbs (left
// blue, right red, centre light grey, as SkeletonView and the Motion Belts draw them), joints
// as spheres, a ground grid, a soft shadow under the body and a ring under each foot that
// is on the ground. The camera orbits (left drag), pans (middle drag or Shift+left drag) and
// zooms (wheel); a new motion is framed at the body's size and the camera follows the root as
// it travels, keeping the user's orbit and zoom (Follow Root off frames the whole path instead).
// Right click offers the view's actions.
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
    const WorldPose &pose() const { return m_pose; }

    const OrbitCamera &camera() const { return m_camera; }
    void setCamera(const OrbitCamera &camera);
    double yaw() const { return m_camera.yaw; }
    double pitch() const { return m_camera.pitch; }
    QPointF project(const Eigen::Vector3d &world) const;

    bool followRoot() const { return m_follow; }
    bool gridVisible() const { return m_showGrid; }
    void setGridVisible(bool visible);
    double floorHeight() const { return m_floor; }
    double bodyHeight() const { return m_bodyHeight; }
    // Whether the left and the right foot touch the ground at the shown frame.
    std::array<bool, 2> footContacts() const { return m_contacts; }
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
    struct Bone
    {
        int joint, parent;
        float radius; // at the parent end; the child end tapers
    };
    void analyseSkeleton();
    void updateContacts();
    Eigen::Vector3d rootPosition() const;
    std::vector<Eigen::Vector3d> framingPoints() const;
    void cameraMoved();
    void drawBackground();
    void drawFloor(const Eigen::Matrix4f &viewProjection);
    void drawFigure(const Eigen::Matrix4f &viewProjection);
    void drawSphere(const Eigen::Vector3d &centre, double radius, const QColor &color,
                    float glow = 0);
    void drawDisc(const Eigen::Vector3d &centre, double radiusX, double radiusZ,
                  const QColor &color, bool ring);
    void drawOverlay();
    QColor sideColor(int joint) const;
    Eigen::Vector3d skullCentre() const;
    // `text` untranslated (QT_TR_NOOP), so that a language change can name it again.
    QAction *addViewAction(const char *text, const QKeySequence &key);

    std::shared_ptr<const Motion> m_motion;
    std::optional<HumanoidMap> m_map;
    WorldPose m_pose;
    std::vector<int> m_side;
    std::vector<Bone> m_bones;
    std::array<std::vector<int>, 2> m_feet; // left, right: the ankle and below
    std::array<bool, 2> m_contacts{false, false};
    int m_head = -1;
    int m_skullTop = -1; // the head's farthest child (an end site), or -1
    int m_frame = 0;
    double m_floor = 0;
    double m_bodyHeight = 170;
    Eigen::Vector3d m_extentCentre = Eigen::Vector3d::Zero(); // of the whole motion
    double m_extent = 500;                                    // horizontal radius of the grid

    std::vector<std::pair<QAction *, const char *>> m_viewActions;
    OrbitCamera m_camera;
    // On by default: a clip is framed at the body's size and the camera travels with it, as an
    // animator looks at a walk, instead of the whole path seen from afar with a tiny figure.
    bool m_follow = true;
    bool m_autoFramed = true; // the user has not moved the camera since it was framed
    bool m_showGrid = true;
    QPoint m_lastMouse;
    QAction *m_followAction = nullptr;

    QString m_renderer;
    QOpenGLShaderProgram m_lit, m_background, m_grid, m_disc;
    QOpenGLVertexArrayObject m_tubeVao, m_sphereVao, m_quadVao, m_emptyVao;
    QOpenGLBuffer m_tubeVertices{QOpenGLBuffer::VertexBuffer},
        m_tubeIndices{QOpenGLBuffer::IndexBuffer}, m_sphereVertices{QOpenGLBuffer::VertexBuffer},
        m_sphereIndices{QOpenGLBuffer::IndexBuffer}, m_quadVertices{QOpenGLBuffer::VertexBuffer};
    int m_tubeIndexCount = 0, m_sphereIndexCount = 0;
    Eigen::Matrix4f m_viewProjection = Eigen::Matrix4f::Identity();
};

} // namespace ms

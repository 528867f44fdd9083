#include "GlSkeletonView.h"

#include "BodySides.h"
#include "GlSkeletonShaders.h"
#include "LimbMeshes.h"
#include "MotionBounds.h"
#include "SidePalette.h"
#include "analysis/BodyFrame.h"
#include "models/FrameNumbering.h"

#include <Eigen/Geometry>
#include <QAction>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

namespace {
// Proportions of the limbs against the body height: thick enough to read as a body at a
// glance, thin enough that crossing limbs stay apart.
constexpr double kTrunkRadius = 0.036, kLimbRadius = 0.03, kTaper = 0.72;
constexpr double kHeadRadius = 0.068;
// A foot this close to the floor (body heights) is standing on it.
constexpr double kContactHeight = 0.04;
constexpr double kDefaultYaw = 35, kDefaultPitch = 12; // a three-quarter view from the front
const QColor kContactColor(255, 196, 92);

void setMatrix(QOpenGLFunctions *gl, QOpenGLShaderProgram &program, const char *name,
               const Eigen::Matrix4f &m)
{
    gl->glUniformMatrix4fv(program.uniformLocation(name), 1, GL_FALSE, m.data());
}

QVector3D qvec(const Eigen::Vector3d &v)
{
    return {float(v.x()), float(v.y()), float(v.z())};
}

QVector3D rgb(const QColor &c)
{
    return {float(c.redF()), float(c.greenF()), float(c.blueF())};
}

// A rotation taking +y onto direction (unit) and translating to origin.
Eigen::Matrix4f boneFrame(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction)
{
    const Eigen::Vector3d reference =
        std::abs(direction.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = direction.cross(reference).normalized();
    const Eigen::Vector3d z = x.cross(direction);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = x;
    m.block<3, 1>(0, 1) = direction;
    m.block<3, 1>(0, 2) = z;
    m.block<3, 1>(0, 3) = origin;
    return m.cast<float>();
}

bool link(QOpenGLShaderProgram &program, const char *vertex, const char *fragment)
{
    program.addShaderFromSourceCode(QOpenGLShader::Vertex, vertex);
    program.addShaderFromSourceCode(QOpenGLShader::Fragment, fragment);
    if (program.link())
        return true;
    qWarning("GlSkeletonView: shader link failed: %s", qPrintable(program.log()));
    return false;
}
} // namespace

GlSkeletonView::GlSkeletonView(QWidget *parent) : QOpenGLWidget(parent)
{
    // With nothing loaded, a person-sized patch of floor from the default angle.
    m_camera.yaw = kDefaultYaw;
    m_camera.pitch = kDefaultPitch;
    m_camera.target = Eigen::Vector3d(0, 0.5 * m_bodyHeight, 0);
    m_camera.distance = 3 * m_bodyHeight;
    setFormat(surfaceFormat());
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 150);
    setContextMenuPolicy(Qt::ActionsContextMenu);
    // The Play menu's F: every pose of the clip, around the root when the view follows it.
    connect(addViewAction(QT_TR_NOOP("&Frame All"), QKeySequence(Qt::Key_F)), &QAction::triggered,
            this, &GlSkeletonView::frameMotion);
    connect(addViewAction(QT_TR_NOOP("&Reset View"), QKeySequence(Qt::Key_Home)),
            &QAction::triggered, this, &GlSkeletonView::resetView);
    m_followAction = addViewAction(QT_TR_NOOP("F&ollow Root"), QKeySequence(Qt::Key_T));
    m_followAction->setCheckable(true);
    m_followAction->setChecked(m_follow);
    connect(m_followAction, &QAction::toggled, this, &GlSkeletonView::setFollowRoot);
    QAction *grid = addViewAction(QT_TR_NOOP("Show &Grid"), QKeySequence(Qt::Key_G));
    grid->setCheckable(true);
    grid->setChecked(true);
    connect(grid, &QAction::toggled, this, &GlSkeletonView::setGridVisible);
}

GlSkeletonView::~GlSkeletonView()
{
    // The buffers belong to this widget's context, which has to be current to free them.
    makeCurrent();
    for (QOpenGLVertexArrayObject *vao : {&m_tubeVao, &m_sphereVao, &m_quadVao, &m_emptyVao})
        vao->destroy();
    for (QOpenGLBuffer *buffer :
         {&m_tubeVertices, &m_tubeIndices, &m_sphereVertices, &m_sphereIndices, &m_quadVertices})
        buffer->destroy();
    doneCurrent();
}

QAction *GlSkeletonView::addViewAction(const char *text, const QKeySequence &key)
{
    auto *action = new QAction(tr(text), this);
    m_viewActions.emplace_back(action, text);
    action->setShortcut(key);
    // The keys work while the view has focus and do not clash with the window's menus.
    action->setShortcutContext(Qt::WidgetShortcut);
    addAction(action);
    return action;
}

void GlSkeletonView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        for (const auto &[action, text] : m_viewActions)
            action->setText(tr(text));
        update(); // the frame counter and hints are painted
    }
    QOpenGLWidget::changeEvent(event);
}

QSurfaceFormat GlSkeletonView::surfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    return format;
}

void GlSkeletonView::setMotion(std::shared_ptr<const Motion> motion)
{
    m_motion = std::move(motion);
    m_frame = 0;
    analyseSkeleton();
    setFrame(0);
    resetView();
}

void GlSkeletonView::analyseSkeleton()
{
    m_map.reset();
    m_bones.clear();
    m_feet = {};
    m_head = -1;
    m_side.clear();
    if (!m_motion || m_motion->frameCount() == 0)
        return;
    const Skeleton &skeleton = m_motion->skeleton();
    if (Result<HumanoidMap> map = HumanoidMap::detect(*m_motion))
        m_map = *map;
    m_side = bodySides(skeleton, m_map ? &*m_map : nullptr);

    const std::vector<Eigen::Vector3d> rest = worldPositions(*m_motion, 0);
    const Eigen::AlignedBox3d bounds = motionBounds(*m_motion, 120);
    const Eigen::Vector3d low = bounds.min(), high = bounds.max();
    m_floor = low.y();
    m_bodyHeight = m_map ? ms::bodyHeight(m_map->stickPose(rest)) : high.y() - low.y();
    m_bodyHeight = std::max(m_bodyHeight, 1e-3);
    m_extentCentre =
        Eigen::Vector3d(0.5 * (low.x() + high.x()), m_floor, 0.5 * (low.z() + high.z()));
    m_extent = std::max(4 * m_bodyHeight, 0.5 * std::hypot(high.x() - low.x(), high.z() - low.z()) +
                                              2 * m_bodyHeight);

    // A root with a single child is a placement node (a ground projection such as Bandai
    // Namco's joint_Root), not a body part: its "bone" would be a line down to the floor.
    const bool placementRoot = skeleton.children(0).size() == 1;
    m_head = m_map ? m_map->joint(StickJoint::Head) : -1;
    m_skullTop = -1;
    for (int child : m_head >= 0 ? skeleton.children(m_head) : std::vector<int>())
        if (m_skullTop < 0 || (rest[size_t(child)] - rest[size_t(m_head)]).norm() >
                                  (rest[size_t(m_skullTop)] - rest[size_t(m_head)]).norm())
            m_skullTop = child;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int parent = skeleton.joint(j).parent;
        // The head sphere stands for the bones inside the skull.
        if (parent < 0 || (parent == 0 && placementRoot) || (parent == m_head && m_head >= 0))
            continue;
        const double length = (rest[size_t(j)] - rest[size_t(parent)]).norm();
        const double base = (m_side[size_t(j)] == 0 ? kTrunkRadius : kLimbRadius) * m_bodyHeight;
        // Short bones (fingers, toes, the rig's helpers) get thinner than the limbs.
        m_bones.push_back({j, parent, float(std::min(base, 0.45 * length))});
    }
    if (m_map) {
        const StickJoint ankles[2] = {StickJoint::LeftAnkle, StickJoint::RightAnkle};
        for (int side = 0; side < 2; ++side) {
            std::vector<bool> in(size_t(skeleton.jointCount()), false);
            in[size_t(m_map->joint(ankles[side]))] = true;
            for (int j = 0; j < skeleton.jointCount(); ++j) {
                const int parent = skeleton.joint(j).parent;
                if (parent >= 0 && in[size_t(parent)])
                    in[size_t(j)] = true;
                if (in[size_t(j)])
                    m_feet[size_t(side)].push_back(j);
            }
        }
    }
}

void GlSkeletonView::setFrame(int frame)
{
    if (!m_motion || m_motion->frameCount() == 0)
        return;
    m_frame = std::clamp(frame, 0, m_motion->frameCount() - 1);
    computeWorldPose(*m_motion, m_frame, m_pose);
    updateContacts();
    if (m_follow)
        m_camera.follow(rootPosition());
    else
        m_camera.subject = rootPosition(); // followed from here when turned on
    update();
}

void GlSkeletonView::updateContacts()
{
    for (size_t side = 0; side < 2; ++side) {
        double lowest = 1e300;
        for (int j : m_feet[side])
            lowest = std::min(lowest, m_pose.positions[size_t(j)].y());
        m_contacts[side] =
            !m_feet[side].empty() && lowest - m_floor < kContactHeight * m_bodyHeight;
    }
}

Eigen::Vector3d GlSkeletonView::rootPosition() const
{
    if (m_pose.positions.empty())
        return Eigen::Vector3d::Zero();
    const int pelvis = m_map ? m_map->joint(StickJoint::Pelvis) : 0;
    return m_pose.positions[size_t(pelvis)];
}

double GlSkeletonView::headingAt(int frame) const
{
    return m_motion && m_map ? motionHeading(*m_motion, *m_map, frame) : 0;
}

std::vector<Eigen::Vector3d> GlSkeletonView::framingPoints() const
{
    if (!m_motion || m_motion->frameCount() == 0)
        return {};
    const int pelvis = m_map ? m_map->joint(StickJoint::Pelvis) : 0;
    std::vector<Eigen::Vector3d> points =
        motionPoints(*m_motion, 60, pelvis,
                     m_follow ? std::optional(rootPosition()) : std::optional<Eigen::Vector3d>());
    if (m_head >= 0) { // the top of the head sphere of each pose
        const size_t joints = size_t(m_motion->jointCount()), poses = points.size() / joints;
        for (size_t i = 0; i < poses; ++i)
            points.push_back(points[i * joints + size_t(m_head)] +
                             Eigen::Vector3d(0, 2 * kHeadRadius * m_bodyHeight, 0));
    }
    return points;
}

void GlSkeletonView::frameMotion()
{
    const std::vector<Eigen::Vector3d> points = framingPoints();
    if (!points.empty()) {
        m_camera.fit(points, double(width()) / std::max(1, height()));
        m_camera.subject = rootPosition();
    }
    m_autoFramed = true;
    cameraMoved();
}

void GlSkeletonView::resetView()
{
    m_camera.yaw = std::remainder(headingAt(m_frame) + kDefaultYaw, 360.0);
    m_camera.pitch = kDefaultPitch;
    m_camera.fieldOfView = 40;
    frameMotion();
}

void GlSkeletonView::viewFromSketch(double yaw, double pitch, int frame)
{
    setFrame(frame);
    m_camera.yaw = std::remainder(headingAt(m_frame) + yaw * 180 / std::numbers::pi, 360.0);
    m_camera.pitch = std::clamp(pitch * 180 / std::numbers::pi, -89.0, 89.0);
    m_camera.fieldOfView = 12;
    std::vector<Eigen::Vector3d> points = m_pose.positions;
    if (m_head >= 0)
        points.push_back(skullCentre() + Eigen::Vector3d(0, kHeadRadius * m_bodyHeight, 0));
    m_camera.fit(points, double(width()) / std::max(1, height()), 0.75);
    m_camera.subject = rootPosition();
    m_autoFramed = false;
    cameraMoved();
}

void GlSkeletonView::setCamera(const OrbitCamera &camera)
{
    m_camera = camera;
    if (!m_camera.subject)
        m_camera.subject = rootPosition();
    m_autoFramed = false;
    cameraMoved();
}

void GlSkeletonView::setFollowRoot(bool follow)
{
    if (follow == m_follow)
        return;
    m_follow = follow;
    m_followAction->setChecked(follow);
    m_camera.subject = rootPosition();
    if (m_autoFramed)
        frameMotion(); // the body alone now has to fit, so it can come closer
}

void GlSkeletonView::setGridVisible(bool visible)
{
    m_showGrid = visible;
    update();
}

void GlSkeletonView::cameraMoved()
{
    update();
    emit cameraChanged();
}

QPointF GlSkeletonView::project(const Eigen::Vector3d &world) const
{
    return m_camera.project(world, QSizeF(size()));
}

QColor GlSkeletonView::sideColor(int joint) const
{
    return SidePalette::of(m_side.empty() ? 0 : m_side[size_t(joint)], Ground::Dark);
}

void GlSkeletonView::initializeGL()
{
    initializeOpenGLFunctions();
    m_renderer = QString::fromLatin1(reinterpret_cast<const char *>(glGetString(GL_RENDERER)));
    link(m_lit, glsl::litVertex, glsl::litFragment);
    link(m_background, glsl::backgroundVertex, glsl::backgroundFragment);
    link(m_grid, glsl::floorVertex, glsl::gridFragment);
    link(m_disc, glsl::floorVertex, glsl::discFragment);

    const auto upload = [](QOpenGLVertexArrayObject &vao, QOpenGLBuffer &vertices,
                           QOpenGLBuffer &indices, const LimbMesh &mesh, QOpenGLFunctions *gl) {
        vao.create();
        vao.bind();
        vertices.create();
        vertices.bind();
        vertices.allocate(mesh.vertices.data(), int(mesh.vertices.size() * sizeof(float)));
        indices.create();
        indices.bind();
        indices.allocate(mesh.indices.data(), int(mesh.indices.size() * sizeof(unsigned)));
        gl->glEnableVertexAttribArray(0);
        gl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
        vao.release();
        return int(mesh.indices.size());
    };
    m_tubeIndexCount = upload(m_tubeVao, m_tubeVertices, m_tubeIndices, unitTube(24), this);
    m_sphereIndexCount =
        upload(m_sphereVao, m_sphereVertices, m_sphereIndices, unitSphere(24, 16), this);

    const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    m_quadVao.create();
    m_quadVao.bind();
    m_quadVertices.create();
    m_quadVertices.bind();
    m_quadVertices.allocate(corners, sizeof(corners));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    m_quadVao.release();
    m_emptyVao.create(); // core profile draws nothing without a bound array object
}

void GlSkeletonView::resizeGL(int, int)
{
    if (m_autoFramed && m_motion)
        frameMotion(); // the framing depends on the aspect ratio
}

void GlSkeletonView::paintGL()
{
    const qreal ratio = devicePixelRatioF();
    glViewport(0, 0, int(width() * ratio), int(height() * ratio));
    glClearColor(0.2f, 0.21f, 0.23f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawBackground();
    m_viewProjection =
        m_camera.projectionMatrix(double(width()) / std::max(1, height())) * m_camera.viewMatrix();
    drawFloor(m_viewProjection);
    if (m_motion && !m_pose.positions.empty())
        drawFigure(m_viewProjection);
    drawOverlay();
}

void GlSkeletonView::drawBackground()
{
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    m_background.bind();
    // Neutral grey-blue, lighter above: the modelling packages' default, and what keeps the
    // red and blue limbs and the grey trunk legible.
    m_background.setUniformValue("u_top", rgb(QColor(92, 97, 106)));
    m_background.setUniformValue("u_bottom", rgb(QColor(38, 40, 45)));
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    m_emptyVao.release();
    m_background.release();
}

void GlSkeletonView::drawFloor(const Eigen::Matrix4f &viewProjection)
{
    // The floor writes no depth: it lies under everything, and the limbs drawn after it
    // simply cover it.
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Colour blends, alpha stays opaque: the widget is composited into the window by its
    // alpha, and a translucent floor would let the window show through.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_quadVao.bind();
    if (m_showGrid) {
        m_grid.bind();
        setMatrix(this, m_grid, "u_viewProjection", viewProjection);
        const Eigen::Vector3d centre(m_extentCentre.x(), m_floor, m_extentCentre.z());
        m_grid.setUniformValue("u_centre", qvec(centre));
        m_grid.setUniformValue("u_radii", QVector2D(float(m_extent), float(m_extent)));
        // Ten minor lines a major one, the major lines about a body height apart (1 m).
        const double spacing = std::pow(10.0, std::round(std::log10(m_bodyHeight * 0.06)));
        m_grid.setUniformValue("u_spacing", float(spacing));
        m_grid.setUniformValue("u_origin", QVector2D(0, 0));
        m_grid.setUniformValue("u_lineColor", rgb(QColor(200, 204, 212)));
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        m_grid.release();
    }
    if (m_motion && !m_pose.positions.empty()) {
        m_disc.bind();
        setMatrix(this, m_disc, "u_viewProjection", viewProjection);
        // A soft shadow under the whole body, lighter as the body leaves the ground.
        Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
        for (const Bone &bone : m_bones) {
            low = low.cwiseMin(m_pose.positions[size_t(bone.joint)]);
            high = high.cwiseMax(m_pose.positions[size_t(bone.joint)]);
        }
        if (!m_bones.empty()) {
            const double lift = std::clamp((low.y() - m_floor) / m_bodyHeight, 0.0, 1.0);
            const Eigen::Vector3d centre(0.5 * (low.x() + high.x()), m_floor,
                                         0.5 * (low.z() + high.z()));
            drawDisc(centre, 0.5 * (high.x() - low.x()) + 0.18 * m_bodyHeight,
                     0.5 * (high.z() - low.z()) + 0.18 * m_bodyHeight,
                     QColor(0, 0, 0, int(150 * (1 - 0.7 * lift))), false);
        }
        // Under each foot a darker spot, and a ring when it stands on the ground.
        for (size_t side = 0; side < 2; ++side) {
            if (m_feet[side].empty())
                continue;
            Eigen::Vector3d centre = Eigen::Vector3d::Zero();
            double lowest = 1e300;
            for (int j : m_feet[side]) {
                centre += m_pose.positions[size_t(j)];
                lowest = std::min(lowest, m_pose.positions[size_t(j)].y());
            }
            centre /= double(m_feet[side].size());
            centre.y() = m_floor;
            const double height = std::clamp((lowest - m_floor) / (0.3 * m_bodyHeight), 0.0, 1.0);
            drawDisc(centre, 0.08 * m_bodyHeight, 0.08 * m_bodyHeight,
                     QColor(0, 0, 0, int(120 * (1 - height))), false);
            if (m_contacts[side])
                drawDisc(centre, 0.12 * m_bodyHeight, 0.12 * m_bodyHeight, kContactColor, true);
        }
        m_disc.release();
    }
    m_quadVao.release();
    glDisable(GL_BLEND);
}

void GlSkeletonView::drawDisc(const Eigen::Vector3d &centre, double radiusX, double radiusZ,
                              const QColor &color, bool ring)
{
    m_disc.setUniformValue("u_centre", qvec(centre));
    m_disc.setUniformValue("u_radii", QVector2D(float(radiusX), float(radiusZ)));
    m_disc.setUniformValue("u_color", QVector4D(rgb(color), float(color.alphaF())));
    m_disc.setUniformValue("u_ring", ring ? 1.0f : 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void GlSkeletonView::drawFigure(const Eigen::Matrix4f &viewProjection)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    m_lit.bind();
    setMatrix(this, m_lit, "u_viewProjection", viewProjection);
    const Eigen::Matrix3d axes = m_camera.rotation();
    const Eigen::Vector3d right = axes.row(0), up = axes.row(1), back = axes.row(2);
    // Lights that move with the camera, as a modelling viewport's default: a key over the
    // viewer's left shoulder and a weak fill from the right.
    m_lit.setUniformValue("u_eye", qvec(m_camera.eye()));
    m_lit.setUniformValue("u_key", qvec((-0.45 * right + 0.75 * up + 0.6 * back).normalized()));
    m_lit.setUniformValue("u_fill", qvec((0.8 * right - 0.1 * up + 0.4 * back).normalized()));
    m_lit.setUniformValue("u_glowColor", rgb(kContactColor));
    m_lit.setUniformValue("u_glow", 0.0f);

    std::vector<double> jointRadius(m_pose.positions.size(), 0.0);
    m_lit.setUniformValue("u_tube", 1);
    m_tubeVao.bind();
    for (const Bone &bone : m_bones) {
        const Eigen::Vector3d &a = m_pose.positions[size_t(bone.parent)];
        const Eigen::Vector3d &b = m_pose.positions[size_t(bone.joint)];
        const double length = (b - a).norm();
        if (length < 1e-9)
            continue;
        const double r1 = bone.radius * (m_side[size_t(bone.joint)] == 0 ? 0.9 : kTaper);
        jointRadius[size_t(bone.parent)] =
            std::max(jointRadius[size_t(bone.parent)], double(bone.radius));
        jointRadius[size_t(bone.joint)] = std::max(jointRadius[size_t(bone.joint)], r1);
        setMatrix(this, m_lit, "u_model", boneFrame(a, (b - a) / length));
        m_lit.setUniformValue("u_shape", QVector3D(bone.radius, float(r1), float(length)));
        m_lit.setUniformValue("u_color", rgb(sideColor(bone.joint)));
        glDrawElements(GL_TRIANGLES, m_tubeIndexCount, GL_UNSIGNED_INT, nullptr);
    }
    m_tubeVao.release();

    m_lit.setUniformValue("u_tube", 0);
    m_sphereVao.bind();
    std::vector<bool> planted(m_pose.positions.size(), false);
    for (size_t side = 0; side < 2; ++side)
        for (int j : m_feet[side])
            planted[size_t(j)] = m_contacts[side];
    // Joints round off the limbs' ends a shade lighter, so that the bends read.
    for (size_t j = 0; j < m_pose.positions.size(); ++j)
        if (jointRadius[j] > 0)
            drawSphere(m_pose.positions[j], 1.08 * jointRadius[j], sideColor(int(j)).lighter(112),
                       planted[j] ? 0.55f : 0.0f);
    if (m_head >= 0)
        drawSphere(skullCentre(), kHeadRadius * m_bodyHeight, sideColor(m_head), 0);
    m_sphereVao.release();
    m_lit.release();
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
}

Eigen::Vector3d GlSkeletonView::skullCentre() const
{
    const Eigen::Vector3d head = m_pose.positions[size_t(m_head)];
    if (m_skullTop >= 0) // a head end site: the skull lies between it and the head joint
        return head + 0.55 * (m_pose.positions[size_t(m_skullTop)] - head);
    const Eigen::Vector3d neck = m_pose.positions[size_t(m_map->joint(StickJoint::Neck))];
    const Eigen::Vector3d up = (head - neck).norm() > 1e-9
                                   ? Eigen::Vector3d((head - neck).normalized())
                                   : Eigen::Vector3d::UnitY();
    return head + up * 0.5 * kHeadRadius * m_bodyHeight;
}

void GlSkeletonView::drawSphere(const Eigen::Vector3d &centre, double radius, const QColor &color,
                                float glow)
{
    setMatrix(this, m_lit, "u_model", boneFrame(centre, Eigen::Vector3d::UnitY()));
    m_lit.setUniformValue("u_shape", QVector3D(float(radius), 0, 0));
    m_lit.setUniformValue("u_color", rgb(color));
    m_lit.setUniformValue("u_glow", glow);
    glDrawElements(GL_TRIANGLES, m_sphereIndexCount, GL_UNSIGNED_INT, nullptr);
    m_lit.setUniformValue("u_glow", 0.0f);
}

void GlSkeletonView::drawOverlay()
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QColor text(228, 230, 234);
    if (!m_motion || m_pose.positions.empty()) {
        painter.setPen(text);
        painter.drawText(rect(), Qt::AlignCenter, tr("Open a motion file to see it here"));
        return;
    }
    painter.setPen(text);
    painter.drawText(rect().adjusted(10, 8, -10, -8), Qt::AlignTop | Qt::AlignLeft,
                     tr("%1  frame %2 / %3")
                         .arg(m_motion->name())
                         .arg(FrameNumbering::shown(m_frame))
                         .arg(FrameNumbering::shown(m_motion->frameCount() - 1)));
    // The world axes in a corner, as modelling packages show them, so that the orientation
    // stays clear after orbiting.
    const QPointF origin(34, height() - 34);
    const Eigen::Matrix3d axes = m_camera.rotation();
    const std::pair<Eigen::Vector3d, QColor> gizmo[] = {
        {Eigen::Vector3d::UnitX(), QColor(230, 90, 90)},
        {Eigen::Vector3d::UnitY(), QColor(120, 210, 110)},
        {Eigen::Vector3d::UnitZ(), QColor(100, 150, 240)}};
    const char *names[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d c = axes * gizmo[i].first;
        const QPointF tip = origin + QPointF(c.x(), -c.y()) * 22;
        painter.setPen(QPen(gizmo[i].second, 2));
        painter.drawLine(origin, tip);
        painter.drawText(QRectF(tip - QPointF(6, 7), QSizeF(12, 14)), Qt::AlignCenter,
                         QString::fromLatin1(names[i]));
    }
}

void GlSkeletonView::mousePressEvent(QMouseEvent *event)
{
    m_lastMouse = event->position().toPoint();
}

void GlSkeletonView::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint delta = event->position().toPoint() - m_lastMouse;
    m_lastMouse = event->position().toPoint();
    const bool pan =
        (event->buttons() & Qt::MiddleButton) ||
        ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
    if (pan)
        m_camera.pan(delta.x(), delta.y(), height());
    else if (event->buttons() & Qt::LeftButton)
        m_camera.orbit(delta.x(), delta.y());
    else
        return;
    m_autoFramed = false;
    cameraMoved();
}

void GlSkeletonView::wheelEvent(QWheelEvent *event)
{
    m_camera.zoom(event->angleDelta().y());
    m_autoFramed = false;
    cameraMoved();
}

} // namespace ms

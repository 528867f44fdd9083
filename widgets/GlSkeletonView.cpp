#include "GlSkeletonView.h"

#include "MotionBounds.h"
#include "models/FrameNumbering.h"

#include <QAction>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

namespace {
constexpr double kDefaultYaw = 35, kDefaultPitch = 12; // a three-quarter view from the front
} // namespace

GlSkeletonView::GlSkeletonView(QWidget *parent) : QOpenGLWidget(parent)
{
    // With nothing loaded, a person-sized patch of floor from the default angle.
    m_camera.yaw = kDefaultYaw;
    m_camera.pitch = kDefaultPitch;
    m_camera.target = Eigen::Vector3d(0, 0.5 * bodyHeight(), 0);
    m_camera.distance = 3 * bodyHeight();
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
    m_glRenderer.destroy();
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

void GlSkeletonView::setFloorPaths(std::vector<Eigen::Vector2d> route,
                                   std::vector<Eigen::Vector2d> walked)
{
    m_route = std::move(route);
    m_walked = std::move(walked);
    update();
}

void GlSkeletonView::setMotion(std::shared_ptr<const Motion> motion)
{
    m_route.clear();
    m_walked.clear();
    m_motion = std::move(motion);
    m_frame = 0;
    m_figure.analyze(m_motion.get());
    setFrame(0);
    resetView();
}

void GlSkeletonView::setFrame(int frame)
{
    if (!m_motion || m_motion->frameCount() == 0)
        return;
    m_frame = std::clamp(frame, 0, m_motion->frameCount() - 1);
    m_figure.poseAt(*m_motion, m_frame);
    if (m_follow)
        m_camera.follow(m_figure.rootPosition());
    else
        m_camera.subject = m_figure.rootPosition(); // followed from here when turned on
    update();
}

double GlSkeletonView::headingAt(int frame) const
{
    const std::optional<HumanoidMap> &map = m_figure.map();
    return m_motion && map ? motionHeading(*m_motion, *map, frame) : 0;
}

std::vector<Eigen::Vector3d> GlSkeletonView::framingPoints() const
{
    if (!m_motion || m_motion->frameCount() == 0)
        return {};
    const std::optional<HumanoidMap> &map = m_figure.map();
    const int pelvis = map ? map->joint(StickJoint::Pelvis) : 0;
    std::vector<Eigen::Vector3d> points = motionPoints(
        *m_motion, 60, pelvis,
        m_follow ? std::optional(m_figure.rootPosition()) : std::optional<Eigen::Vector3d>());
    if (const int head = m_figure.head(); head >= 0) { // the top of the head sphere of each pose
        const size_t joints = size_t(m_motion->jointCount()), poses = points.size() / joints;
        for (size_t i = 0; i < poses; ++i)
            points.push_back(points[i * joints + size_t(head)] +
                             Eigen::Vector3d(0, 2 * SkeletonFigure::kHeadRadius * bodyHeight(), 0));
    }
    return points;
}

void GlSkeletonView::frameMotion()
{
    const std::vector<Eigen::Vector3d> points = framingPoints();
    if (!points.empty()) {
        m_camera.fit(points, double(width()) / std::max(1, height()));
        m_camera.subject = m_figure.rootPosition();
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
    std::vector<Eigen::Vector3d> points = m_figure.pose().positions;
    if (m_figure.head() >= 0)
        points.push_back(m_figure.skullCenter() +
                         Eigen::Vector3d(0, SkeletonFigure::kHeadRadius * bodyHeight(), 0));
    m_camera.fit(points, double(width()) / std::max(1, height()), 0.75);
    m_camera.subject = m_figure.rootPosition();
    m_autoFramed = false;
    cameraMoved();
}

void GlSkeletonView::setCamera(const OrbitCamera &camera)
{
    m_camera = camera;
    if (!m_camera.subject)
        m_camera.subject = m_figure.rootPosition();
    m_autoFramed = false;
    cameraMoved();
}

void GlSkeletonView::setFollowRoot(bool follow)
{
    if (follow == m_follow)
        return;
    m_follow = follow;
    m_followAction->setChecked(follow);
    m_camera.subject = m_figure.rootPosition();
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

void GlSkeletonView::initializeGL()
{
    initializeOpenGLFunctions();
    m_renderer = QString::fromLatin1(reinterpret_cast<const char *>(glGetString(GL_RENDERER)));
    m_glRenderer.initialize();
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
    m_glRenderer.drawBackground();
    m_viewProjection =
        m_camera.projectionMatrix(double(width()) / std::max(1, height())) * m_camera.viewMatrix();
    const bool posed = m_motion && !m_figure.pose().positions.empty();
    m_glRenderer.drawFloor(m_viewProjection, m_figure, m_showGrid, posed);
    if (posed) {
        m_glRenderer.drawFloorPath(m_viewProjection, m_figure, m_walked, QColor(90, 150, 235, 200));
        m_glRenderer.drawFloorPath(m_viewProjection, m_figure, m_route, QColor(235, 140, 50, 220));
    }
    if (posed)
        m_glRenderer.drawFigure(m_viewProjection, m_camera, m_figure);
    drawOverlay();
}

void GlSkeletonView::drawOverlay()
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QColor text(228, 230, 234);
    if (!m_motion || m_figure.pose().positions.empty()) {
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

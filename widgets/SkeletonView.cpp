#include "SkeletonView.h"

#include "BodySides.h"
#include "MotionBounds.h"
#include "SidePalette.h"

#include "models/FrameNumbering.h"

#include "humanoid/HumanoidMap.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

SkeletonView::SkeletonView(QWidget *parent) : SkeletonViewport(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 150);
    setAutoFillBackground(false);
}

void SkeletonView::setMotion(std::shared_ptr<const Motion> motion)
{
    m_motion = std::move(motion);
    m_side.clear();
    if (m_motion) {
        const Result<HumanoidMap> map = HumanoidMap::detect(*m_motion);
        m_side = bodySides(m_motion->skeleton(), map ? &*map : nullptr);
        m_pelvis = map ? map->joint(StickJoint::Pelvis) : 0;
        // As the OpenGL view starts: the default angle from the body's front, not the world's.
        const OrbitCamera start;
        m_camera.yaw =
            std::remainder((map ? motionHeading(*m_motion, *map, 0) : 0) + start.yaw, 360.0);
        m_camera.pitch = start.pitch;
    }
    m_frame = 0;
    frameMotion();
}

void SkeletonView::setFrame(int frame)
{
    if (!m_motion || m_motion->frameCount() == 0)
        return;
    m_frame = std::clamp(frame, 0, m_motion->frameCount() - 1);
    computeWorldPose(*m_motion, m_frame, m_pose);
    m_camera.follow(rootPosition());
    update();
}

Eigen::Vector3d SkeletonView::rootPosition() const
{
    return m_pose.positions.empty() ? Eigen::Vector3d::Zero() : m_pose.positions[size_t(m_pelvis)];
}

void SkeletonView::setCamera(const OrbitCamera &camera)
{
    m_camera = camera;
    if (!m_camera.subject)
        m_camera.subject = rootPosition();
    update();
}

void SkeletonView::frameMotion()
{
    if (!m_motion || m_motion->frameCount() == 0) {
        update();
        return;
    }
    m_floor = motionBounds(*m_motion, 60).min().y();
    computeWorldPose(*m_motion, m_frame, m_pose);
    m_camera.fit(motionPoints(*m_motion, 60, m_pelvis, rootPosition()),
                 double(width()) / std::max(1, height()));
    m_camera.subject = rootPosition();
    setFrame(m_frame);
}

Eigen::Vector3d SkeletonView::toCamera(const Eigen::Vector3d &world) const
{
    return m_camera.toCamera(world);
}

QPointF SkeletonView::project(const Eigen::Vector3d &world) const
{
    return m_camera.project(world, QSizeF(size()));
}

void SkeletonView::drawGrid(QPainter &painter) const
{
    const double extent = m_camera.distance;
    const Eigen::Vector3d &target = m_camera.target;
    const double spacing = std::pow(10.0, std::floor(std::log10(std::max(1e-6, extent / 5))));
    painter.setPen(QPen(QColor(255, 255, 255, 28), 1));
    const int lines = int(extent / spacing);
    for (int i = -lines; i <= lines; ++i) {
        const double x = std::round(target.x() / spacing) * spacing + i * spacing;
        const double z = std::round(target.z() / spacing) * spacing + i * spacing;
        const double x0 = target.x() - extent, x1 = target.x() + extent;
        const double z0 = target.z() - extent, z1 = target.z() + extent;
        const Eigen::Vector3d a(x, m_floor, z0), b(x, m_floor, z1), c(x0, m_floor, z),
            d(x1, m_floor, z);
        if (toCamera(a).z() < 0 && toCamera(b).z() < 0)
            painter.drawLine(project(a), project(b));
        if (toCamera(c).z() < 0 && toCamera(d).z() < 0)
            painter.drawLine(project(c), project(d));
    }
}

QColor SkeletonView::boneColor(int joint) const
{
    return SidePalette::of(m_side.empty() ? 0 : m_side[size_t(joint)], Ground::Dark);
}

void SkeletonView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    QLinearGradient sky(0, 0, 0, height());
    sky.setColorAt(0, QColor(58, 62, 70));
    sky.setColorAt(1, QColor(30, 32, 36));
    painter.fillRect(rect(), sky);
    if (!m_motion || m_pose.positions.empty()) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(rect(), Qt::AlignCenter, tr("Open a motion file to see it here"));
        return;
    }
    drawGrid(painter);

    const Skeleton &skeleton = m_motion->skeleton();
    const double focal = 0.5 * height() / std::tan(m_camera.fieldOfView * std::numbers::pi / 360.0);
    const double thickness = 0.025 * m_camera.distance * 0.35;
    struct Bone
    {
        int joint;
        double depth;
    };
    // A root with a single child is a placement node (a ground projection such as Bandai
    // Namco's joint_Root), not a body part: its "bone" would be a line down to the floor.
    const bool placementRoot = skeleton.children(0).size() == 1;
    std::vector<Bone> bones;
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (skeleton.joint(j).parent > 0 || (skeleton.joint(j).parent == 0 && !placementRoot))
            bones.push_back({j, toCamera(0.5 * (m_pose.positions[j] +
                                                m_pose.positions[skeleton.joint(j).parent]))
                                    .z()});
    // Painter's algorithm: far bones first.
    std::sort(bones.begin(), bones.end(),
              [](const Bone &a, const Bone &b) { return a.depth < b.depth; });

    // Shadows: the bones flattened onto the floor.
    painter.setPen(QPen(QColor(0, 0, 0, 70), 3, Qt::SolidLine, Qt::RoundCap));
    for (const Bone &bone : bones) {
        Eigen::Vector3d a = m_pose.positions[bone.joint],
                        b = m_pose.positions[skeleton.joint(bone.joint).parent];
        a.y() = b.y() = m_floor;
        painter.drawLine(project(a), project(b));
    }
    for (const Bone &bone : bones) {
        const Eigen::Vector3d &a = m_pose.positions[bone.joint];
        const Eigen::Vector3d &b = m_pose.positions[skeleton.joint(bone.joint).parent];
        const double depth = std::max(1e-6, -bone.depth);
        const double width = std::clamp(focal * thickness / depth, 1.5, 14.0);
        const QColor color = boneColor(bone.joint);
        painter.setPen(QPen(color.darker(160), width + 2, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(project(a), project(b));
        painter.setPen(QPen(color, width, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(project(a), project(b));
    }
    painter.setPen(palette().color(QPalette::BrightText));
    painter.drawText(
        rect().adjusted(8, 6, -8, -6), Qt::AlignTop | Qt::AlignLeft,
        tr("%1  frame %2 / %3")
            .arg(m_motion->name())
            .arg(FrameNumbering::shown(m_frame))
            .arg(FrameNumbering::shown(m_motion->frameCount() - 1))); // the last frame's number
}

void SkeletonView::mousePressEvent(QMouseEvent *event)
{
    m_lastMouse = event->position().toPoint();
}

void SkeletonView::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint delta = event->position().toPoint() - m_lastMouse;
    m_lastMouse = event->position().toPoint();
    if (event->buttons() & Qt::LeftButton)
        m_camera.orbit(delta.x(), delta.y());
    else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton))
        m_camera.pan(delta.x(), delta.y(), height());
    update();
}

void SkeletonView::wheelEvent(QWheelEvent *event)
{
    m_camera.zoom(event->angleDelta().y());
    update();
}

void SkeletonView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_F)
        frameMotion();
    else
        QWidget::keyPressEvent(event);
}

} // namespace ms

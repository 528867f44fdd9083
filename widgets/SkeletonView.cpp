#include "SkeletonView.h"

#include "BodySides.h"
#include "MotionBounds.h"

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

namespace {
constexpr double kFieldOfView = 40.0; // degrees, vertical
} // namespace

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
    update();
}

void SkeletonView::frameMotion()
{
    if (!m_motion || m_motion->frameCount() == 0) {
        update();
        return;
    }
    // Bounds over a sample of frames: the whole path of the motion should be in view.
    const Eigen::AlignedBox3d bounds = motionBounds(*m_motion, 60);
    const Eigen::Vector3d low = bounds.min(), high = bounds.max();
    m_floor = low.y();
    m_target = 0.5 * (low + high);
    const double radius = std::max(1e-6, 0.5 * (high - low).norm());
    m_distance = radius / std::tan(kFieldOfView * std::numbers::pi / 360.0) * 1.1;
    setFrame(m_frame);
}

Eigen::Vector3d SkeletonView::toCamera(const Eigen::Vector3d &world) const
{
    const double yaw = m_yaw * std::numbers::pi / 180, pitch = m_pitch * std::numbers::pi / 180;
    const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitY()))
                                         .toRotationMatrix();
    Eigen::Vector3d c = rotation * (world - m_target);
    c.z() -= m_distance; // camera looks down -z
    return c;
}

QPointF SkeletonView::project(const Eigen::Vector3d &world) const
{
    const Eigen::Vector3d c = toCamera(world);
    const double focal = 0.5 * height() / std::tan(kFieldOfView * std::numbers::pi / 360.0);
    const double depth = std::max(1e-6, -c.z());
    return {0.5 * width() + focal * c.x() / depth, 0.5 * height() - focal * c.y() / depth};
}

void SkeletonView::drawGrid(QPainter &painter) const
{
    const double extent = m_distance;
    const double spacing = std::pow(10.0, std::floor(std::log10(std::max(1e-6, extent / 5))));
    painter.setPen(QPen(QColor(255, 255, 255, 28), 1));
    const int lines = int(extent / spacing);
    for (int i = -lines; i <= lines; ++i) {
        const double x = std::round(m_target.x() / spacing) * spacing + i * spacing;
        const double z = std::round(m_target.z() / spacing) * spacing + i * spacing;
        const double x0 = m_target.x() - extent, x1 = m_target.x() + extent;
        const double z0 = m_target.z() - extent, z1 = m_target.z() + extent;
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
    // Animators' convention: left blue, right red, centre light.
    switch (m_side.empty() ? 0 : m_side[joint]) {
    case 1:
        return QColor(90, 150, 255);
    case -1:
        return QColor(255, 110, 90);
    default:
        return QColor(225, 225, 225);
    }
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
    const double focal = 0.5 * height() / std::tan(kFieldOfView * std::numbers::pi / 360.0);
    const double thickness = 0.025 * m_distance * 0.35;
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
    if (event->buttons() & Qt::LeftButton) {
        m_yaw -= delta.x() * 0.4;
        m_pitch = std::clamp(m_pitch + delta.y() * 0.4, -89.0, 89.0);
    } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
        const double yaw = m_yaw * std::numbers::pi / 180;
        const double scale = m_distance / std::max(1, height());
        const Eigen::Vector3d right(std::cos(yaw), 0, -std::sin(yaw));
        m_target += (-delta.x() * right + delta.y() * Eigen::Vector3d::UnitY()) * scale;
    }
    update();
}

void SkeletonView::wheelEvent(QWheelEvent *event)
{
    m_distance *= std::pow(0.999, event->angleDelta().y());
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

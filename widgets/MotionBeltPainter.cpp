#include "MotionBeltPainter.h"

#include "SidePalette.h"

#include "models/PoseKeyframe.h"
#include "sketch/Sketch.h"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

namespace {

// Body-frame point seen from yaw: x to the viewer's right, y up.
QPointF seen(const Eigen::Vector3d &p, double yaw)
{
    return {p.x() * std::cos(yaw) - p.z() * std::sin(yaw), p.y()};
}

// Limbs take their side's colour below the shoulders and hips; the trunk is ink.
QColor boneColor(StickJoint to)
{
    const bool limb = to != StickJoint::LeftShoulder && to != StickJoint::RightShoulder &&
                      to != StickJoint::LeftHip && to != StickJoint::RightHip;
    return SidePalette::of(limb ? sideOf(to) : 0, Ground::Paper);
}

constexpr double kHeadRadius = 0.05; // body heights

} // namespace

double MotionBeltPainter::bestView(const StickPose &pose)
{
    return PoseKeyframe::bestView(pose); // the view a pose dropped on the storyboard is drawn from
}

QRectF MotionBeltPainter::poseBounds(const StickPose &pose)
{
    const double yaw = bestView(pose);
    double left = 0, right = 0, bottom = 0, top = 0;
    for (const auto &[from, to] : kSketchBones)
        for (const StickJoint j : {from, to}) {
            const QPointF p = seen(pose[toIndex(j)], yaw);
            const double r = j == StickJoint::Head ? kHeadRadius : 0;
            left = std::min(left, p.x() - r);
            right = std::max(right, p.x() + r);
            bottom = std::min(bottom, p.y() - r);
            top = std::max(top, p.y() + r);
        }
    return QRectF(QPointF(left, bottom), QPointF(right, top));
}

void MotionBeltPainter::drawPose(QPainter &painter, const StickPose &pose, const QPointF &pelvis,
                                 double height, double penWidth)
{
    drawPoseFrom(painter, pose, bestView(pose), pelvis, height, penWidth);
}

void MotionBeltPainter::drawPoseFrom(QPainter &painter, const StickPose &pose, double yaw,
                                     const QPointF &pelvis, double height, double penWidth)
{
    auto place = [&](StickJoint j) {
        const QPointF p = seen(pose[toIndex(j)], yaw);
        return pelvis + QPointF(p.x() * height, -p.y() * height);
    };
    for (const auto &[from, to] : kSketchBones) {
        painter.setPen(QPen(boneColor(to), penWidth, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(place(from), place(to));
    }
    painter.setPen(QPen(QColor(60, 60, 60), penWidth * 0.75));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(place(StickJoint::Head), kHeadRadius * height, kHeadRadius * height);
}

QImage MotionBeltPainter::renderPose(const StickPose &pose, const QSize &size,
                                     qreal devicePixelRatio)
{
    const qreal dpr = devicePixelRatio > 0 ? devicePixelRatio : 1;
    QImage image(size * dpr, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(dpr);
    image.fill(Qt::transparent);
    if (size.isEmpty())
        return image;
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    // One scale for every pose (a crouch looks smaller than a stretch), reduced only when the
    // pose would not fit; the figure is centred on its own extent.
    const QRectF bounds = poseBounds(pose);
    const double margin = 0.08 * size.height();
    const double room = size.height() - 2 * margin;
    const double height = std::min({room * 0.95, room / std::max(bounds.height(), 1e-6),
                                    (size.width() - 2 * margin) / std::max(bounds.width(), 1e-6)});
    const QPointF pelvis(0.5 * size.width() - bounds.center().x() * height,
                         0.5 * size.height() + bounds.center().y() * height);
    drawPose(painter, pose, pelvis, height, std::max(1.4, height / 38));
    return image;
}

void MotionBeltPainter::drawBelt(QPainter &painter, const MotionBelt &belt, const QRectF &area)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(area, QColor(250, 250, 247));
    const double frames = std::max(1, belt.frameCount - 1);
    auto xOf = [&](int frame) { return area.left() + area.width() * frame / frames; };
    if (belt.spanStart >= 0 && belt.spanEnd >= belt.spanStart) {
        const QRectF span(xOf(belt.spanStart), area.top(),
                          std::max(2.0, xOf(belt.spanEnd) - xOf(belt.spanStart)), area.height());
        painter.fillRect(span, SidePalette::matchedSpan());
    }
    painter.setPen(QPen(QColor(200, 200, 195), 1));
    painter.drawLine(QPointF(area.left(), area.bottom() - 2),
                     QPointF(area.right(), area.bottom() - 2));
    const double height = area.height() * 0.8;
    const bool viewed = belt.views.size() == belt.poses.size();
    for (size_t k = 0; k < belt.poses.size() && k < belt.frames.size(); ++k)
        drawPoseFrom(painter, belt.poses[k], viewed ? belt.views[k] : bestView(belt.poses[k]),
                     QPointF(xOf(belt.frames[k]), area.top() + 0.57 * area.height()), height);
    painter.restore();
}

int MotionBeltPainter::keyPoseAt(const MotionBelt &belt, const QRectF &area, double x)
{
    const double frames = std::max(1, belt.frameCount - 1);
    int best = -1;
    double bestDistance = 0;
    for (size_t k = 0; k < belt.poses.size() && k < belt.frames.size(); ++k) {
        const double d = std::abs(area.left() + area.width() * belt.frames[k] / frames - x);
        if (best < 0 || d < bestDistance) {
            best = int(k);
            bestDistance = d;
        }
    }
    return best;
}

} // namespace ms

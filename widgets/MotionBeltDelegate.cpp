#include "MotionBeltDelegate.h"

#include "sketch/Sketch.h"

#include <QApplication>
#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace ms {

namespace {

constexpr int kTextHeight = 34; // two lines of the row's text above the belt
constexpr int kBeltHeight = 64;

// Body-frame point seen from yaw: x to the viewer's right, y up.
QPointF seen(const Eigen::Vector3d &p, double yaw)
{
    return {p.x() * std::cos(yaw) - p.z() * std::sin(yaw), p.y()};
}

QColor sideColour(StickJoint joint)
{
    switch (joint) {
    case StickJoint::LeftElbow:
    case StickJoint::LeftWrist:
    case StickJoint::LeftKnee:
    case StickJoint::LeftAnkle:
        return {40, 110, 220};
    case StickJoint::RightElbow:
    case StickJoint::RightWrist:
    case StickJoint::RightKnee:
    case StickJoint::RightAnkle:
        return {210, 50, 50};
    default:
        return {60, 60, 60};
    }
}

// One key pose, height pixels tall, its pelvis at `at`.
void drawPose(QPainter &painter, const StickPose &pose, const QPointF &at, double height)
{
    const double yaw = MotionBeltDelegate::bestView(pose);
    auto place = [&](StickJoint j) {
        const QPointF p = seen(pose[toIndex(j)], yaw);
        return at + QPointF(p.x() * height, -p.y() * height);
    };
    for (const auto &[from, to] : kSketchBones) {
        painter.setPen(QPen(sideColour(to), 1.6, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(place(from), place(to));
    }
    painter.setPen(QPen(QColor(60, 60, 60), 1.2));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(place(StickJoint::Head), 0.05 * height, 0.05 * height);
}

} // namespace

double MotionBeltDelegate::bestView(const StickPose &pose)
{
    double best = 0, bestYaw = 0;
    for (int k = 0; k < 8; ++k) {
        const double yaw = k * std::numbers::pi / 8; // a view and its opposite show the same spread
        double spread = 0;
        for (const auto &[from, to] : kSketchBones) {
            const QPointF d = seen(pose[toIndex(to)], yaw) - seen(pose[toIndex(from)], yaw);
            spread += std::hypot(d.x(), d.y());
        }
        if (spread > best + 1e-9) {
            best = spread;
            bestYaw = yaw;
        }
    }
    return bestYaw;
}

QSize MotionBeltDelegate::sizeHint(const QStyleOptionViewItem &option,
                                   const QModelIndex &index) const
{
    QSize size = QStyledItemDelegate::sizeHint(option, index);
    if (index.data(Qt::UserRole).canConvert<MotionBelt>())
        size.setHeight(std::max(size.height(), kTextHeight) + kBeltHeight);
    return size;
}

void MotionBeltDelegate::paint(QPainter *painter, const QStyleOptionViewItem &option,
                               const QModelIndex &index) const
{
    const QVariant data = index.data(Qt::UserRole);
    if (!data.canConvert<MotionBelt>()) {
        QStyledItemDelegate::paint(painter, option, index);
        return;
    }
    const MotionBelt belt = data.value<MotionBelt>();
    QStyleOptionViewItem text = option;
    text.rect.setHeight(option.rect.height() - kBeltHeight);
    QStyledItemDelegate::paint(painter, text, index);

    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    const QRectF area(option.rect.left() + 6, option.rect.bottom() - kBeltHeight + 2,
                      option.rect.width() - 12, kBeltHeight - 6);
    painter->fillRect(area, QColor(250, 250, 247));
    const double frames = std::max(1, belt.frameCount - 1);
    auto xOf = [&](int frame) { return area.left() + area.width() * frame / frames; };
    if (belt.spanStart >= 0 && belt.spanEnd >= belt.spanStart) {
        const QRectF span(xOf(belt.spanStart), area.top(),
                          std::max(2.0, xOf(belt.spanEnd) - xOf(belt.spanStart)), area.height());
        painter->fillRect(span, QColor(255, 214, 102, 150));
    }
    painter->setPen(QPen(QColor(200, 200, 195), 1));
    painter->drawLine(QPointF(area.left(), area.bottom() - 2),
                      QPointF(area.right(), area.bottom() - 2));
    const double height = area.height() * 0.8;
    for (size_t k = 0; k < belt.poses.size() && k < belt.frames.size(); ++k)
        drawPose(*painter, belt.poses[k],
                 QPointF(xOf(belt.frames[k]), area.top() + 0.57 * area.height()), height);
    painter->restore();
}

} // namespace ms

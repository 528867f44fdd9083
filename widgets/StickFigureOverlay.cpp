#include "StickFigureOverlay.h"

#include "SidePalette.h"

#include <QPainter>
#include <QTransform>

#include <cmath>
#include <utility>

namespace ms {

namespace {
using J = StickJoint;

constexpr double kGrabRadius = 10; // viewport pixels: how near a dot a drag must start
constexpr double kDotRadius = 4.5; // viewport pixels

// The joints a drawing shows: shoulders and hips coincide with the Neck and the Pelvis.
constexpr J kDots[] = {J::Head,       J::Neck,      J::Pelvis,     J::LeftElbow,
                       J::RightElbow, J::LeftWrist, J::RightWrist, J::LeftKnee,
                       J::RightKnee,  J::LeftAnkle, J::RightAnkle};
constexpr std::pair<J, J> kLimbs[] = {{J::Head, J::Neck},
                                      {J::Neck, J::Pelvis},
                                      {J::LeftShoulder, J::LeftElbow},
                                      {J::LeftElbow, J::LeftWrist},
                                      {J::RightShoulder, J::RightElbow},
                                      {J::RightElbow, J::RightWrist},
                                      {J::LeftHip, J::LeftKnee},
                                      {J::LeftKnee, J::LeftAnkle},
                                      {J::RightHip, J::RightKnee},
                                      {J::RightKnee, J::RightAnkle}};

// 1 left, -1 right, 0 centre; from LeftShoulder on, left and right alternate.
int sideOf(int joint)
{
    if (joint < toIndex(J::LeftShoulder))
        return 0;
    return (joint - toIndex(J::LeftShoulder)) % 2 == 0 ? 1 : -1;
}

QColor sideColor(int joint)
{
    const int side = sideOf(joint);
    return side == 0 ? SidePalette::centerMarker() : SidePalette::of(side, Ground::Paper);
}

// Labels name the body part only: the dot's colour tells the side.
QString partName(int joint)
{
    static const char *const names[kStickJointCount] = {
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "head"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "neck"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "pelvis"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "shoulder"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "shoulder"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "elbow"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "elbow"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "wrist"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "wrist"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "hip"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "hip"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "knee"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "knee"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "ankle"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "ankle")};
    return StickFigureOverlay::tr(names[joint]);
}

QPointF toQt(const Eigen::Vector2d &p)
{
    return {p.x(), p.y()};
}

} // namespace

SketchJoints StickFigureOverlay::moved(SketchJoints joints, int joint, QPointF to)
{
    const Eigen::Vector2d delta = Eigen::Vector2d(to.x(), to.y()) - joints[joint];
    joints[joint] += delta;
    if (joint == toIndex(J::Neck))
        for (J j : {J::LeftShoulder, J::RightShoulder})
            joints[toIndex(j)] += delta;
    if (joint == toIndex(J::Pelvis))
        for (J j : {J::LeftHip, J::RightHip})
            joints[toIndex(j)] += delta;
    return joints;
}

QString StickFigureOverlay::jointName(int joint)
{
    const int side = sideOf(joint);
    return side == 0  ? partName(joint)
           : side > 0 ? tr("left %1").arg(partName(joint))
                      : tr("right %1").arg(partName(joint));
}

int StickFigureOverlay::jointAt(const SketchJoints &joints, const QTransform &toViewport,
                                QPointF viewportPos)
{
    int hit = -1;
    double best = kGrabRadius;
    for (J joint : kDots) {
        const QPointF d = toViewport.map(toQt(joints[toIndex(joint)])) - viewportPos;
        const double distance = std::hypot(d.x(), d.y());
        if (distance < best)
            best = distance, hit = toIndex(joint);
    }
    return hit;
}

void StickFigureOverlay::paint(QPainter &painter, const SketchJoints &joints,
                               const QTransform &toViewport, bool labels,
                               const std::array<bool, kStickJointCount> &missing)
{
    auto at = [&](J joint) { return toViewport.map(toQt(joints[toIndex(joint)])); };
    for (const auto &[a, b] : kLimbs) {
        if (missing[size_t(toIndex(b))])
            painter.setPen(QPen(QColor(170, 170, 176), 1, Qt::DashLine));
        else
            painter.setPen(QPen(sideColor(toIndex(b)), 1.5));
        painter.drawLine(at(a), at(b));
    }
    for (J joint : kDots) {
        if (missing[size_t(toIndex(joint))])
            continue;
        const QPointF dot = at(joint);
        painter.setPen(QPen(Qt::white, 1));
        painter.setBrush(sideColor(toIndex(joint)));
        painter.drawEllipse(dot, kDotRadius, kDotRadius);
        if (labels) { // names help only while correcting
            painter.setPen(sideColor(toIndex(joint)).darker(130));
            painter.drawText(dot + QPointF(kDotRadius + 2, -kDotRadius), partName(toIndex(joint)));
        }
    }
}

} // namespace ms

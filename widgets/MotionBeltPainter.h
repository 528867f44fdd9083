#pragma once

#include "humanoid/StickFigure.h"
#include "models/MotionBelt.h"

#include <QImage>
#include <QRectF>

#include <vector>

class QPainter;

namespace ms {

// How Motion Belts draw a key pose, shared by the result list's belts and the belt widget:
// the stick figure seen from the side that shows it best (the view in which its limbs spread
// the most, as Motion Belts choose), left limbs blue, right limbs red. Everything here is
// safe to call from any thread (poses are rendered into images off the UI thread).
namespace MotionBeltPainter {

// The yaw (radians) from which a body-frame pose shows most of itself.
double bestView(const StickPose &pose);

// The pose as seen from its best view, in body heights, y up, pelvis at the origin.
QRectF poseBounds(const StickPose &pose);

// One key pose, height pixels to a body height, its pelvis at `pelvis`.
void drawPose(QPainter &painter, const StickPose &pose, const QPointF &pelvis, double height,
              double penWidth = 1.6);
// The same, seen from yaw (a view chosen ahead, MotionBelt::views).
void drawPoseFrom(QPainter &painter, const StickPose &pose, double yaw, const QPointF &pelvis,
                  double height, double penWidth = 1.6);

// The pose alone on a transparent image of `size` device-independent pixels (physical size
// size * devicePixelRatio, the ratio set on the image), as large as fits with a margin.
QImage renderPose(const StickPose &pose, const QSize &size, qreal devicePixelRatio);

// A whole belt in a list row's strip: the key poses along the clip's timeline over a light
// band, the matched span shaded. A belt without poses (a placeholder while they are being
// built) is the band and the span alone.
void drawBelt(QPainter &painter, const MotionBelt &belt, const QRectF &area);

// The key pose drawBelt draws nearest to x in area (an index into belt.frames), or -1.
int keyPoseAt(const MotionBelt &belt, const QRectF &area, double x);

} // namespace MotionBeltPainter

} // namespace ms

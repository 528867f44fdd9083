#pragma once

#include "sketch/Sketch.h"

#include <QCoreApplication>
#include <QPointF>

#include <array>

class QPainter;
class QTransform;

namespace ms {

// The stick figure the sketch canvas lays over the drawing: its limbs and a dot for every
// joint a drawing shows, in the side's colour (left blue, right red, the centre line green),
// with the body part's name beside each dot while the animator corrects them; which dot is
// under the cursor; and where the figure's joints go when one is dragged. It draws in
// viewport pixels, so that the feedback keeps its size however large the canvas is shown.
class StickFigureOverlay
{
    // The joints' names are the canvas's words: one context for the translators.
    Q_DECLARE_TR_FUNCTIONS(ms::SketchCanvas)
public:
    // joints with one moved to `to`. The shoulders travel with the Neck and the hips with the
    // Pelvis: a sketch has no shoulder or hip width.
    static SketchJoints moved(SketchJoints joints, int joint, QPointF to);
    // A joint as an undo step names it: "left elbow", "neck".
    static QString jointName(int joint);

    // The joint whose dot is nearest viewportPos and within reach of a drag, or -1; toViewport
    // maps the canvas's scene to its viewport.
    static int jointAt(const SketchJoints &joints, const QTransform &toViewport,
                       QPointF viewportPos);
    // Limbs and dots on a painter in viewport pixels; labels: the dots' names too. The limbs of
    // missing joints (a partial figure's, not drawn and not searched) are a faint dashed line
    // without dots.
    static void paint(QPainter &painter, const SketchJoints &joints, const QTransform &toViewport,
                      bool labels, const std::array<bool, kStickJointCount> &missing = {});
};

} // namespace ms

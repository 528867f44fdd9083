#pragma once

#include "humanoid/StickFigure.h"

#include <QColor>

namespace ms {

// What a figure is drawn on: paper (the sketch canvas, the Motion Belts, the sketch beside the
// 3D view) or the dark ground of the 3D views.
enum class Ground { Paper, Dark };

// The animators' convention for the body's sides, one palette for every view: left blue, right
// red, the centre neutral. Ink on paper is darker than the lit figures of the dark views, so that
// each reads on its ground; the hues are the same.
class SidePalette
{
public:
    // side: 1 left, -1 right, 0 centre (bodySides(), sideOf()).
    static QColor of(int side, Ground ground);
    static QColor left(Ground ground) { return of(1, ground); }
    static QColor right(Ground ground) { return of(-1, ground); }
    static QColor center(Ground ground) { return of(0, ground); }
    // A centre joint's marker where markers stand over ink of the centre's colour (the
    // canvas's Adjust joints dots).
    static QColor centerMarker() { return {30, 150, 70}; }
    // The matched part of a clip on its Motion Belt.
    static QColor matchedSpan() { return {255, 214, 102, 150}; }
};

// The side a stick joint is on by its name: the Left... and Right... joints, the head, neck and
// pelvis in the centre.
int sideOf(StickJoint joint);

} // namespace ms

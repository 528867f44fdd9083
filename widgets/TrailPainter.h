#pragma once

#include "sketch/Sketch.h"

#include <QColor>

#include <vector>

class QPainter;

namespace ms {

// Motion trails as the storyboard shows them: a dashed line in their own colour (no limb's ink
// and no side's) ending in an arrowhead, so that a trail is never taken for a bone and the way
// the joint goes reads at a glance. Shared by the canvas and the keyframe cards.
namespace TrailPainter {

QColor colour();
// width: the line's width in the painter's units (scene pixels on the canvas).
void paint(QPainter &painter, const std::vector<Trail> &trails, double width);

} // namespace TrailPainter

} // namespace ms

#pragma once

#include "sketch/Sketch.h"

#include <QGraphicsItem>

#include <vector>

namespace ms {

// Strokes on the sketch canvas as the pen drew them: the width follows the pressure when there
// is one. Left-limb strokes are in the left side's blue, the others in ink; a faint item (the
// onion skin of the keyframe before) draws both lighter.
class StrokesItem : public QGraphicsItem
{
public:
    StrokesItem(bool faint, double z);

    void setStrokes(std::vector<Stroke> strokes);

    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override;

private:
    std::vector<Stroke> m_strokes;
    QRectF m_bounds;
    bool m_faint;
};

} // namespace ms

#pragma once

#include "sketch/Sketch.h"

#include <QGraphicsItem>

#include <vector>

namespace ms {

// A keyframe's motion trails on the sketch canvas (TrailPainter), above its strokes.
class TrailsItem : public QGraphicsItem
{
public:
    explicit TrailsItem(double z);

    void setTrails(std::vector<Trail> trails);

    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override;

    static constexpr double kWidth = 2.5; // scene pixels

private:
    std::vector<Trail> m_trails;
    QRectF m_bounds;
};

} // namespace ms

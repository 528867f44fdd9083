#include "TrailsItem.h"

#include "TrailPainter.h"

#include <QPainter>

namespace ms {

TrailsItem::TrailsItem(double z)
{
    setZValue(z);
}

void TrailsItem::setTrails(std::vector<Trail> trails)
{
    prepareGeometryChange();
    m_trails = std::move(trails);
    QRectF bounds;
    for (const Trail &trail : m_trails)
        for (const Eigen::Vector2d &p : trail.points)
            bounds = bounds.isNull() ? QRectF(p.x(), p.y(), 1e-3, 1e-3)
                                     : bounds.united(QRectF(p.x(), p.y(), 1e-3, 1e-3));
    // Room for the arrowhead and the line's width.
    const double pad = 5 * kWidth;
    m_bounds = bounds.isNull() ? QRectF() : bounds.adjusted(-pad, -pad, pad, pad);
}

void TrailsItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    TrailPainter::paint(*painter, m_trails, kWidth);
}

} // namespace ms

#include "TrailPainter.h"

#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace ms::TrailPainter {

QColor colour()
{
    return {226, 120, 20}; // the floor route's orange: both say where something goes
}

void paint(QPainter &painter, const std::vector<Trail> &trails, double width)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    for (const Trail &trail : trails) {
        if (trail.points.size() < 2)
            continue;
        QPainterPath path(QPointF(trail.points[0].x(), trail.points[0].y()));
        for (const Eigen::Vector2d &p : trail.points)
            path.lineTo(p.x(), p.y());
        QPen pen(colour(), width, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin);
        painter.setPen(pen);
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(path);
        // The arrowhead points along the last stretch of some length (the last two points
        // may be a pixel apart, pointing anywhere).
        const Eigen::Vector2d tip = trail.points.back();
        Eigen::Vector2d from = trail.points.front();
        for (auto it = trail.points.rbegin(); it != trail.points.rend(); ++it)
            if ((tip - *it).norm() >= 6 * width) {
                from = *it;
                break;
            }
        const Eigen::Vector2d along = tip - from;
        if (along.norm() <= 0)
            continue;
        const Eigen::Vector2d d = along.normalized(), side(-d.y(), d.x());
        const double size = 4 * width;
        const Eigen::Vector2d a = tip - size * d + 0.6 * size * side;
        const Eigen::Vector2d b = tip - size * d - 0.6 * size * side;
        painter.setPen(QPen(colour(), width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(colour());
        painter.drawPolygon(
            QPolygonF({QPointF(tip.x(), tip.y()), QPointF(a.x(), a.y()), QPointF(b.x(), b.y())}));
    }
    painter.restore();
}

} // namespace ms::TrailPainter

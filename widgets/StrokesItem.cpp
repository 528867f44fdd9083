#include "StrokesItem.h"

#include "SidePalette.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace ms {

namespace {

constexpr double kStrokeWidth = 3.0; // scene pixels, for a pen without pressure

// Ink on white paper. Left-limb strokes share the blue of SkeletonView's left side (darker,
// to read on white).
const QColor kBodyInk(60, 60, 64);
const QColor kLeftInk = SidePalette::left(Ground::Paper);
const QColor kFaintBodyInk(200, 200, 206);
const QColor kFaintLeftInk(175, 200, 240);

QPointF toQt(const Eigen::Vector2d &p)
{
    return {p.x(), p.y()};
}

double widthAt(double pressure)
{
    return pressure < 0 ? kStrokeWidth : kStrokeWidth * (0.35 + 1.3 * pressure);
}

} // namespace

StrokesItem::StrokesItem(bool faint, double z) : m_faint(faint)
{
    setZValue(z);
}

void StrokesItem::setStrokes(std::vector<Stroke> strokes)
{
    prepareGeometryChange();
    m_strokes = std::move(strokes);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Stroke &stroke : m_strokes)
        for (const StrokePoint &p : stroke.points) {
            x0 = std::min(x0, p.position.x()), x1 = std::max(x1, p.position.x());
            y0 = std::min(y0, p.position.y()), y1 = std::max(y1, p.position.y());
        }
    const double pad = widthAt(1);
    m_bounds =
        x0 > x1 ? QRectF() : QRectF(x0 - pad, y0 - pad, x1 - x0 + 2 * pad, y1 - y0 + 2 * pad);
}

void StrokesItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    for (const Stroke &stroke : m_strokes) {
        const bool left = stroke.pen == Pen::Left;
        const QColor ink =
            m_faint ? (left ? kFaintLeftInk : kFaintBodyInk) : (left ? kLeftInk : kBodyInk);
        const auto &points = stroke.points;
        const bool pressure = std::any_of(points.begin(), points.end(),
                                          [](const StrokePoint &p) { return p.pressure >= 0; });
        if (points.size() == 1 || !pressure) {
            QPainterPath path(toQt(points.front().position));
            for (const StrokePoint &p : points)
                path.lineTo(toQt(p.position));
            painter->strokePath(
                path, QPen(ink, kStrokeWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            continue;
        }
        for (size_t i = 1; i < points.size(); ++i) {
            const double p =
                0.5 * (std::max(0.0, points[i - 1].pressure) + std::max(0.0, points[i].pressure));
            painter->setPen(QPen(ink, widthAt(p), Qt::SolidLine, Qt::RoundCap));
            painter->drawLine(toQt(points[i - 1].position), toQt(points[i].position));
        }
    }
}

} // namespace ms

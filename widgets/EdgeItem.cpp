#include "EdgeItem.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>
#include <QWidget>

#include <algorithm>
#include <cmath>

namespace ms {

EdgeItem::EdgeItem(std::optional<GraphEdge> edge) : m_edge(edge)
{
    // Under the nodes, so that sockets stay on top of the curves that reach them.
    setZValue(0);
    if (m_edge)
        setFlag(ItemIsSelectable);
    else
        m_state = State::Dragging;
}

void EdgeItem::setEnds(const QPointF &from, const QPointF &to)
{
    // Tangents grow with the distance, and stay long when the input lies behind the output so
    // that the curve loops around instead of folding onto itself.
    const double reach =
        std::max(40.0, std::abs(to.x() - from.x()) * 0.5 +
                           (to.x() < from.x() ? 0.25 * std::abs(to.y() - from.y()) : 0.0));
    QPainterPath path(from);
    path.cubicTo(from + QPointF(reach, 0), to - QPointF(reach, 0), to);
    setPath(path);
}

void EdgeItem::setState(State state)
{
    if (state != m_state) {
        m_state = state;
        update();
    }
}

QPainterPath EdgeItem::shape() const
{
    QPainterPathStroker stroker;
    stroker.setWidth(10);
    return stroker.createStroke(path());
}

void EdgeItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget)
{
    const QPalette pal = widget ? widget->palette() : QPalette();
    painter->setRenderHint(QPainter::Antialiasing);
    QColor color = pal.color(QPalette::Text);
    color.setAlphaF(0.5);
    double width = 2;
    Qt::PenStyle style = Qt::SolidLine;
    switch (m_state) {
    case State::Normal:
        if (option->state & QStyle::State_Selected) {
            color = pal.color(QPalette::Highlight);
            width = 3;
        }
        break;
    case State::Dragging:
        color = pal.color(QPalette::Highlight);
        style = Qt::DashLine;
        break;
    case State::Accepted:
        color = QColor(46, 160, 67);
        width = 2.5;
        break;
    case State::Refused:
        color = QColor(218, 54, 51);
        style = Qt::DashLine;
        width = 2.5;
        break;
    }
    painter->setPen(QPen(color, width, style, Qt::RoundCap));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path());
}

} // namespace ms

#pragma once

#include "graph/MotionGraph.h"

#include <QGraphicsPathItem>

#include <optional>

namespace ms {

// An edge of the node editor: a curve leaving the output socket and entering the input socket
// horizontally, as node editors draw them. Without an edge it is the one being dragged out of
// a socket, dashed, green over an input that takes it and red over one that refuses it.
class EdgeItem : public QGraphicsPathItem
{
public:
    enum { Type = UserType + 2 };
    enum class State { Normal, Dragging, Accepted, Refused };

    explicit EdgeItem(std::optional<GraphEdge> edge = std::nullopt);
    int type() const override { return Type; }
    const std::optional<GraphEdge> &edge() const { return m_edge; }
    void setEnds(const QPointF &from, const QPointF &to);
    void setState(State state);
    State state() const { return m_state; }

    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    std::optional<GraphEdge> m_edge;
    State m_state = State::Normal;
};

} // namespace ms

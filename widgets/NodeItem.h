#pragma once

#include "graph/GraphNode.h"

#include <QCoreApplication>
#include <QGraphicsItem>

#include <functional>
#include <optional>

namespace ms {

// One node of the node editor: a card with the kind as its title, input sockets down the left
// side, the output socket on the right, what the parameters are set to, and a badge that says
// whether the node evaluates (its error, or the upstream one it waits on, in the badge's
// tooltip). The item's position is the node's position in the graph.
class NodeItem : public QGraphicsItem
{
    Q_DECLARE_TR_FUNCTIONS(NodeItem)
public:
    enum { Type = UserType + 1 };
    enum class Status { Unknown, Ok, Error, Upstream };
    struct Socket
    {
        bool output = false;
        int port = 0;
    };

    explicit NodeItem(const GraphNode &node);
    int type() const override { return Type; }
    int nodeId() const { return m_node.id; }
    const GraphNode &node() const { return m_node; }
    void setNode(const GraphNode &node);
    // What the last evaluation said: the badge, its tooltip, and a footer ("96 frames").
    void setStatus(Status status, const QString &message, const QString &info);
    Status status() const { return m_status; }
    QString statusMessage() const { return m_message; }

    // Sockets in scene coordinates; socketAt is generous so that they are easy to hit.
    QPointF inputPos(int port) const;
    QPointF outputPos() const;
    std::optional<Socket> socketAt(const QPointF &scenePos) const;
    // The input a connection being dragged would land on, shown lit (-1: none); a refused
    // connection flashes the node red.
    void setHighlightedInput(int port, bool accepted);
    void setFlash(bool on);
    QRectF badgeRect() const; // in item coordinates
    // The lines the card shows under its title ("12 frames cross-fade").
    QStringList summary() const;

    // Called when the user (not setNode) moved the item.
    void setMovedCallback(std::function<void(NodeItem *)> moved) { m_moved = std::move(moved); }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant &value) override;

private:
    QRectF card() const;
    int rows() const;

    GraphNode m_node;
    Status m_status = Status::Unknown;
    QString m_message, m_info;
    int m_highlighted = -1;
    bool m_highlightAccepted = true;
    bool m_flash = false;
    bool m_settingNode = false;
    std::function<void(NodeItem *)> m_moved;
    QGraphicsItem *m_badge;
};

// The colour a kind has, in the editor and on the output timeline.
QColor nodeKindColor(NodeKind kind);

} // namespace ms

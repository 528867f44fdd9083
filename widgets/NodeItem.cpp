#include "NodeItem.h"

#include "GraphCommands.h"
#include "compose/RouteBend.h"

#include <QFileInfo>
#include <QGraphicsScene>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QWidget>

#include <cmath>

namespace ms {

namespace {

constexpr double kWidth = 184;
constexpr double kHeader = 26;
constexpr double kRow = 22;
constexpr double kLine = 17;
constexpr double kSocket = 5.5;
constexpr double kSocketReach = 11; // how far from a socket a press still takes it

const QColor kOk(46, 160, 67);
const QColor kError(218, 54, 51);
const QColor kUpstream(210, 153, 34);
const QColor kMotionSocket(96, 140, 200);

// The badge is its own item so that its tooltip (the error) shows only over it.
class BadgeItem : public QGraphicsItem
{
public:
    explicit BadgeItem(NodeItem *node) : QGraphicsItem(node), m_node(node) {}
    QRectF boundingRect() const override { return m_node->badgeRect(); }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override
    {
        const QRectF r = boundingRect().adjusted(1, 1, -1, -1);
        painter->setRenderHint(QPainter::Antialiasing);
        QColor fill;
        QString glyph;
        switch (m_node->status()) {
        case NodeItem::Status::Ok:
            fill = kOk;
            glyph = u"\u2713"_qs;
            break;
        case NodeItem::Status::Error:
            fill = kError;
            glyph = u"!"_qs;
            break;
        case NodeItem::Status::Upstream:
            fill = kUpstream;
            glyph = u"\u2026"_qs;
            break;
        case NodeItem::Status::Unknown:
            painter->setPen(QPen(QColor(255, 255, 255, 150), 1.2));
            painter->setBrush(Qt::NoBrush);
            painter->drawEllipse(r);
            return;
        }
        painter->setPen(QPen(QColor(255, 255, 255, 220), 1.2));
        painter->setBrush(fill);
        painter->drawEllipse(r);
        QFont font = painter->font();
        font.setBold(true);
        font.setPixelSize(int(r.height() * 0.72));
        painter->setFont(font);
        painter->setPen(Qt::white);
        painter->drawText(r, Qt::AlignCenter, glyph);
    }

private:
    NodeItem *m_node;
};

QString frameText(int frame)
{
    return frame < 0 ? NodeItem::tr("end") : QString::number(frame);
}

} // namespace

QColor nodeKindColor(NodeKind kind)
{
    switch (kind) {
    case NodeKind::Clip:
        return {59, 125, 216};
    case NodeKind::Cut:
        return {42, 150, 138};
    case NodeKind::Blend:
        return {214, 140, 40};
    case NodeKind::Concatenate:
        return {132, 98, 201};
    case NodeKind::Mirror:
        return {76, 160, 80};
    case NodeKind::Speed:
        return {204, 90, 150};
    case NodeKind::Warp:
        return {190, 120, 60};
    case NodeKind::Route:
        return {96, 150, 60};
    case NodeKind::Output:
        return {90, 98, 112};
    }
    return Qt::gray;
}

NodeItem::NodeItem(const GraphNode &node) : m_node(node), m_badge(new BadgeItem(this))
{
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setPos(node.position);
    setZValue(1);
}

void NodeItem::setNode(const GraphNode &node)
{
    if (node.parameters == m_node.parameters && node.position == m_node.position)
        return;
    prepareGeometryChange();
    m_node = node;
    m_settingNode = true;
    setPos(node.position);
    m_settingNode = false;
    update();
}

void NodeItem::setStatus(Status status, const QString &message, const QString &info)
{
    if (status == m_status && message == m_message && info == m_info)
        return;
    const bool grows = info.isEmpty() != m_info.isEmpty();
    if (grows)
        prepareGeometryChange();
    m_status = status;
    m_message = message;
    m_info = info;
    m_badge->setToolTip(status == Status::Ok ? tr("Evaluates: %1").arg(info)
                        : status == Status::Unknown && message.isEmpty() ? tr("Not evaluated yet")
                                                                         : message);
    m_badge->update();
    update();
}

int NodeItem::rows() const
{
    return std::max(m_node.inputCount(), m_node.outputCount());
}

QStringList NodeItem::summary() const
{
    const GraphNode &n = m_node;
    switch (n.kind) {
    case NodeKind::Clip: {
        const QString path = n.stringParameter(u"path"_qs);
        const QString label = n.stringParameter(u"label"_qs);
        const QString frames = tr("frames %1\u2013%2")
                                   .arg(n.intParameter(u"in"_qs))
                                   .arg(frameText(n.intParameter(u"out"_qs)));
        return {path.isEmpty() ? tr("no clip chosen") : QFileInfo(path).completeBaseName(),
                label.isEmpty() ? frames : tr("%1 \u00b7 %2").arg(label, frames)};
    }
    case NodeKind::Cut:
        return {tr("frames %1\u2013%2")
                    .arg(n.intParameter(u"first"_qs))
                    .arg(frameText(n.intParameter(u"last"_qs)))};
    case NodeKind::Blend:
        return {tr("%1 frames cross-fade").arg(n.intParameter(u"frames"_qs))};
    case NodeKind::Concatenate: {
        QStringList blends;
        for (const int b : n.intListParameter(u"blends"_qs))
            blends << QString::number(b);
        return {tr("blends %1").arg(blends.join(u", "_qs))};
    }
    case NodeKind::Mirror:
        return {tr("left \u2194 right")};
    case NodeKind::Speed:
        return {tr("\u00d7%1 speed").arg(n.doubleParameter(u"factor"_qs), 0, 'g', 3)};
    case NodeKind::Warp: {
        QStringList lines{n.intParameter(u"timing"_qs)
                              ? tr("%n keyframe(s) on the sketch's times", "",
                                   int(n.intListParameter(u"keys"_qs).size()))
                              : tr("timing as captured")};
        if (!n.doubleListParameter(u"drawings"_qs).isEmpty())
            lines << tr("follows the drawing %1%")
                         .arg(std::lround(100 * n.doubleParameter(u"follow"_qs)));
        return lines;
    }
    case NodeKind::Route: {
        const FloorRoute route = RouteBend::fromNumbers(n.doubleListParameter(u"points"_qs));
        if (route.empty())
            return {tr("no route drawn")};
        return {tr("%1 m on the floor").arg(RouteBend::lengthOf(route), 0, 'f', 1),
                tr("%n keyframe(s) pinned", "", int(n.intListParameter(u"keyframes"_qs).size()))};
    }
    case NodeKind::Output:
        return {};
    }
    return {};
}

QRectF NodeItem::card() const
{
    const double lines = double(summary().size()) + (m_info.isEmpty() ? 0 : 1);
    return {0, 0, kWidth, kHeader + 4 + rows() * kRow + lines * kLine + 8};
}

QRectF NodeItem::boundingRect() const
{
    // The sockets stick out of the card, and the shadow falls below it.
    return card().adjusted(-kSocket - 3, -3, kSocket + 3, 5);
}

QRectF NodeItem::badgeRect() const
{
    return {kWidth - 24, (kHeader - 16) / 2, 16, 16};
}

QPointF NodeItem::inputPos(int port) const
{
    return mapToScene(QPointF(0, kHeader + 4 + (port + 0.5) * kRow));
}

QPointF NodeItem::outputPos() const
{
    return mapToScene(QPointF(kWidth, kHeader + 4 + 0.5 * kRow));
}

std::optional<NodeItem::Socket> NodeItem::socketAt(const QPointF &scenePos) const
{
    auto near = [&](const QPointF &p) {
        return std::hypot(p.x() - scenePos.x(), p.y() - scenePos.y()) <= kSocketReach;
    };
    if (m_node.outputCount() > 0 && near(outputPos()))
        return Socket{true, 0};
    for (int port = 0; port < m_node.inputCount(); ++port)
        if (near(inputPos(port)))
            return Socket{false, port};
    return std::nullopt;
}

void NodeItem::setHighlightedInput(int port, bool accepted)
{
    if (port == m_highlighted && accepted == m_highlightAccepted)
        return;
    m_highlighted = port;
    m_highlightAccepted = accepted;
    update();
}

void NodeItem::setFlash(bool on)
{
    m_flash = on;
    update();
}

QVariant NodeItem::itemChange(GraphicsItemChange change, const QVariant &value)
{
    if (change == ItemPositionChange && !m_settingNode) {
        // Whole pixels: positions in the project file stay readable.
        const QPointF p = value.toPointF();
        return QPointF(std::round(p.x()), std::round(p.y()));
    }
    if (change == ItemPositionHasChanged && !m_settingNode && m_moved)
        m_moved(this);
    return QGraphicsItem::itemChange(change, value);
}

void NodeItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget)
{
    const QPalette pal = widget ? widget->palette() : QPalette();
    const QRectF body = card();
    const QColor color = nodeKindColor(m_node.kind);
    painter->setRenderHint(QPainter::Antialiasing);

    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(0, 0, 0, 38));
    painter->drawRoundedRect(body.translated(0, 2.5), 7, 7);

    QColor border = pal.color(QPalette::Mid);
    double borderWidth = 1;
    if (m_flash) {
        border = kError;
        borderWidth = 3;
    } else if (option->state & QStyle::State_Selected) {
        border = pal.color(QPalette::Highlight);
        borderWidth = 2.5;
    }
    painter->setBrush(m_flash ? pal.color(QPalette::Base).darker(103) : pal.color(QPalette::Base));
    painter->setPen(QPen(border, borderWidth));
    painter->drawRoundedRect(body, 7, 7);

    // The header: the kind's colour, clipped to the card's rounded top.
    QPainterPath header;
    header.addRoundedRect(body.adjusted(borderWidth / 2, borderWidth / 2, -borderWidth / 2, 0), 6,
                          6);
    QPainterPath top;
    top.addRect(QRectF(body.left(), body.top(), body.width(), kHeader));
    painter->setPen(Qt::NoPen);
    painter->setBrush(color);
    painter->drawPath(header.intersected(top));

    QFont font = painter->font();
    QFont title = font;
    title.setBold(true);
    painter->setFont(title);
    painter->setPen(Qt::white);
    const QRectF titleRect(10, 0, kWidth - 40, kHeader);
    painter->drawText(titleRect, Qt::AlignVCenter | Qt::AlignLeft, nodeKindTitle(m_node.kind));
    const double titleWidth = QFontMetricsF(title).horizontalAdvance(nodeKindTitle(m_node.kind));
    painter->setFont(font);
    painter->setPen(QColor(255, 255, 255, 170));
    painter->drawText(titleRect.adjusted(titleWidth + 6, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft,
                      u"#%1"_qs.arg(m_node.id));

    // Ports: inputs named on the left, the output on the right.
    const QColor text = pal.color(QPalette::Text);
    auto socket = [&](const QPointF &at, bool lit, bool accepted) {
        painter->setPen(QPen(pal.color(QPalette::Base), 1.5));
        painter->setBrush(kMotionSocket);
        const double r = lit ? kSocket + 1.5 : kSocket;
        painter->drawEllipse(at, r, r);
        if (lit) {
            painter->setBrush(Qt::NoBrush);
            painter->setPen(QPen(accepted ? kOk : kError, 2));
            painter->drawEllipse(at, r + 3, r + 3);
        }
    };
    for (int port = 0; port < m_node.inputCount(); ++port) {
        const double y = kHeader + 4 + port * kRow;
        painter->setPen(text);
        painter->drawText(QRectF(14, y, kWidth / 2, kRow), Qt::AlignVCenter | Qt::AlignLeft,
                          m_node.inputName(port));
        socket(QPointF(0, y + kRow / 2), port == m_highlighted, m_highlightAccepted);
    }
    if (m_node.outputCount() > 0) {
        const double y = kHeader + 4;
        painter->setPen(text);
        painter->drawText(QRectF(kWidth / 2, y, kWidth / 2 - 14, kRow),
                          Qt::AlignVCenter | Qt::AlignRight, tr("motion"));
        socket(QPointF(kWidth, y + kRow / 2), false, true);
    }

    // What the parameters say, then what the node makes.
    QFont small = font;
    small.setPointSizeF(font.pointSizeF() * 0.92);
    painter->setFont(small);
    const QFontMetricsF metrics(small);
    double y = kHeader + 4 + rows() * kRow + 2;
    QColor dim = text;
    dim.setAlphaF(0.75);
    painter->setPen(dim);
    for (const QString &line : summary()) {
        painter->drawText(QRectF(10, y, kWidth - 20, kLine), Qt::AlignVCenter | Qt::AlignLeft,
                          metrics.elidedText(line, Qt::ElideMiddle, kWidth - 20));
        y += kLine;
    }
    if (!m_info.isEmpty()) {
        QColor info = m_status == Status::Error ? kError : text;
        info.setAlphaF(m_status == Status::Error ? 1.0 : 0.5);
        painter->setPen(info);
        painter->drawText(QRectF(10, y, kWidth - 20, kLine), Qt::AlignVCenter | Qt::AlignLeft,
                          metrics.elidedText(m_info, Qt::ElideRight, kWidth - 20));
    }
}

} // namespace ms

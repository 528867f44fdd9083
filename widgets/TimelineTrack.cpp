#include "TimelineTrack.h"

#include "MotionBeltWidget.h"
#include "NodeItem.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace ms {

namespace {

constexpr double kGrip = 7; // the width of a bar's end that trims it
const QColor kPlayhead(226, 60, 48);

QString parameterText(const TrimTarget &t)
{
    return t.index >= 0 ? u"%1[%2]"_qs.arg(t.parameter).arg(t.index) : t.parameter;
}

} // namespace

TimelineTrack::TimelineTrack(MotionBeltWidget *belt, QWidget *parent)
    : QWidget(parent), m_belt(belt)
{
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

QSize TimelineTrack::sizeHint() const
{
    return {400, 3 * laneHeight() + 8};
}

int TimelineTrack::laneHeight() const
{
    return fontMetrics().height() + 8;
}

QRectF TimelineTrack::laneRect(int lane) const
{
    const double h = laneHeight(), blendLane = h * 0.7;
    const double top = 4 + (lane == 0 ? 0 : lane == 1 ? h : h + blendLane);
    return {0, top, double(width()), lane == 1 ? blendLane : h};
}

void TimelineTrack::setSegments(const OutputSegments &segments, const QStringList &labels)
{
    m_segments = segments;
    m_labels = labels;
    m_handles.clear();
    m_active = -1;
    for (size_t i = 0; i < segments.segments.size(); ++i) {
        const OutputSegment &s = segments.segments[i];
        if (s.in.valid())
            m_handles.push_back({HandleKind::ClipIn, int(i), s.in});
        if (s.out.valid())
            m_handles.push_back({HandleKind::ClipOut, int(i), s.out});
    }
    for (size_t i = 0; i < segments.blends.size(); ++i) {
        const OutputBlend &b = segments.blends[i];
        if (b.frames.valid()) {
            m_handles.push_back({HandleKind::BlendStart, int(i), b.frames});
            m_handles.push_back({HandleKind::BlendEnd, int(i), b.frames});
        }
    }
    update();
}

double TimelineTrack::toBelt(double x) const
{
    return x + mapTo(window(), QPoint()).x() - m_belt->mapTo(window(), QPoint()).x();
}

double TimelineTrack::edgeX(double frame) const
{
    const double beltX = m_belt->xForFrame(frame) - 0.5 * m_belt->pixelsPerFrame();
    return beltX - toBelt(0);
}

QRectF TimelineTrack::segmentRect(int segment) const
{
    const OutputSegment &s = m_segments.segments[size_t(segment)];
    const QRectF lane = laneRect(segment % 2 == 0 ? 0 : 2).adjusted(0, 1, 0, -1);
    return {QPointF(edgeX(s.start), lane.top()), QPointF(edgeX(s.end), lane.bottom())};
}

QRectF TimelineTrack::blendRect(int blend) const
{
    const OutputBlend &b = m_segments.blends[size_t(blend)];
    const QRectF lane = laneRect(1).adjusted(0, 2, 0, -2);
    QRectF r(QPointF(edgeX(b.start), lane.top()),
             QPointF(edgeX(b.start + b.length), lane.bottom()));
    if (r.width() < 10) // a hard cut: a small pill to grab and pull a blend out of
        r.adjust(-(10 - r.width()) / 2, 0, (10 - r.width()) / 2, 0);
    return r;
}

QRectF TimelineTrack::handleRect(int handle) const
{
    const Handle &h = m_handles[size_t(handle)];
    if (h.kind == HandleKind::ClipIn || h.kind == HandleKind::ClipOut) {
        const QRectF bar = segmentRect(h.index);
        const double w = std::min(kGrip, bar.width() / 3);
        return h.kind == HandleKind::ClipIn ? QRectF(bar.left(), bar.top(), w, bar.height())
                                            : QRectF(bar.right() - w, bar.top(), w, bar.height());
    }
    const QRectF pill = blendRect(h.index);
    const double w = std::min(kGrip, pill.width() / 2);
    return h.kind == HandleKind::BlendStart
               ? QRectF(pill.left(), pill.top(), w, pill.height())
               : QRectF(pill.right() - w, pill.top(), w, pill.height());
}

int TimelineTrack::handleAt(const QPointF &pos) const
{
    for (size_t i = 0; i < m_handles.size(); ++i)
        if (handleRect(int(i)).adjusted(-2, 0, 2, 0).contains(pos))
            return int(i);
    return -1;
}

double TimelineTrack::handleFrame(int handle) const
{
    const Handle &h = m_handles[size_t(handle)];
    switch (h.kind) {
    case HandleKind::ClipIn:
        return m_segments.segments[size_t(h.index)].start;
    case HandleKind::ClipOut:
        return m_segments.segments[size_t(h.index)].end;
    case HandleKind::BlendStart:
        return m_segments.blends[size_t(h.index)].start;
    case HandleKind::BlendEnd:
        return m_segments.blends[size_t(h.index)].start + m_segments.blends[size_t(h.index)].length;
    }
    return 0;
}

// A blend's end pulled right lengthens it as its start pulled left does.
TrimTarget TimelineTrack::draggedTarget(int handle) const
{
    TrimTarget t = m_handles[size_t(handle)].target;
    if (m_handles[size_t(handle)].kind == HandleKind::BlendEnd)
        t.sign = -t.sign;
    return t;
}

int TimelineTrack::draggedValue(double x) const
{
    return trimmedValue(draggedTarget(m_active),
                        (x - m_pressX) / std::max(1e-6, m_belt->pixelsPerFrame()));
}

// ---- input --------------------------------------------------------------------------------

void TimelineTrack::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    m_active = handleAt(event->position());
    m_pressX = m_dragX = event->position().x();
    if (m_active < 0 && m_belt->frameCount() > 0)
        emit frameRequested(m_belt->frameAt(toBelt(event->position().x())));
    update();
}

void TimelineTrack::mouseMoveEvent(QMouseEvent *event)
{
    if (m_active >= 0) {
        m_dragX = event->position().x();
        update();
        return;
    }
    if (event->buttons() & Qt::LeftButton) {
        emit frameRequested(m_belt->frameAt(toBelt(event->position().x())));
        return;
    }
    if (handleAt(event->position()) >= 0)
        setCursor(Qt::SizeHorCursor);
    else
        unsetCursor();
}

void TimelineTrack::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_active < 0)
        return;
    const TrimTarget target = draggedTarget(m_active);
    const int value = draggedValue(event->position().x());
    m_active = -1;
    update();
    if (value != target.value)
        emit trimRequested(target, value);
}

bool TimelineTrack::event(QEvent *event)
{
    if (event->type() != QEvent::ToolTip)
        return QWidget::event(event);
    auto *help = static_cast<QHelpEvent *>(event);
    QString text;
    if (const int h = handleAt(help->pos()); h >= 0) {
        const Handle &handle = m_handles[size_t(h)];
        const bool blend =
            handle.kind == HandleKind::BlendStart || handle.kind == HandleKind::BlendEnd;
        text = (blend ? tr("Drag to change the blend's length") : tr("Drag to trim the clip")) +
               u"\n"_qs +
               tr("node %1, %2 = %3")
                   .arg(handle.target.node)
                   .arg(parameterText(handle.target))
                   .arg(handle.target.value);
    } else {
        for (size_t i = 0; i < m_segments.segments.size(); ++i)
            if (segmentRect(int(i)).contains(help->pos())) {
                const OutputSegment &s = m_segments.segments[i];
                text = tr("%1 (Clip node %2)\nplays output frames %3\u2013%4")
                           .arg(m_labels.value(qsizetype(i)))
                           .arg(s.clipNode)
                           .arg(s.start)
                           .arg(s.end - 1);
            }
    }
    if (text.isEmpty())
        QToolTip::hideText();
    else
        QToolTip::showText(help->globalPos(), text, this);
    return true;
}

// ---- painting -----------------------------------------------------------------------------

void TimelineTrack::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QPalette &pal = palette();
    painter.fillRect(rect(), pal.color(QPalette::Window).darker(104));
    for (const int lane : {0, 2})
        painter.fillRect(laneRect(lane), pal.color(QPalette::Base).darker(102));

    const QColor clip = nodeKindColor(NodeKind::Clip), blend = nodeKindColor(NodeKind::Blend);
    QFont font = painter.font();
    font.setPointSizeF(font.pointSizeF() * 0.9);
    painter.setFont(font);
    const QFontMetricsF metrics(font);
    for (size_t i = 0; i < m_segments.segments.size(); ++i) {
        const QRectF bar = segmentRect(int(i)).adjusted(0.5, 0.5, -0.5, -0.5);
        const QColor fill = i % 2 == 0 ? clip : clip.lighter(118);
        painter.setPen(QPen(fill.darker(135), 1));
        painter.setBrush(fill);
        painter.drawRoundedRect(bar, 4, 4);
        painter.setPen(Qt::white);
        const QRectF text = bar.adjusted(kGrip + 3, 0, -kGrip - 3, 0);
        painter.drawText(
            text, Qt::AlignVCenter | Qt::AlignLeft,
            metrics.elidedText(m_labels.value(qsizetype(i)), Qt::ElideRight, text.width()));
    }
    for (size_t i = 0; i < m_segments.blends.size(); ++i) {
        const QRectF pill = blendRect(int(i)).adjusted(0.5, 0.5, -0.5, -0.5);
        painter.setPen(QPen(blend.darker(130), 1));
        painter.setBrush(blend);
        painter.drawRoundedRect(pill, pill.height() / 2, pill.height() / 2);
        const QString label = tr("%1 f").arg(m_segments.blends[i].length);
        if (metrics.horizontalAdvance(label) + 8 < pill.width()) {
            painter.setPen(Qt::white);
            painter.drawText(pill, Qt::AlignCenter, label);
        }
    }
    // Grips: two short lines at every end that trims something.
    for (size_t i = 0; i < m_handles.size(); ++i) {
        const QRectF r = handleRect(int(i));
        const double cx = r.center().x(), cy = r.center().y(), h = std::min(8.0, r.height() / 3);
        painter.setPen(QPen(QColor(255, 255, 255, int(i) == m_active ? 255 : 170), 1));
        for (const double dx : {-1.5, 1.5})
            painter.drawLine(QPointF(cx + dx, cy - h / 2), QPointF(cx + dx, cy + h / 2));
    }

    if (m_belt->frameCount() > 0) {
        const double x =
            std::round(edgeX(m_belt->playhead()) + 0.5 * m_belt->pixelsPerFrame()) + 0.5;
        painter.setPen(QPen(kPlayhead, 1.5));
        painter.drawLine(QPointF(x, 0), QPointF(x, height()));
    }

    // The edge being dragged, where it would go, with the value it would set.
    if (m_active >= 0) {
        const TrimTarget t = draggedTarget(m_active);
        const int value = draggedValue(m_dragX);
        const double frames = (value - t.value) / (t.sign * t.scale);
        const double x = edgeX(handleFrame(m_active) + frames);
        const QColor accent = pal.color(QPalette::Highlight);
        painter.setPen(QPen(accent, 2, Qt::DashLine));
        painter.drawLine(QPointF(x, 0), QPointF(x, height()));
        const QString label = u"%1 %2 \u2192 %3"_qs.arg(parameterText(t)).arg(t.value).arg(value);
        const double w = metrics.horizontalAdvance(label) + 12;
        QRectF badge(x + 4, laneRect(1).top(), w, laneRect(1).height());
        if (badge.right() > width())
            badge.moveRight(x - 4);
        painter.setPen(Qt::NoPen);
        painter.setBrush(accent);
        painter.drawRoundedRect(badge, 3, 3);
        painter.setPen(pal.color(QPalette::HighlightedText));
        painter.drawText(badge, Qt::AlignCenter, label);
    }
}

} // namespace ms

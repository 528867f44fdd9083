#include "MotionBeltTimelinePainter.h"

#include <QPainter>
#include <QPainterPath>
#include <QPalette>

#include <algorithm>
#include <cmath>

namespace ms {

namespace {

const QColor kPlayhead(226, 60, 48);
const QColor kSelection(52, 120, 246);
const QColor kSpan(240, 170, 30);
const QColor kCard(250, 250, 247);

} // namespace

MotionBeltTimelinePainter::MotionBeltTimelinePainter(QPainter &painter, const QPalette &palette,
                                                     const MotionBeltLayout &layout)
    : m_painter(painter), m_palette(palette), m_layout(layout), m_belt(layout.belt())
{
}

void MotionBeltTimelinePainter::paint(int playhead, int selectionFirst, int selectionLast,
                                      bool timeInFrames, const Thumbnail &thumbnail)
{
    const QRect ruler = m_layout.rulerRect(), strip = m_layout.stripRect();
    m_painter.save();
    drawStrip(strip, playhead, thumbnail);
    m_painter.restore();
    m_painter.save();
    drawRuler(ruler, timeInFrames);
    m_painter.restore();
    if (m_belt.frameCount == 0)
        return;
    if (selectionFirst >= 0)
        drawSelection(ruler, strip, selectionFirst, selectionLast);
    drawPlayhead(ruler, strip, playhead);
}

int MotionBeltTimelinePainter::tickStep(double minPixels, bool timeInFrames) const
{
    std::vector<int> steps;
    if (!timeInFrames) {
        const double fps = m_belt.fps > 0 ? m_belt.fps : 30;
        steps = {1, 2, 5};
        for (const double seconds : {0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0})
            steps.push_back(std::max(1, int(std::lround(fps * seconds))));
    } else {
        steps = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000};
    }
    std::sort(steps.begin(), steps.end());
    for (const int step : steps)
        if (step * m_layout.pixelsPerFrame() >= minPixels)
            return step;
    return steps.back();
}

QString MotionBeltTimelinePainter::timeLabel(int frame, bool timeInFrames) const
{
    if (timeInFrames)
        return QString::number(frame);
    const int fps = std::max(1, int(std::lround(m_belt.fps > 0 ? m_belt.fps : 30)));
    const int seconds = frame / fps, rest = frame % fps;
    if (rest == 0)
        return tr("%1s").arg(seconds);
    return tr("%1s %2f").arg(seconds).arg(rest);
}

void MotionBeltTimelinePainter::drawRuler(const QRect &ruler, bool timeInFrames)
{
    m_painter.fillRect(ruler, m_palette.color(QPalette::Window).darker(104));
    QColor tick = m_palette.color(QPalette::WindowText);
    tick.setAlphaF(0.55);
    QColor minorTick = tick;
    minorTick.setAlphaF(0.25);
    if (m_belt.frameCount == 0)
        return;
    // The matched span and the selection show in the ruler too, as zones.
    const int last = m_belt.frameCount - 1;
    if (m_belt.spanStart >= 0 && m_belt.spanEnd >= m_belt.spanStart) {
        QColor zone = kSpan;
        zone.setAlphaF(0.35);
        m_painter.fillRect(
            QRectF(QPointF(m_layout.xForFrame(m_belt.spanStart), ruler.bottom() - 4.0),
                   QPointF(m_layout.xForFrame(m_belt.spanEnd), ruler.bottom() + 1.0)),
            zone);
    }
    const double pixelsPerFrame = m_layout.pixelsPerFrame();
    const int major = tickStep(70, timeInFrames);
    int minor = 0;
    for (const int divisor : {10, 5, 6, 4, 3, 2})
        if (major % divisor == 0 && major / divisor * pixelsPerFrame >= 7) {
            minor = major / divisor;
            break;
        }
    const int firstVisible = std::max(0, int(std::floor(m_layout.frameAtX(0))));
    const int lastVisible = std::min(last, int(std::ceil(m_layout.frameAtX(ruler.width()))));
    QFont font = m_painter.font();
    font.setPointSizeF(std::max(6.5, font.pointSizeF() * 0.8));
    m_painter.setFont(font);
    if (minor > 0) {
        m_painter.setPen(QPen(minorTick, 1));
        for (int f = firstVisible - firstVisible % minor; f <= lastVisible; f += minor) {
            const double x = std::round(m_layout.xForFrame(f)) + 0.5;
            m_painter.drawLine(QPointF(x, ruler.bottom() - 4), QPointF(x, ruler.bottom()));
        }
    }
    for (int f = firstVisible - firstVisible % major; f <= lastVisible; f += major) {
        const double x = std::round(m_layout.xForFrame(f)) + 0.5;
        m_painter.setPen(QPen(tick, 1));
        m_painter.drawLine(QPointF(x, ruler.bottom() - 9), QPointF(x, ruler.bottom()));
        m_painter.drawText(QRectF(x + 3, ruler.top(), 80, ruler.height() - 8),
                           Qt::AlignLeft | Qt::AlignVCenter, timeLabel(f, timeInFrames));
    }
    m_painter.setPen(QPen(m_palette.color(QPalette::Mid), 1));
    m_painter.drawLine(QPointF(ruler.left(), ruler.bottom() + 0.5),
                       QPointF(ruler.right() + 1, ruler.bottom() + 0.5));
}

void MotionBeltTimelinePainter::drawStrip(const QRect &strip, int playhead,
                                          const Thumbnail &thumbnail)
{
    const QColor background = m_palette.color(QPalette::Base).darker(108);
    m_painter.fillRect(strip, background);
    if (m_belt.frameCount == 0) {
        m_painter.setPen(m_palette.color(QPalette::PlaceholderText));
        m_painter.drawText(strip, Qt::AlignCenter | Qt::TextWordWrap,
                           tr("Choose a matching clip or open a motion to see its Motion Belt"));
        return;
    }
    const double pixelsPerFrame = m_layout.pixelsPerFrame(), margin = m_layout.margin();
    const double firstX = m_layout.xForFrame(0), lastX = m_layout.xForFrame(m_belt.frameCount - 1);
    const double clipLeft = firstX - 0.5 * pixelsPerFrame;
    const double clipRight = lastX + 0.5 * pixelsPerFrame;
    // The clip's body reaches past its first and last frames by half a thumbnail.
    const QRectF clip(QPointF(firstX - margin + 2, strip.top() + 2.0),
                      QPointF(lastX + margin - 2, strip.bottom() - 1.0));
    m_painter.fillRect(clip, background.lighter(104));
    const QRectF lane(QPointF(clipLeft, strip.bottom() - MotionBeltLayout::kLaneHeight - 1.0),
                      QPointF(clipRight, strip.bottom() - 1.0));
    m_painter.fillRect(lane, background.darker(106));

    // The part of the clip the search matched: a tint over the strip and a band in the lane.
    if (m_belt.spanStart >= 0 && m_belt.spanEnd >= m_belt.spanStart) {
        const double left = m_layout.xForFrame(m_belt.spanStart);
        const double right = m_layout.xForFrame(m_belt.spanEnd);
        QColor tint = kSpan;
        tint.setAlphaF(0.16);
        m_painter.fillRect(QRectF(QPointF(left, clip.top()), QPointF(right, lane.top())), tint);
        m_painter.fillRect(QRectF(QPointF(left, lane.top() + 3), QPointF(right, lane.bottom() - 3)),
                           kSpan);
        m_painter.setPen(QPen(kSpan.darker(115), 1.5));
        m_painter.drawLine(QPointF(left, clip.top()), QPointF(left, lane.bottom()));
        m_painter.drawLine(QPointF(right, clip.top()), QPointF(right, lane.bottom()));
    }

    // Key pose marks: every key pose, shown or not.
    m_painter.setPen(Qt::NoPen);
    for (const int frame : m_belt.frames) {
        const double x = m_layout.xForFrame(frame);
        if (x < strip.left() - 6 || x > strip.right() + 6)
            continue;
        QPainterPath diamond;
        const double cy = lane.center().y(), r = 3.5;
        diamond.moveTo(x, cy - r);
        diamond.lineTo(x + r, cy);
        diamond.lineTo(x, cy + r);
        diamond.lineTo(x - r, cy);
        diamond.closeSubpath();
        m_painter.fillPath(diamond, m_palette.color(QPalette::WindowText).lighter(160));
    }

    // The thumbnails: cached images, or a placeholder while the worker renders them.
    // The pose the playhead is in: the last thumbnail shown at or before it.
    int current = -1;
    for (const int k : m_layout.shownKeyPoses())
        if (m_belt.frames[size_t(k)] <= playhead)
            current = k;
    QFont font = m_painter.font();
    font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.75));
    m_painter.setFont(font);
    for (const int k : m_layout.shownKeyPoses()) {
        const QRect rect = m_layout.thumbnailRect(k);
        if (rect.isEmpty())
            continue;
        const QRectF card = QRectF(rect).adjusted(0.5, 0.5, -0.5, -0.5);
        const QImage *image = thumbnail(k);
        m_painter.setBrush(image ? kCard : kCard.darker(103));
        // The pose the playhead is in has a red frame, a matched pose an amber one.
        const int frame = m_belt.frames[size_t(k)];
        const bool matched = frame >= m_belt.spanStart && frame <= m_belt.spanEnd;
        if (k == current)
            m_painter.setPen(QPen(kPlayhead, 1.5));
        else if (matched)
            m_painter.setPen(QPen(kSpan, 2));
        else
            m_painter.setPen(QPen(image ? QColor(0, 0, 0, 60) : QColor(0, 0, 0, 30), 1,
                                  image ? Qt::SolidLine : Qt::DashLine));
        m_painter.drawRoundedRect(card, 3, 3);
        if (image)
            m_painter.drawImage(rect.topLeft(), *image);
        m_painter.setPen(QColor(0, 0, 0, 110));
        m_painter.drawText(card.adjusted(3, 1, -3, -1), Qt::AlignLeft | Qt::AlignBottom,
                           QString::number(frame));
        // A tick from the card down to its frame in the lane.
        const double x = m_layout.xForFrame(frame);
        m_painter.setPen(QPen(QColor(0, 0, 0, 45), 1));
        m_painter.drawLine(QPointF(x, card.bottom() + 1), QPointF(x, lane.top() + 1));
    }
    m_painter.setBrush(Qt::NoBrush);
}

// The selection, over ruler and strip.
void MotionBeltTimelinePainter::drawSelection(const QRect &ruler, const QRect &strip, int first,
                                              int last)
{
    const double left = m_layout.xForFrame(first) - 0.5 * m_layout.pixelsPerFrame();
    const double right = m_layout.xForFrame(last) + 0.5 * m_layout.pixelsPerFrame();
    QColor fill = kSelection;
    fill.setAlphaF(0.22);
    m_painter.fillRect(QRectF(QPointF(left, strip.top()), QPointF(right, strip.bottom() + 1.0)),
                       fill);
    fill.setAlphaF(0.55);
    m_painter.fillRect(QRectF(QPointF(left, ruler.top()), QPointF(right, ruler.top() + 4.0)), fill);
    m_painter.setPen(QPen(kSelection, 1.5));
    m_painter.drawLine(QPointF(left, ruler.top()), QPointF(left, strip.bottom()));
    m_painter.drawLine(QPointF(right, ruler.top()), QPointF(right, strip.bottom()));
}

// The playhead: a line through ruler and strip, a handle with the frame number on the ruler.
void MotionBeltTimelinePainter::drawPlayhead(const QRect &ruler, const QRect &strip, int frame)
{
    const double x = std::round(m_layout.xForFrame(frame)) + 0.5;
    m_painter.setPen(QPen(kPlayhead, 1.5));
    m_painter.drawLine(QPointF(x, ruler.top() + 2), QPointF(x, strip.bottom()));
    const QString label = QString::number(frame);
    const QFontMetrics metrics(m_painter.font());
    const double w = metrics.horizontalAdvance(label) + 10;
    const QRectF badge(x - w / 2, ruler.top() + 2, w, ruler.height() - 9);
    QPainterPath handle;
    handle.addRoundedRect(badge, 3, 3);
    handle.moveTo(x - 4, badge.bottom() - 0.5);
    handle.lineTo(x, badge.bottom() + 5);
    handle.lineTo(x + 4, badge.bottom() - 0.5);
    handle.closeSubpath();
    m_painter.setPen(Qt::NoPen);
    m_painter.fillPath(handle.simplified(), kPlayhead);
    m_painter.setPen(Qt::white);
    m_painter.drawText(badge, Qt::AlignCenter, label);
}

} // namespace ms

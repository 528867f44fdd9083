#include "KeyframeTimeline.h"

#include "TrailPainter.h"

#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace ms {

namespace {

constexpr double kCardWidth = 46, kCardHeight = 40, kRulerHeight = 16, kMargin = 28;
constexpr double kSnap = 0.05; // seconds: times snap to this unless Shift is held

} // namespace

KeyframeTimeline::KeyframeTimeline(QWidget *parent) : QWidget(parent)
{
    setMouseTracking(false);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    retranslateUi();
}

void KeyframeTimeline::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        update(); // the ruler's seconds are painted in the language's number format
    }
    QWidget::changeEvent(event);
}

void KeyframeTimeline::retranslateUi()
{
    setToolTip(tr("The keyframes on the sketch's timeline: click one to draw it, drag it "
                  "sideways to change when it happens (Shift: without snapping)"));
}

QSize KeyframeTimeline::sizeHint() const
{
    return {400, int(kRulerHeight + kCardHeight + 10)};
}

QSize KeyframeTimeline::minimumSizeHint() const
{
    return {160, int(kRulerHeight + kCardHeight + 10)};
}

void KeyframeTimeline::setKeyframes(const std::vector<SketchKeyframe> &keyframes,
                                    const std::vector<char> &segmentStarts, int current)
{
    m_keyframes = keyframes;
    m_segmentStarts = segmentStarts;
    m_segmentStarts.resize(m_keyframes.size(), 0);
    m_current = current;
    if (m_dragged < 0)
        fitScale();
    update();
}

void KeyframeTimeline::fitScale()
{
    // The whole sketch, and half a second more to drag into, fits the width. The scale stays
    // put during a drag so that the card follows the cursor.
    double last = 0;
    for (const SketchKeyframe &k : m_keyframes)
        last = std::max(last, k.time);
    const double span = std::max(1.0, last + 0.5);
    m_origin = kMargin;
    m_pixelsPerSecond = std::max(20.0, (width() - 2 * kMargin) / span);
}

void KeyframeTimeline::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    if (m_dragged < 0)
        fitScale();
}

double KeyframeTimeline::xForTime(double t) const
{
    return m_origin + t * m_pixelsPerSecond;
}

double KeyframeTimeline::timeForX(double x) const
{
    return (x - m_origin) / m_pixelsPerSecond;
}

double KeyframeTimeline::timeOf(int k) const
{
    return k == m_dragged && m_moving ? m_dragTime : m_keyframes[size_t(k)].time;
}

// Cards sit at their times where there is room; keyframes closer than a card's width are
// pushed apart (in time order, within the widget where they fit), and a leader line joins a
// pushed card to its time on the ruler. A card being dragged stays under the cursor.
std::vector<double> KeyframeTimeline::cardCenters() const
{
    const int n = int(m_keyframes.size());
    std::vector<double> x(m_keyframes.size());
    std::vector<int> order;
    for (int k = 0; k < n; ++k) {
        x[size_t(k)] = xForTime(timeOf(k));
        if (!(k == m_dragged && m_moving))
            order.push_back(k);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return x[size_t(a)] < x[size_t(b)]; });
    constexpr double step = kCardWidth + 2;
    for (size_t i = 1; i < order.size(); ++i)
        x[size_t(order[i])] = std::max(x[size_t(order[i])], x[size_t(order[i - 1])] + step);
    const double right = width() - 2 - kCardWidth / 2;
    // Back from the right edge, but never past the left: more cards than fit overlap there.
    for (size_t i = order.size(); i-- > 0;) {
        const double limit = i + 1 < order.size() ? x[size_t(order[i + 1])] - step : right;
        x[size_t(order[i])] = std::max(std::min(x[size_t(order[i])], limit), kCardWidth / 2 + 2);
    }
    return x;
}

QRectF KeyframeTimeline::cardRect(int k) const
{
    const double center = cardCenters()[size_t(k)];
    return {center - kCardWidth / 2, kRulerHeight + 4, kCardWidth, kCardHeight};
}

int KeyframeTimeline::cardAt(const QPointF &p) const
{
    // The current card first: it is drawn on top where cards overlap.
    if (m_current >= 0 && m_current < int(m_keyframes.size()) && cardRect(m_current).contains(p))
        return m_current;
    for (int k = int(m_keyframes.size()) - 1; k >= 0; --k)
        if (cardRect(k).contains(p))
            return k;
    return -1;
}

double KeyframeTimeline::draggedTime(double x, Qt::KeyboardModifiers modifiers) const
{
    double t = m_pressTime + (x - m_pressX) / m_pixelsPerSecond;
    if (!(modifiers & Qt::ShiftModifier))
        t = std::round(t / kSnap) * kSnap;
    return std::max(0.0, t);
}

void KeyframeTimeline::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    const int k = cardAt(event->position());
    if (k < 0)
        return;
    m_dragged = k;
    m_moving = false;
    m_pressX = event->position().x();
    m_pressTime = m_dragTime = m_keyframes[size_t(k)].time;
    if (k != m_current) {
        m_current = k;
        emit currentChanged(k);
    }
    update();
}

void KeyframeTimeline::mouseMoveEvent(QMouseEvent *event)
{
    if (m_dragged < 0)
        return;
    if (!m_moving && std::abs(event->position().x() - m_pressX) < 3)
        return;
    m_moving = true;
    const double t = draggedTime(event->position().x(), event->modifiers());
    if (t != m_dragTime) {
        m_dragTime = t;
        emit timeDragged(m_dragged, t);
    }
    update();
}

void KeyframeTimeline::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_dragged < 0 || event->button() != Qt::LeftButton)
        return;
    const int k = m_dragged;
    const bool moved = m_moving;
    const double t = moved ? draggedTime(event->position().x(), event->modifiers()) : 0;
    m_dragged = -1;
    m_moving = false;
    if (moved && t != m_keyframes[size_t(k)].time)
        emit timeChosen(k, t); // the owner sets the times back with setKeyframes
    fitScale();
    update();
}

void KeyframeTimeline::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QPalette &pal = palette();
    painter.fillRect(rect(), pal.base());
    // The ruler: a tick every tenth of a second, labelled every second (or every half when
    // there is room).
    painter.fillRect(QRectF(0, 0, width(), kRulerHeight), pal.alternateBase());
    const double labelStep = m_pixelsPerSecond > 120 ? 0.5 : 1.0;
    painter.setPen(pal.color(QPalette::Mid));
    for (int tenth = 0; xForTime(tenth / 10.0) < width(); ++tenth) {
        const double x = xForTime(tenth / 10.0);
        const bool labeled = tenth % int(labelStep * 10) == 0;
        painter.drawLine(QPointF(x, kRulerHeight - (labeled ? 7 : 3)), QPointF(x, kRulerHeight));
        if (labeled) {
            painter.setPen(pal.color(QPalette::Text));
            painter.drawText(QPointF(x + 2, kRulerHeight - 5),
                             tr("%1 s").arg(locale().toString(tenth / 10.0, 'g', 3)));
            painter.setPen(pal.color(QPalette::Mid));
        }
    }
    // Segment starts: a bar between the segments, before the keyframe that starts one.
    for (int k = 1; k < int(m_keyframes.size()); ++k)
        if (m_segmentStarts[size_t(k)]) {
            const double x = cardRect(k).left() - 3;
            painter.setPen(QPen(pal.color(QPalette::Highlight), 3));
            painter.drawLine(QPointF(x, kRulerHeight), QPointF(x, height()));
        }
    std::vector<int> order(m_keyframes.size());
    for (size_t k = 0; k < order.size(); ++k)
        order[k] = int(k);
    std::stable_partition(order.begin(), order.end(), [&](int k) { return k != m_current; });
    const std::vector<double> centers = cardCenters();
    for (int k : order) {
        const QRectF card(centers[size_t(k)] - kCardWidth / 2, kRulerHeight + 4, kCardWidth,
                          kCardHeight);
        const bool current = k == m_current;
        // A card pushed aside by its neighbours points at its time.
        if (const double at = xForTime(timeOf(k)); std::abs(card.center().x() - at) > 1) {
            painter.setPen(QPen(pal.color(QPalette::Mid), 1));
            painter.drawLine(QPointF(at, kRulerHeight), QPointF(card.center().x(), card.top()));
        }
        painter.setPen(QPen(current ? pal.color(QPalette::Highlight) : pal.color(QPalette::Mid),
                            current ? 2 : 1));
        painter.setBrush(QColor(255, 255, 255));
        painter.drawRoundedRect(card, 4, 4);
        // The drawing, scaled into the card.
        QRectF ink;
        const auto include = [&ink](const Eigen::Vector2d &p) {
            ink = ink.isNull() ? QRectF(p.x(), p.y(), 1e-3, 1e-3)
                               : ink.united(QRectF(p.x(), p.y(), 1e-3, 1e-3));
        };
        for (const Stroke &s : m_keyframes[size_t(k)].strokes)
            for (const StrokePoint &p : s.points)
                include(p.position);
        for (const Trail &t : m_keyframes[size_t(k)].trails)
            for (const Eigen::Vector2d &p : t.points)
                include(p);
        if (!ink.isNull()) {
            const QRectF inner = card.adjusted(4, 4, -4, -12);
            const double scale = std::min(inner.width() / std::max(1.0, ink.width()),
                                          inner.height() / std::max(1.0, ink.height()));
            painter.save();
            painter.translate(inner.center());
            painter.scale(scale, scale);
            painter.translate(-ink.center());
            painter.setPen(QPen(QColor(40, 40, 40), 1.2 / scale));
            painter.setBrush(Qt::NoBrush);
            for (const Stroke &s : m_keyframes[size_t(k)].strokes) {
                QPainterPath path;
                for (size_t i = 0; i < s.points.size(); ++i)
                    i == 0 ? path.moveTo(s.points[i].position.x(), s.points[i].position.y())
                           : path.lineTo(s.points[i].position.x(), s.points[i].position.y());
                painter.drawPath(path);
            }
            TrailPainter::paint(painter, m_keyframes[size_t(k)].trails, 1.2 / scale);
            painter.restore();
        }
        // Cards are paper whatever the theme: their number in the ink's colour.
        painter.setPen(current ? pal.color(QPalette::Highlight) : QColor(60, 60, 60));
        painter.drawText(card.adjusted(0, 0, 0, -1), Qt::AlignHCenter | Qt::AlignBottom,
                         QString::number(k + 1));
    }
}

} // namespace ms

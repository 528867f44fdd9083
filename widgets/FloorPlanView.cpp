#include "FloorPlanView.h"

#include "StoryboardCommands.h"
#include "compose/RouteBend.h"
#include "project/Storyboard.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace ms {

using Eigen::Vector2d;

namespace {

// A drawn route keeps a point every this many metres, and a drag shorter than this is a click.
constexpr double kStepMetres = 0.1;
constexpr double kShortestRouteMetres = 0.3;
// A click this close to the route (or a pin) is on it.
constexpr double kReachPixels = 10;
// The plan shows at least this many metres across when it frames the route.
constexpr double kLeastSpanMetres = 10;
// Zooming stays between a room's detail and a city block.
constexpr double kLeastScale = 1, kGreatestScale = 2000; // pixels per metre

const QColor kRoute(214, 120, 40);
const QColor kWalked(59, 125, 216);
const QColor kPin(190, 60, 60);

} // namespace

FloorPlanView::FloorPlanView(QWidget *parent) : QWidget(parent)
{
    setMinimumSize(160, 160);
    setFocusPolicy(Qt::ClickFocus);
    retranslate();
}

void FloorPlanView::retranslate()
{
    setToolTip(tr("Drag to draw the route the character walks; click the route to pin the "
                  "current keyframe there, drag a pin to move it. The wheel zooms, the middle "
                  "button pans, Home frames the route"));
}

void FloorPlanView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        update(); // what is painted is translated as it is painted
    }
    QWidget::changeEvent(event);
}

void FloorPlanView::setStoryboard(Storyboard *storyboard)
{
    if (m_storyboard)
        disconnect(m_storyboard, nullptr, this, nullptr);
    m_storyboard = storyboard;
    if (storyboard) {
        auto refresh = [this] {
            fit();
            update();
        };
        connect(storyboard, &Storyboard::routeChanged, this, refresh);
        // Another document: framed afresh, whatever the last one's view was.
        connect(storyboard, &Storyboard::wasReset, this, [this] {
            fit(true);
            update();
        });
        connect(storyboard, &Storyboard::layoutChanged, this, refresh);
    }
    fit();
    update();
}

void FloorPlanView::setCurrentKeyframe(int index)
{
    m_current = index;
    update();
}

void FloorPlanView::setWalkedPath(std::vector<Vector2d> path)
{
    m_walked = std::move(path);
    // Framed again only when it leaves the view: a trim of the composition keeps the plan still.
    const QRectF shown = QRectF(rect()).adjusted(8, 8, -8, -8);
    if (std::any_of(m_walked.begin(), m_walked.end(),
                    [&](const Vector2d &p) { return !shown.contains(toScreen(p)); }))
        fit();
    update();
}

QPointF FloorPlanView::toScreen(const Vector2d &floor) const
{
    const Vector2d d = (floor - m_centre) * m_scale;
    return {width() / 2.0 + d.x(), height() / 2.0 + d.y()};
}

Vector2d FloorPlanView::toFloor(const QPointF &screen) const
{
    return m_centre + Vector2d(screen.x() - width() / 2.0, screen.y() - height() / 2.0) / m_scale;
}

void FloorPlanView::fit(bool force)
{
    if (force)
        m_viewedByUser = false;
    if (m_pressed || m_draggedPin >= 0 || m_viewedByUser)
        return;
    Vector2d low = Vector2d::Zero(), high = Vector2d::Zero();
    auto take = [&](const std::vector<Vector2d> &points) {
        for (const Vector2d &p : points) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
    };
    if (m_storyboard)
        take(m_storyboard->sketch().path.points);
    take(m_walked);
    const Vector2d span = (high - low).cwiseMax(Vector2d(kLeastSpanMetres, kLeastSpanMetres));
    m_centre = (low + high) / 2;
    const double margin = 24;
    m_scale = std::max(
        1.0, std::min((width() - 2 * margin) / span.x(), (height() - 2 * margin) / span.y()));
}

int FloorPlanView::pinAt(const QPointF &at) const
{
    if (!m_storyboard)
        return -1;
    const FloorPath &path = m_storyboard->sketch().path;
    const double length = RouteBend::lengthOf(path.points);
    if (path.points.size() < 2 || length <= 1e-9)
        return -1;
    // The current keyframe's pin first: it is drawn on top of the others.
    int best = -1;
    double closest = kReachPixels;
    for (const auto &[key, along] : m_storyboard->pinsByKey()) {
        const double d =
            QLineF(at, toScreen(RouteBend::pointAt(path.points, along * length))).length();
        const bool current = m_storyboard->indexOf(key) == m_current;
        if (d < closest || (current && d <= kReachPixels)) {
            closest = current ? 0 : d;
            best = key;
        }
    }
    return best;
}

void FloorPlanView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return QWidget::wheelEvent(event);
    // About the cursor: the floor point under it stays under it.
    const QPointF at = event->position();
    const Vector2d under = toFloor(at);
    m_scale = std::clamp(m_scale * std::pow(1.2, steps), kLeastScale, kGreatestScale);
    m_centre = under - Vector2d(at.x() - width() / 2.0, at.y() - height() / 2.0) / m_scale;
    m_viewedByUser = true;
    event->accept();
    update();
}

void FloorPlanView::resizeEvent(QResizeEvent *event)
{
    fit();
    QWidget::resizeEvent(event);
}

void FloorPlanView::paintGrid(QPainter &painter) const
{
    const Vector2d a = toFloor({0, 0}), b = toFloor(QPointF(width(), height()));
    const QColor minor = palette().color(QPalette::Mid), major = palette().color(QPalette::Dark);
    for (int axis = 0; axis < 2; ++axis)
        for (double m = std::floor(a[axis]); m <= b[axis]; m += 1) {
            const bool five = std::lround(m) % 5 == 0;
            painter.setPen(QPen(five ? major : minor, m == 0 ? 2 : 1));
            const QPointF from = axis == 0 ? toScreen({m, a.y()}) : toScreen({a.x(), m});
            const QPointF to = axis == 0 ? toScreen({m, b.y()}) : toScreen({b.x(), m});
            painter.drawLine(from, to);
        }
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(toScreen({0, 0}) + QPointF(4, 16), tr("origin")); // ("start" goes above)
    painter.drawText(QRectF(rect()).adjusted(6, 4, -6, -4), Qt::AlignRight | Qt::AlignBottom,
                     tr("x \u2192   z \u2193   grid 1 m"));
}

void FloorPlanView::paintPins(QPainter &painter) const
{
    const FloorPath &path = m_storyboard->sketch().path;
    const double length = RouteBend::lengthOf(path.points);
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    for (const FloorPath::Pin &pin : path.pins) {
        const bool dragged =
            m_draggedPin >= 0 && m_storyboard->indexOf(m_draggedPin) == pin.keyframe;
        const QPointF at =
            toScreen(RouteBend::pointAt(path.points, (dragged ? m_draggedAt : pin.at) * length));
        const bool current = pin.keyframe == m_current;
        painter.setPen(QPen(Qt::white, 2));
        painter.setBrush(current ? kPin : kPin.lighter(140));
        painter.drawEllipse(at, 9, 9);
        painter.drawText(QRectF(at - QPointF(9, 9), QSizeF(18, 18)), Qt::AlignCenter,
                         QString::number(pin.keyframe + 1));
    }
}

void FloorPlanView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().color(QPalette::Base));
    paintGrid(painter);
    auto polyline = [&](const std::vector<Vector2d> &points, const QPen &pen) {
        QPainterPath line;
        for (size_t i = 0; i < points.size(); ++i)
            i == 0 ? line.moveTo(toScreen(points[i])) : line.lineTo(toScreen(points[i]));
        painter.setPen(pen);
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(line);
    };
    // (A press that has not yet moved as far as a drag may still be a click on the route.)
    const bool drawing = m_pressed && RouteBend::lengthOf(m_drawing) * m_scale > 2 * kReachPixels;
    const std::vector<Vector2d> route =
        drawing ? m_drawing
                : (m_storyboard ? m_storyboard->sketch().path.points : std::vector<Vector2d>());
    polyline(m_walked, QPen(kWalked, 1.5));
    polyline(route, QPen(kRoute, 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    if (!route.empty()) {
        // Where the character starts.
        painter.setPen(QPen(Qt::white, 2));
        painter.setBrush(kRoute);
        painter.drawEllipse(toScreen(route.front()), 6, 6);
        painter.setPen(palette().color(QPalette::WindowText));
        painter.drawText(toScreen(route.front()) + QPointF(9, -6), tr("start"));
    }
    if (m_storyboard && !drawing)
        paintPins(painter);
    if (route.empty()) {
        painter.setPen(palette().color(QPalette::PlaceholderText));
        painter.drawText(QRectF(rect()).adjusted(12, 12, -12, -12),
                         Qt::AlignCenter | Qt::TextWordWrap,
                         tr("Drag to draw the route the character walks, from where it starts. "
                            "Then click the route to pin the current keyframe there."));
    }
}

void FloorPlanView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton) {
        m_panning = true;
        m_panFrom = event->position();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton || !m_storyboard)
        return QWidget::mousePressEvent(event);
    if (const int key = pinAt(event->position()); key >= 0) {
        m_draggedPin = key;
        m_draggedAt = m_storyboard->pinOf(key).value_or(0);
        m_pinMoved = false;
        return;
    }
    m_pressed = true;
    m_drawing = {toFloor(event->position())};
    update();
}

void FloorPlanView::mouseMoveEvent(QMouseEvent *event)
{
    if (m_panning) {
        const QPointF d = event->position() - m_panFrom;
        m_panFrom = event->position();
        m_centre -= Vector2d(d.x(), d.y()) / m_scale;
        m_viewedByUser = true;
        update();
        return;
    }
    if (m_draggedPin >= 0) {
        const FloorPath &path = m_storyboard->sketch().path;
        const double length = RouteBend::lengthOf(path.points);
        const double at = RouteBend::closestAlong(path.points, toFloor(event->position())) / length;
        m_pinMoved = m_pinMoved || std::abs(at - m_draggedAt) * length * m_scale > 2;
        m_draggedAt = at;
        update();
        return;
    }
    if (!m_pressed)
        return QWidget::mouseMoveEvent(event);
    const Vector2d at = toFloor(event->position());
    if ((at - m_drawing.back()).norm() >= kStepMetres)
        m_drawing.push_back(at);
    update();
}

void FloorPlanView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panning && event->button() == Qt::MiddleButton) {
        m_panning = false;
        unsetCursor();
        return;
    }
    if (m_draggedPin >= 0 && event->button() == Qt::LeftButton) {
        const int key = std::exchange(m_draggedPin, -1);
        if (m_pinMoved)
            StoryboardCommand::apply(m_stack, new PinCommand(m_storyboard, key, m_draggedAt));
        else
            click(event->position()); // a click on a pin: as on the route there
        update();
        return;
    }
    if (!m_pressed || event->button() != Qt::LeftButton)
        return QWidget::mouseReleaseEvent(event);
    m_pressed = false;
    std::vector<Vector2d> drawn = std::move(m_drawing);
    m_drawing.clear();
    const Vector2d last = toFloor(event->position());
    if ((last - drawn.back()).norm() > 1e-6)
        drawn.push_back(last);
    const double length = RouteBend::lengthOf(drawn);
    if (length >= kShortestRouteMetres && length * m_scale > 2 * kReachPixels)
        StoryboardCommand::apply(m_stack, new RouteCommand(m_storyboard, std::move(drawn)));
    else
        click(event->position());
    fit();
    update();
}

void FloorPlanView::click(const QPointF &at)
{
    const FloorPath &path = m_storyboard->sketch().path;
    if (path.points.size() < 2 || m_current < 0 || m_current >= m_storyboard->size())
        return;
    const int key = m_storyboard->keyAt(m_current);
    const double length = RouteBend::lengthOf(path.points);
    if (length <= 1e-9)
        return; // (a route of one place, as a file may give: nowhere along it to pin)
    // On the current keyframe's own pin: unpinned.
    if (const std::optional<double> pinned = m_storyboard->pinOf(key);
        pinned &&
        QLineF(at, toScreen(RouteBend::pointAt(path.points, *pinned * length))).length() <=
            kReachPixels) {
        StoryboardCommand::apply(m_stack, new PinCommand(m_storyboard, key, std::nullopt));
        return;
    }
    const double along = RouteBend::closestAlong(path.points, toFloor(at));
    if (QLineF(at, toScreen(RouteBend::pointAt(path.points, along))).length() > kReachPixels)
        return;
    StoryboardCommand::apply(m_stack, new PinCommand(m_storyboard, key, along / length));
}

void FloorPlanView::cancelDrawing()
{
    m_pressed = false;
    m_draggedPin = -1;
    m_drawing.clear();
    fit();
    update();
}

void FloorPlanView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && (m_pressed || m_draggedPin >= 0))
        return cancelDrawing();
    if (event->key() == Qt::Key_Home) {
        fit(true);
        update();
        return;
    }
    QWidget::keyPressEvent(event);
}

void FloorPlanView::focusOutEvent(QFocusEvent *event)
{
    if (m_pressed || m_draggedPin >= 0)
        cancelDrawing();
    QWidget::focusOutEvent(event);
}

void FloorPlanView::contextMenuEvent(QContextMenuEvent *event)
{
    if (m_pressed || m_draggedPin >= 0)
        cancelDrawing();
    if (!m_storyboard || m_storyboard->sketch().path.empty())
        return;
    QMenu menu(this);
    connect(menu.addAction(tr("Frame the route")), &QAction::triggered, this, [this] {
        fit(true);
        update();
    });
    const bool current = m_current >= 0 && m_current < m_storyboard->size();
    const int key = current ? m_storyboard->keyAt(m_current) : -1;
    if (current && m_storyboard->pinOf(key))
        connect(menu.addAction(tr("Unpin keyframe %1").arg(m_current + 1)), &QAction::triggered,
                this, [this, key] {
                    StoryboardCommand::apply(m_stack,
                                             new PinCommand(m_storyboard, key, std::nullopt));
                });
    connect(menu.addAction(tr("Clear the route")), &QAction::triggered, this,
            [this] { StoryboardCommand::apply(m_stack, new RouteCommand(m_storyboard, {})); });
    menu.exec(event->globalPos());
}

} // namespace ms

#include "SketchCanvas.h"

#include "SidePalette.h"
#include "SketchCommands.h"
#include "sketch/Ink.h"

#include <QAction>
#include <QActionGroup>
#include <QEvent>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QTabletEvent>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace ms {

namespace {
using J = StickJoint;

constexpr double kStrokeWidth = 3.0;      // scene pixels, for a pen without pressure
constexpr double kMinPointDistance = 1.5; // scene pixels: closer points add only noise
constexpr double kSheetMargin = 8;        // scene pixels of desk around the sheet
constexpr double kEraseRadius = 8;        // viewport pixels: the eraser's reach
constexpr double kGrabRadius = 10;        // viewport pixels: how near a dot a drag must start
constexpr double kDotRadius = 4.5;        // viewport pixels

// Ink on white paper. Left-limb strokes and left joints share the blue of SkeletonView's
// left side (darker, to read on white); right is red, the centre line green.
const QColor kBodyInk(60, 60, 64);
const QColor kLeftInk = SidePalette::left(Ground::Paper);
const QColor kFaintBodyInk(200, 200, 206);
const QColor kFaintLeftInk(175, 200, 240);

// The joints a drawing shows: shoulders and hips coincide with the Neck and the Pelvis.
constexpr J kDots[] = {J::Head,       J::Neck,      J::Pelvis,     J::LeftElbow,
                       J::RightElbow, J::LeftWrist, J::RightWrist, J::LeftKnee,
                       J::RightKnee,  J::LeftAnkle, J::RightAnkle};
constexpr std::pair<J, J> kLimbs[] = {{J::Head, J::Neck},
                                      {J::Neck, J::Pelvis},
                                      {J::LeftShoulder, J::LeftElbow},
                                      {J::LeftElbow, J::LeftWrist},
                                      {J::RightShoulder, J::RightElbow},
                                      {J::RightElbow, J::RightWrist},
                                      {J::LeftHip, J::LeftKnee},
                                      {J::LeftKnee, J::LeftAnkle},
                                      {J::RightHip, J::RightKnee},
                                      {J::RightKnee, J::RightAnkle}};

// 1 left, -1 right, 0 centre; from LeftShoulder on, left and right alternate.
int sideOf(int joint)
{
    if (joint < toIndex(J::LeftShoulder))
        return 0;
    return (joint - toIndex(J::LeftShoulder)) % 2 == 0 ? 1 : -1;
}

QColor sideColour(int joint)
{
    const int side = sideOf(joint);
    return side == 0 ? SidePalette::centreMarker() : SidePalette::of(side, Ground::Paper);
}

// Labels name the body part only: the dot's colour tells the side.
QString partName(int joint)
{
    static const char *const names[kStickJointCount] = {
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "head"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "neck"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "pelvis"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "shoulder"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "shoulder"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "elbow"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "elbow"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "wrist"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "wrist"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "hip"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "hip"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "knee"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "knee"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "ankle"),
        QT_TRANSLATE_NOOP("ms::SketchCanvas", "ankle")};
    return SketchCanvas::tr(names[joint]);
}

QString jointName(int joint)
{
    const int side = sideOf(joint);
    return side == 0  ? partName(joint)
           : side > 0 ? SketchCanvas::tr("left %1").arg(partName(joint))
                      : SketchCanvas::tr("right %1").arg(partName(joint));
}

// joints with one moved. The shoulders travel with the Neck and the hips with the Pelvis: a
// sketch has no shoulder or hip width.
SketchJoints moved(SketchJoints joints, int joint, QPointF to)
{
    const Eigen::Vector2d delta = Eigen::Vector2d(to.x(), to.y()) - joints[joint];
    joints[joint] += delta;
    if (joint == toIndex(J::Neck))
        for (J j : {J::LeftShoulder, J::RightShoulder})
            joints[toIndex(j)] += delta;
    if (joint == toIndex(J::Pelvis))
        for (J j : {J::LeftHip, J::RightHip})
            joints[toIndex(j)] += delta;
    return joints;
}

QPointF toQt(const Eigen::Vector2d &p)
{
    return {p.x(), p.y()};
}

double widthAt(double pressure)
{
    return pressure < 0 ? kStrokeWidth : kStrokeWidth * (0.35 + 1.3 * pressure);
}

// A tablet's pressure, or -1 for a device without it (a mouse reports 1 while pressed).
double pressureOf(const QSinglePointEvent &event)
{
    const QInputDevice *device = event.device();
    if (!device || !device->capabilities().testFlag(QInputDevice::Capability::Pressure))
        return -1;
    return std::clamp(event.points().constFirst().pressure(), 0.0, 1.0);
}

} // namespace

// Paints strokes as the pen drew them: the width follows the pressure when there is one.
class StrokesItem : public QGraphicsItem
{
public:
    StrokesItem(bool faint, double z) : m_faint(faint) { setZValue(z); }

    void setStrokes(std::vector<Stroke> strokes)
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

    QRectF boundingRect() const override { return m_bounds; }

    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override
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
                const double p = 0.5 * (std::max(0.0, points[i - 1].pressure) +
                                        std::max(0.0, points[i].pressure));
                painter->setPen(QPen(ink, widthAt(p), Qt::SolidLine, Qt::RoundCap));
                painter->drawLine(toQt(points[i - 1].position), toQt(points[i].position));
            }
        }
    }

private:
    std::vector<Stroke> m_strokes;
    QRectF m_bounds;
    bool m_faint;
};

SketchCanvas::SketchCanvas(QWidget *parent)
    : QGraphicsView(parent), m_recognition(SketchRecogniser::recognise({}))
{
    auto *scene = new QGraphicsScene(this);
    scene->setSceneRect(
        canvasRect().adjusted(-kSheetMargin, -kSheetMargin, kSheetMargin, kSheetMargin));
    m_onionItem = new StrokesItem(true, 0);
    m_strokesItem = new StrokesItem(false, 1);
    m_liveItem = new StrokesItem(false, 2);
    for (QGraphicsItem *item : {m_onionItem, m_strokesItem, m_liveItem})
        scene->addItem(item);
    setScene(scene);
    setRenderHint(QPainter::Antialiasing);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setContextMenuPolicy(Qt::PreventContextMenu); // the right button erases
    setFocusPolicy(Qt::StrongFocus);
    viewport()->setCursor(Qt::CrossCursor);

    // The actions' texts are set by retranslateUi(), again on a change of language.
    auto makeAction = [this](Qt::Key key) {
        auto *action = new QAction(this);
        action->setShortcut(key);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(action);
        return action;
    };
    m_drawAction = makeAction(Qt::Key_B);
    m_eraseAction = makeAction(Qt::Key_E);
    m_jointsAction = makeAction(Qt::Key_J);
    auto *tools = new QActionGroup(this);
    for (auto [action, tool] :
         {std::pair{m_drawAction, Tool::Draw}, std::pair{m_eraseAction, Tool::Erase},
          std::pair{m_jointsAction, Tool::Joints}}) {
        action->setCheckable(true);
        tools->addAction(action);
        connect(action, &QAction::triggered, this, [this, t = tool] { setTool(t); });
    }
    m_drawAction->setChecked(true);
    m_leftPenAction = makeAction(Qt::Key_L);
    m_leftPenAction->setCheckable(true);
    connect(m_leftPenAction, &QAction::toggled, this, &SketchCanvas::setLeftPen);
    m_clearAction = new QAction(this);
    connect(m_clearAction, &QAction::triggered, this, &SketchCanvas::clear);
    m_resetJointsAction = new QAction(this);
    connect(m_resetJointsAction, &QAction::triggered, this, &SketchCanvas::resetJoints);
    retranslateUi();
    refresh();
}

void SketchCanvas::retranslateUi()
{
    m_drawAction->setText(tr("Draw"));
    m_drawAction->setToolTip(tr("Draw strokes"));
    m_eraseAction->setText(tr("Erase"));
    m_eraseAction->setToolTip(tr("Erase the stroke under the cursor (also: right button)"));
    m_jointsAction->setText(tr("Adjust joints"));
    m_jointsAction->setToolTip(tr("Drag a recognised joint into place"));
    m_leftPenAction->setText(tr("Left-limb pen"));
    m_leftPenAction->setToolTip(
        tr("Draw the figure's left arm and leg with this pen, so that left and right are known"));
    m_clearAction->setText(tr("Clear drawing"));
    m_resetJointsAction->setText(tr("Reset joints"));
    m_resetJointsAction->setToolTip(
        tr("Forget the joints placed by hand and read the drawing again"));
}

void SketchCanvas::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        refresh(); // the status text and the labels drawn over the figure
    }
    QGraphicsView::changeEvent(event);
}

SketchCanvas::~SketchCanvas() = default;

void SketchCanvas::setKeyframe(const SketchKeyframe &keyframe)
{
    m_gesture = Gesture::None; // a half-drawn stroke belonged to the old keyframe
    m_live = {};
    m_liveItem->setStrokes({});
    m_keyframe = keyframe;
    refresh();
}

void SketchCanvas::setOnionSkin(const SketchKeyframe *previous)
{
    m_onionItem->setStrokes(previous ? previous->strokes : std::vector<Stroke>());
}

std::optional<SketchJoints> SketchCanvas::shownJoints() const
{
    if (m_keyframe.joints)
        return m_keyframe.joints;
    if (m_recognition)
        return m_recognition->joints;
    return std::nullopt;
}

QString SketchCanvas::statusText() const
{
    if (m_keyframe.joints)
        return tr("Joints placed by hand: reset joints to read the drawing again");
    if (!m_keyframe.strokes.empty() && !m_recognition)
        return tr("Not read as a stick figure: %1").arg(m_recognition.error());
    return {};
}

QString SketchCanvas::guessText() const
{
    if (m_keyframe.joints || !m_recognition)
        return {};
    return m_recognition->guesses.join(u'\n');
}

void SketchCanvas::setTool(Tool tool)
{
    if (tool == m_tool)
        return;
    m_tool = tool;
    (tool == Tool::Draw    ? m_drawAction
     : tool == Tool::Erase ? m_eraseAction
                           : m_jointsAction)
        ->setChecked(true);
    viewport()->setCursor(tool == Tool::Draw    ? Qt::CrossCursor
                          : tool == Tool::Erase ? Qt::PointingHandCursor
                                                : Qt::OpenHandCursor);
    viewport()->update(); // labels show with the joints tool
    emit toolChanged(tool);
}

void SketchCanvas::setLeftPen(bool left)
{
    if (left == m_leftPen)
        return;
    m_leftPen = left;
    m_leftPenAction->setChecked(left);
    emit leftPenChanged(left);
}

void SketchCanvas::clear()
{
    if (!m_keyframe.strokes.empty() || m_keyframe.joints)
        push(new ClearSketchCommand(this, m_keyframe));
}

void SketchCanvas::resetJoints()
{
    if (m_keyframe.joints)
        push(new SetJointsCommand(this, tr("Reset joints"), m_keyframe.joints, std::nullopt));
}

void SketchCanvas::replaceDrawing(const SketchKeyframe &drawing, const QString &undoText)
{
    push(new ReplaceDrawingCommand(this, undoText, m_keyframe, drawing));
}

void SketchCanvas::edit(const std::function<void(SketchKeyframe &)> &change)
{
    change(m_keyframe);
    refresh();
    emit keyframeChanged();
}

void SketchCanvas::push(QUndoCommand *command)
{
    if (m_undoStack) {
        m_undoStack->push(command); // runs redo()
        return;
    }
    std::unique_ptr<QUndoCommand> owned(command);
    owned->redo();
}

void SketchCanvas::refresh()
{
    // About 0.2 ms for a figure: cheap enough to read the drawing after every edit.
    m_recognition = SketchRecogniser::recognise(m_keyframe.strokes);
    m_strokesItem->setStrokes(m_keyframe.strokes);
    m_clearAction->setEnabled(!m_keyframe.strokes.empty() || m_keyframe.joints);
    m_resetJointsAction->setEnabled(m_keyframe.joints.has_value());
    viewport()->update();
}

bool SketchCanvas::viewportEvent(QEvent *event)
{
    // Tablet events carry the pressure; accepting them stops Qt from making mouse events.
    switch (event->type()) {
    case QEvent::TabletPress: {
        const auto *tablet = static_cast<QTabletEvent *>(event);
        press(*tablet, tablet->pointerType() == QPointingDevice::PointerType::Eraser ||
                           tablet->button() == Qt::RightButton);
        break;
    }
    case QEvent::TabletMove:
        move(*static_cast<QTabletEvent *>(event));
        break;
    case QEvent::TabletRelease:
        release(*static_cast<QTabletEvent *>(event));
        break;
    default:
        return QGraphicsView::viewportEvent(event);
    }
    event->accept();
    return true;
}

void SketchCanvas::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton || event->button() == Qt::RightButton)
        press(*event, event->button() == Qt::RightButton);
    event->accept();
}

void SketchCanvas::mouseDoubleClickEvent(QMouseEvent *event)
{
    // A quick second stroke arrives as a double click instead of a press.
    mousePressEvent(event);
}

void SketchCanvas::mouseMoveEvent(QMouseEvent *event)
{
    move(*event);
    event->accept();
}

void SketchCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    release(*event);
    event->accept();
}

void SketchCanvas::press(const QSinglePointEvent &event, bool erase)
{
    if (m_gesture != Gesture::None)
        return; // a second button during a gesture
    m_gestureButton = event.button();
    if (erase || m_tool == Tool::Erase) {
        m_gesture = Gesture::Erase;
        eraseAt(toScene(event.position()));
    } else if (m_tool == Tool::Joints) {
        m_dragJoint = jointAt(event.position());
        if (m_dragJoint >= 0) {
            m_gesture = Gesture::DragJoint;
            m_dragPos = toScene(event.position());
            viewport()->setCursor(Qt::ClosedHandCursor);
        }
    } else {
        m_gesture = Gesture::Draw;
        m_live = Stroke{{}, m_leftPen ? Pen::Left : Pen::Body};
        m_liveStart = event.timestamp();
        addPoint(event);
    }
}

void SketchCanvas::move(const QSinglePointEvent &event)
{
    switch (m_gesture) {
    case Gesture::Draw:
        addPoint(event);
        break;
    case Gesture::Erase:
        eraseAt(toScene(event.position()));
        break;
    case Gesture::DragJoint:
        m_dragPos = toScene(event.position());
        viewport()->update();
        break;
    case Gesture::None:
        break;
    }
}

void SketchCanvas::release(const QSinglePointEvent &event)
{
    if (m_gesture == Gesture::None || event.button() != m_gestureButton)
        return;
    const Gesture gesture = std::exchange(m_gesture, Gesture::None);
    if (gesture == Gesture::Draw) {
        if (pressureOf(event) < 0) // a pen's release reports zero pressure: keep its last move
            addPoint(event);
        Stroke stroke = std::exchange(m_live, {});
        m_liveItem->setStrokes({});
        if (stroke.points.size() >= 2) // a tap is not a stroke
            push(new AddStrokeCommand(this, std::move(stroke)));
    } else if (gesture == Gesture::DragJoint) {
        viewport()->setCursor(Qt::OpenHandCursor);
        const std::optional<SketchJoints> shown = shownJoints();
        const int joint = std::exchange(m_dragJoint, -1);
        if (shown && (toQt((*shown)[joint]) - m_dragPos).manhattanLength() > 0.5)
            push(new SetJointsCommand(this, tr("Move %1").arg(jointName(joint)), m_keyframe.joints,
                                      moved(*shown, joint, m_dragPos)));
        viewport()->update();
    }
}

void SketchCanvas::addPoint(const QSinglePointEvent &event)
{
    const QPointF p = toScene(event.position());
    StrokePoint point;
    point.position = {p.x(), p.y()};
    if (!m_live.points.empty() &&
        (point.position - m_live.points.back().position).norm() < kMinPointDistance)
        return;
    // Event timestamps, not a clock: they say when the device moved, however late we are.
    const double time =
        event.timestamp() > m_liveStart ? double(event.timestamp() - m_liveStart) : 0;
    point.time = m_live.points.empty() ? 0 : std::max(time, m_live.points.back().time);
    point.pressure = pressureOf(event);
    m_live.points.push_back(point);
    m_liveItem->setStrokes({m_live});
}

void SketchCanvas::eraseAt(QPointF scenePos)
{
    const Eigen::Vector2d p(scenePos.x(), scenePos.y());
    double best = kEraseRadius / std::max(1e-6, transform().m11());
    int hit = -1;
    for (int s = 0; s < int(m_keyframe.strokes.size()); ++s) {
        const auto &points = m_keyframe.strokes[size_t(s)].points;
        for (size_t i = 0; i < points.size(); ++i) {
            const double d = std::sqrt(ink::squaredDistanceToSegment(
                p, points[i].position, points[std::min(i + 1, points.size() - 1)].position));
            if (d <= best) // later strokes lie on top: they win ties
                best = d, hit = s;
        }
    }
    if (hit >= 0)
        push(new EraseStrokeCommand(this, hit, m_keyframe.strokes[size_t(hit)]));
}

int SketchCanvas::jointAt(QPointF viewportPos) const
{
    const std::optional<SketchJoints> joints = shownJoints();
    if (!joints)
        return -1;
    int hit = -1;
    double best = kGrabRadius;
    for (J joint : kDots) {
        const QPointF d = toViewport((*joints)[toIndex(joint)]) - viewportPos;
        const double distance = std::hypot(d.x(), d.y());
        if (distance < best)
            best = distance, hit = toIndex(joint);
    }
    return hit;
}

QPointF SketchCanvas::toScene(QPointF viewportPos) const
{
    // mapToScene() would round to whole viewport pixels.
    const QPointF p = viewportTransform().inverted().map(viewportPos);
    const QRectF sheet = canvasRect();
    return {std::clamp(p.x(), sheet.left(), sheet.right()),
            std::clamp(p.y(), sheet.top(), sheet.bottom())};
}

QPointF SketchCanvas::toViewport(const Eigen::Vector2d &scenePos) const
{
    return viewportTransform().map(toQt(scenePos));
}

void SketchCanvas::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    fitInView(scene()->sceneRect(), Qt::KeepAspectRatio);
}

void SketchCanvas::drawBackground(QPainter *painter, const QRectF &rect)
{
    painter->fillRect(rect, palette().color(QPalette::Window).darker(115));
    painter->fillRect(canvasRect(), Qt::white);
    painter->setPen(QPen(QColor(180, 180, 186), 0));
    painter->drawRect(canvasRect());
}

void SketchCanvas::drawForeground(QPainter *painter, const QRectF &)
{
    // The overlay is feedback, not drawing: it is painted in viewport pixels so that dots and
    // text keep their size however large the canvas is shown.
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing);
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    painter->setFont(small);

    std::optional<SketchJoints> joints = shownJoints();
    if (joints && m_gesture == Gesture::DragJoint)
        joints = moved(*joints, m_dragJoint, m_dragPos);
    if (joints) {
        for (const auto &[a, b] : kLimbs) {
            painter->setPen(QPen(sideColour(toIndex(b)), 1.5));
            painter->drawLine(toViewport((*joints)[toIndex(a)]), toViewport((*joints)[toIndex(b)]));
        }
        for (J joint : kDots) {
            const QPointF at = toViewport((*joints)[toIndex(joint)]);
            painter->setPen(QPen(Qt::white, 1));
            painter->setBrush(sideColour(toIndex(joint)));
            painter->drawEllipse(at, kDotRadius, kDotRadius);
            if (m_tool == Tool::Joints) { // names help only while correcting
                painter->setPen(sideColour(toIndex(joint)).darker(130));
                painter->drawText(at + QPointF(kDotRadius + 2, -kDotRadius),
                                  partName(toIndex(joint)));
            }
        }
    }

    const QRectF sheet = viewportTransform().mapRect(canvasRect()).adjusted(8, 6, -8, -6);
    if (m_keyframe.strokes.empty() && statusText().isEmpty()) {
        painter->setPen(QColor(150, 150, 156));
        painter->drawText(sheet, Qt::AlignTop | Qt::AlignHCenter | Qt::TextWordWrap,
                          tr("Draw a stick figure: head, body, arms and legs"));
    }
    painter->setPen(m_keyframe.joints ? QColor(70, 90, 140) : QColor(190, 40, 30));
    painter->drawText(sheet, Qt::AlignTop | Qt::AlignHCenter | Qt::TextWordWrap, statusText());
    painter->setPen(QColor(120, 120, 126));
    painter->drawText(sheet, Qt::AlignBottom | Qt::AlignLeft | Qt::TextWordWrap, guessText());
    painter->restore();
}

} // namespace ms

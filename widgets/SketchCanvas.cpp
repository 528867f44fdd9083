#include "SketchCanvas.h"

#include "StickFigureOverlay.h"
#include "StoryboardCommands.h"
#include "StrokesItem.h"
#include "TrailsItem.h"
#include "project/Storyboard.h"
#include "sketch/Ink.h"

#include <QAction>
#include <QActionGroup>
#include <QEvent>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QTabletEvent>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace ms {

namespace {

constexpr double kMinPointDistance = 1.5; // scene pixels: closer points add only noise
constexpr double kSheetMargin = 8;        // scene pixels of desk around the sheet
constexpr double kEraseRadius = 8;        // viewport pixels: the eraser's reach
// How far from a hand, a foot or the pelvis a trail may start, in figure heights (at least
// kTrailReachPixels): a quick stroke seldom starts exactly on the joint.
constexpr double kTrailReach = 0.15;
constexpr double kTrailReachPixels = 20;

QPointF toQt(const Eigen::Vector2d &p)
{
    return {p.x(), p.y()};
}

// A stroke drawn with the trail tool, as a trail (its joint still to be found).
Trail trailOf(const Stroke &stroke)
{
    Trail trail;
    for (const StrokePoint &p : stroke.points)
        trail.points.push_back(p.position);
    return trail;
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

SketchCanvas::SketchCanvas(QWidget *parent)
    : QGraphicsView(parent), m_ownStoryboard(new Storyboard(this)),
      m_recognition(SketchRecognizer::recognize({}))
{
    auto *scene = new QGraphicsScene(this);
    scene->setSceneRect(
        canvasRect().adjusted(-kSheetMargin, -kSheetMargin, kSheetMargin, kSheetMargin));
    m_onionItem = new StrokesItem(true, 0);
    m_strokesItem = new StrokesItem(false, 1);
    m_liveItem = new StrokesItem(false, 2);
    m_trailsItem = new TrailsItem(3);
    m_liveTrailItem = new TrailsItem(4);
    for (QGraphicsItem *item :
         {static_cast<QGraphicsItem *>(m_onionItem), static_cast<QGraphicsItem *>(m_strokesItem),
          static_cast<QGraphicsItem *>(m_liveItem), static_cast<QGraphicsItem *>(m_trailsItem),
          static_cast<QGraphicsItem *>(m_liveTrailItem)})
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
    m_trailAction = makeAction(Qt::Key_T);
    auto *tools = new QActionGroup(this);
    for (auto [action, tool] :
         {std::pair{m_drawAction, Tool::Draw}, std::pair{m_eraseAction, Tool::Erase},
          std::pair{m_jointsAction, Tool::Joints}, std::pair{m_trailAction, Tool::Trail}}) {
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
    m_anyLimbsMenu = new QMenu(this);
    for (QAction **action : {&m_anyLeftArm, &m_anyRightArm, &m_anyLegs}) {
        *action = m_anyLimbsMenu->addAction(QString());
        (*action)->setCheckable(true);
        connect(*action, &QAction::triggered, this, &SketchCanvas::setAnyLimbs);
    }
    retranslateUi();
    setStoryboard(nullptr);
}

void SketchCanvas::retranslateUi()
{
    m_drawAction->setText(tr("Draw"));
    m_drawAction->setToolTip(tr("Draw strokes"));
    m_eraseAction->setText(tr("Erase"));
    m_eraseAction->setToolTip(tr("Erase the stroke under the cursor (also: right button)"));
    m_jointsAction->setText(tr("Adjust joints"));
    m_jointsAction->setToolTip(tr("Drag a recognised joint into place"));
    m_trailAction->setText(tr("Trail"));
    m_trailAction->setToolTip(
        tr("Draw how a hand, a foot or the pelvis moves: start the stroke on that joint and draw "
           "the way it goes (a walk's route, a hand's sweep)"));
    m_leftPenAction->setText(tr("Left-limb pen"));
    m_leftPenAction->setToolTip(
        tr("Draw the figure's left arm and leg with this pen, so that left and right are known"));
    m_clearAction->setText(tr("Clear drawing"));
    m_resetJointsAction->setText(tr("Reset joints"));
    m_anyLimbsMenu->setTitle(tr("Any limb"));
    m_anyLimbsMenu->setToolTip(
        tr("Limbs the search leaves out, drawn or not: whatever they do matches"));
    m_anyLeftArm->setText(tr("Left arm (blue)"));
    m_anyRightArm->setText(tr("Right arm (red)"));
    m_anyLegs->setText(tr("Legs"));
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

void SketchCanvas::setStoryboard(Storyboard *storyboard)
{
    if (m_storyboard)
        disconnect(m_storyboard, nullptr, this, nullptr);
    m_storyboard = storyboard ? storyboard : m_ownStoryboard;
    connect(m_storyboard, &Storyboard::drawingChanged, this, [this](int index) {
        if (m_storyboard->keyAt(index) != m_key)
            return;
        refresh();
        emit keyframeChanged();
    });
    // Whoever shows the storyboard picks the keyframe after a reset; until then, the first.
    connect(m_storyboard, &Storyboard::wasReset, this,
            [this] { showKeyframe(m_storyboard->keyAt(0)); });
    showKeyframe(m_storyboard->keyAt(0));
}

Storyboard *SketchCanvas::storyboard() const
{
    return m_storyboard;
}

void SketchCanvas::showKeyframe(int key)
{
    dropGesture(); // a half-drawn stroke belonged to the keyframe shown before
    m_trailRefusal.clear();
    m_key = key;
    refresh();
}

void SketchCanvas::dropGesture()
{
    m_gesture = Gesture::None;
    m_live = {};
    m_liveItem->setStrokes({});
    m_liveTrailItem->setTrails({});
    m_dragJoint = -1;
}

const SketchKeyframe &SketchCanvas::keyframe() const
{
    static const SketchKeyframe none;
    const int index = m_storyboard ? m_storyboard->indexOf(m_key) : -1;
    return index < 0 ? none : m_storyboard->keyframe(index);
}

void SketchCanvas::setOnionSkin(const SketchKeyframe *previous)
{
    m_onionItem->setStrokes(previous ? previous->strokes : std::vector<Stroke>());
}

std::optional<SketchJoints> SketchCanvas::shownJoints() const
{
    if (keyframe().joints)
        return keyframe().joints;
    if (m_recognition)
        return m_recognition->joints;
    return std::nullopt;
}

QString SketchCanvas::statusText() const
{
    if (!m_trailRefusal.isEmpty())
        return m_trailRefusal;
    if (keyframe().joints)
        return tr("Joints placed by hand: reset joints to read the drawing again");
    if (!keyframe().strokes.empty() && !m_recognition)
        return tr("Not read as a stick figure: %1").arg(m_recognition.error());
    if (!keyframe().strokes.empty() && m_recognition->partial())
        return tr("Partial figure: %1").arg(m_recognition->partialDescription());
    return {};
}

QString SketchCanvas::guessText() const
{
    if (keyframe().joints || !m_recognition)
        return {};
    return m_recognition->guesses.join(u'\n');
}

void SketchCanvas::setTool(Tool tool)
{
    if (tool == m_tool)
        return;
    m_tool = tool;
    (tool == Tool::Draw     ? m_drawAction
     : tool == Tool::Erase  ? m_eraseAction
     : tool == Tool::Joints ? m_jointsAction
                            : m_trailAction)
        ->setChecked(true);
    viewport()->setCursor(tool == Tool::Joints  ? Qt::OpenHandCursor
                          : tool == Tool::Erase ? Qt::PointingHandCursor
                                                : Qt::CrossCursor);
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
    if (!keyframe().strokes.empty() || keyframe().joints || !keyframe().trails.empty())
        push(new SetDrawingCommand(m_storyboard, m_key,
                                   [] { return StoryboardCommand::tr("Clear drawing"); }, {}));
}

void SketchCanvas::resetJoints()
{
    if (keyframe().joints)
        push(new SetJointsCommand(
            m_storyboard, m_key, [] { return tr("Reset joints"); }, std::nullopt));
}

void SketchCanvas::setAnyLimbs()
{
    AnyLimbs limbs;
    limbs.leftArm = m_anyLeftArm->isChecked();
    limbs.rightArm = m_anyRightArm->isChecked();
    limbs.legs = m_anyLegs->isChecked();
    if (limbs != keyframe().anyLimbs)
        push(new SetAnyLimbsCommand(
            m_storyboard, m_key, [] { return tr("Mark limbs as any"); }, limbs));
}

void SketchCanvas::replaceDrawing(const SketchKeyframe &drawing, TranslatedCommand::Text undoText)
{
    push(new SetDrawingCommand(m_storyboard, m_key, std::move(undoText), drawing));
}

void SketchCanvas::push(QUndoCommand *command)
{
    StoryboardCommand::apply(m_undoStack, command);
}

void SketchCanvas::refresh()
{
    // About 0.2 ms for a figure: cheap enough to read the drawing after every edit.
    const SketchKeyframe &shown = keyframe();
    m_trailRefusal.clear(); // an edit, its undo or another keyframe: said of another drawing
    m_recognition = SketchRecognizer::recognize(shown.strokes);
    if (m_recognition)
        m_recognition->leaveOut(shown.anyLimbs);
    for (auto [action, on] : {std::pair{m_anyLeftArm, shown.anyLimbs.leftArm},
                              std::pair{m_anyRightArm, shown.anyLimbs.rightArm},
                              std::pair{m_anyLegs, shown.anyLimbs.legs}})
        action->setChecked(on); // triggered, not toggled, makes the edit: no loop
    m_strokesItem->setStrokes(shown.strokes);
    m_trailsItem->setTrails(shown.trails);
    m_clearAction->setEnabled(!shown.strokes.empty() || shown.joints || !shown.trails.empty());
    m_resetJointsAction->setEnabled(shown.joints.has_value());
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
    if (!m_trailRefusal.isEmpty()) {
        m_trailRefusal.clear();
        viewport()->update();
    }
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
        m_liveIsTrail = m_tool == Tool::Trail;
        m_live = Stroke{{}, m_leftPen && !m_liveIsTrail ? Pen::Left : Pen::Body};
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
        m_liveTrailItem->setTrails({});
        if (stroke.points.size() < 2) // a tap is not a stroke
            return;
        if (m_liveIsTrail)
            addTrail(stroke);
        else
            push(new AddStrokeCommand(m_storyboard, m_key, std::move(stroke)));
    } else if (gesture == Gesture::DragJoint) {
        viewport()->setCursor(Qt::OpenHandCursor);
        const std::optional<SketchJoints> shown = shownJoints();
        const int joint = std::exchange(m_dragJoint, -1);
        if (shown && (toQt((*shown)[joint]) - m_dragPos).manhattanLength() > 0.5) {
            // The limbs a partial figure does not draw stay out of the search once its joints
            // are placed by hand: they become "any".
            std::optional<AnyLimbs> any;
            if (!keyframe().joints && m_recognition && m_recognition->partial()) {
                const auto gone = [&](StickJoint j) {
                    return m_recognition->missing[size_t(toIndex(j))];
                };
                any = keyframe().anyLimbs;
                any->leftArm = any->leftArm || gone(StickJoint::LeftWrist);
                any->rightArm = any->rightArm || gone(StickJoint::RightWrist);
                any->legs = any->legs || gone(StickJoint::LeftAnkle);
            }
            push(new SetJointsCommand(
                m_storyboard, m_key,
                [joint] { return tr("Move %1").arg(StickFigureOverlay::jointName(joint)); },
                StickFigureOverlay::moved(*shown, joint, m_dragPos), any));
        }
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
    if (m_liveIsTrail) {
        m_liveTrailItem->setTrails({trailOf(m_live)});
    } else {
        m_liveItem->setStrokes({m_live});
    }
}

int SketchCanvas::trailJointOf(const std::vector<Eigen::Vector2d> &points) const
{
    const std::optional<SketchJoints> joints = shownJoints();
    if (!joints || points.empty())
        return -1;
    const double height = sketchFigureHeight(*joints);
    const double reach = std::max(kTrailReachPixels, kTrailReach * height);
    const bool placed = keyframe().joints.has_value();
    const auto nearest = [&](const auto &distanceTo) {
        int best = -1;
        double closest = reach;
        for (const StickJoint joint : kTrailJoints) {
            const size_t j = size_t(toIndex(joint));
            if (!placed && m_recognition && m_recognition->missing[j])
                continue; // a limb not drawn has no hand to leave
            const double d = distanceTo((*joints)[j]);
            if (d <= closest)
                closest = d, best = toIndex(joint);
        }
        return best;
    };
    const int first =
        nearest([&](const Eigen::Vector2d &j) { return (j - points.front()).norm(); });
    if (first >= 0)
        return first;
    return nearest([&](const Eigen::Vector2d &j) {
        double d = 1e300;
        for (const Eigen::Vector2d &p : points)
            d = std::min(d, (j - p).norm());
        return d;
    });
}

void SketchCanvas::addTrail(const Stroke &stroke)
{
    Trail trail = trailOf(stroke);
    const int joint = trailJointOf(trail.points);
    if (joint < 0) {
        m_trailRefusal = shownJoints()
                             ? tr("A trail starts on a hand, a foot or the pelvis: draw it from "
                                  "one of them")
                             : tr("Draw the figure first: a trail leaves one of its hands, feet "
                                  "or its pelvis");
        viewport()->update();
        return;
    }
    trail.joint = static_cast<StickJoint>(joint);
    std::vector<Trail> trails = keyframe().trails;
    // One trail per joint: a new one replaces the old.
    std::erase_if(trails, [&](const Trail &t) { return t.joint == trail.joint; });
    trails.push_back(std::move(trail));
    push(new SetTrailsCommand(
        m_storyboard, m_key,
        [joint] { return tr("Draw trail of %1").arg(StickFigureOverlay::jointName(joint)); },
        std::move(trails)));
}

void SketchCanvas::eraseAt(QPointF scenePos)
{
    const Eigen::Vector2d p(scenePos.x(), scenePos.y());
    double best = kEraseRadius / std::max(1e-6, transform().m11());
    int hit = -1;
    const std::vector<Stroke> &strokes = keyframe().strokes;
    for (int s = 0; s < int(strokes.size()); ++s) {
        const auto &points = strokes[size_t(s)].points;
        for (size_t i = 0; i < points.size(); ++i) {
            const double d = std::sqrt(ink::squaredDistanceToSegment(
                p, points[i].position, points[std::min(i + 1, points.size() - 1)].position));
            if (d <= best) // later strokes lie on top: they win ties
                best = d, hit = s;
        }
    }
    // A trail lies on top of the strokes: it wins a tie.
    const std::vector<Trail> &trails = keyframe().trails;
    int trailHit = -1;
    for (int t = 0; t < int(trails.size()); ++t) {
        const auto &points = trails[size_t(t)].points;
        for (size_t i = 0; i + 1 < points.size(); ++i)
            if (const double d =
                    std::sqrt(ink::squaredDistanceToSegment(p, points[i], points[i + 1]));
                d <= best)
                best = d, trailHit = t;
    }
    if (trailHit >= 0) {
        std::vector<Trail> after = trails;
        const int joint = toIndex(after[size_t(trailHit)].joint);
        after.erase(after.begin() + trailHit);
        push(new SetTrailsCommand(
            m_storyboard, m_key,
            [joint] { return tr("Erase trail of %1").arg(StickFigureOverlay::jointName(joint)); },
            std::move(after)));
    } else if (hit >= 0) {
        push(new EraseStrokeCommand(m_storyboard, m_key, hit));
    }
}

int SketchCanvas::jointAt(QPointF viewportPos) const
{
    const std::optional<SketchJoints> joints = shownJoints();
    if (!joints)
        return -1;
    const int joint = StickFigureOverlay::jointAt(*joints, viewportTransform(), viewportPos);
    // A missing limb shows no dots: nothing there to drag.
    if (joint >= 0 && !keyframe().joints && m_recognition && m_recognition->missing[size_t(joint)])
        return -1;
    return joint;
}

QPointF SketchCanvas::toScene(QPointF viewportPos) const
{
    // mapToScene() would round to whole viewport pixels.
    const QPointF p = viewportTransform().inverted().map(viewportPos);
    const QRectF sheet = canvasRect();
    return {std::clamp(p.x(), sheet.left(), sheet.right()),
            std::clamp(p.y(), sheet.top(), sheet.bottom())};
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
        joints = StickFigureOverlay::moved(*joints, m_dragJoint, m_dragPos);
    if (joints)
        StickFigureOverlay::paint(*painter, *joints, viewportTransform(), m_tool == Tool::Joints,
                                  keyframe().joints || !m_recognition
                                      ? std::array<bool, kStickJointCount>{}
                                      : m_recognition->missing);

    const QRectF sheet = viewportTransform().mapRect(canvasRect()).adjusted(8, 6, -8, -6);
    if (keyframe().strokes.empty() && statusText().isEmpty()) {
        painter->setPen(QColor(150, 150, 156));
        painter->drawText(sheet, Qt::AlignTop | Qt::AlignHCenter | Qt::TextWordWrap,
                          tr("Draw a stick figure: head, body, arms and legs"));
    }
    const bool refused = (!keyframe().joints && !m_recognition) || !m_trailRefusal.isEmpty();
    painter->setPen(refused ? QColor(190, 40, 30) : QColor(70, 90, 140));
    painter->drawText(sheet, Qt::AlignTop | Qt::AlignHCenter | Qt::TextWordWrap, statusText());
    painter->setPen(QColor(120, 120, 126));
    painter->drawText(sheet, Qt::AlignBottom | Qt::AlignLeft | Qt::TextWordWrap, guessText());
    painter->restore();
}

} // namespace ms

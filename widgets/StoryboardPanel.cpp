#include "StoryboardPanel.h"

#include "KeyframeTimeline.h"
#include "SketchCanvas.h"
#include "StoryboardCommands.h"
#include "project/Storyboard.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QSignalBlocker>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace ms {

namespace {

constexpr double kDefaultSpacing = 0.5; // seconds between keyframes, as DESIGN.md's default

} // namespace

StoryboardPanel::StoryboardPanel(QWidget *parent)
    : QWidget(parent), m_strip(new KeyframeTimeline(this)), m_canvas(new SketchCanvas(this)),
      m_time(new QDoubleSpinBox(this)), m_newSegment(new QCheckBox(this)),
      m_ownStack(new QUndoStack(this)), m_stack(m_ownStack)
{
    m_ownBoard = new Storyboard(this);
    m_canvas->setUndoStack(m_stack);
    m_time->setRange(0, 3600);
    m_time->setDecimals(2);
    m_time->setSingleStep(0.1);

    // The texts of these widgets are set by retranslateUi(), again on a change of language.
    auto button = [this](QToolButton *&b, auto slot) {
        b = new QToolButton(this);
        connect(b, &QToolButton::clicked, this, slot);
        return b;
    };
    auto *bar = new QHBoxLayout;
    bar->addWidget(button(m_addButton, &StoryboardPanel::addKeyframe));
    bar->addWidget(button(m_duplicateButton, &StoryboardPanel::duplicateKeyframe));
    bar->addWidget(button(m_removeButton, &StoryboardPanel::removeKeyframe));
    bar->addStretch(1);
    m_timeLabel = new QLabel(this);
    bar->addWidget(m_timeLabel);
    bar->addWidget(m_time);
    bar->addWidget(m_newSegment);
    retranslateUi();
    // The drawing tools get their own row, so the panel stays narrow beside the viewer; a
    // toolbar, so that in a panel narrower still (or in a longer language) the tools that do
    // not fit are behind its » button rather than cut off.
    auto *tools = new QToolBar(this);
    tools->setObjectName(u"drawingTools"_qs);
    tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tools->addActions({m_canvas->drawAction(), m_canvas->eraseAction(), m_canvas->jointsAction(),
                       m_canvas->trailAction(), m_canvas->leftPenAction(),
                       m_canvas->clearAction()});
    tools->addAction(m_canvas->anyLimbsMenu()->menuAction());
    if (auto *any = qobject_cast<QToolButton *>(
            tools->widgetForAction(m_canvas->anyLimbsMenu()->menuAction())))
        any->setPopupMode(QToolButton::InstantPopup);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_strip);
    layout->addLayout(bar);
    layout->addWidget(tools);
    layout->addWidget(m_canvas, 1);

    connect(m_strip, &KeyframeTimeline::currentChanged, this, &StoryboardPanel::setCurrentKeyframe);
    connect(m_strip, &KeyframeTimeline::timeDragged, this, [this](int index, double t) {
        if (index == m_current) {
            const QSignalBlocker blocker(m_time);
            m_time->setValue(t);
        }
    });
    connect(m_strip, &KeyframeTimeline::timeChosen, this, &StoryboardPanel::retime);
    connect(m_newSegment, &QCheckBox::toggled, this, [this](bool starts) {
        if (m_current > 0 && m_board->startsSegment(m_current) != starts)
            startSegment(starts);
    });
    connect(m_time, &QDoubleSpinBox::valueChanged, this,
            [this](double t) { retime(m_current, t); });
    // Drops land on the panel whichever part is under the cursor; the canvas's scene would
    // take them and refuse.
    setAcceptDrops(true);
    m_canvas->setAcceptDrops(false);
    setStoryboard(nullptr);
}

void StoryboardPanel::dragEnterEvent(QDragEnterEvent *event)
{
    if (FrameReference::fromMimeData(event->mimeData())) {
        event->setDropAction(Qt::CopyAction);
        event->accept();
    }
}

void StoryboardPanel::dragMoveEvent(QDragMoveEvent *event)
{
    if (FrameReference::fromMimeData(event->mimeData())) {
        event->setDropAction(Qt::CopyAction);
        event->accept();
    }
}

void StoryboardPanel::dropEvent(QDropEvent *event)
{
    if (const std::optional<FrameReference> frame =
            FrameReference::fromMimeData(event->mimeData())) {
        event->setDropAction(Qt::CopyAction);
        event->accept();
        emit frameDropped(*frame);
    }
}

void StoryboardPanel::insertKeyframe(const SketchKeyframe &drawing,
                                     TranslatedCommand::Text undoText)
{
    const SketchKeyframe &current = m_board->keyframe(m_current);
    TranslatedCommand::beginMacro(m_stack, undoText);
    if (!current.strokes.empty() || current.joints || !current.trails.empty())
        addKeyframe(); // and makes it the current one
    push(new SetDrawingCommand(m_board, m_board->keyAt(m_current), undoText, drawing));
    TranslatedCommand::endMacro(m_stack);
}

void StoryboardPanel::nextKeyframe()
{
    setCurrentKeyframe(m_current + 1);
}

void StoryboardPanel::previousKeyframe()
{
    setCurrentKeyframe(m_current - 1);
}

StoryboardPanel::~StoryboardPanel() = default;

void StoryboardPanel::setUndoStack(QUndoStack *stack)
{
    // The steps on the stack before act on this panel: none may stay where nobody undoes them.
    m_stack->clear();
    m_stack = stack ? stack : m_ownStack;
    m_canvas->setUndoStack(m_stack);
}

void StoryboardPanel::setStoryboard(Storyboard *storyboard)
{
    if (m_board)
        disconnect(m_board, nullptr, this, nullptr);
    m_board = storyboard ? storyboard : m_ownBoard;
    m_canvas->setStoryboard(m_board);
    connect(m_board, &Storyboard::drawingChanged, this, [this](int index) {
        // An edit undone or redone on another keyframe brings it onto the canvas.
        setCurrentKeyframe(index);
        rebuildStrip(); // its card shows the drawing at once
    });
    connect(m_board, &Storyboard::layoutChanged, this, &StoryboardPanel::showLayout);
    connect(m_board, &Storyboard::changed, this, &StoryboardPanel::sketchChanged);
    connect(m_board, &Storyboard::wasReset, this, [this] {
        showLayout(0);
        emit sketchReplaced();
    });
    showLayout(0);
}

const Sketch &StoryboardPanel::sketch() const
{
    return m_board->sketch();
}

void StoryboardPanel::setSketch(const Sketch &sketch)
{
    // The steps on the history edit the storyboard that is going.
    m_stack->clear();
    m_board->reset(sketch);
}

void StoryboardPanel::showLayout(int focus)
{
    m_current = -1; // shown again, wherever the keyframe now sits
    setCurrentKeyframe(std::clamp(focus, 0, m_board->size() - 1));
}

void StoryboardPanel::rebuildStrip()
{
    const QSignalBlocker blocker(m_strip);
    m_strip->setKeyframes(m_board->sketch().keyframes, m_board->segmentStarts(), m_current);
}

void StoryboardPanel::push(QUndoCommand *command)
{
    StoryboardCommand::apply(m_stack, command);
}

void StoryboardPanel::retime(int index, double time)
{
    if (index >= 0 && index < m_board->size() && m_board->keyframe(index).time != time)
        push(new RetimeCommand(m_board, m_board->keyAt(index), time));
}

void StoryboardPanel::startSegment(bool starts)
{
    push(new SegmentStartCommand(m_board, m_board->keyAt(m_current), starts));
}

void StoryboardPanel::setCurrentKeyframe(int index)
{
    if (index < 0 || index >= m_board->size() || index == m_current)
        return;
    m_current = index;
    m_canvas->showKeyframe(m_board->keyAt(index));
    m_canvas->setOnionSkin(index > 0 ? &m_board->keyframe(index - 1) : nullptr);
    const QSignalBlocker blocker(m_time);
    m_time->setValue(m_board->keyframe(index).time);
    const QSignalBlocker segmentBlocker(m_newSegment);
    m_newSegment->setChecked(m_board->startsSegment(index));
    m_newSegment->setEnabled(index > 0);
    rebuildStrip();
    emit currentKeyframeChanged(index);
}

void StoryboardPanel::addKeyframe()
{
    SketchKeyframe next;
    next.time = m_board->sketch().keyframes.back().time + kDefaultSpacing;
    push(new KeyframeCommand(m_board, m_board->size(), next, [] { return tr("Add keyframe"); }));
}

void StoryboardPanel::duplicateKeyframe()
{
    SketchKeyframe copy = m_board->keyframe(m_current);
    copy.time = m_board->sketch().keyframes.back().time + kDefaultSpacing;
    push(new KeyframeCommand(m_board, m_board->size(), copy,
                             [] { return tr("Duplicate keyframe"); }));
}

void StoryboardPanel::removeKeyframe()
{
    if (m_board->size() <= 1) {
        m_canvas->clear();
        return;
    }
    push(new KeyframeCommand(m_board, m_current, [] { return tr("Remove keyframe"); }));
}

void StoryboardPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void StoryboardPanel::retranslateUi()
{
    m_time->setSuffix(tr(" s"));
    m_time->setToolTip(tr("When this keyframe happens: the spacing of keyframes is the timing "
                          "the search looks for"));
    m_addButton->setText(tr("Add"));
    m_addButton->setToolTip(tr("Add a keyframe after the last one"));
    m_duplicateButton->setText(tr("Duplicate"));
    m_duplicateButton->setToolTip(tr("Copy this keyframe's drawing to a new keyframe"));
    m_removeButton->setText(tr("Remove"));
    m_removeButton->setToolTip(tr("Remove this keyframe"));
    m_timeLabel->setText(tr("Time:"));
    m_newSegment->setText(tr("New segment"));
    m_newSegment->setToolTip(tr("Start a new segment at this keyframe: each segment is searched "
                                "on its own (walk… then punch)"));
}

} // namespace ms

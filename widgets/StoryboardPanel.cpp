#include "StoryboardPanel.h"

#include "KeyframeTimeline.h"
#include "SketchCanvas.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMimeData>
#include <QSignalBlocker>
#include <QToolButton>
#include <QUndoGroup>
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
      m_undo(new QUndoGroup(this))
{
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
    // The drawing tools get their own row, so the panel stays narrow beside the viewer.
    auto *tools = new QHBoxLayout;
    for (QAction *a : {m_canvas->drawAction(), m_canvas->eraseAction(), m_canvas->jointsAction(),
                       m_canvas->leftPenAction(), m_canvas->clearAction()}) {
        auto *b = new QToolButton(this);
        b->setDefaultAction(a);
        tools->addWidget(b);
    }
    tools->addStretch(1);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_strip);
    layout->addLayout(bar);
    layout->addLayout(tools);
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
        if (m_current <= 0 || startsSegment(m_current) == starts)
            return;
        m_segmentStarts[size_t(m_current)] = starts;
        updateSegments();
        rebuildStrip();
        emit sketchChanged();
    });
    connect(m_canvas, &SketchCanvas::keyframeChanged, this, [this] {
        storeCanvas();
        emit sketchChanged();
    });
    connect(m_time, &QDoubleSpinBox::valueChanged, this, [this](double t) {
        if (m_current < int(m_sketch.keyframes.size()) && m_sketch.keyframes[m_current].time != t)
            retime(m_current, t);
    });
    // Drops land on the panel whichever part is under the cursor; the canvas's scene would
    // take them and refuse.
    setAcceptDrops(true);
    m_canvas->setAcceptDrops(false);
    setSketch({});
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

void StoryboardPanel::insertKeyframe(const SketchKeyframe &drawing, const QString &undoText)
{
    storeCanvas();
    const SketchKeyframe &current = m_sketch.keyframes[size_t(m_current)];
    if (!current.strokes.empty() || current.joints)
        addKeyframe();
    m_canvas->replaceDrawing(drawing, undoText); // stored and announced by keyframeChanged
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

QUndoStack *StoryboardPanel::stackFor(int index)
{
    while (int(m_stacks.size()) <= index) {
        auto *stack = new QUndoStack(m_undo);
        m_stacks.push_back(stack);
    }
    return m_stacks[size_t(index)];
}

void StoryboardPanel::setSketch(const Sketch &sketch)
{
    m_sketch = sketch;
    if (m_sketch.keyframes.empty())
        m_sketch.keyframes.emplace_back();
    for (QUndoStack *stack : m_stacks)
        delete stack;
    m_stacks.clear();
    // Segments that follow each other from the first keyframe become segment starts; other
    // layouts (a file's own) are kept as they are until the user changes them.
    m_segmentStarts.assign(m_sketch.keyframes.size(), 0);
    int next = 0;
    bool contiguous = !m_sketch.segments.empty();
    for (const std::vector<int> &segment : m_sketch.segments) {
        for (int k : segment)
            contiguous = contiguous && k == next++;
        if (contiguous && !segment.empty() && segment.front() > 0)
            m_segmentStarts[size_t(segment.front())] = 1;
    }
    m_ownSegmentLayout = !m_sketch.segments.empty() && !contiguous;
    m_current = -1;
    rebuildStrip();
    setCurrentKeyframe(0);
    emit sketchReplaced();
}

bool StoryboardPanel::startsSegment(int index) const
{
    return index > 0 && index < int(m_segmentStarts.size()) && m_segmentStarts[size_t(index)];
}

void StoryboardPanel::updateSegments()
{
    m_segmentStarts.resize(m_sketch.keyframes.size(), 0);
    m_sketch.segments.clear();
    if (std::none_of(m_segmentStarts.begin(), m_segmentStarts.end(), [](char c) { return c; }))
        return;
    m_sketch.segments.emplace_back();
    for (int k = 0; k < int(m_sketch.keyframes.size()); ++k) {
        if (startsSegment(k))
            m_sketch.segments.emplace_back();
        m_sketch.segments.back().push_back(k);
    }
}

void StoryboardPanel::rebuildStrip()
{
    const QSignalBlocker blocker(m_strip);
    m_strip->setKeyframes(m_sketch.keyframes, m_segmentStarts, m_current);
}

// A keyframe's move in time, in the history of that keyframe (found by its stack, since the
// move may change its place); spin-box steps on one keyframe merge into one step.
class RetimeCommand : public QUndoCommand
{
public:
    RetimeCommand(StoryboardPanel *panel, QUndoStack *stack, double from, double to)
        : m_panel(panel), m_stack(stack), m_from(from), m_to(to)
    {
        setText(StoryboardPanel::tr("Move keyframe in time"));
    }
    void redo() override { m_panel->applyRetime(m_panel->indexOfStack(m_stack), m_to); }
    void undo() override { m_panel->applyRetime(m_panel->indexOfStack(m_stack), m_from); }
    int id() const override { return 0x7e71; }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *o = static_cast<const RetimeCommand *>(other);
        if (o->m_stack != m_stack)
            return false;
        m_to = o->m_to;
        return true;
    }

private:
    StoryboardPanel *m_panel;
    QUndoStack *m_stack;
    double m_from, m_to;
};

void StoryboardPanel::retime(int index, double time)
{
    const double from = m_sketch.keyframes[size_t(index)].time;
    if (from != time)
        stackFor(index)->push(new RetimeCommand(this, stackFor(index), from, time));
}

int StoryboardPanel::indexOfStack(const QUndoStack *stack) const
{
    const auto it = std::find(m_stacks.begin(), m_stacks.end(), stack);
    return it == m_stacks.end() ? -1 : int(it - m_stacks.begin());
}

void StoryboardPanel::applyRetime(int index, double time)
{
    if (index < 0 || index >= int(m_sketch.keyframes.size()))
        return;
    storeCanvas();
    m_sketch.keyframes[size_t(index)].time = time;
    m_segmentStarts.resize(m_sketch.keyframes.size(), 0);
    // Sorted by time, ties kept in their order; drawings, histories and segment starts move
    // with their keyframes.
    std::vector<int> order(m_sketch.keyframes.size());
    for (size_t k = 0; k < order.size(); ++k)
        order[k] = int(k);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return m_sketch.keyframes[size_t(a)].time < m_sketch.keyframes[size_t(b)].time;
    });
    std::vector<SketchKeyframe> keyframes;
    std::vector<QUndoStack *> stacks;
    std::vector<char> starts;
    std::vector<int> placeOf(order.size());
    int current = 0;
    for (int k : order) {
        placeOf[size_t(k)] = int(keyframes.size());
        keyframes.push_back(m_sketch.keyframes[size_t(k)]);
        stacks.push_back(stackFor(k));
        starts.push_back(m_segmentStarts[size_t(k)]);
        if (k == index)
            current = int(keyframes.size()) - 1;
    }
    // A segment's first keyframe moved before all others: the segment now starts with the
    // keyframe after it, rather than vanishing into the first.
    if (starts.size() > 1 && starts[0]) {
        starts[0] = 0;
        starts[1] = 1;
    }
    m_sketch.keyframes = std::move(keyframes);
    m_stacks = std::move(stacks);
    m_segmentStarts = std::move(starts);
    if (m_ownSegmentLayout) {
        // The file's own layout keeps its keyframes wherever they now sit.
        for (std::vector<int> &segment : m_sketch.segments) {
            for (int &k : segment)
                k = placeOf[size_t(k)];
            std::sort(segment.begin(), segment.end());
        }
    } else {
        updateSegments();
    }
    m_current = -1; // the canvas already holds the keyframe's drawing, stored above
    rebuildStrip();
    setCurrentKeyframe(current);
    emit sketchChanged();
}

void StoryboardPanel::storeCanvas()
{
    if (m_current >= 0 && m_current < int(m_sketch.keyframes.size())) {
        const double time = m_sketch.keyframes[m_current].time;
        m_sketch.keyframes[m_current] = m_canvas->keyframe();
        m_sketch.keyframes[m_current].time = time;
    }
}

void StoryboardPanel::setCurrentKeyframe(int index)
{
    if (index < 0 || index >= int(m_sketch.keyframes.size()) || index == m_current)
        return;
    storeCanvas();
    m_current = index;
    m_canvas->setUndoStack(stackFor(index));
    m_undo->setActiveStack(stackFor(index));
    m_canvas->setKeyframe(m_sketch.keyframes[index]);
    m_canvas->setOnionSkin(index > 0 ? &m_sketch.keyframes[index - 1] : nullptr);
    const QSignalBlocker blocker(m_time);
    m_time->setValue(m_sketch.keyframes[index].time);
    const QSignalBlocker segmentBlocker(m_newSegment);
    m_newSegment->setChecked(startsSegment(index));
    m_newSegment->setEnabled(index > 0);
    rebuildStrip();
    emit currentKeyframeChanged(index);
}

void StoryboardPanel::addKeyframe()
{
    storeCanvas();
    SketchKeyframe next;
    next.time = m_sketch.keyframes.back().time + kDefaultSpacing;
    m_sketch.keyframes.push_back(next);
    updateSegments();
    rebuildStrip();
    setCurrentKeyframe(int(m_sketch.keyframes.size()) - 1);
    emit sketchChanged();
}

void StoryboardPanel::duplicateKeyframe()
{
    storeCanvas();
    SketchKeyframe copy = m_sketch.keyframes[m_current];
    copy.time = m_sketch.keyframes.back().time + kDefaultSpacing;
    m_sketch.keyframes.push_back(copy);
    updateSegments();
    rebuildStrip();
    setCurrentKeyframe(int(m_sketch.keyframes.size()) - 1);
    emit sketchChanged();
}

void StoryboardPanel::removeKeyframe()
{
    if (m_sketch.keyframes.size() <= 1) {
        m_canvas->clear();
        return;
    }
    const int removed = m_current;
    m_sketch.keyframes.erase(m_sketch.keyframes.begin() + removed);
    delete m_stacks[size_t(removed)];
    m_stacks.erase(m_stacks.begin() + removed);
    if (removed < int(m_segmentStarts.size()))
        m_segmentStarts.erase(m_segmentStarts.begin() + removed);
    updateSegments();
    m_current = -1;
    rebuildStrip();
    setCurrentKeyframe(std::min(removed, int(m_sketch.keyframes.size()) - 1));
    emit sketchChanged();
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

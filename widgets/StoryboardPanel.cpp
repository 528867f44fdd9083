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
    m_canvas->setUndoStack(m_stack);
    m_canvas->setKeyframeShower([this](int key) { setCurrentKeyframe(indexOfKey(key)); });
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
        startSegment(starts);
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
    m_stack->beginMacro(undoText);
    if (!current.strokes.empty() || current.joints)
        addKeyframe();
    m_canvas->replaceDrawing(drawing, undoText); // stored and announced by keyframeChanged
    m_stack->endMacro();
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

void StoryboardPanel::setSketch(const Sketch &sketch)
{
    m_sketch = sketch;
    if (m_sketch.keyframes.empty())
        m_sketch.keyframes.emplace_back();
    m_stack->clear();
    m_keys.clear();
    for (size_t k = 0; k < m_sketch.keyframes.size(); ++k)
        m_keys.push_back(m_nextKey++);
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

// A keyframe's move in time (found by its key, since the move may change its place);
// spin-box steps on one keyframe merge into one step.
class RetimeCommand : public QUndoCommand
{
public:
    RetimeCommand(StoryboardPanel *panel, int key, double from, double to)
        : m_panel(panel), m_key(key), m_from(from), m_to(to)
    {
        setText(StoryboardPanel::tr("Move keyframe in time"));
    }
    void redo() override { m_panel->applyRetime(m_panel->indexOfKey(m_key), m_to); }
    void undo() override { m_panel->applyRetime(m_panel->indexOfKey(m_key), m_from); }
    int id() const override { return 0x7e71; }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *o = static_cast<const RetimeCommand *>(other);
        if (o->m_key != m_key)
            return false;
        m_to = o->m_to;
        return true;
    }

private:
    StoryboardPanel *m_panel;
    int m_key;
    double m_from, m_to;
};

// A keyframe added (or duplicated) at index, or removed from it, with its drawing, time, key and
// segment start as they were: every later step is undone before this one, so that is what the
// storyboard holds again when it is.
class KeyframeCommand : public QUndoCommand
{
public:
    KeyframeCommand(StoryboardPanel *panel, bool adds, int index, const QString &text)
        : m_panel(panel), m_adds(adds), m_index(index)
    {
        setText(text);
    }
    // What an added keyframe is; a removed one is read from the storyboard.
    void setKeyframe(SketchKeyframe keyframe, int key, bool starts)
    {
        m_keyframe = std::move(keyframe);
        m_key = key;
        m_starts = starts;
    }
    void redo() override { m_adds ? put() : take(); }
    void undo() override { m_adds ? take() : put(); }

private:
    void put() { m_panel->insertAt(m_index, m_keyframe, m_key, m_starts); }
    void take()
    {
        m_panel->storeCanvas();
        m_keyframe = m_panel->m_sketch.keyframes[size_t(m_index)];
        m_key = m_panel->m_keys[size_t(m_index)];
        m_starts = m_panel->startsSegment(m_index);
        m_panel->removeAt(m_index);
    }

    StoryboardPanel *m_panel;
    bool m_adds;
    int m_index;
    SketchKeyframe m_keyframe;
    int m_key = -1;
    bool m_starts = false;
};

// "New segment" ticked or cleared on a keyframe.
class SegmentStartCommand : public QUndoCommand
{
public:
    SegmentStartCommand(StoryboardPanel *panel, int key, bool starts)
        : m_panel(panel), m_key(key), m_starts(starts)
    {
        setText(starts ? StoryboardPanel::tr("Start a segment")
                       : StoryboardPanel::tr("Join the segment before"));
    }
    void redo() override { m_panel->applySegmentStart(m_key, m_starts); }
    void undo() override { m_panel->applySegmentStart(m_key, !m_starts); }

private:
    StoryboardPanel *m_panel;
    int m_key;
    bool m_starts;
};

void StoryboardPanel::retime(int index, double time)
{
    const double from = m_sketch.keyframes[size_t(index)].time;
    if (from != time)
        m_stack->push(new RetimeCommand(this, m_keys[size_t(index)], from, time));
}

int StoryboardPanel::indexOfKey(int key) const
{
    const auto it = std::find(m_keys.begin(), m_keys.end(), key);
    return it == m_keys.end() ? -1 : int(it - m_keys.begin());
}

void StoryboardPanel::startSegment(bool starts)
{
    m_stack->push(new SegmentStartCommand(this, m_keys[size_t(m_current)], starts));
}

void StoryboardPanel::applySegmentStart(int key, bool starts)
{
    const int index = indexOfKey(key);
    if (index <= 0)
        return;
    m_segmentStarts.resize(m_sketch.keyframes.size(), 0);
    m_segmentStarts[size_t(index)] = starts;
    updateSegments();
    rebuildStrip();
    if (index == m_current) {
        const QSignalBlocker blocker(m_newSegment);
        m_newSegment->setChecked(starts);
    }
    emit sketchChanged();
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
    std::vector<int> keys;
    std::vector<char> starts;
    std::vector<int> placeOf(order.size());
    int current = 0;
    for (int k : order) {
        placeOf[size_t(k)] = int(keyframes.size());
        keyframes.push_back(m_sketch.keyframes[size_t(k)]);
        keys.push_back(m_keys[size_t(k)]);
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
    m_keys = std::move(keys);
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
    m_canvas->setKeyframeKey(m_keys[size_t(index)]);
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
    auto *add = new KeyframeCommand(this, true, int(m_sketch.keyframes.size()), tr("Add keyframe"));
    add->setKeyframe(next, m_nextKey++, false);
    m_stack->push(add);
}

void StoryboardPanel::duplicateKeyframe()
{
    storeCanvas();
    SketchKeyframe copy = m_sketch.keyframes[size_t(m_current)];
    copy.time = m_sketch.keyframes.back().time + kDefaultSpacing;
    auto *add =
        new KeyframeCommand(this, true, int(m_sketch.keyframes.size()), tr("Duplicate keyframe"));
    add->setKeyframe(copy, m_nextKey++, false);
    m_stack->push(add);
}

void StoryboardPanel::removeKeyframe()
{
    if (m_sketch.keyframes.size() <= 1) {
        m_canvas->clear();
        return;
    }
    m_stack->push(new KeyframeCommand(this, false, m_current, tr("Remove keyframe")));
}

void StoryboardPanel::insertAt(int index, const SketchKeyframe &keyframe, int key,
                               bool startsSegment)
{
    storeCanvas();
    index = std::clamp(index, 0, int(m_sketch.keyframes.size()));
    m_sketch.keyframes.insert(m_sketch.keyframes.begin() + index, keyframe);
    m_keys.insert(m_keys.begin() + index, key);
    m_segmentStarts.resize(m_sketch.keyframes.size() - 1, 0);
    m_segmentStarts.insert(m_segmentStarts.begin() + index, startsSegment ? 1 : 0);
    updateSegments();
    m_current = -1; // stored above; the canvas shows the keyframe put in next
    rebuildStrip();
    setCurrentKeyframe(index);
    emit sketchChanged();
}

void StoryboardPanel::removeAt(int index)
{
    if (m_sketch.keyframes.size() <= 1 || index < 0 || index >= int(m_sketch.keyframes.size()))
        return;
    m_sketch.keyframes.erase(m_sketch.keyframes.begin() + index);
    m_keys.erase(m_keys.begin() + index);
    if (index < int(m_segmentStarts.size()))
        m_segmentStarts.erase(m_segmentStarts.begin() + index);
    updateSegments();
    m_current = -1; // the canvas's drawing is the removed keyframe's: not stored
    rebuildStrip();
    setCurrentKeyframe(std::min(index, int(m_sketch.keyframes.size()) - 1));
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

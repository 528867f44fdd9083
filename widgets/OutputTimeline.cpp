#include "OutputTimeline.h"

#include "GraphCommands.h"
#include "MotionBeltWidget.h"
#include "NodeItem.h"
#include "TimelineTrack.h"
#include "analysis/MotionAnalysis.h"
#include "graph/GraphEvaluator.h"

#include <QActionGroup>
#include <QContextMenuEvent>
#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <atomic>

namespace ms {

namespace {

std::atomic<int> g_outputs = 0;

// Drawn over the belt's poses, letting the mouse through to the belt: a line where each clip
// starts and a hatched tint over each blend.
class BeltMarks : public QWidget
{
public:
    BeltMarks(MotionBeltWidget *belt, const TimelineTrack *track)
        : QWidget(belt), m_belt(belt), m_track(track)
    {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
    }

protected:
    void paintEvent(QPaintEvent *) override
    {
        if (m_belt->frameCount() == 0)
            return;
        QPainter painter(this);
        const QRect strip = m_belt->stripRect();
        const double half = 0.5 * m_belt->pixelsPerFrame();
        auto x = [&](double frame) { return m_belt->xForFrame(frame) - half; };
        QColor tint = nodeKindColor(NodeKind::Blend);
        tint.setAlphaF(0.18);
        QColor hatch = tint;
        hatch.setAlphaF(0.45);
        for (const OutputBlend &b : m_track->segments().blends) {
            const QRectF r(QPointF(x(b.start), strip.top()),
                           QPointF(x(b.start + b.length), strip.bottom() + 1.0));
            painter.fillRect(r, tint);
            painter.fillRect(r, QBrush(hatch, Qt::BDiagPattern));
        }
        const QColor line = nodeKindColor(NodeKind::Clip).darker(120);
        for (const OutputSegment &s : m_track->segments().segments) {
            if (s.start <= 0)
                continue;
            const double at = std::round(x(s.start)) + 0.5;
            painter.setPen(QPen(line, 2));
            painter.drawLine(QPointF(at, m_belt->rulerRect().top()), QPointF(at, strip.bottom()));
        }
    }

private:
    MotionBeltWidget *m_belt;
    const TimelineTrack *m_track;
};

QString clipLabel(const MotionGraph &graph, const OutputSegment &segment)
{
    const GraphNode *clip = graph.node(segment.clipNode);
    const QString path = clip ? clip->stringParameter(u"path"_qs) : QString();
    return OutputTimeline::tr("%1  #%2")
        .arg(path.isEmpty() ? OutputTimeline::tr("clip") : QFileInfo(path).completeBaseName())
        .arg(segment.clipNode);
}

} // namespace

OutputTimeline::OutputTimeline(QWidget *parent)
    : QWidget(parent), m_header(new QLabel(this)), m_stopOrEvaluate(new QToolButton(this)),
      m_progress(new QTimer(this)), m_belt(new MotionBeltWidget(this))
{
    m_track = new TimelineTrack(m_belt, this);
    m_marks = new BeltMarks(m_belt, m_track);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_header->setObjectName(u"outputHeader"_qs);
    m_header->setContentsMargins(8, 3, 8, 3);
    m_header->setForegroundRole(QPalette::PlaceholderText);
    m_stopOrEvaluate->setObjectName(u"stopOrEvaluate"_qs);
    m_stopOrEvaluate->setAutoRaise(true);
    m_stopOrEvaluate->hide();
    connect(m_stopOrEvaluate, &QToolButton::clicked, this, [this] {
        if (!m_evaluator)
            return;
        if (m_evaluator->isBusy())
            m_evaluator->cancel();
        else
            m_evaluator->request();
    });
    m_progress->setInterval(200);
    connect(m_progress, &QTimer::timeout, this, [this] {
        if (m_graph && m_graph->outputNode())
            updateHeader(m_graph->lastEvaluation(*m_graph->outputNode()), true);
    });
    auto *header = new QHBoxLayout;
    header->setContentsMargins(0, 0, 4, 0);
    header->addWidget(m_header, 1);
    header->addWidget(m_stopOrEvaluate);
    layout->addLayout(header);
    layout->addWidget(m_track);
    layout->addWidget(m_belt, 1);
    m_belt->installEventFilter(this);
    m_track->installEventFilter(this);
    connect(m_belt, &MotionBeltWidget::frameRequested, this, &OutputTimeline::frameRequested);
    connect(m_track, &TimelineTrack::frameRequested, this, [this](int frame) {
        m_belt->setPlayhead(frame);
        m_track->update();
        emit frameRequested(m_belt->playhead());
    });
    connect(m_track, &TimelineTrack::trimRequested, this, &OutputTimeline::trim);
    refresh();
}

void OutputTimeline::setGraph(MotionGraph *graph)
{
    if (graph != m_graph && m_composed) {
        // The last output was another graph's: not shown while this one's is on its way.
        m_composed = nullptr;
        m_track->setSegments({}, {});
        m_belt->setBelt(MotionBelt(), u"#output-%1"_qs.arg(++g_outputs));
        emit outputChanged();
    }
    m_graph = graph;
    refresh();
}

void OutputTimeline::setUndoStack(QUndoStack *stack)
{
    if (m_stack)
        disconnect(m_stack, nullptr, this, nullptr);
    m_stack = stack;
    if (stack)
        connectGraphChanges(stack, this, [this](GraphChange) {
            if (m_evaluator)
                m_evaluator->request();
            refresh();
        });
}

void OutputTimeline::setEvaluator(GraphEvaluator *evaluator)
{
    if (m_evaluator)
        disconnect(m_evaluator, nullptr, this, nullptr);
    m_evaluator = evaluator;
    if (evaluator) {
        connect(evaluator, &GraphEvaluator::evaluated, this, &OutputTimeline::refresh);
        connect(evaluator, &GraphEvaluator::busyChanged, this, &OutputTimeline::refresh);
    }
    refresh();
}

const OutputSegments &OutputTimeline::segments() const
{
    return m_track->segments();
}

int OutputTimeline::playhead() const
{
    return m_belt->playhead();
}

double OutputTimeline::boundaryX(int frame) const
{
    return m_belt->xForFrame(frame) - 0.5 * m_belt->pixelsPerFrame() + m_belt->x();
}

void OutputTimeline::setPlayhead(int frame)
{
    m_belt->setPlayhead(frame);
    m_track->update();
}

void OutputTimeline::refresh()
{
    GraphEvaluation result;
    const std::optional<int> output = m_graph ? m_graph->outputNode() : std::nullopt;
    // The output's result stands for the graph only once evaluated again after an edit: until
    // then the belt and lanes keep the output as it was, and the header says it is coming.
    const bool outdated = output && m_graph->outdatedNodes().contains(*output);
    if (output)
        result = m_graph->lastEvaluation(*output);
    else if (m_graph)
        result.error = tr("the graph has no Output node");
    updateHeader(result, outdated);
    if (outdated) {
        m_marks->update();
        return;
    }
    std::optional<OutputSegments> segments;
    if (result.ok())
        segments = outputSegments(*m_graph);
    QStringList labels;
    if (segments)
        for (const OutputSegment &s : segments->segments)
            labels << clipLabel(*m_graph, s);
    m_track->setSegments(segments.value_or(OutputSegments{}), labels);
    if (result.result == m_composed) {
        m_marks->update();
        return;
    }
    // A new output: its key poses for the belt (the analysis finds them as it does for a
    // database clip); a motion that is no body still shows its frames.
    m_composed = result.result;
    MotionBelt belt;
    if (m_composed) {
        const Motion &motion = m_composed->motion;
        if (Result<MotionSummary> summary = analyzeMotion(motion))
            belt = MotionBelt::fromSummary(*summary);
        belt.frameCount = motion.frameCount();
        belt.fps = motion.fps();
    }
    m_belt->setBelt(belt, u"#output-%1"_qs.arg(++g_outputs));
    m_marks->update();
    emit outputChanged();
}

// Every time, not only for a new output: a language change refreshes it too.
void OutputTimeline::updateHeader(const GraphEvaluation &result, bool outdated)
{
    const bool evaluating = outdated && m_evaluator && m_evaluator->isBusy();
    if (evaluating && !m_progress->isActive())
        m_progress->start();
    else if (!evaluating)
        m_progress->stop();
    m_stopOrEvaluate->setVisible(outdated && m_evaluator);
    m_stopOrEvaluate->setText(evaluating ? tr("Stop") : tr("Evaluate"));
    m_stopOrEvaluate->setToolTip(evaluating ? tr("Stop evaluating the graph; edits start it again")
                                            : tr("Evaluate the graph again"));
    if (evaluating) {
        const int total = m_evaluator->nodesTotal();
        m_header->setText(total > 0 ? tr("Evaluating the graph\u2026 %1 of %2 nodes")
                                          .arg(m_evaluator->nodesDone())
                                          .arg(total)
                                    : tr("Evaluating the graph\u2026"));
    } else if (outdated) {
        m_header->setText(tr("Not evaluated: the output is not up to date with the graph"));
    } else if (const ComposedMotion *composed = result.result.get()) {
        const Motion &motion = composed->motion;
        m_header->setText(tr("Output: %1 frames, %2 s \u00b7 clips: %3 \u00b7 blends: %4")
                              .arg(motion.frameCount())
                              .arg(motion.frameCount() / std::max(1.0, motion.fps()), 0, 'f', 1)
                              .arg(composed->clipStarts.size())
                              .arg(composed->transitions.size()));
    } else {
        m_header->setText(m_graph ? tr("No output: %1").arg(result.error) : tr("No motion graph"));
    }
}

void OutputTimeline::trim(const TrimTarget &target, int value)
{
    const GraphNode *node = m_graph ? m_graph->node(target.node) : nullptr;
    if (!node)
        return;
    QVariant parameter = value;
    if (target.index >= 0) {
        QList<int> list = node->intListParameter(target.parameter);
        if (target.index >= list.size())
            return;
        list[target.index] = value;
        parameter = QVariant::fromValue(list);
    }
    setParameter(target.node, target.parameter, parameter);
}

void OutputTimeline::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        refresh();
    QWidget::changeEvent(event);
}

QMenu *OutputTimeline::segmentMenu(int segment, QWidget *parent)
{
    const std::vector<OutputSegment> &all = segments().segments;
    if (!m_graph || segment < 0 || segment >= int(all.size()))
        return nullptr;
    const int warp = all[size_t(segment)].warpNode;
    const GraphNode *node = m_graph->node(warp);
    if (!node || node->kind != NodeKind::Warp)
        return nullptr;
    auto *menu = new QMenu(parent);
    menu->addSection(clipLabel(*m_graph, all[size_t(segment)]));
    QMenu *drawing = menu->addMenu(tr("Follow &Drawing"));
    drawing->setObjectName(u"followDrawing"_qs);
    auto *shares = new QActionGroup(drawing);
    const double follow = node->doubleParameter(u"follow"_qs);
    const bool drawn = !node->doubleListParameter(u"drawings"_qs).isEmpty();
    for (const int percent : {0, 25, 50, 75, 100}) {
        QAction *a =
            drawing->addAction(percent == 0 ? tr("0% (as captured)") : tr("%1%").arg(percent));
        a->setCheckable(true);
        a->setChecked(std::lround(follow * 100) == percent);
        a->setData(percent / 100.0);
        a->setEnabled(drawn);
        shares->addAction(a);
        connect(a, &QAction::triggered, this,
                [this, warp, a] { setParameter(warp, u"follow"_qs, a->data()); });
    }
    if (!drawn)
        drawing->setToolTip(tr("This Warp has no drawn poses: Generate again from the sketch"));
    QAction *timing = menu->addAction(tr("Follow &Timing"));
    timing->setObjectName(u"followTiming"_qs);
    timing->setCheckable(true);
    timing->setChecked(node->intParameter(u"timing"_qs) != 0);
    connect(timing, &QAction::triggered, this,
            [this, warp](bool on) { setParameter(warp, u"timing"_qs, on ? 1 : 0); });
    return menu;
}

void OutputTimeline::setParameter(int node, const QString &name, const QVariant &value)
{
    if (!m_graph)
        return;
    if (!m_stack) {
        emit trimRequested(node, name, value);
        return;
    }
    if (Status status = pushGraphCommand(
            m_stack, std::make_unique<SetParameterCommand>(m_graph, node, name, value, false));
        !status)
        emit statusMessage(status.error());
}

bool OutputTimeline::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_track && event->type() == QEvent::ContextMenu) {
        const auto *menuEvent = static_cast<QContextMenuEvent *>(event);
        const double frame = m_belt->frameAtX(m_track->mapTo(m_belt, menuEvent->pos()).x());
        const std::vector<OutputSegment> &all = segments().segments;
        for (size_t i = 0; i < all.size(); ++i)
            if (frame >= all[i].start && frame < all[i].end) {
                if (QMenu *menu = segmentMenu(int(i), this)) {
                    menu->setAttribute(Qt::WA_DeleteOnClose);
                    menu->popup(menuEvent->globalPos());
                    return true;
                }
                break;
            }
    }
    // The lanes follow the belt's zoom and scroll: whenever it repaints, so do they.
    if (watched == m_belt) {
        if (event->type() == QEvent::Resize)
            m_marks->setGeometry(m_belt->rect());
        else if (event->type() == QEvent::Paint)
            m_track->update();
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace ms

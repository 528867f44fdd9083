#pragma once

#include "graph/MotionGraph.h"
#include "graph/OutputSegments.h"

#include <QPointer>
#include <QWidget>

#include <memory>

class QLabel;
class QMenu;
class QTimer;
class QToolButton;
class QUndoStack;

namespace ms {

class GraphEvaluator;
class MotionBeltWidget;
class TimelineTrack;

// The output timeline (issue 7, part 4): the graph's composed motion as a Motion Belt, with
// where each clip starts and where blends cross-fade marked on the belt, and the clip and
// blend lanes above it (TimelineTrack) whose ends trim the graph's parameters.
//
// The playhead is the belt's: frameRequested when the user moves it, setPlayhead to follow
// the 3D viewport. A trim dragged on the lanes is a SetParameterCommand on the node that sets
// that edge (OutputSegments says which: a Clip's in/out, a Cut's first/last, a Blend's frames
// or a Concatenate's blends[i]), pushed on the undo stack when the timeline has one, asked
// for with trimRequested when it has none. After every change on the stack it asks its
// GraphEvaluator to evaluate the graph and re-reads the output when the results come; while
// they are on their way the header says how far the evaluation is, with a button to stop it.
// A right click on a clip's lanes sets its Warp's Follow drawing and Follow timing.
class OutputTimeline : public QWidget
{
    Q_OBJECT
public:
    explicit OutputTimeline(QWidget *parent = nullptr);

    // Neither is owned.
    void setGraph(MotionGraph *graph);
    void setUndoStack(QUndoStack *stack);
    // Not owned; its graph is this timeline's. Without one the timeline shows what the graph
    // was last evaluated to by someone else.
    void setEvaluator(GraphEvaluator *evaluator);

    MotionBeltWidget *belt() const { return m_belt; }
    TimelineTrack *track() const { return m_track; }
    // The output as last evaluated (null when the graph does not evaluate) and its clips.
    std::shared_ptr<const ComposedMotion> composed() const { return m_composed; }
    const OutputSegments &segments() const;
    // Where the boundary before output frame `frame` is drawn, in this widget's coordinates.
    double boundaryX(int frame) const;
    int playhead() const;
    // What a right click on segment i's lanes offers: how far its Warp follows the drawn poses
    // (0-100%) and whether it follows the sketch's timing, each an undoable edit of the Warp.
    // Null when the segment has no Warp. The caller owns the menu.
    QMenu *segmentMenu(int segment, QWidget *parent = nullptr);

    QSize sizeHint() const override { return {900, 230}; }

public slots:
    void refresh();
    void setPlayhead(int frame);

signals:
    void frameRequested(int frame);
    // Without an undo stack: the edit a trim asks for (the whole list for "blends").
    void trimRequested(int node, const QString &parameter, const QVariant &value);
    void statusMessage(const QString &message);
    // The output changed (or went away): the app shows the new motion in its viewport.
    void outputChanged();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void trim(const TrimTarget &target, int value);
    // An edit the timeline makes: a SetParameterCommand on the stack, or asked for without one.
    void setParameter(int node, const QString &name, const QVariant &value);
    void updateHeader(const GraphEvaluation &result, bool outdated);

    MotionGraph *m_graph = nullptr;
    QPointer<QUndoStack> m_stack;
    QPointer<GraphEvaluator> m_evaluator;
    QLabel *m_header;
    QToolButton *m_stopOrEvaluate;
    QTimer *m_progress; // the header follows a long evaluation
    TimelineTrack *m_track;
    MotionBeltWidget *m_belt;
    QWidget *m_marks;
    std::shared_ptr<const ComposedMotion> m_composed;
};

} // namespace ms

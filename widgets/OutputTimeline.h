#pragma once

#include "graph/MotionGraph.h"
#include "graph/OutputSegments.h"

#include <QPointer>
#include <QWidget>

#include <memory>

class QLabel;
class QUndoStack;

namespace ms {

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
// for with trimRequested when it has none. The timeline re-reads the graph when the stack's
// index changes, and on refresh().
class OutputTimeline : public QWidget
{
    Q_OBJECT
public:
    explicit OutputTimeline(QWidget *parent = nullptr);

    // Neither is owned.
    void setGraph(MotionGraph *graph);
    void setUndoStack(QUndoStack *stack);

    MotionBeltWidget *belt() const { return m_belt; }
    TimelineTrack *track() const { return m_track; }
    // The output as last evaluated (null when the graph does not evaluate) and its clips.
    std::shared_ptr<const ComposedMotion> composed() const { return m_composed; }
    const OutputSegments &segments() const;
    // Where the boundary before output frame `frame` is drawn, in this widget's coordinates.
    double boundaryX(int frame) const;
    int playhead() const;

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

    MotionGraph *m_graph = nullptr;
    QPointer<QUndoStack> m_stack;
    QLabel *m_header;
    TimelineTrack *m_track;
    MotionBeltWidget *m_belt;
    QWidget *m_marks;
    std::shared_ptr<const ComposedMotion> m_composed;
};

} // namespace ms

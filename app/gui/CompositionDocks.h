#pragma once

#include "Result.h"
#include "graph/MotionGraph.h"

#include <QObject>
#include <QPointer>

#include <memory>

class QUndoGroup;
class QUndoStack;
class QWidget;

namespace ms {

class ClipCache;
class NodeEditorPanel;
class OutputTimeline;
struct Composition;

// The composed motion as the window edits it: the node graph (NodeEditorPanel) and the output
// timeline (OutputTimeline) on one undo stack, over a graph of their own that reads its clips
// from the database folder. Generate hands it the composer's graph, opening a project the
// project's; every edit re-evaluates the output and says so (outputEdited), and the output
// is what Compose ▸ Export writes.
class CompositionDocks : public QObject
{
    Q_OBJECT
public:
    explicit CompositionDocks(QWidget *parent);
    ~CompositionDocks() override;

    NodeEditorPanel *panel() const { return m_panel; }
    OutputTimeline *timeline() const { return m_timeline; }
    QUndoStack *undoStack() const { return m_stack; }

    // Where Clip nodes' relative paths are; a change forgets the graph (it named that
    // database's clips).
    void setDatabaseFolder(const QString &folder);
    // The composer's graph, read again through this object's clips.
    void showComposition(std::shared_ptr<const Composition> composition);
    // A graph from elsewhere (an opened project); the composition is then unknown.
    void setGraph(MotionGraph graph);
    void clear();

    // Null when there is none.
    const MotionGraph *graph() const { return m_graph.get(); }
    const Composition *composition() const { return m_composition.get(); }
    // The graph's current output, edits included; null when there is no graph or it fails.
    std::shared_ptr<const ComposedMotion> output() const;
    // Writes the output (MotionFile: the format from the suffix).
    Status writeOutput(const QString &path) const;
    // Asks where (a file dialog opening in `folder`) and writes the output there.
    void exportOutput(const QString &folder);

    // Edit ▸ Undo and Redo of `group` act on the graph while focus is in the docks, and go
    // back to the stack that was active when focus moves into `other` (the storyboard).
    void shareUndo(QUndoGroup *group, QWidget *other);

signals:
    // The user edited the graph: the new output (null when it no longer evaluates).
    void outputEdited(std::shared_ptr<const ms::ComposedMotion> output);
    // The graph was replaced or edited: what a project keeps.
    void graphChanged();
    // showComposition() was called.
    void compositionShown();
    void statusMessage(const QString &message);

private:
    void attach();
    void detach();
    bool owns(const QWidget *widget) const;

    QUndoStack *m_stack;
    NodeEditorPanel *m_panel;
    OutputTimeline *m_timeline;
    QString m_folder;
    std::unique_ptr<ClipCache> m_clips;
    std::unique_ptr<MotionGraph> m_graph;
    std::shared_ptr<const Composition> m_composition;
    QPointer<QWidget> m_panelAlive, m_timelineAlive;
    QPointer<QUndoGroup> m_group;
    QPointer<QUndoStack> m_previous; // the group's stack before focus came here
};

} // namespace ms

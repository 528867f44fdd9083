#pragma once

#include <QWidget>

class QLabel;
class QSplitter;
class QToolBar;
class QUndoStack;

namespace ms {

class GraphEvaluator;
class MotionGraph;
class NodeEditor;
class NodeInspector;

// The node editor as the app docks it: a palette of node kinds with undo and redo above the
// graph, and the inspector of the selected node beside it, all on one undo stack.
class NodeEditorPanel : public QWidget
{
    Q_OBJECT
public:
    explicit NodeEditorPanel(QWidget *parent = nullptr);

    // Not owned; see NodeEditor::setGraph.
    void setGraph(MotionGraph *graph);
    void setUndoStack(QUndoStack *stack);
    // Not owned; see NodeEditor::setEvaluator.
    void setEvaluator(GraphEvaluator *evaluator);
    NodeEditor *editor() const { return m_editor; }
    NodeInspector *inspector() const { return m_inspector; }
    QToolBar *palette() const { return m_palette; }

    QSize sizeHint() const override { return {960, 420}; }

protected:
    void changeEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

signals:
    // Refusals and failed edits from the editor and the inspector, for the status bar.
    void statusMessage(const QString &message);

private:
    void updateUndoActions();

    NodeEditor *m_editor;
    NodeInspector *m_inspector;
    QSplitter *m_splitter = nullptr;
    bool m_splitByUser = false; // the user moved the splitter: their widths stay
    QToolBar *m_palette;
    QLabel *m_addLabel;
    QList<QAction *> m_stackActions;
};

} // namespace ms

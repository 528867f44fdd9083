#pragma once

#include "graph/MotionGraph.h"

#include <QHash>
#include <QPointer>
#include <QWidget>

class QFormLayout;
class QLabel;
class QUndoStack;

namespace ms {

class GraphEvaluator;

// The parameters of the node selected in the node editor, one field per parameter its kind
// has (generated from the parameter descriptions): spin boxes for whole numbers and numbers,
// bounded below by the description's minimum ("out" and "last" at -1 read "last frame"), a
// line for text with a button to browse for a clip file, and a comma-separated line for lists.
// Each edit is a SetParameterCommand on the undo stack; stepping a spin box merges into one.
// What the graph refuses, and the node's own evaluation error, show under the fields.
class NodeInspector : public QWidget
{
    Q_OBJECT
public:
    explicit NodeInspector(QWidget *parent = nullptr);

    // Not owned; the stack is the node editor's, so that both see every edit.
    void setGraph(MotionGraph *graph);
    void setUndoStack(QUndoStack *stack);
    // Not owned: what the node evaluates to is shown when its results come.
    void setEvaluator(GraphEvaluator *evaluator);
    // Clip paths chosen by browsing are made relative to this folder (the database's) when
    // they lie inside it.
    void setBaseFolder(const QString &folder) { m_baseFolder = folder; }
    int node() const { return m_node; }
    // The field editing a parameter of the shown node, or null.
    QWidget *field(const QString &parameter) const { return m_fields.value(parameter); }

    QSize sizeHint() const override { return {280, 360}; }

public slots:
    void setNode(int id); // -1: none
    // The fields again from the graph (after an undo, say), without emitting edits.
    void refresh();

signals:
    void statusMessage(const QString &message);

protected:
    void changeEvent(QEvent *event) override;

private:
    // The subtitle and problem line from the node's last evaluation.
    void showEvaluation();
    void rebuild();
    void edit(const QString &name, const QVariant &value, bool mergeable);
    void browse(const QString &name);
    QWidget *makeField(const ParameterSpec &spec);

    MotionGraph *m_graph = nullptr;
    QPointer<QUndoStack> m_stack;
    QPointer<GraphEvaluator> m_evaluator;
    QString m_baseFolder;
    int m_node = -1;
    NodeKind m_kind = NodeKind::Output;
    QHash<QString, QWidget *> m_fields;
    QLabel *m_title;
    QLabel *m_subtitle;
    QWidget *m_form;
    QFormLayout *m_layout;
    QLabel *m_problem;
    QLabel *m_placeholder;
};

} // namespace ms

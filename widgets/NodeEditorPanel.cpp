#include "NodeEditorPanel.h"

#include "NodeEditor.h"
#include "NodeInspector.h"

#include <QAction>
#include <QEvent>
#include <QLabel>
#include <QSplitter>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace ms {

namespace {
constexpr int kInspectorMinimum = 220; // px: the widest form (Concatenate's) fits
} // namespace

NodeEditorPanel::NodeEditorPanel(QWidget *parent)
    : QWidget(parent), m_editor(new NodeEditor), m_inspector(new NodeInspector),
      m_palette(new QToolBar(this)), m_addLabel(new QLabel(tr("Add:"), m_palette))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_palette->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_palette->setIconSize(QSize(16, 16));
    m_addLabel->setContentsMargins(6, 0, 4, 0);
    m_palette->addWidget(m_addLabel);
    m_palette->addActions(m_editor->addNodeActions());
    layout->addWidget(m_palette);

    m_splitter = new QSplitter(Qt::Horizontal, this);
    m_splitter->addWidget(m_editor);
    m_splitter->addWidget(m_inspector);
    m_splitter->setStretchFactor(0, 1);
    m_splitter->setStretchFactor(1, 0);
    m_splitter->setChildrenCollapsible(false);
    // Wide enough for every kind's form, so that choosing another node never moves the split.
    m_inspector->setMinimumWidth(kInspectorMinimum);
    connect(m_splitter, &QSplitter::splitterMoved, this, [this] { m_splitByUser = true; });
    layout->addWidget(m_splitter, 1);

    m_inspector->setUndoStack(m_editor->undoStack());
    connect(m_editor, &NodeEditor::currentNodeChanged, m_inspector, &NodeInspector::setNode);
    connect(m_editor, &NodeEditor::statusMessage, this, &NodeEditorPanel::statusMessage);
    connect(m_inspector, &NodeInspector::statusMessage, this, &NodeEditorPanel::statusMessage);
    updateUndoActions();
}

void NodeEditorPanel::setGraph(MotionGraph *graph)
{
    m_inspector->setGraph(graph);
    m_editor->setGraph(graph);
}

void NodeEditorPanel::setUndoStack(QUndoStack *stack)
{
    m_editor->setUndoStack(stack);
    m_inspector->setUndoStack(m_editor->undoStack());
    updateUndoActions();
}

void NodeEditorPanel::setEvaluator(GraphEvaluator *evaluator)
{
    m_editor->setEvaluator(evaluator);
    m_inspector->setEvaluator(evaluator);
}

void NodeEditorPanel::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    // The graph keeps most of the panel: the inspector about a third, 300 px at most, whatever
    // node it shows, until the user drags the splitter.
    if (m_splitByUser)
        return;
    const int total = m_splitter->width();
    const int inspector = std::clamp(total * 3 / 10, kInspectorMinimum, 300);
    m_splitter->setSizes({std::max(1, total - inspector), inspector});
}

void NodeEditorPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        m_addLabel->setText(tr("Add:"));
        updateUndoActions(); // made again, with their names in the new language
    }
    QWidget::changeEvent(event);
}

// Undo and redo of the stack in use, at the palette's end.
void NodeEditorPanel::updateUndoActions()
{
    for (QAction *action : std::as_const(m_stackActions)) {
        m_palette->removeAction(action);
        delete action;
    }
    m_stackActions.clear();
    QUndoStack *stack = m_editor->undoStack();
    m_stackActions << m_palette->addSeparator();
    // Short names in the bar; what they would undo or redo is in their tooltips.
    auto *undo = new QAction(QIcon::fromTheme(u"edit-undo"_qs), tr("Undo"), m_palette);
    auto *redo = new QAction(QIcon::fromTheme(u"edit-redo"_qs), tr("Redo"), m_palette);
    connect(undo, &QAction::triggered, stack, &QUndoStack::undo);
    connect(redo, &QAction::triggered, stack, &QUndoStack::redo);
    auto update = [undo, redo, stack] {
        undo->setEnabled(stack->canUndo());
        redo->setEnabled(stack->canRedo());
        undo->setToolTip(tr("Undo %1").arg(stack->undoText()));
        redo->setToolTip(tr("Redo %1").arg(stack->redoText()));
    };
    connect(stack, &QUndoStack::indexChanged, undo, update);
    connect(stack, &QUndoStack::cleanChanged, undo, update);
    update();
    m_palette->addAction(undo);
    m_palette->addAction(redo);
    // First in the bar, so that a narrow dock never hides it in the overflow menu.
    auto *frame = new QAction(tr("Frame All"), m_palette);
    connect(frame, &QAction::triggered, m_editor, &NodeEditor::frameAll);
    frame->setToolTip(tr("Show the whole graph (Home)"));
    QAction *front = m_palette->actions().value(0);
    m_palette->insertAction(front, frame);
    m_stackActions << undo << redo << frame << m_palette->insertSeparator(front);
}

} // namespace ms

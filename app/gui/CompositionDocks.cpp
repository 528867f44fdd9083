#include "gui/CompositionDocks.h"

#include "NodeEditorPanel.h"
#include "NodeInspector.h"
#include "OutputTimeline.h"
#include "graph/AutoComposer.h"
#include "graph/ClipLoader.h"
#include "io/MotionFile.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QUndoGroup>
#include <QUndoStack>
#include <QWidget>

namespace ms {

CompositionDocks::CompositionDocks(QWidget *parent)
    : QObject(parent), m_stack(new QUndoStack(this)), m_panel(new NodeEditorPanel(parent)),
      m_timeline(new OutputTimeline(parent)), m_clips(std::make_unique<ClipCache>())
{
    m_panelAlive = m_panel;
    m_timelineAlive = m_timeline;
    m_panel->setObjectName(u"nodeGraphPanel"_qs);
    m_timeline->setObjectName(u"outputTimeline"_qs);
    m_panel->setUndoStack(m_stack);
    m_timeline->setUndoStack(m_stack); // which refreshes the timeline on every edit, before:
    connect(m_stack, &QUndoStack::indexChanged, this, [this] {
        if (!m_graph)
            return;
        emit outputEdited(m_timeline->composed());
        emit graphChanged();
    });
    connect(m_panel, &NodeEditorPanel::statusMessage, this, &CompositionDocks::statusMessage);
    connect(m_timeline, &OutputTimeline::statusMessage, this, &CompositionDocks::statusMessage);
}

CompositionDocks::~CompositionDocks()
{
    // The window may have deleted its docks, and these with them, first.
    if (m_panelAlive)
        m_panel->setGraph(nullptr);
    if (m_timelineAlive)
        m_timeline->setGraph(nullptr);
}

void CompositionDocks::detach()
{
    const QSignalBlocker quiet(this); // clearing the stack is no edit
    m_panel->setGraph(nullptr);
    m_timeline->setGraph(nullptr);
    m_stack->clear();
}

void CompositionDocks::attach()
{
    m_panel->setGraph(m_graph.get());
    m_timeline->setGraph(m_graph.get());
    m_timeline->refresh();
    emit graphChanged();
}

void CompositionDocks::setDatabaseFolder(const QString &folder)
{
    if (folder == m_folder && m_clips)
        return;
    clear();
    m_folder = folder;
    m_clips = std::make_unique<ClipCache>(folder);
    m_panel->inspector()->setBaseFolder(folder);
}

void CompositionDocks::showComposition(std::shared_ptr<const Composition> composition)
{
    if (!composition) {
        clear();
        return;
    }
    setGraph(composition->graph);
    m_composition = std::move(composition);
    emit compositionShown();
}

void CompositionDocks::setGraph(MotionGraph graph)
{
    detach();
    m_composition.reset();
    graph.setLoader(m_clips->loader());
    m_graph = std::make_unique<MotionGraph>(std::move(graph));
    attach();
}

void CompositionDocks::clear()
{
    detach();
    m_composition.reset();
    const bool had = m_graph != nullptr;
    m_graph.reset();
    m_timeline->refresh();
    if (had)
        emit graphChanged();
}

std::shared_ptr<const ComposedMotion> CompositionDocks::output() const
{
    return m_graph ? m_timeline->composed() : nullptr;
}

Status CompositionDocks::writeOutput(const QString &path) const
{
    const std::shared_ptr<const ComposedMotion> motion = output();
    if (!motion)
        return Status::failure(tr("There is no composed motion to export"));
    return MotionFile::save(motion->motion, path);
}

void CompositionDocks::exportOutput(const QString &folder)
{
    auto *window = qobject_cast<QWidget *>(parent());
    const QString path = QFileDialog::getSaveFileName(
        window, tr("Export Composed Motion"), QDir(folder).filePath(u"composed.fbx"_qs),
        tr("FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)"));
    if (path.isEmpty())
        return;
    if (const Status written = writeOutput(path); !written) {
        emit statusMessage(written.error());
        QMessageBox::warning(window, tr("Export failed"), written.error());
        return;
    }
    emit statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
}

bool CompositionDocks::owns(const QWidget *widget) const
{
    for (; widget; widget = widget->parentWidget())
        if (widget == m_panel || widget == m_timeline)
            return true;
    return false;
}

void CompositionDocks::shareUndo(QUndoGroup *group, QWidget *other)
{
    m_group = group;
    group->addStack(m_stack);
    connect(qApp, &QApplication::focusChanged, this,
            [this, other = QPointer<QWidget>(other)](QWidget *, QWidget *now) {
                if (!m_group)
                    return;
                if (owns(now)) {
                    if (m_group->activeStack() != m_stack) {
                        m_previous = m_group->activeStack();
                        m_group->setActiveStack(m_stack);
                    }
                    return;
                }
                bool inOther = false;
                for (const QWidget *w = now; w && !inOther; w = w->parentWidget())
                    inOther = w == other;
                if (inOther && m_group->activeStack() == m_stack)
                    m_group->setActiveStack(m_previous);
            });
}

} // namespace ms

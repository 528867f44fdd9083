#include "gui/CompositionDocks.h"

#include "i18n/PhraseBreaks.h"

#include "GraphCommands.h"
#include "NodeEditor.h"
#include "NodeEditorPanel.h"
#include "NodeInspector.h"
#include "OutputTimeline.h"
#include "graph/AutoComposer.h"
#include "graph/ClipLoader.h"
#include "graph/GraphEvaluator.h"
#include "gui/ExportDialog.h"
#include "gui/JointMappingDialog.h"
#include "io/MotionFile.h"
#include "project/ProjectDocument.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFrame>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWidget>

namespace ms {

namespace {

// The graph replaced by a composition, and the state it came with swapped too.
class ComposeCommand : public ReplaceGraphCommand
{
public:
    ComposeCommand(MotionGraph *graph, MotionGraph replacement, CompositionState *live,
                   CompositionState state, Text text)
        : ReplaceGraphCommand(graph, std::move(replacement), std::move(text)), m_live(live),
          m_state(std::move(state))
    {
    }

protected:
    Status doRedo() override
    {
        std::swap(*m_live, m_state);
        return ReplaceGraphCommand::doRedo();
    }
    void doUndo() override
    {
        std::swap(*m_live, m_state);
        ReplaceGraphCommand::doUndo();
    }

private:
    CompositionState *m_live;
    CompositionState m_state;
};

} // namespace

CompositionDocks::CompositionDocks(ProjectDocument *document, QUndoStack *history, QWidget *parent)
    : QObject(parent), m_document(document), m_stack(history),
      m_evaluator(new GraphEvaluator(this)), m_panel(new NodeEditorPanel(parent)),
      m_timeline(new OutputTimeline(parent)), m_clips(std::make_unique<ClipCache>())
{
    m_panelAlive = m_panel;
    m_timelineAlive = m_timeline;
    m_panel->setObjectName(u"nodeGraphPanel"_qs);
    m_timeline->setObjectName(u"outputTimeline"_qs);
    m_panel->setUndoStack(m_stack);
    m_timeline->setUndoStack(m_stack); // which refreshes the timeline on every edit, before:
    connectGraphChanges(m_stack, this, [this](GraphChange change) { graphStepped(change); });
    // The same order for results: the timeline has the new output when it is announced.
    m_panel->setEvaluator(m_evaluator);
    m_timeline->setEvaluator(m_evaluator);
    connect(m_evaluator, &GraphEvaluator::evaluated, this, &CompositionDocks::outputEvaluated);
    connect(document, &ProjectDocument::graphAboutToBeReplaced, this, &CompositionDocks::detach);
    connect(document, &ProjectDocument::graphReplaced, this, &CompositionDocks::attach);
    m_graphDock = withNotice(m_panel);
    m_outputDock = withNotice(m_timeline);
    updateNotices();
    connect(m_panel, &NodeEditorPanel::statusMessage, this, &CompositionDocks::statusMessage);
    connect(m_timeline, &OutputTimeline::statusMessage, this, &CompositionDocks::statusMessage);
}

CompositionDocks::~CompositionDocks()
{
    // The document (and its graph) may be gone already: nothing more is evaluated or shown.
    m_evaluator->disconnect();
    m_evaluator->setGraph(nullptr);
    // The window may have deleted its docks, and these with them, first.
    if (m_panelAlive)
        m_panel->setGraph(nullptr);
    if (m_timelineAlive)
        m_timeline->setGraph(nullptr);
}

// Above the widget, hidden while the graph matches the sketch.
QWidget *CompositionDocks::withNotice(QWidget *widget)
{
    auto *box = new QWidget(widget->parentWidget());
    auto *layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto *notice = new QFrame(box);
    notice->setObjectName(u"staleNotice"_qs);
    notice->setFrameShape(QFrame::StyledPanel);
    notice->setAutoFillBackground(true);
    QPalette palette = notice->palette();
    palette.setColor(QPalette::Window, QColor(255, 236, 179)); // amber: a warning, not an error
    palette.setColor(QPalette::WindowText, Qt::black);
    palette.setColor(QPalette::ButtonText, Qt::black);
    notice->setPalette(palette);
    auto *row = new QHBoxLayout(notice);
    row->setContentsMargins(8, 4, 8, 4);
    auto *label = new QLabel(notice);
    label->setWordWrap(true);
    auto *again = new QPushButton(notice);
    again->setObjectName(u"generateAgain"_qs);
    connect(again, &QPushButton::clicked, this, &CompositionDocks::regenerateRequested);
    row->addWidget(label, 1);
    row->addWidget(again);
    notice->hide();
    layout->addWidget(notice);
    layout->addWidget(widget, 1);
    m_notices.emplace_back(notice, label);
    box->installEventFilter(this); // LanguageChange
    return box;
}

void CompositionDocks::updateNotices()
{
    for (const auto &[notice, label] : m_notices) {
        label->setText(PhraseBreaks::wrapped(
            tr("This graph was composed for an earlier sketch: it no longer matches "
               "the storyboard. Your edits stay until you generate again.")));
        notice->findChild<QPushButton *>()->setText(tr("Generate Again"));
        notice->setVisible(m_stale);
    }
}

bool CompositionDocks::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        updateNotices();
    return QObject::eventFilter(watched, event);
}

void CompositionDocks::setSketchSource(std::function<QByteArray()> current)
{
    m_sketch = std::move(current);
    checkSketch();
}

void CompositionDocks::checkSketch()
{
    const MotionGraph *graph = m_document->graph();
    const bool stale = graph && !graph->nodes().empty() && m_sketch &&
                       m_document->composition().sketch != m_sketch();
    if (stale == m_stale)
        return;
    m_stale = stale;
    updateNotices();
    if (stale)
        emit statusMessage(tr("The node graph no longer matches the sketch; it stays as it is "
                              "until Compose ▸ Generate Motion"));
}

const MotionGraph *CompositionDocks::graph() const
{
    return m_document->graph();
}

const Composition *CompositionDocks::composition() const
{
    return m_document->composition().composition.get();
}

void CompositionDocks::graphStepped(GraphChange change)
{
    MotionGraph *graph = m_document->graph();
    if (!graph)
        return;
    if (change == GraphChange::Replaced) {
        // The graph undone or redone to kept the loader of the character it was made on; it
        // plays on the one chosen now, or on the skeleton its composition met on.
        const Composition *composed = composition();
        if (composed)
            m_graphCharacter = composed->character;
        graph->setLoader(graphLoader());
        m_timeline->refresh();
        m_panel->setGraph(graph); // its items made anew, framed
        if (composed)
            emit compositionShown();
    }
    m_evaluator->request(); // outputEdited when its results come
    emit graphChanged();
    checkSketch();
}

void CompositionDocks::outputEvaluated()
{
    const std::optional<std::shared_ptr<const ComposedMotion>> current = currentOutput();
    if (!current)
        return; // an edit came meanwhile: its evaluation follows
    const std::shared_ptr<const ComposedMotion> &now = *current;
    if (now ? now == m_announced.lock() : m_announcedNone)
        return;
    m_announced = now;
    m_announcedNone = !now;
    emit outputEdited(now);
}

void CompositionDocks::finishEvaluation()
{
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    m_evaluator->finish();
    QGuiApplication::restoreOverrideCursor();
}

void CompositionDocks::detach()
{
    const QSignalBlocker quiet(this); // clearing the history is no edit
    m_evaluator->setGraph(nullptr);
    m_panel->setGraph(nullptr);
    m_timeline->setGraph(nullptr);
    // The graph's steps point at it: they go with it, and the storyboard's with them, since a
    // history with holes would undo edits out of order. Without any, the strokes stay undoable
    // (opening a database before the first Generate).
    for (int i = 0; i < m_stack->count(); ++i)
        if (graphChangeOf(m_stack->command(i)) != GraphChange::None) {
            m_stack->clear();
            break;
        }
}

void CompositionDocks::attach()
{
    MotionGraph *graph = m_document->graph();
    m_evaluator->setGraph(graph);
    m_evaluator->request();
    m_panel->setGraph(graph);
    m_timeline->setGraph(graph);
    checkSketch();
    const bool had = std::exchange(m_shown, graph != nullptr);
    if (graph || had)
        emit graphChanged();
}

void CompositionDocks::setDatabaseFolder(const QString &folder)
{
    if (folder == m_folder && m_clips)
        return;
    clear();
    m_folder = folder;
    m_clips = std::make_unique<ClipCache>(folder);
    m_graphLoader = {};
    m_panel->inspector()->setBaseFolder(folder);
}

ClipLoader CompositionDocks::clipLoader() const
{
    return m_clips->loader();
}

ClipLoader CompositionDocks::graphLoader() const
{
    // One loader per character, so that each clip is retargeted once however often the graph
    // is composed again, undone or redone, rather than once per graph on the undo stack.
    const std::shared_ptr<const Character> &onto = m_character ? m_character : m_graphCharacter;
    if (!m_graphLoader || m_graphLoaderCharacter != onto) {
        m_graphLoader = loaderOnto(m_clips->loader(), onto);
        m_graphLoaderCharacter = onto;
    }
    return m_graphLoader;
}

// The skeleton of the graph's first clip: what a composition made without a character meets
// on, for a graph that was composed on a character that is no longer chosen.
static std::shared_ptr<const Character> firstClipCharacter(const MotionGraph &graph,
                                                           const ClipLoader &clips)
{
    for (const GraphNode &node : graph.nodes())
        if (node.kind == NodeKind::Clip)
            if (const Result<std::shared_ptr<const Character>> character = Character::ofClip(
                    clips, node.stringParameter(u"path"_qs), node.intParameter(u"take"_qs)))
                return *character;
    return {};
}

void CompositionDocks::followDrawings(const std::vector<DrawnPose> &keyframes)
{
    MotionGraph *graph = m_document->graph();
    if (!graph)
        return;
    bool changed = false;
    for (const GraphNode &node : graph->nodes()) {
        if (node.kind != NodeKind::Warp)
            continue;
        const QList<int> shown = node.intListParameter(u"keyframes"_qs);
        const QList<double> before = node.doubleListParameter(u"drawings"_qs);
        if (shown.isEmpty() || before.size() != shown.size() * DrawnPose::kNumbers)
            continue;
        QList<double> after;
        for (qsizetype i = 0; i < shown.size(); ++i) {
            const int k = shown[i];
            if (k >= 0 && size_t(k) < keyframes.size() && keyframes[size_t(k)].drawn())
                keyframes[size_t(k)].appendTo(after);
            else // not read now: the drawing it was generated with stays
                after << before.mid(i * DrawnPose::kNumbers, DrawnPose::kNumbers);
        }
        if (after != before &&
            graph->setParameter(node.id, u"drawings"_qs, QVariant::fromValue(after)))
            changed = true;
    }
    if (!changed)
        return;
    m_evaluator->request(); // outputEdited when its results come
    m_panel->editor()->sync();
    m_timeline->refresh();
    emit graphChanged();
}

void CompositionDocks::setCharacter(std::shared_ptr<const Character> character)
{
    MotionGraph *graph = m_document->graph();
    if (!character && graph && (!m_graphCharacter || m_graphCharacter == m_character))
        m_graphCharacter = firstClipCharacter(*graph, m_clips->loader());
    m_character = std::move(character);
    if (graph) {
        graph->setLoader(graphLoader());
        m_evaluator->request(); // outputEdited when it is played there
        m_panel->editor()->sync();
        m_timeline->refresh();
    }
    emit characterChanged(m_character);
}

void CompositionDocks::chooseCharacter()
{
    auto *window = qobject_cast<QWidget *>(parent());
    const QString path = QFileDialog::getOpenFileName(
        window, tr("Choose a Character"),
        m_character && !m_character->path().isEmpty() ? m_character->path() : QString(),
        tr("Rigs (*.fbx *.glb *.gltf *.bvh *.dae);;All files (*)"));
    if (!path.isEmpty())
        useCharacter(path);
}

void CompositionDocks::useCharacter(const QString &path)
{
    auto *window = qobject_cast<QWidget *>(parent());
    Result<Character> character = Character::load(path);
    if (!character) {
        emit statusMessage(character.error());
        // A rig whose names and shape do not tell can still be mapped by hand.
        const Result<Motion> rig = MotionFile::loadFirst(path);
        if (!rig) {
            QMessageBox::warning(window, tr("Not a character"),
                                 PhraseBreaks::wrapped(character.error()));
            return;
        }
        QMessageBox question(QMessageBox::Warning, tr("Not a character"),
                             PhraseBreaks::wrapped(character.error()), QMessageBox::Cancel, window);
        QPushButton *map = question.addButton(tr("Map the Joints…"), QMessageBox::AcceptRole);
        question.exec();
        if (question.clickedButton() != map)
            return;
        JointMappingDialog mapping(*rig, path, window);
        if (mapping.exec() != QDialog::Accepted)
            return;
        character = Character::load(path);
        if (!character) {
            QMessageBox::warning(window, tr("Not a character"),
                                 PhraseBreaks::wrapped(character.error()));
            return;
        }
    }
    setCharacter(std::make_shared<const Character>(std::move(*character)));
    recentCharacters().add(path);
    emit statusMessage(tr("Character: %1 (%2 bones); compositions are put on it")
                           .arg(m_character->name())
                           .arg(m_character->rig().jointCount()));
}

void CompositionDocks::compose(std::shared_ptr<const Composition> composition,
                               std::map<int, SearchResult> pins, TranslatedCommand::Text undoText)
{
    if (!composition)
        return;
    m_graphCharacter = composition->character;
    // The first composition goes into an empty graph, so that undo brings back no graph at all.
    if (!m_document->graph())
        m_document->setGraph(std::make_unique<MotionGraph>(graphLoader()),
                             m_document->composition());
    MotionGraph graph = composition->graph;
    graph.setLoader(graphLoader());
    CompositionState state{std::move(composition), std::move(pins),
                           m_sketch ? m_sketch() : QByteArray()};
    m_stack->push(new ComposeCommand(m_document->graph(), std::move(graph),
                                     &m_document->composition(), std::move(state),
                                     std::move(undoText)));
}

void CompositionDocks::setGraph(MotionGraph graph, std::shared_ptr<const Character> playsOn)
{
    m_graphCharacter = std::move(playsOn);
    graph.setLoader(graphLoader());
    // An opened project's composition is what the window shows and plays, as a composed one
    // is, once evaluated (outputEdited).
    m_document->setGraph(std::make_unique<MotionGraph>(std::move(graph)),
                         {nullptr, {}, m_sketch ? m_sketch() : QByteArray()});
}

void CompositionDocks::clear()
{
    m_document->setGraph(nullptr);
}

std::optional<std::shared_ptr<const ComposedMotion>> CompositionDocks::currentOutput() const
{
    const MotionGraph *graph = m_document->graph();
    const std::optional<int> node = graph ? graph->outputNode() : std::nullopt;
    if (!node)
        return nullptr;
    if (graph->outdatedNodes().contains(*node))
        return std::nullopt;
    return graph->lastEvaluation(*node).result;
}

std::shared_ptr<const ComposedMotion> CompositionDocks::output() const
{
    // Null while the output is on its way: what an export writes is the graph as it is.
    return currentOutput().value_or(nullptr);
}

Status CompositionDocks::writeOutput(const QString &path) const
{
    return writeOutput(path, {});
}

Status CompositionDocks::writeOutput(const QString &path, const ExportOptions &options) const
{
    m_evaluator->finish(); // the graph as it is now
    const std::shared_ptr<const ComposedMotion> motion = output();
    if (!motion)
        return Status::failure(tr("There is no composed motion to export"));
    Motion named = motion->motion;
    named.setName(QFileInfo(path).completeBaseName());
    return MotionFile::save(named, path, options);
}

void CompositionDocks::exportOutput()
{
    auto *window = qobject_cast<QWidget *>(parent());
    finishEvaluation();
    const std::shared_ptr<const ComposedMotion> motion = output();
    if (!motion)
        return;
    const QString name =
        m_character ? m_character->name() + u"_composed.fbx"_qs : u"composed.fbx"_qs;
    ExportDialog dialog(motion->motion.frameCount(), motion->motion.fps(), name, window);
    dialog.setPath(ExportDialog::suggestedPath(m_folder, name));
    dialog.setOptions(m_exportDefaults ? *m_exportDefaults : ExportDialog::lastOptions());
    if (dialog.exec() != QDialog::Accepted || dialog.path().isEmpty())
        return;
    const QString path = QDir::fromNativeSeparators(dialog.path());
    if (const Status written = writeOutput(path, dialog.options()); !written) {
        emit statusMessage(written.error());
        QMessageBox::warning(window, tr("Export failed"), PhraseBreaks::wrapped(written.error()));
        return;
    }
    ExportDialog::remember(dialog.options(), path);
    m_exportDefaults = dialog.options();
    emit exported(dialog.options());
    emit statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
}

} // namespace ms

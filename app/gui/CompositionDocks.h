#pragma once

#include "GraphCommands.h"
#include "Result.h"
#include "compose/Character.h"
#include "compose/DrawnPose.h"
#include "graph/MotionGraph.h"
#include "gui/RecentList.h"
#include "io/ExportOptions.h"
#include "search/SearchEngine.h"

#include <QObject>
#include <QPointer>

#include <functional>
#include <map>
#include <memory>
#include <optional>

class QFrame;
class QLabel;
class QUndoStack;
class QWidget;

namespace ms {

class ClipCache;
class GraphEvaluator;
class NodeEditorPanel;
class OutputTimeline;
class ProjectDocument;
struct Composition;

// The composed motion as the window edits it: the node graph (NodeEditorPanel) and the output
// timeline (OutputTimeline) over the document's graph, which reads its clips from the database
// folder. Their edits are steps of the document's one history, among the storyboard's. Generate
// hands it the composer's graph as an undo step, opening a project the project's; every edit
// has the graph evaluated again off the GUI thread (GraphEvaluator), the new output is
// announced when it comes (outputEdited), and it is what Compose ▸ Export writes. When the sketch
// has changed since the graph was composed, both docks say so (a notice with Generate Again) until
// the next Generate.
class CompositionDocks : public QObject
{
    Q_OBJECT
public:
    // history: the document's undo stack, which the graph's edits are pushed on.
    CompositionDocks(ProjectDocument *document, QUndoStack *history, QWidget *parent);
    ~CompositionDocks() override;

    NodeEditorPanel *panel() const { return m_panel; }
    OutputTimeline *timeline() const { return m_timeline; }
    // What the window docks: the panel and the timeline, each under its notice.
    QWidget *graphDock() const { return m_graphDock; }
    QWidget *outputDock() const { return m_outputDock; }
    QUndoStack *undoStack() const { return m_stack; }

    // Where Clip nodes' relative paths are; a change forgets the graph (it named that
    // database's clips).
    void setDatabaseFolder(const QString &folder);
    // How compositions read their clips: this object's, so the graph does not read them again.
    ClipLoader clipLoader() const;
    // The animator's character (File ▸ Character…): compositions are put on it and the graph
    // plays on it; null for the clips' own skeleton (the first segment's). Changing it plays
    // the graph there at once.
    void setCharacter(std::shared_ptr<const Character> character);
    const std::shared_ptr<const Character> &character() const { return m_character; }
    // Asks for a rig file and makes it the character; says why when it cannot be one (and
    // offers to map its joints by hand).
    void chooseCharacter();
    // The same for a rig file already known (File ▸ Recent Characters).
    void useCharacter(const QString &path);
    // The rig files chosen last, newest first.
    static RecentList recentCharacters() { return {QStringLiteral("character/recent"), 8}; }
    // The composer's graph in place of the graph there (hand edits and all), with the pins it
    // was made with, as one undo step named `undoText`.
    void compose(std::shared_ptr<const Composition> composition, std::map<int, SearchResult> pins,
                 TranslatedCommand::Text undoText);
    // A graph from elsewhere (an opened project); the composition is then unknown. Steps of
    // the graph that was there leave the history (which the opener starts again anyway).
    // playsOn: the skeleton its clips met on (a project's database-clip character), used when
    // no character is chosen.
    void setGraph(MotionGraph graph, std::shared_ptr<const Character> playsOn = {});
    void clear();

    // The sketch now (SketchFile::toJson): the graph is out of date when it was composed for
    // another. checkSketch() looks again (after a sketch edit); the notice follows.
    void setSketchSource(std::function<QByteArray()> current);
    void checkSketch();
    // Whether there is a graph and it was composed for another sketch than the one now.
    bool isStale() const { return m_stale; }
    // The sketch's keyframes as now drawn (nothing drawn: not read): every Warp that shows one
    // of them (its "keyframes") takes its new drawing. Not an undo step of its own: the drawing
    // is, and undoing it brings the old drawing back here the same way.
    void followDrawings(const std::vector<DrawnPose> &keyframes);

    // Null when there is none.
    const MotionGraph *graph() const;
    const Composition *composition() const;
    // The graph's output, edits included; null when there is no graph, it fails, or its
    // evaluation is still on its way (finishEvaluation() waits for it).
    std::shared_ptr<const ComposedMotion> output() const;
    // Waits for the evaluation going on, or evaluates what a Stop left (Export).
    void finishEvaluation();
    GraphEvaluator *evaluator() const { return m_evaluator; }
    // Writes the output (MotionFile: the format from the suffix).
    Status writeOutput(const QString &path) const;
    // Writes the output as `options` say.
    Status writeOutput(const QString &path, const ExportOptions &options) const;
    // The export dialog (where, and the options, as last used) and the output written there.
    void exportOutput();
    // What the export dialog starts from: a project's options; none: the last export's.
    void setExportDefaults(std::optional<ExportOptions> options) { m_exportDefaults = options; }

signals:
    // The user edited the graph: the new output (null when it no longer evaluates).
    void outputEdited(std::shared_ptr<const ms::ComposedMotion> output);
    // The graph was replaced or edited: what a project keeps.
    void graphChanged();
    // A composition came with the graph: compose(), or undo or redo of one.
    void compositionShown();
    // The notice's Generate Again.
    void regenerateRequested();
    // The character was chosen or taken off (null).
    void characterChanged(std::shared_ptr<const ms::Character> character);
    // An export was written with these options (what a project keeps).
    void exported(const ms::ExportOptions &options);
    void statusMessage(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    // The document's graph replaced: the views let go of the old one, then show the new one.
    void detach();
    void attach();
    ClipLoader graphLoader() const;
    void graphStepped(GraphChange change);
    void outputEvaluated();
    // The output as the graph is now (null: none, or it fails); nullopt while on its way.
    std::optional<std::shared_ptr<const ComposedMotion>> currentOutput() const;
    QWidget *withNotice(QWidget *widget);
    void updateNotices();

    ProjectDocument *m_document;
    QUndoStack *m_stack;
    GraphEvaluator *m_evaluator;
    // The output last announced (outputEdited), to announce only a new one.
    std::weak_ptr<const ComposedMotion> m_announced;
    bool m_announcedNone = true;
    NodeEditorPanel *m_panel;
    OutputTimeline *m_timeline;
    QString m_folder;
    std::unique_ptr<ClipCache> m_clips;
    std::shared_ptr<const Character> m_character;
    // What the graph plays on: the character, or the skeleton its composition met on.
    std::shared_ptr<const Character> m_graphCharacter;
    std::optional<ExportOptions> m_exportDefaults;
    mutable ClipLoader m_graphLoader; // graphLoader()'s, for m_graphLoaderCharacter
    mutable std::shared_ptr<const Character> m_graphLoaderCharacter;
    bool m_shown = false; // a graph was attached
    std::function<QByteArray()> m_sketch;
    bool m_stale = false;
    QWidget *m_graphDock = nullptr, *m_outputDock = nullptr;
    std::vector<std::pair<QFrame *, QLabel *>> m_notices;
    QPointer<QWidget> m_panelAlive, m_timelineAlive;
};

} // namespace ms

#pragma once

#include "graph/MotionGraph.h"
#include "io/ExportOptions.h"
#include "project/Project.h"
#include "search/SearchEngine.h"

#include <QByteArray>
#include <QObject>

#include <map>
#include <memory>

namespace ms {

class MotionDatabase;
class SegmentsModel;
class Storyboard;
struct Composition;

// What a graph was composed from, kept with it on the undo stack so that undo brings it back
// with the graph: the composer's result, the result the user pinned for each segment ("Use
// This Clip for Segment N") and the sketch it was composed for (SketchFile::toJson).
struct CompositionState
{
    std::shared_ptr<const Composition> composition;
    std::map<int, SearchResult> pins;
    QByteArray sketch;
};

// The project as the window edits it: the storyboard, the composition's graph with what it
// was composed from (the pins among it), the character and the export options, the database
// and where the file is. The views and controllers edit these parts (the storyboard and the
// graph through the commands of the document's one history) and redraw from their signals;
// toProject() is what a save or an autosave writes, read from them as they are, so nothing is
// kept twice. The search results per segment live in the window's SegmentsModel, which
// toProject() is given.
class ProjectDocument : public QObject
{
    Q_OBJECT
public:
    explicit ProjectDocument(QObject *parent = nullptr);
    ~ProjectDocument() override;

    Storyboard *storyboard() const { return m_storyboard; }

    // The graph of the composed motion; null before the first Generate or opened graph.
    MotionGraph *graph() const { return m_graph.get(); }
    // graph in place of the one there (null: none), with what it was composed from, between
    // graphAboutToBeReplaced() and graphReplaced().
    void setGraph(std::unique_ptr<MotionGraph> graph, CompositionState state = {});
    // What the graph was composed from: the compose command's undo and redo swap it.
    CompositionState &composition() { return m_composition; }
    const CompositionState &composition() const { return m_composition; }
    // The results the user pinned per segment ("Use This Clip for Segment N"). Set and cleared
    // here without an undo step (an opened project's choices, results that no longer hold the
    // clip); a composition brings its own.
    const std::map<int, SearchResult> &pins() const { return m_composition.pins; }
    void setPin(int segment, const SearchResult &result);
    void clearPin(int segment);
    void clearPins();

    // The character the composition is put on, as the project keeps it.
    const ProjectCharacter &character() const { return m_character; }
    void setCharacter(ProjectCharacter character) { m_character = std::move(character); }
    // How the composition was last exported, the starting point of the next export.
    const ExportOptions &exportOptions() const { return m_exportOptions; }
    void setExportOptions(const ExportOptions &options) { m_exportOptions = options; }
    // The database folder and its catalog, as Project keeps them.
    const QString &databaseFolder() const { return m_databaseFolder; }
    const QString &catalogPath() const { return m_catalogPath; }
    void setDatabase(const QString &folder, const QString &catalogPath = {});
    // Where the project was last saved or opened from; empty for a new one.
    const QString &filePath() const { return m_filePath; }
    void setFilePath(const QString &path) { m_filePath = path; }

    // Everything but the storyboard, the graph and the pins from an opened project; the
    // storyboard and the graph its opener puts in place (they need the window's parts).
    void takeSettingsOf(const Project &project);
    // Starts afresh: an empty storyboard, no graph, no pins, no character, default options;
    // the database stays.
    void clear();

    // The project file's content now. Per segment of the storyboard: the results of `results`
    // (the window's model) and the choice, the pin or else the composition's pick, against
    // `database` (none: no results nor choices). revision and modified are the document's
    // (ProjectRecovery asks them).
    Project toProject(const MotionDatabase *database, const SegmentsModel *results,
                      quint64 revision, bool modified) const;

signals:
    // setGraph(): views let go of the graph that goes first, then take the new one.
    void graphAboutToBeReplaced();
    void graphReplaced();

private:
    Storyboard *m_storyboard;
    std::unique_ptr<MotionGraph> m_graph;
    CompositionState m_composition;
    ProjectCharacter m_character;
    ExportOptions m_exportOptions;
    QString m_databaseFolder, m_catalogPath;
    QString m_filePath;
};

} // namespace ms

#include "project/ProjectDocument.h"

#include "database/MotionDatabase.h"
#include "graph/AutoComposer.h"
#include "models/SegmentsModel.h"
#include "project/Storyboard.h"

#include <algorithm>

namespace ms {

ProjectDocument::ProjectDocument(QObject *parent)
    : QObject(parent), m_storyboard(new Storyboard(this))
{
}

ProjectDocument::~ProjectDocument() = default;

void ProjectDocument::setGraph(std::unique_ptr<MotionGraph> graph, CompositionState state)
{
    emit graphAboutToBeReplaced();
    m_graph = std::move(graph);
    m_composition = std::move(state);
    emit graphReplaced();
}

void ProjectDocument::setPin(int segment, const SearchResult &result)
{
    m_composition.pins[segment] = result;
}

void ProjectDocument::clearPin(int segment)
{
    m_composition.pins.erase(segment);
}

void ProjectDocument::clearPins()
{
    m_composition.pins.clear();
}

void ProjectDocument::setDatabase(const QString &folder, const QString &catalogPath)
{
    m_databaseFolder = folder;
    m_catalogPath = catalogPath;
}

void ProjectDocument::takeSettingsOf(const Project &project)
{
    m_character = project.character();
    m_exportOptions = project.exportOptions();
    m_databaseFolder = project.databaseFolder();
    m_catalogPath = project.catalogPath();
    m_filePath = project.filePath();
}

void ProjectDocument::clear()
{
    m_storyboard->reset({});
    setGraph(nullptr);
    m_character = {};
    m_exportOptions = {};
    m_filePath.clear();
}

Project ProjectDocument::toProject(const MotionDatabase *database, const SegmentsModel *results,
                                   quint64 revision, bool modified) const
{
    Project project;
    project.setSketch(m_storyboard->sketch());
    project.setDatabase(m_databaseFolder, m_catalogPath);
    project.setGraph(m_graph ? *m_graph : MotionGraph());
    project.setCharacter(m_character);
    project.setExportOptions(m_exportOptions);
    if (database) {
        // Segments the search has not caught up with (a sketch edited a moment ago) have no
        // results yet, and their choices are their pins alone.
        const int searched = std::min(project.segmentCount(), results ? results->rowCount() : 0);
        for (int s = 0; s < searched; ++s)
            project.setResults(s, *database, results->results(s));
        // The composer's pick where nothing is pinned; a pin's rank is its place among the
        // segment's results (0 while they have not come).
        if (const Composition *composed = m_composition.composition.get())
            for (size_t s = 0; s < composed->segments.size(); ++s)
                project.setChosen(int(s),
                                  ProjectResult::fromSearch(*database, composed->segments[s].result,
                                                            composed->segments[s].candidate + 1));
        for (const auto &[segment, pin] : m_composition.pins) {
            const int rank =
                segment < searched ? indexOfSpan(results->results(segment), pin) + 1 : 0;
            project.setChosen(segment, ProjectResult::fromSearch(*database, pin, rank));
        }
    }
    project.markSaved(m_filePath);
    project.stamp(revision, modified);
    return project;
}

} // namespace ms

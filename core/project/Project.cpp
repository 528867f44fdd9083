#include "project/Project.h"

#include "database/MotionDatabase.h"
#include "graph/AutoComposer.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace ms {

namespace {

// path relative to folder when it lies inside it, else nothing.
std::optional<QString> inside(const QString &folder, const QString &path)
{
    if (folder.isEmpty() || path.isEmpty() || QDir::isRelativePath(path))
        return std::nullopt;
    const QString relative = QDir(folder).relativeFilePath(path);
    if (relative.startsWith(u"../"_qs) || relative == u".."_qs || QDir::isAbsolutePath(relative))
        return std::nullopt;
    return relative;
}

} // namespace

ProjectResult ProjectResult::fromSearch(const MotionDatabase &database, const SearchResult &result,
                                        int rank)
{
    ProjectResult r;
    if (result.motion >= 0 && result.motion < database.motionCount()) {
        r.path = database.motion(result.motion).path;
        r.take = database.motion(result.motion).take;
    }
    r.rank = rank;
    r.cost = result.cost;
    r.startFrame = result.startFrame;
    r.endFrame = result.endFrame;
    r.matches = result.matches;
    return r;
}

std::optional<SearchResult> ProjectResult::toSearch(const MotionDatabase &database) const
{
    const int motion = database.indexOf(path, take);
    if (motion < 0)
        return std::nullopt;
    return SearchResult{motion, cost, startFrame, endFrame, matches};
}

void Project::setSketch(Sketch sketch)
{
    m_sketch = std::move(sketch);
    m_segments.resize(m_sketch.effectiveSegments().size());
    m_currentSegment = std::clamp(m_currentSegment, 0, segmentCount() - 1);
    touch();
}

void Project::setChosen(int segment, std::optional<ProjectResult> chosen)
{
    if (segment < 0 || segment >= segmentCount())
        return;
    m_segments[size_t(segment)].chosen = std::move(chosen);
    touch();
}

void Project::setResults(int segment, std::vector<ProjectResult> results)
{
    if (segment < 0 || segment >= segmentCount())
        return;
    m_segments[size_t(segment)].results = std::move(results);
    touch();
}

void Project::setResults(int segment, const MotionDatabase &database,
                         const std::vector<SearchResult> &results)
{
    std::vector<ProjectResult> kept;
    kept.reserve(results.size());
    for (size_t i = 0; i < results.size(); ++i)
        kept.push_back(ProjectResult::fromSearch(database, results[i], int(i) + 1));
    setResults(segment, std::move(kept));
}

void Project::applyComposition(const MotionDatabase &database, const Composition &composition)
{
    for (size_t s = 0; s < composition.segments.size(); ++s) {
        const SegmentChoice &c = composition.segments[s];
        setChosen(int(s), ProjectResult::fromSearch(database, c.result, c.candidate + 1));
    }
    setGraph(composition.graph);
    setCharacter(ProjectCharacter::of(composition.character.get()));
}

ProjectCharacter ProjectCharacter::of(const Character *character)
{
    ProjectCharacter c;
    if (!character)
        return c;
    // A character read from a rig file has an absolute path; one taken from the database has
    // the clip's database path.
    const bool fromDatabase = QDir::isRelativePath(character->path());
    c.file = fromDatabase ? QString() : character->path();
    c.databaseClip = fromDatabase ? character->path() : QString();
    c.take = character->take();
    c.referenceFrame = character->referenceFrame();
    return c;
}

void Project::setCharacter(ProjectCharacter character)
{
    if (!character.file.isEmpty())
        character.file = QDir::cleanPath(QFileInfo(character.file).absoluteFilePath());
    m_character = std::move(character);
    touch();
}

void Project::setExportOptions(const ExportOptions &options)
{
    m_exportOptions = options;
    touch();
}

void Project::setGraph(MotionGraph graph)
{
    m_graph = std::move(graph);
    touch();
}

void Project::setDatabase(const QString &folder, const QString &catalogPath)
{
    // Clean, so that a path read back from its relative form compares equal.
    auto absolute = [](const QString &path) {
        return path.isEmpty() ? QString() : QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    };
    m_databaseFolder = absolute(folder);
    m_catalogPath = absolute(catalogPath);
    touch();
}

void Project::relocateDatabase(const QString &newFolder)
{
    const QString old = m_databaseFolder;
    const QString folder = QFileInfo(newFolder).absoluteFilePath();
    // A catalog kept inside the data (a custom name next to the default one) moved with it; one
    // elsewhere (the user's cache) did not.
    QString catalog = m_catalogPath;
    if (const std::optional<QString> relative = inside(old, catalog))
        catalog = QDir(folder).filePath(*relative);
    // Clip nodes normally name database motions relative to the folder and need nothing; one
    // that names a file inside the old folder by its absolute path is made relative, so that it
    // follows this move and any later one.
    for (const GraphNode &node : std::vector<GraphNode>(m_graph.nodes())) {
        if (node.kind != NodeKind::Clip)
            continue;
        if (const std::optional<QString> relative = inside(old, node.stringParameter(u"path"_qs)))
            (void)m_graph.setParameter(node.id, u"path"_qs, *relative);
    }
    setDatabase(folder, catalog);
}

void Project::setCurrentSegment(int segment)
{
    m_currentSegment = std::clamp(segment, 0, segmentCount() - 1);
}

void Project::setPlayheadFrame(int frame)
{
    m_playheadFrame = std::max(0, frame);
}

void Project::markSaved(const QString &path)
{
    m_filePath = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    m_savedRevision = m_revision;
}

} // namespace ms

#pragma once

#include "graph/MotionGraph.h"
#include "io/ExportOptions.h"
#include "search/SearchEngine.h"
#include "sketch/Sketch.h"

#include <QString>

#include <optional>
#include <utility>
#include <vector>

namespace ms {

class Character;
class MotionDatabase;
struct Composition;

// A search result as a project keeps it: by the motion's database-relative path and take, not
// by its index in the database, which changes whenever the folder is indexed again.
struct ProjectResult
{
    QString path; // relative to the database folder
    int take = 0;
    int rank = 0; // 1-based place in the segment's results when it was chosen; 0: unknown
    double cost = 0;
    int startFrame = 0, endFrame = 0;         // the matched span
    std::vector<std::pair<int, int>> matches; // (query keyframe, frame)

    static ProjectResult fromSearch(const MotionDatabase &database, const SearchResult &result,
                                    int rank = 0);
    // The result against an open database, or nothing when the database no longer holds the
    // motion (the folder changed since the project was saved).
    std::optional<SearchResult> toSearch(const MotionDatabase &database) const;
    bool operator==(const ProjectResult &) const = default;
};

// The rig the composition is put on: an animator's rig file (absolute), or a database clip
// (relative to the database folder) whose skeleton the clips met on. Neither: the clips' own.
struct ProjectCharacter
{
    QString file;
    QString databaseClip;
    int take = 0;
    int referenceFrame = -1; // of the rig file: its reference pose; -1 found (T- or A-pose)
    bool isEmpty() const { return file.isEmpty() && databaseClip.isEmpty(); }
    // Where a character came from, as a project keeps it (none for null).
    static ProjectCharacter of(const Character *character);
    bool operator==(const ProjectCharacter &) const = default;
};

// What the user did with one segment of the sketch.
struct ProjectSegment
{
    std::optional<ProjectResult> chosen;
    std::vector<ProjectResult> results; // the last results list, when kept
    bool operator==(const ProjectSegment &) const = default;
};

// Everything a .msproj holds (DESIGN.md, "Editing and generation"): the sketch, per segment
// the chosen result and the last results, the node graph, the database and the UI state worth
// reopening with. Paths are held absolute; ProjectFile makes them relative to the project file
// where it can. Every change of content goes through a setter and bumps revision() (the UI
// state does not), so the app can tell when to autosave (ProjectRecovery) and whether closing
// loses anything (isModified()).
class Project
{
public:
    Project() = default;

    const Sketch &sketch() const { return m_sketch; }
    // The segments list follows the sketch's segments: choices of segments that still exist
    // are kept, those of segments that are gone are dropped.
    void setSketch(Sketch sketch);

    // One per sketch.effectiveSegments().
    const std::vector<ProjectSegment> &segments() const { return m_segments; }
    int segmentCount() const { return int(m_segments.size()); }
    // Out-of-range segments are ignored: the caller's segment list was older than the sketch.
    void setChosen(int segment, std::optional<ProjectResult> chosen);
    void setResults(int segment, std::vector<ProjectResult> results);
    void setResults(int segment, const MotionDatabase &database,
                    const std::vector<SearchResult> &results);
    // The composer's choice per segment and its graph (the "Generate" button, compose --project).
    void applyComposition(const MotionDatabase &database, const Composition &composition);

    const MotionGraph &graph() const { return m_graph; }
    void setGraph(MotionGraph graph);

    const ProjectCharacter &character() const { return m_character; }
    void setCharacter(ProjectCharacter character);
    // How the composition was last exported, the starting point of the next export.
    const ExportOptions &exportOptions() const { return m_exportOptions; }
    void setExportOptions(const ExportOptions &options);
    // For edits made on the graph in place (the node editor's commands); each one must be
    // followed by touch() so that it is saved.
    MotionGraph &graphForEditing() { return m_graph; }

    // The database folder and its catalog, absolute; an empty catalog is the folder's default
    // (MotionDatabase::open's), and only a catalog chosen elsewhere is set here.
    const QString &databaseFolder() const { return m_databaseFolder; }
    const QString &catalogPath() const { return m_catalogPath; }
    void setDatabase(const QString &folder, const QString &catalogPath = {});
    // The database moved (ProjectFile's missingDatabase): the folder becomes newFolder, and a
    // catalog or Clip node file inside the old folder moves with it.
    void relocateDatabase(const QString &newFolder);

    // Where the user was: saved with the project, but not a change of it (playback moves the
    // playhead all the time; that must neither ask "save changes?" nor wake the autosave).
    int currentSegment() const { return m_currentSegment; }
    void setCurrentSegment(int segment);
    int playheadFrame() const { return m_playheadFrame; }
    void setPlayheadFrame(int frame);

    // Where the project was last saved or opened from; empty for a new project.
    const QString &filePath() const { return m_filePath; }

    // Bumped by every change; never goes back, so a saved or autosaved revision names exactly
    // one state of the project.
    quint64 revision() const { return m_revision; }
    void touch() { ++m_revision; }
    bool isModified() const { return m_revision != m_savedRevision; }
    // After a save to (or an open from) path.
    void markSaved(const QString &path);
    // A restored project differs from its file until saved.
    void markModified() { m_savedRevision = ~quint64(0); }
    // A project written from the window's document carries the document's revision and
    // modified state rather than its own.
    void stamp(quint64 revision, bool modified)
    {
        m_revision = revision;
        m_savedRevision = modified ? ~quint64(0) : revision;
    }

private:
    Sketch m_sketch;
    std::vector<ProjectSegment> m_segments{1};
    MotionGraph m_graph;
    ProjectCharacter m_character;
    ExportOptions m_exportOptions;
    QString m_databaseFolder, m_catalogPath;
    int m_currentSegment = 0;
    int m_playheadFrame = 0;
    QString m_filePath;
    quint64 m_revision = 0;
    quint64 m_savedRevision = 0;
};

} // namespace ms

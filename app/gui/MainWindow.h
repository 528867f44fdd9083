#pragma once

#include "SketchComparison.h"
#include "gui/ClipViewer.h"
#include "gui/DatabaseController.h"
#include "gui/ResultsPanel.h"
#include "gui/StoryboardController.h"
#include "models/FrameReference.h"

#include <QMainWindow>

#include <map>
#include <memory>
#include <optional>

class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QUndoStack;

namespace ms {

class ClipListView;
class CompositionController;
class CompositionDocks;
struct Composition;
class DatabaseBrowser;
class DockLayout;
class Motion;
class MotionBeltWidget;
class SegmentChoiceModel;
class MotionDatabase;
class MotionLibraryModel;
class Playback;
class ProjectController;
class SearchResultsModel;
class SegmentsModel;
class SkeletonViewport;
class SketchSearch;
class ProjectDocument;
class FloorPlanView;
class StoryboardPanel;
class TransportBar;
struct SearchResult;

// The search window of the paper: the storyboard of keyframe sketches (left), the clips that
// match it and the database browser (right), the chosen clip played on the skeleton (centre)
// over its Motion Belt. Composition windows of DESIGN.md grow from here.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Loads the first motion of a file; a bad file is reported and the current one stays.
    bool openMotion(const QString &path) { return m_viewer->openMotion(path); }
    // Indexes the folder (new or changed files only, with a progress dialog that can cancel)
    // and searches it from then on; remembered for the next start and in Recent Databases.
    bool openDatabase(const QString &folder) { return m_databases->open(folder); }
    bool openSketch(const QString &path) { return m_sketches->openSketch(path); }
    // The built-in demo library (made on first use when the app has none beside it), and with
    // withSample the sample sketch of a walk then a punch searched over it, its first result
    // playing: a new user's first minute.
    bool openDemo(bool withSample);
    // Composes a new motion from the sketch's segments: the result chosen in each segment, or
    // for segments with none chosen the best of their top results for the transitions
    // (AutoComposer), blended one into the next, as an undo step of the graph; it then plays
    // and Compose ▸ Export writes it.
    bool generate();
    // The composition in the docks while it matches the sketch.
    const Composition *composition() const;
    // Whether no database was ever opened (the first start).
    static bool isFirstStart() { return DatabaseController::isFirstStart(); }
    // A clip's frame as a new storyboard keyframe (query by example), drawn as its stick
    // figure; what a drop on the storyboard and "Use This Pose as Keyframe" do.
    bool usePose(const FrameReference &frame) { return m_sketches->usePose(frame); }
    // Shows database clip `motion` in the 3D view and the belt dock and plays it from
    // startFrame; a search result passes its matched span.
    void previewClip(int motion, int startFrame = 0, int spanStart = -1, int spanEnd = -1);
    // A passing preview of database clip `motion` (the browser's hover): shown and played as
    // previewClip() does, the selection untouched; endHoverPreview() shows again what was shown
    // before (motion, belt, frame, playing or not), unless something else has been shown since.
    void startHoverPreview(int motion);
    void endHoverPreview();
    bool isHoverPreviewing() const { return m_viewer->isPreviewing(); }
    // The shown result's keyframe sketch and matched frame, which View ▸ Side by Side with
    // Sketch shows in the OpenGL viewport; none for anything but a search result.
    const std::optional<SketchComparison> &comparison() const { return m_viewer->comparison(); }
    // Applies the settings (AppSettings) to the window.
    void applySettings();
    // Labels the open database's clips again with its label pattern (DatabaseLabels), indexing
    // it again only when it has to.
    bool relabelDatabase() { return m_databases->relabel(); }

    StoryboardPanel *storyboard() const { return m_storyboard; }
    // The route on the floor and the composed motion's path over it.
    FloorPlanView *floorPlan() const { return m_floorPlan; }
    ClipListView *results() const { return m_resultsPanel->list(); }
    SearchResultsModel *resultsModel() const { return m_resultsPanel->model(); }
    SegmentsModel *segments() const { return m_segments; }
    // Which segment's results the Matching Clips list shows (each row names its best clip).
    QComboBox *segmentChoice() const { return m_resultsPanel->segmentChoice(); }
    SketchSearch *sketchSearch() const { return m_sketchSearch; }
    DatabaseBrowser *browser() const { return m_browser; }
    MotionLibraryModel *library() const { return m_library; }
    const MotionDatabase *database() const { return m_databases->database().get(); }
    // The project the window edits: its storyboard, graph, pins, character.
    ProjectDocument *document() const { return m_document; }
    // The Node Graph and Output docks, and File ▸ Project.
    CompositionDocks *compositionDocks() const { return m_compositionDocks; }
    ProjectController *projects() const { return m_projects; }
    // Per segment, the row of the result chosen with "Use This Clip for Segment N" (an opened
    // project's choices come back here); selecting a result only previews it.
    std::map<int, int> chosen() const;
    CompositionController *composer() const { return m_composer; }

    ClipViewer *viewer() const { return m_viewer; }
    Playback *playback() const { return m_viewer->playback(); }
    SkeletonViewport *view() const { return m_viewer->view(); }
    MotionBeltWidget *motionBelt() const { return m_viewer->belt(); }
    const Motion *motion() const { return m_viewer->motion().get(); }
    QMenu *viewMenu() const { return m_viewMenu; }
    QMenu *recentDatabasesMenu() const { return m_databases->recentMenu(); }

public slots:
    void resetLayout();
    void showSettings();
    void showShortcuts();

protected:
    void closeEvent(QCloseEvent *event) override;
    // QEvent::LanguageChange (Settings ▸ Language): the texts built once are set again.
    void changeEvent(QEvent *event) override;

private:
    void createDocks();
    void createMenus();
    // The texts of the window in the current language: dock titles and tool tips; the menus
    // are built again, createMenus() being the one place that writes their texts and keys.
    void retranslateUi();
    void setDatabase(const std::shared_ptr<const MotionDatabase> &database);
    void showAbout();
    void showResults(int segment, const std::vector<SearchResult> &results);
    void updateSegmentChoice();
    void playResult(const QModelIndex &index);

    ClipViewer *m_viewer = nullptr;
    QUndoStack *m_history = nullptr;       // the document's
    ProjectDocument *m_document = nullptr; // what the project is; m_storyboard shows its storyboard
    CompositionDocks *m_compositionDocks = nullptr;
    CompositionController *m_composer = nullptr;
    ProjectController *m_projects = nullptr;
    QMenu *m_viewMenu = nullptr;
    StoryboardPanel *m_storyboard;
    FloorPlanView *m_floorPlan = nullptr;
    SegmentsModel *m_segments;
    ResultsPanel *m_resultsPanel;
    SketchSearch *m_sketchSearch;
    MotionLibraryModel *m_library;
    DatabaseBrowser *m_browser;
    DatabaseController *m_databases = nullptr;
    StoryboardController *m_sketches = nullptr;
    DockLayout *m_layout = nullptr;
    std::weak_ptr<const Motion> m_composedShown; // the composition last put in the 3D view
    bool m_playComposedFromStart = false;        // Generate: the next output plays from frame 0
    bool m_playFirstResult = false; // the welcome plays the sample's first result when it comes
    QString m_searchSaid;           // what the sketch's search last put in the status bar
};

} // namespace ms

#include "gui/MainWindow.h"

#include "graph/GraphEvaluator.h"

#include "ClipListView.h"
#include "DatabaseBrowser.h"
#include "FloorPlanView.h"
#include "GlSkeletonViewport.h"
#include "MotionBeltWidget.h"
#include "OutputTimeline.h"
#include "SkeletonViewFactory.h"
#include "SkeletonViewport.h"
#include "StoryboardPanel.h"
#include "TranslatedCommand.h"
#include "compose/RouteBend.h"
#include "database/MotionDatabase.h"
#include "demo/DemoLibrary.h"
#include "gui/AppSettings.h"
#include "gui/ClipViewer.h"
#include "gui/CompositionController.h"
#include "gui/CompositionDocks.h"
#include "gui/DatabaseController.h"
#include "gui/DockLayout.h"
#include "gui/ProjectController.h"
#include "gui/ResultComparison.h"
#include "gui/ResultsPanel.h"
#include "gui/SettingsDialog.h"
#include "gui/ShortcutsDialog.h"
#include "gui/SketchSearch.h"
#include "gui/StoryboardController.h"
#include "i18n/Translations.h"
#include "models/FrameNumbering.h"
#include "models/MotionLibraryModel.h"
#include "models/SearchResultsModel.h"
#include "models/SegmentsModel.h"
#include "motion/Motion.h"
#include "motion/Units.h"
#include "playback/Playback.h"
#include "project/ProjectDocument.h"
#include "project/Storyboard.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QUndoStack>

namespace ms {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent), m_storyboard(new StoryboardPanel(this)),
      m_segments(new SegmentsModel(this)), m_resultsPanel(new ResultsPanel(m_segments, this)),
      m_sketchSearch(new SketchSearch(this)), m_library(new MotionLibraryModel(this)),
      m_browser(new DatabaseBrowser(m_library, this))
{
    setWindowTitle(tr("MotionSketch"));
    m_layout = new DockLayout(this);
    m_databases = new DatabaseController(this);
    connect(m_databases, &DatabaseController::databaseChanged, this, &MainWindow::setDatabase);
    m_viewer = new ClipViewer(this);
    setCentralWidget(m_viewer);
    statusBar()->addPermanentWidget(m_viewer->skeletonInfo());
    connect(m_viewer, &ClipViewer::titleChanged, this, &QWidget::setWindowTitle);
    // What the parts say: gone after timeout ms (0: until the next message); empty clears it.
    auto showTimed = [this](const QString &text, int timeout) {
        text.isEmpty() ? statusBar()->clearMessage() : statusBar()->showMessage(text, timeout);
    };
    connect(m_viewer, &ClipViewer::statusMessage, this, showTimed);
    connect(m_databases, &DatabaseController::statusMessage, this, showTimed);
    m_sketches = new StoryboardController(
        m_storyboard, m_sketchSearch, [this] { return database(); }, this);
    connect(m_sketches, &StoryboardController::statusMessage, this, showTimed);

    // The document's one history: strokes, keyframes and graph edits in the order they were
    // made, undone by Edit ▸ Undo wherever the focus is.
    m_history = new QUndoStack(this);
    m_document = new ProjectDocument(this);
    m_storyboard->setStoryboard(m_document->storyboard());
    m_storyboard->setUndoStack(m_history);
    m_compositionDocks = new CompositionDocks(m_document, m_history, this);
    m_composer = new CompositionController(m_compositionDocks, m_document, m_segments, this);
    m_composer->setSketchSearch(m_sketchSearch);
    // A keyframe drawn again after Generate: its Warp bends the clip towards the new drawing at
    // once, without searching again (searching stays Generate's).
    connect(m_sketchSearch, &SketchSearch::readingsChanged, this, [this] {
        std::vector<DrawnPose> drawn;
        for (const KeyframeReading &reading : m_sketchSearch->readings())
            drawn.push_back(reading.drawnPose());
        m_compositionDocks->followDrawings(drawn);
    });
    createDocks();
    // Tabs beside the Motion Belt, which stays in front.
    auto *beltDock = findChild<QDockWidget *>(u"motionBelt"_qs);
    tabifyDockWidget(beltDock, m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Node Graph"),
                                             u"nodeGraph"_qs, m_compositionDocks->graphDock(),
                                             Qt::BottomDockWidgetArea));
    tabifyDockWidget(beltDock,
                     m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Output"), u"output"_qs,
                                   m_compositionDocks->outputDock(), Qt::BottomDockWidgetArea));
    beltDock->raise();
    m_projects = new ProjectController({this, m_document, m_history, m_sketchSearch, m_segments,
                                        m_composer, m_compositionDocks, m_databases});
    auto showStatus = [this](const QString &message) { statusBar()->showMessage(message, 5000); };
    connect(m_compositionDocks, &CompositionDocks::statusMessage, this, showStatus);
    connect(m_projects, &ProjectController::statusMessage, this, showStatus);
    connect(m_composer, &CompositionController::statusMessage, this, showStatus);
    // A new composition plays from the start once its output is evaluated (outputEdited).
    connect(m_composer, &CompositionController::composed, this,
            [this] { m_playComposedFromStart = true; });
    connect(m_compositionDocks->evaluator(), &GraphEvaluator::canceled, this,
            [this] { m_playComposedFromStart = false; });
    connect(m_compositionDocks->timeline(), &OutputTimeline::frameRequested, m_viewer->playback(),
            &Playback::setFrame);
    connect(m_viewer->playback(), &Playback::frameChanged, m_compositionDocks->timeline(),
            &OutputTimeline::setPlayhead);
    connect(m_compositionDocks, &CompositionDocks::outputEdited, this,
            [this](const std::shared_ptr<const ComposedMotion> &output) {
                const bool fromStart = std::exchange(m_playComposedFromStart, false);
                if (!output) {
                    m_floorPlan->setWalkedPath({});
                    return;
                }
                auto motion = std::make_shared<Motion>(output->motion);
                motion->setName(tr("composed"));
                m_floorPlan->setWalkedPath(RouteBend::pelvisPath(*motion));
                // An edit of the composition shown keeps its playhead and playing; a new
                // composition plays from the start (composed).
                Playback *playback = m_viewer->playback();
                const bool edit =
                    m_viewer->motion() && m_viewer->motion() == m_composedShown.lock();
                const int frame = playback->frame();
                const bool playing = playback->isPlaying();
                m_viewer->showMotion(motion, tr("Composed motion"));
                m_composedShown = m_viewer->motion();
                // On the 3D view's floor too: the route the graph walks (a Route node's, which
                // the floor plan may have changed since), and where the pelvis goes over it.
                const double meters = lengthUnitOf(*motion).meters;
                std::vector<Eigen::Vector2d> route, walked;
                if (const MotionGraph *graph = m_document->graph())
                    for (const GraphNode &node : graph->nodes())
                        if (node.kind == NodeKind::Route)
                            for (const Eigen::Vector2d &p :
                                 RouteBend::fromNumbers(node.doubleListParameter(u"points"_qs)))
                                route.push_back(p / meters);
                for (const Eigen::Vector2d &p : m_floorPlan->walkedPath())
                    walked.push_back(p / meters);
                m_viewer->view()->setFloorPaths(std::move(route), std::move(walked));
                m_viewer->showBeltOf(m_viewer->motion(), QString());
                if (fromStart) {
                    if (database())
                        m_viewer->setPath(QDir(database()->folder()).filePath(u"composed.bvh"_qs));
                    playback->setFrame(0);
                    playback->play();
                } else if (edit) {
                    playback->setFrame(frame);
                    if (playing)
                        playback->play();
                }
            });
    createMenus();
    applySettings();

    // The belt (and the docks tabbed with it) a strip under the 3D view, which keeps the height.
    resizeDocks({beltDock}, {190}, Qt::Vertical);
    // The storyboard as wide as its drawing tools, which a narrower panel hides behind ».
    if (auto *storyboardDock = findChild<QDockWidget *>(u"storyboard"_qs))
        resizeDocks({storyboardDock}, {m_storyboard->sizeHint().width()}, Qt::Horizontal);
    m_layout->restore();
    statusBar()->showMessage(tr("Open a motion database (File ▸ Open Database), then draw a "
                                "stick figure in the storyboard or drop a clip's pose on it"));
    m_databases->reopenLast();
}

MainWindow::~MainWindow()
{
    // The Database panel, hidden as the docks go, ends a hover preview: showing again what was
    // shown, in a window whose members are going, crashed.
    disconnect(m_browser, nullptr, this, nullptr);
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange && m_composer)
        retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::retranslateUi()
{
    TranslatedCommand::retranslate(m_history); // before the undo actions are made again
    m_layout->retranslate();
    m_resultsPanel->retranslateUi();
    m_composer->retranslate();
    m_viewer->refreshText(); // the texts the views paint
    if (menuBar()->actions().isEmpty())
        return; // the first call, from createDocks(): the menus are not there yet
    const QList<QAction *> menus = menuBar()->actions();
    menuBar()->clear();
    for (QAction *menu : menus)
        if (menu->menu())
            menu->menu()->deleteLater(); // and with it the actions it owns
    createMenus();
}

void MainWindow::createDocks()
{
    m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Storyboard"), QStringLiteral("storyboard"),
                  m_storyboard, Qt::LeftDockWidgetArea);
    m_resultsPanel->setUseAction(m_composer->useAction());
    m_composer->attachResults(results(), segmentChoice());
    QDockWidget *resultsDock =
        m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Matching Clips"),
                      QStringLiteral("results"), m_resultsPanel, Qt::RightDockWidgetArea);
    QDockWidget *browser =
        m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Database"), QStringLiteral("database"),
                      m_browser, Qt::RightDockWidgetArea);
    tabifyDockWidget(resultsDock, browser);
    // The route the motion walks, drawn on the floor seen from above, with the sketch's edits.
    m_floorPlan = new FloorPlanView(this);
    m_floorPlan->setStoryboard(m_document->storyboard());
    m_floorPlan->setUndoStack(m_history);
    m_floorPlan->setCurrentKeyframe(m_storyboard->currentKeyframe());
    connect(m_storyboard, &StoryboardPanel::currentKeyframeChanged, m_floorPlan,
            &FloorPlanView::setCurrentKeyframe);
    tabifyDockWidget(resultsDock, m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Floor Plan"),
                                                QStringLiteral("floorPlan"), m_floorPlan,
                                                Qt::RightDockWidgetArea));
    resultsDock->raise();
    // The shown clip's Motion Belt under the 3D view, its playhead the player's.
    m_layout->add(QT_TRANSLATE_NOOP("ms::DockLayout", "Motion Belt"), QStringLiteral("motionBelt"),
                  m_viewer->belt(), Qt::BottomDockWidgetArea);
    // The side panels run the window's height; the belt sits under the 3D view alone.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    connect(m_viewer->belt(), &MotionBeltWidget::poseRequested, this, &MainWindow::usePose);
    connect(m_sketchSearch, &SketchSearch::resultsReady, this, &MainWindow::showResults);
    // The reading's complaint ("keyframe 2: no second leg found") goes once it no longer holds.
    connect(m_sketchSearch, &SketchSearch::message, this, [this](const QString &text) {
        if (!text.isEmpty())
            statusBar()->showMessage(text);
        else if (statusBar()->currentMessage() == m_searchSaid)
            statusBar()->clearMessage();
        m_searchSaid = text;
    });
    connect(results()->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &MainWindow::playResult);
    connect(results(), &ClipListView::poseRequested, this, &MainWindow::usePose);
    connect(m_browser, &DatabaseBrowser::clipChosen, this,
            [this](int motion) { previewClip(motion); });
    connect(m_browser, &DatabaseBrowser::poseRequested, this, &MainWindow::usePose);
    connect(m_browser, &DatabaseBrowser::hoverPreviewRequested, this,
            &MainWindow::startHoverPreview);
    connect(m_browser, &DatabaseBrowser::hoverPreviewEnded, this, &MainWindow::endHoverPreview);
    connect(m_sketchSearch, &SketchSearch::segmentsChanged, this, &MainWindow::updateSegmentChoice);
    connect(m_storyboard, &StoryboardPanel::currentKeyframeChanged, m_resultsPanel,
            &ResultsPanel::showSegmentOfKeyframe);
    updateSegmentChoice();
    retranslateUi();
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    m_projects->addActions(file);
    file->addSeparator();
    m_databases->addActions(file);
    file->addSeparator();
    m_sketches->addFileActions(file);
    file->addSeparator();
    m_viewer->addFileActions(file);
    file->addSeparator();
    file->addAction(tr("&Character…"), m_compositionDocks, &CompositionDocks::chooseCharacter)
        ->setToolTip(tr("The rig found motions are put on: any humanoid FBX, glTF, BVH or "
                        "Collada file"));
    QMenu *recentCharacters = file->addMenu(tr("Recent C&haracters"));
    connect(recentCharacters, &QMenu::aboutToShow, this, [this, recentCharacters] {
        fillRecentMenu(
            recentCharacters, CompositionDocks::recentCharacters(),
            {tr("%1 (missing)"), tr("This file cannot be found"), tr("Character missing"),
             tr("%1 is no longer there; it is removed from the recent characters."),
             tr("Remove Missing Files"), tr("Clear Menu")},
            [this](const QString &path) { m_compositionDocks->useCharacter(path); }, this);
    });
    file->addAction(tr("&Without a Character"), this,
                    [this] { m_compositionDocks->setCharacter({}); })
        ->setToolTip(tr("Play and export the clips on their own skeleton"));
    file->addSeparator();
    file->addAction(tr("Se&ttings…"), QKeySequence(tr("Ctrl+,")), this, &MainWindow::showSettings)
        ->setMenuRole(QAction::PreferencesRole);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    // Owned by the menu, so that retranslateUi() removes them with it.
    QAction *undo = m_history->createUndoAction(edit, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_history->createRedoAction(edit, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Find Clip…"), QKeySequence::Find, this, [this] {
        if (QDockWidget *dock = m_layout->dockOf(m_browser)) {
            dock->show();
            dock->raise();
        }
        m_browser->filterField()->setFocus();
        m_browser->filterField()->selectAll();
    });

    QMenu *sketch = menuBar()->addMenu(tr("&Storyboard"));
    sketch->addAction(tr("&New Keyframe"), QKeySequence(tr("Ctrl+K")), m_storyboard,
                      &StoryboardPanel::addKeyframe);
    sketch->addAction(tr("&Duplicate Keyframe"), QKeySequence(tr("Ctrl+D")), m_storyboard,
                      &StoryboardPanel::duplicateKeyframe);
    sketch->addAction(tr("&Remove Keyframe"), QKeySequence(tr("Ctrl+Del")), m_storyboard,
                      &StoryboardPanel::removeKeyframe);
    sketch->addSeparator();
    sketch->addAction(tr("Ne&xt Keyframe"), QKeySequence(tr("Alt+Right")), m_storyboard,
                      &StoryboardPanel::nextKeyframe);
    sketch->addAction(tr("&Previous Keyframe"), QKeySequence(tr("Alt+Left")), m_storyboard,
                      &StoryboardPanel::previousKeyframe);
    sketch->addSeparator();
    sketch->addAction(tr("&Search Now"), QKeySequence::Refresh, m_sketchSearch,
                      &SketchSearch::searchNow);

    QMenu *compose = menuBar()->addMenu(tr("&Compose"));
    compose
        ->addAction(tr("&Generate Motion"), QKeySequence(tr("Ctrl+G")), this, &MainWindow::generate)
        ->setToolTip(tr("A clip per segment (the one you chose, or the best fit), blended one "
                        "into the next"));
    compose->addAction(m_composer->useAction());
    // The graph's output, edits included, whatever clip is on screen.
    compose->addAction(tr("&Export Composed Motion…"), this, [this] {
        m_compositionDocks->finishEvaluation();
        // Generate only when there is nothing composed yet: a graph that fails says why.
        if (!m_compositionDocks->graph()) {
            generate();
            m_compositionDocks->finishEvaluation();
        }
        if (m_compositionDocks->output())
            m_compositionDocks->exportOutput();
    });

    QMenu *playMenu = menuBar()->addMenu(tr("&Playback"));
    m_viewer->addPlaybackActions(playMenu);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_layout->addToggleActions(m_viewMenu);
    m_viewMenu->addSeparator();
    m_viewMenu->setToolTipsVisible(true);
    if (QAction *sideBySide = m_viewer->view()->sideBySideAction()) {
        m_viewMenu->addAction(sideBySide); // the viewport's: enabled while it has a comparison
    } else {
        QString why;
        glViewportAvailable(&why);
        // The viewport's own words (and their translation) for the entry it would give.
        QAction *none = m_viewMenu->addAction(GlSkeletonViewport::tr("&Side by Side with Sketch"));
        none->setEnabled(false);
        none->setToolTip(
            tr("Needs the OpenGL 3D view; this one is drawn without it (%1)").arg(why));
    }
    m_viewMenu->addAction(tr("&Reset Layout"), this, &MainWindow::resetLayout);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("Open the &Demo Library"), this, [this] { openDemo(false); });
    help->addAction(tr("Try the &Sample Sketch"), this, [this] { openDemo(true); });
    help->addSeparator();
    help->addAction(tr("&Keyboard Shortcuts"), QKeySequence::HelpContents, this,
                    &MainWindow::showShortcuts);
    help->addAction(tr("&About MotionSketch"), this, &MainWindow::showAbout)
        ->setMenuRole(QAction::AboutRole);
}

void MainWindow::applySettings()
{
    m_sketchSearch->setTop(AppSettings::searchTop());
    results()->setBeltHeight(AppSettings::beltHeight());
    m_browser->view()->setBeltHeight(AppSettings::beltHeight());
    if (FrameNumbering::base() != AppSettings::frameBase()) {
        FrameNumbering::setBase(AppSettings::frameBase());
        resultsModel()->refreshText();
        m_viewer->refreshText();
    }
}

void MainWindow::showSettings()
{
    SettingsDialog dialog(this, database());
    const int top = AppSettings::searchTop();
    const QString language = AppSettings::language();
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (AppSettings::language() != language)
        Translations::apply(AppSettings::language()); // every window retranslates itself
    applySettings();
    if (AppSettings::searchTop() != top)
        m_sketchSearch->searchNow();
    statusBar()->showMessage(tr("Settings saved"), 3000);
    if (dialog.labelPatternChanged())
        relabelDatabase();
}

void MainWindow::showShortcuts()
{
    ShortcutsDialog dialog(menuBar(), this);
    dialog.exec();
}

void MainWindow::resetLayout()
{
    m_layout->reset();
    statusBar()->showMessage(tr("Panels back in their places"), 3000);
}

void MainWindow::startHoverPreview(int motion)
{
    m_viewer->preview(m_projects->baseTitle(), [this, motion] { previewClip(motion); });
}

void MainWindow::endHoverPreview()
{
    if (const std::optional<QString> title = m_viewer->endPreview()) {
        setWindowTitle(*title);
        statusBar()->clearMessage();
    }
}

bool MainWindow::generate()
{
    return m_composer->generate();
}

const Composition *MainWindow::composition() const
{
    return m_compositionDocks->isStale() ? nullptr : m_compositionDocks->composition();
}

std::map<int, int> MainWindow::chosen() const
{
    return m_composer->chosenRows();
}

void MainWindow::showAbout()
{
    QMessageBox::about(
        this, tr("About MotionSketch"),
        tr("<b>MotionSketch %1</b><p>Draw a few stick-figure keyframes, find matching motion "
           "capture, and assemble it into new motion. After Kaihara, Taki, Saito and "
           "Nakajima, <i>Motion Data Generation from Database Using Sketch Interface</i>, and "
           "Yasuda et al.'s Motion Belts.</p><p>Built with Qt %2 (running on Qt %3).</p>"
           "<p>MotionSketch is free software under the MIT licence. Qt is used under the "
           "LGPL v3. Motion databases keep their own licences: the Bandai Namco Research "
           "datasets are CC BY-NC 4.0, for non-commercial use only.</p>")
            .arg(QCoreApplication::applicationVersion(), QStringLiteral(QT_VERSION_STR),
                 QString::fromLatin1(qVersion())));
}

void MainWindow::setDatabase(const std::shared_ptr<const MotionDatabase> &database)
{
    m_composer->setDatabase(database);
    m_resultsPanel->setDatabase(database);
    m_segments->clearResults();
    m_library->setDatabase(database);
    m_sketchSearch->setDatabase(database);
    if (database)
        setWindowTitle(tr("%1 — MotionSketch").arg(QDir(database->folder()).dirName()));
}

void MainWindow::updateSegmentChoice()
{
    m_segments->setSegments(m_sketchSearch->segments());
    m_resultsPanel->updateSegments();
}

void MainWindow::showResults(int segment, const std::vector<SearchResult> &results)
{
    if (segment < 0)
        return;
    const bool played = m_resultsPanel->setResults(segment, results, m_playFirstResult);
    m_composer->keepChoiceAmongResults(segment);
    if (played)
        m_playFirstResult = false;
}

bool MainWindow::openDemo(bool withSample)
{
    QString error;
    const QString folder = DemoLibrary::find(&error);
    if (folder.isEmpty()) {
        statusBar()->showMessage(tr("The demo library cannot be made: %1").arg(error));
        return false;
    }
    if (!openDatabase(folder))
        return false;
    if (!withSample)
        return true;
    m_playFirstResult = true;
    if (!openSketch(QStringLiteral(":/samples/walk_then_punch.json"))) {
        m_playFirstResult = false;
        return false;
    }
    statusBar()->showMessage(
        tr("A sample sketch, a walk then a punch, searched over the demo library: choose a "
           "clip to play it, draw your own keyframes, or open your motion database (File ▸ "
           "Open Database)"));
    return true;
}

void MainWindow::playResult(const QModelIndex &index)
{
    if (!index.isValid() || !database())
        return;
    const SearchResult &result = resultsModel()->result(index.row());
    previewClip(result.motion, result.startFrame, result.startFrame, result.endFrame);
    const Sketch &read = m_sketchSearch->readSketch();
    const std::vector<std::vector<int>> segments = read.effectiveSegments();
    const int segment = m_resultsPanel->currentSegment();
    if (segment >= 0 && segment < int(segments.size()))
        m_viewer->setComparison(resultComparison(read, m_sketchSearch->readings(),
                                                 segments[size_t(segment)], result,
                                                 m_storyboard->currentKeyframe()));
}

void MainWindow::previewClip(int motion, int startFrame, int spanStart, int spanEnd)
{
    if (!database() || motion < 0 || motion >= database()->motionCount())
        return;
    // The belt the database panel built from the database's key poses (its model holds the
    // database), instead of analysing the file again.
    MotionBelt belt = m_library->belt(motion);
    belt.spanStart = spanStart;
    belt.spanEnd = spanEnd;
    m_viewer->showClip(*database(), motion, belt, startFrame);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    m_layout->save();
    event->accept();
}

} // namespace ms

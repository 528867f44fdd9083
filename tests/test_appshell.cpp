// The window's shell as an animator meets it: a real database's labels set in Settings, recent
// projects, a clip previewed by resting the mouse on it in the Database panel, and a played
// result compared side by side with its keyframe sketch.

#include "ClipListView.h"
#include "DatabaseBrowser.h"
#include "GlSkeletonViewport.h"
#include "GlTestMain.h"
#include "MotionBeltDelegate.h"
#include "MotionBeltWidget.h"
#include "SkeletonViewport.h"
#include "SketchPoseView.h"
#include "StoryboardPanel.h"
#include "TestData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "gui/DatabaseLabels.h"
#include "gui/MainWindow.h"
#include "gui/ProjectController.h"
#include "gui/RecentProjects.h"
#include "gui/SettingsDialog.h"
#include "gui/SketchSearch.h"
#include "i18n/Translations.h"
#include "io/BvhWriter.h"
#include "models/ClipFilterModel.h"
#include "models/ModelRoles.h"
#include "models/MotionLibraryModel.h"
#include "models/SearchResultsModel.h"
#include "models/SegmentsModel.h"
#include "motion/ForwardKinematics.h"
#include "motion/Motion.h"
#include "playback/Playback.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QScopeGuard>
#include <QScrollBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolTip>

using namespace ms;

class TestAppShell : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void labelPatternRelabelsTheDatabase();
    void fileNamesSuggestLabels();
    void recentProjectsReopen();
    void browserHoverPreviewsAndRestores();
    void sideBySideComparesTheMatchedPose();
    void bandaiSearchKeepsTheWindowResponsive();

private:
    // Synthetic walks named walk_40, walk_60 and run_90 (frames) in a folder of their own.
    QString library(const QString &name);

    QTemporaryDir m_dir;
};

void TestAppShell::initTestCase()
{
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_qs));
    QCoreApplication::setOrganizationName(u"MotionSketchTest"_qs);
    QCoreApplication::setApplicationName(u"AppShell"_qs);
    // As the app starts: English with its plural forms, so the screenshot shows "20 clips", not
    // the source text's "20 clip(s)".
    Translations::apply(u"en"_qs);
}

QString TestAppShell::library(const QString &name)
{
    const QString folder = m_dir.filePath(name);
    QDir().mkpath(folder);
    for (const auto &[clip, frames] :
         {std::pair{u"walk_40"_qs, 40}, std::pair{u"walk_60"_qs, 60}, std::pair{u"run_90"_qs, 90}})
        BvhWriter::writeFile(test::syntheticWalk(frames, 30), folder + u'/' + clip + u".bvh"_qs);
    return folder;
}

namespace {

QStringList labels(const MotionDatabase &db)
{
    QStringList all;
    for (const DatabaseMotion &m : db.motions())
        all << QFileInfo(m.path).completeBaseName() + u'=' + m.label;
    all.sort();
    return all;
}

QAction *actionNamed(QMenu *menu, const QString &text)
{
    for (QAction *action : menu->actions())
        if (action->text().remove(u'&') == text)
            return action;
    return nullptr;
}

} // namespace

// Settings ▸ Labels of a database: the pattern is previewed on its clips, an invalid one keeps
// the dialog open, accepting relabels the open database; the pattern is kept for that folder
// alone and used when it is opened (indexed) again, and a folder indexed by the CLI with a
// pattern keeps its labels when the window opens it.
void TestAppShell::labelPatternRelabelsTheDatabase()
{
    const QString folder = library(u"labels"_qs);
    MainWindow window;
    window.show();
    QVERIFY(window.openDatabase(folder));
    QCOMPARE(labels(*window.database()),
             (QStringList{u"run_90="_qs, u"walk_40="_qs, u"walk_60="_qs}));

    bool checked = false;
    QTimer::singleShot(0, this, [&] {
        auto *dialog = qobject_cast<SettingsDialog *>(QApplication::activeModalWidget());
        // A failed check must not leave the dialog waiting for ever.
        const auto close = qScopeGuard([&] {
            if (!checked && dialog)
                dialog->reject();
        });
        QVERIFY(dialog && dialog->labelPatternField());
        dialog->labelPatternField()->setText(u"(unclosed"_qs);
        QVERIFY2(dialog->labelPreview()->text().contains(u"valid"_qs),
                 qPrintable(dialog->labelPreview()->text()));
        dialog->accept();
        QVERIFY(dialog->isVisible()); // refused
        dialog->labelPatternField()->setText(u"^(?<label>[a-z]+)_"_qs);
        QVERIFY2(dialog->labelPreview()->text().contains(u"3 of 3"_qs),
                 qPrintable(dialog->labelPreview()->text()));
        QVERIFY2(dialog->labelPreview()->text().contains(u"→ run"_qs),
                 qPrintable(dialog->labelPreview()->text()));
        dialog->accept();
        checked = true;
    });
    window.showSettings();
    QVERIFY(checked);
    QCOMPARE(labels(*window.database()),
             (QStringList{u"run_90=run"_qs, u"walk_40=walk"_qs, u"walk_60=walk"_qs}));
    // The browser filters by the new labels.
    window.browser()->filterField()->setText(u"walk"_qs);
    QCOMPARE(window.browser()->proxy()->rowCount(), 2);
    window.browser()->filterField()->clear();
    QCOMPARE(DatabaseLabels::pattern(folder), u"^(?<label>[a-z]+)_"_qs);

    // Another folder has no pattern of its own; opening the first one again keeps its labels.
    const QString other = library(u"other"_qs);
    QCOMPARE(DatabaseLabels::pattern(other), QString());
    QVERIFY(window.openDatabase(other));
    QCOMPARE(window.database()->motion(0).label, QString());
    QVERIFY(window.openDatabase(folder));
    QCOMPARE(labels(*window.database()),
             (QStringList{u"run_90=run"_qs, u"walk_40=walk"_qs, u"walk_60=walk"_qs}));

    // motionsketch-cli index --label-pattern, then the window: the labels stay.
    const QString cli = library(u"cli"_qs);
    IndexOptions options;
    options.labelPattern = u"_(?<label>\\d+)$"_qs;
    QVERIFY(MotionIndexer::index(cli, options).ok());
    QVERIFY(window.openDatabase(cli));
    QCOMPARE(labels(*window.database()),
             (QStringList{u"run_90=90"_qs, u"walk_40=40"_qs, u"walk_60=60"_qs}));
    QCOMPARE(DatabaseLabels::pattern(cli), options.labelPattern);
}

// A library first opened with no labels and no pattern takes its labels from its file names
// when they have a word for it, as if the pattern were chosen in Settings (where it shows);
// a folder whose user chose "no pattern" keeps its clips unlabelled.
void TestAppShell::fileNamesSuggestLabels()
{
    auto libraryOf = [this](const QString &name, const QStringList &clips) {
        const QString folder = m_dir.filePath(name);
        QDir().mkpath(folder);
        for (const QString &clip : clips)
            BvhWriter::writeFile(test::syntheticWalk(20, 30), folder + u'/' + clip + u".bvh"_qs);
        return folder;
    };
    const QStringList clips = {u"walk_fast_01"_qs, u"walk_slow_02"_qs, u"run_fast_03"_qs,
                               u"run_slow_04"_qs,  u"jump_high_05"_qs, u"jump_low_06"_qs};
    const QString named = libraryOf(u"named"_qs, clips);
    MainWindow window;
    window.show();
    QVERIFY(window.openDatabase(named));
    QCOMPARE(
        labels(*window.database()),
        (QStringList{u"jump_high_05=jump"_qs, u"jump_low_06=jump"_qs, u"run_fast_03=run"_qs,
                     u"run_slow_04=run"_qs, u"walk_fast_01=walk"_qs, u"walk_slow_02=walk"_qs}));
    QCOMPARE(DatabaseLabels::pattern(named), u"^(?<label>[^_]+)"_qs);

    const QString declined = libraryOf(u"declined"_qs, clips);
    DatabaseLabels::setPattern(declined, QString());
    QVERIFY(window.openDatabase(declined));
    QCOMPARE(window.database()->motion(0).label, QString());
}

// File ▸ Open Recent Project lists the projects saved and opened, newest first, and opens
// them; a project that has gone is greyed until removed.
void TestAppShell::recentProjectsReopen()
{
    RecentProjects::paths().clear();
    const QString first = m_dir.filePath(u"first.msproj"_qs);
    const QString second = m_dir.filePath(u"second.msproj"_qs);
    {
        MainWindow window;
        QVERIFY(window.projects()->saveTo(first));
        window.storyboard()->addKeyframe();
        window.storyboard()->addKeyframe();
        QVERIFY(window.projects()->saveTo(second));
    }
    QCOMPARE(RecentProjects::paths().list(), (QStringList{second, first}));

    MainWindow window;
    window.show();
    QMenu *recent = window.projects()->recentMenu();
    QVERIFY(recent);
    emit recent->aboutToShow();
    QAction *entry = actionNamed(recent, QDir::toNativeSeparators(second));
    QVERIFY(entry && entry->isEnabled());
    QVERIFY(actionNamed(recent, QDir::toNativeSeparators(first)));
    entry->trigger();
    QCOMPARE(window.projects()->project().filePath(), second);
    QCOMPARE(window.storyboard()->sketch().keyframes.size(), size_t(3));
    QVERIFY(window.windowTitle().startsWith(u"second"_qs));

    // Opening one puts it first.
    emit recent->aboutToShow();
    actionNamed(recent, QDir::toNativeSeparators(first))->trigger();
    QCOMPARE(window.projects()->project().filePath(), first);
    QCOMPARE(RecentProjects::paths().list(), (QStringList{first, second}));

    QVERIFY(QFile::remove(second));
    emit recent->aboutToShow();
    QAction *gone = nullptr;
    for (QAction *action : recent->actions())
        if (action->text().contains(QDir::toNativeSeparators(second)))
            gone = action;
    QVERIFY(gone && !gone->isEnabled());
    QVERIFY(gone->text().contains(u"missing"_qs));
    QAction *removeMissing = actionNamed(recent, u"Remove Missing Projects"_qs);
    QVERIFY(removeMissing && removeMissing->isEnabled());
    removeMissing->trigger();
    QCOMPARE(RecentProjects::paths().list(), QStringList{first});
}

// Resting the mouse on a row of the Database panel previews that clip (3D view, belt,
// playing) without choosing it; leaving the list shows again what was there, at its frame;
// a click during a preview makes it the chosen clip, which leaving keeps.
void TestAppShell::browserHoverPreviewsAndRestores()
{
    const QString folder = library(u"hover"_qs);
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openDatabase(folder));
    DatabaseBrowser *browser = window.browser();
    // The Database panel is a tab behind Matching Clips.
    window.findChild<QDockWidget *>(u"database"_qs)->raise();
    QTRY_VERIFY(browser->isVisible());
    ClipListView *list = browser->view();
    QCOMPARE(list->model()->rowCount(), 3);
    const MotionDatabase *db = window.database();
    const auto clipOf = [&](int row) {
        return db->motion(list->model()->index(row, 0).data(MotionIndexRole).toInt());
    };

    list->setCurrentIndex(list->model()->index(0, 0));
    QCOMPARE(window.motion()->frameCount(), clipOf(0).frames);
    const Motion *chosen = window.motion();
    window.playback()->pause();
    window.playback()->setFrame(7);
    const QString title = window.windowTitle();
    // The user's own view of the chosen clip, turned and zoomed out.
    OrbitCamera mine = window.view()->camera();
    mine.yaw = std::remainder(mine.yaw + 40, 360.0);
    mine.distance *= 1.5;
    window.view()->setCamera(mine);
    const QPointF pelvisSeen = window.view()->project(worldPositions(*chosen, 7)[0]);

    QWidget *viewport = list->viewport();
    const auto moveTo = [&](int row) {
        const QPoint at = list->visualRect(list->model()->index(row, 0)).center();
        QMouseEvent move(QEvent::MouseMove, at, viewport->mapToGlobal(at), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QCoreApplication::sendEvent(viewport, &move);
    };
    const auto leave = [&] {
        QEvent leaveEvent(QEvent::Leave);
        QCoreApplication::sendEvent(viewport, &leaveEvent);
    };

    // Passing over a row shows nothing; resting on it previews it.
    moveTo(2);
    QTest::qWait(DatabaseBrowser::kHoverDwellMs / 4);
    moveTo(1);
    QTest::qWait(DatabaseBrowser::kHoverDwellMs / 2);
    QCOMPARE(window.motion(), chosen);
    QTRY_COMPARE_WITH_TIMEOUT(window.motion()->frameCount(), clipOf(1).frames, 3000);
    QVERIFY(window.isHoverPreviewing());
    QCOMPARE(browser->hoverPreview(), list->model()->index(1, 0).data(MotionIndexRole).toInt());
    QCOMPARE(list->currentIndex().row(), 0); // the selection is untouched
    QCOMPARE(window.motionBelt()->belt().frames, clipOf(1).keyframes);
    QVERIFY(window.playback()->isPlaying());
    // Another row while previewing: that one.
    moveTo(2);
    QTRY_COMPARE_WITH_TIMEOUT(window.motion()->frameCount(), clipOf(2).frames, 3000);

    // Leaving brings back the chosen clip where it was, paused as it was.
    leave();
    QVERIFY(!window.isHoverPreviewing());
    QCOMPARE(window.motion(), chosen);
    QCOMPARE(window.playback()->frameCount(), clipOf(0).frames);
    QCOMPARE(window.playback()->frame(), 7);
    QVERIFY(!window.playback()->isPlaying());
    QCOMPARE(window.motionBelt()->belt().frames, clipOf(0).keyframes);
    QCOMPARE(window.windowTitle(), title);
    // ...and the camera as the user left it, not framed anew.
    QCOMPARE(window.view()->yaw(), mine.yaw);
    QCOMPARE(window.view()->camera().distance, mine.distance);
    QVERIFY((window.view()->project(worldPositions(*chosen, 7)[0]) - pelvisSeen).manhattanLength() <
            0.5);
    // The row that is chosen already is not previewed.
    moveTo(0);
    QTest::qWait(DatabaseBrowser::kHoverDwellMs * 2);
    QVERIFY(!window.isHoverPreviewing());

    // A click while previewing chooses the clip; leaving keeps it.
    moveTo(1);
    QTRY_VERIFY_WITH_TIMEOUT(window.isHoverPreviewing(), 3000);
    list->setCurrentIndex(list->model()->index(1, 0));
    QVERIFY(!window.isHoverPreviewing());
    const Motion *clicked = window.motion();
    QCOMPARE(clicked->frameCount(), clipOf(1).frames);
    leave();
    QCOMPARE(window.motion(), clicked);

    // Rows scrolled under a still mouse (the wheel, the keys): the preview follows the row now
    // under it, and ends over the chosen one. A list of a row and a fifth in height.
    const int rowHeight = list->visualRect(list->model()->index(0, 0)).height();
    list->setFixedHeight(rowHeight * 6 / 5 + 2 * list->frameWidth());
    QTRY_VERIFY(list->verticalScrollBar()->maximum() > rowHeight * 3 / 2);
    list->verticalScrollBar()->setValue(0);
    moveTo(0); // half a row down the viewport
    QTRY_VERIFY_WITH_TIMEOUT(window.isHoverPreviewing(), 3000);
    QCOMPARE(browser->hoverPreview(), list->model()->index(0, 0).data(MotionIndexRole).toInt());
    list->verticalScrollBar()->setValue(list->verticalScrollBar()->maximum()); // row 3 there
    QTRY_COMPARE_WITH_TIMEOUT(browser->hoverPreview(),
                              list->model()->index(2, 0).data(MotionIndexRole).toInt(), 3000);
    QCOMPARE(window.motion()->frameCount(), clipOf(2).frames);
    list->verticalScrollBar()->setValue(rowHeight); // the chosen row 2 under the mouse
    QTRY_VERIFY_WITH_TIMEOUT(!window.isHoverPreviewing(), 3000);
    QCOMPARE(window.motion(), clicked);
    // The window closed during a preview goes without showing anything again.
    list->verticalScrollBar()->setValue(0);
    QTRY_VERIFY_WITH_TIMEOUT(window.isHoverPreviewing(), 3000);
}

// A result of the sketch search, played: the window hands the viewport the keyframe's
// drawing as the search read it and the frame it was matched with, which View ▸ Side by Side
// with Sketch shows where the viewport is OpenGL; elsewhere the menu entry is there, disabled,
// and says why. A clip chosen in the browser has no sketch to compare.
void TestAppShell::sideBySideComparesTheMatchedPose()
{
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openDemo(true)); // the sample, a walk then a punch, searched
    QTRY_VERIFY_WITH_TIMEOUT(
        window.segments()->rowCount() == 2 && !window.segments()->results(0).empty(), 20000);
    window.results()->setCurrentIndex(window.resultsModel()->index(0, 0));
    const SearchResult result = window.resultsModel()->result(0);
    const std::optional<SketchComparison> &comparison = window.comparison();
    QVERIFY(comparison);
    const Sketch &read = window.sketchSearch()->readSketch();
    const int keyframe = comparison->caption.section(u' ', -1).toInt() - 1;
    QVERIFY2(keyframe >= 0 && keyframe < 3, qPrintable(comparison->caption)); // segment 1
    QCOMPARE(comparison->strokes.size(), read.keyframes[size_t(keyframe)].strokes.size());
    bool matched = false;
    for (const auto &[query, frame] : result.matches)
        matched = matched || frame == comparison->frame;
    QVERIFY(matched);
    QVERIFY(comparison->joints);

    QAction *sideBySide = nullptr;
    for (QAction *action : window.viewMenu()->actions())
        if (action->text().remove(u'&') == u"Side by Side with Sketch")
            sideBySide = action;
    QVERIFY(sideBySide);
    if (auto *gl = qobject_cast<GlSkeletonViewport *>(window.view())) {
        QVERIFY(sideBySide->isEnabled());
        sideBySide->trigger();
        QVERIFY(gl->sideBySide());
        QVERIFY(gl->sketchView()->isVisible());
        QCOMPARE(gl->frame(), comparison->frame);
        QVERIFY(gl->sketchView()->figure());
        // The next result played is compared at once.
        window.results()->setCurrentIndex(window.resultsModel()->index(1, 0));
        QVERIFY(window.comparison());
        QVERIFY(gl->sideBySide());
        QCOMPARE(gl->frame(), window.comparison()->frame);
    } else {
        qInfo("no OpenGL viewport here: the entry is disabled and says why");
        QVERIFY(!sideBySide->isEnabled());
        QVERIFY2(sideBySide->toolTip().contains(u"OpenGL"_qs), qPrintable(sideBySide->toolTip()));
    }
    // A clip of the browser: nothing to compare.
    window.browser()->view()->setCurrentIndex(window.browser()->proxy()->index(0, 0));
    QVERIFY(!window.comparison());
    if (qobject_cast<GlSkeletonViewport *>(window.view())) {
        QVERIFY(!sideBySide->isEnabled());
        QVERIFY(!sideBySide->toolTip().isEmpty());
    }
}

// The scenario over the Bandai Namco data (3076 clips): the sample sketch, a walk then a
// punch in two segments, searched while the window keeps its event loop turning. The longest
// gap between two turns of the UI thread, from opening the sketch until both segments have
// their results, is the stall the user would feel (goal: under 50 ms; measured on the
// offscreen platform, whose painting costs what a GPU's would, not llvmpipe's). The first walk
// then plays and the window is saved as build/screenshots/bandai-walk-then-punch.png.
void TestAppShell::bandaiSearchKeepsTheWindowResponsive()
{
    const QStringList files = test::bandaiFiles();
    MS_REQUIRE_DATA(files.isEmpty() ? QString() : files.front());
    // The data's own folder may be shared and read-only: a folder of links, with its own index.
    const QString folder = m_dir.filePath(u"bandai"_qs);
    QDir().mkpath(folder);
    for (const QString &file : files)
        QFile::link(file, folder + u'/' + QFileInfo(file).fileName());
    DatabaseLabels::setPattern(folder, u"^dataset-\\d+_(?<label>[^_]+)_"_qs);
    MainWindow window;
    window.resize(1366, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openDatabase(folder));
    QCOMPARE(window.database()->motionCount(), int(files.size()));
    QVERIFY(!window.database()->motion(0).label.isEmpty());

    QElapsedTimer clock;
    qint64 last = 0, worst = 0;
    QTimer tick;
    tick.setInterval(0);
    connect(&tick, &QTimer::timeout, this, [&] {
        const qint64 now = clock.nsecsElapsed();
        worst = std::max(worst, now - last);
        last = now;
    });
    clock.start();
    tick.start();
    QVERIFY(window.openSketch(
        QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json")));
    const auto ready = [&window] {
        return window.segments()->rowCount() == 2 && !window.segments()->results(0).empty() &&
               !window.segments()->results(1).empty();
    };
    QTRY_VERIFY_WITH_TIMEOUT(ready(), 30000);
    tick.stop();
    const double worstMs = worst / 1e6;
    qInfo("longest UI-thread stall while the Bandai search ran: %.1f ms (%.0f ms in all)", worstMs,
          clock.nsecsElapsed() / 1e6);

    // Every result's name has the row's first line to itself, whole at this width, and its
    // tooltip is the whole summary.
    ClipListView *list = window.results();
    const QFontMetrics metrics(list->font());
    for (int row = 0; row < list->model()->rowCount(); ++row) {
        const QModelIndex index = list->model()->index(row, 0);
        const QString name =
            QFileInfo(window.database()->motion(index.data(MotionIndexRole).toInt()).path)
                .completeBaseName();
        const QString first =
            MotionBeltDelegate::rowText(index).section(QChar::LineSeparator, 0, 0);
        QVERIFY2(first.endsWith(name) &&
                     metrics.horizontalAdvance(first) < list->viewport()->width() - 8,
                 qPrintable(first));
    }
    const QModelIndex fourth = list->model()->index(3, 0);
    const QPoint at = list->visualRect(fourth).center();
    QHelpEvent help(QEvent::ToolTip, at, list->viewport()->mapToGlobal(at));
    QCoreApplication::sendEvent(list->viewport(), &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().startsWith(fourth.data(SummaryRole).toString()),
             qPrintable(QToolTip::text()));
    QToolTip::hideText();

    window.results()->setCurrentIndex(window.resultsModel()->index(0, 0)); // plays it
    QTest::qWait(300);                                                     // a few frames
    const QString shots = QStringLiteral(MOTIONSKETCH_BINARY_DIR "/screenshots");
    QDir().mkpath(shots);
    const QString shot = shots + u"/bandai-walk-then-punch.png"_qs;
    QVERIFY(window.grab().save(shot));
    qInfo("saved %s", qPrintable(shot));
    if (worstMs >= 50)
        qWarning("the stall is over the 50 ms goal");
#if !defined(__SANITIZE_ADDRESS__)
    // Twice the goal fails: a window that froze, not a busy machine's jitter.
    QVERIFY2(worstMs < 100, qPrintable(QString::number(worstMs)));
#endif
}

int main(int argc, char **argv)
{
    return test::runGlTests<TestAppShell>(argc, argv);
}

#include "test_appshell.moc"

// How soon the window answers a drawing (issues 22 and 24), driven as a user drives it: stick
// figures drawn stroke by stroke with the mouse on the storyboard's canvas of a window over the
// Bandai Namco data (3076 clips; the demo library without the data). Per figure, from the last
// pen-up: until the result list shows the new results, and until the belts of the rows in view
// are built. After Generate, per edit of a keyframe's joints (Adjust joints, as one drag ends):
// until the segment's Warp holds the new drawing, and until the Output plays the bent motion.
//   bench_window [DATA_DIR] [FIGURES]
// Run it under a display (Xvfb) or QT_QPA_PLATFORM=offscreen; the figures vary with the
// machine's load, so compare rows of one run.

#include "BenchData.h"
#include "ClipListView.h"
#include "SketchCanvas.h"
#include "StoryboardCommands.h"
#include "StoryboardPanel.h"
#include "graph/AutoComposer.h"
#include "graph/GraphEvaluator.h"
#include "graph/GraphNode.h"
#include "gui/CompositionDocks.h"
#include "gui/DatabaseLabels.h"
#include "gui/MainWindow.h"
#include "gui/SketchSearch.h"
#include "models/ModelRoles.h"
#include "models/MotionBelt.h"
#include "models/SearchResultsModel.h"
#include "models/SegmentsModel.h"
#include "project/ProjectDocument.h"
#include "project/Storyboard.h"
#include "sketch/SketchSynthesizer.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMenu>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <random>

using namespace ms;
using bench::median;

namespace {

double worst(const std::vector<double> &v)
{
    return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

// Turns the event loop until ready() holds, in steps of a millisecond; the time it took, or a
// negative one after `limit` ms.
template <typename Ready> double waitFor(const QElapsedTimer &clock, Ready ready, int limit = 10000)
{
    while (!ready()) {
        if (clock.elapsed() > limit)
            return -1;
        QTest::qWait(1);
    }
    return clock.nsecsElapsed() / 1e6;
}

std::vector<int> shownResults(MainWindow &window)
{
    std::vector<int> motions;
    for (const SearchResult &r : window.segments()->results(0))
        motions.push_back(r.motion);
    return motions;
}

// Whether every row of the result list in view has its belt (the placeholder has no poses).
bool beltsInView(MainWindow &window)
{
    ClipListView *list = window.results();
    const QAbstractItemModel *model = list->model();
    if (model->rowCount() == 0)
        return false;
    for (int row = 0; row < model->rowCount(); ++row) {
        const QModelIndex index = model->index(row, 0);
        if (!list->viewport()->rect().intersects(list->visualRect(index)))
            continue;
        if (index.data(BeltRole).value<MotionBelt>().poses.empty())
            return false;
    }
    return true;
}

// A sum over every frame's rotations: whether a motion changed.
double fingerprint(const Motion &m)
{
    double sum = 0;
    for (int f = 0; f < m.frameCount(); ++f)
        for (int j = 0; j < m.jointCount(); ++j)
            sum += (f % 7 + 1) * m.rotation(f, j).coeffs().sum();
    return sum;
}

void draw(SketchCanvas *canvas, const std::vector<Stroke> &strokes)
{
    QWidget *viewport = canvas->viewport();
    auto at = [canvas](const StrokePoint &p) {
        return canvas->mapFromScene(QPointF(p.position.x(), p.position.y()));
    };
    for (const Stroke &stroke : strokes) {
        if (stroke.points.empty())
            continue;
        QTest::mousePress(viewport, Qt::LeftButton, {}, at(stroke.points.front()));
        for (size_t i = 1; i + 1 < stroke.points.size(); ++i)
            QTest::mouseMove(viewport, at(stroke.points[i]));
        QTest::mouseRelease(viewport, Qt::LeftButton, {}, at(stroke.points.back()));
    }
}

} // namespace

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    QTemporaryDir settings;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
    QCoreApplication::setOrganizationName(u"MotionSketchBench"_qs);
    const QString root = benchDataRoot(argc, argv);
    const int figures = argc > 2 ? std::max(1, atoi(argv[2])) : 12;

    MainWindow window;
    window.resize(1366, 768);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return 1;
    // The data's own folder may be read-only: a folder of links, kept between runs so that its
    // index is made once.
    const QDir data(root + u"/bandai-namco/dataset"_qs);
    QString library = u"demo library"_qs;
    const QStringList clips = [&] {
        QStringList files;
        for (const QString &sub : data.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
            for (const QString &name : QDir(data.filePath(sub + u"/data"_qs))
                                           .entryList({u"*.bvh"_qs}, QDir::Files, QDir::Name))
                files << data.filePath(sub + u"/data/"_qs + name);
        return files;
    }();
    if (!clips.isEmpty()) {
        const QString folder = QDir::tempPath() + u"/motionsketch-bench-window/bandai"_qs;
        QDir().mkpath(folder);
        for (const QString &file : clips)
            QFile::link(file, folder + u'/' + QFileInfo(file).fileName());
        DatabaseLabels::setPattern(folder, u"^dataset-\\d+_(?<label>[^_]+)_"_qs);
        QElapsedTimer opening;
        opening.start();
        if (!window.openDatabase(folder)) {
            std::fprintf(stderr, "could not open %s\n", qPrintable(folder));
            return 1;
        }
        library = u"Bandai Namco, %1 clips"_qs.arg(clips.size());
        std::printf("opened %s in %.1f s\n", qPrintable(library), opening.elapsed() / 1000.0);
    } else if (!window.openDemo(false)) {
        std::fprintf(stderr, "could not open the demo library\n");
        return 1;
    }
    const MotionDatabase *db = window.database();

    StoryboardPanel *board = window.storyboard();
    Storyboard *storyboard = window.document()->storyboard();
    QUndoStack *undo = window.compositionDocks()->undoStack();
    SketchCanvas *canvas = board->canvas();
    std::mt19937 random(24);
    std::uniform_int_distribution<int> rowPick(0, db->keyframeCount() - 1);
    std::uniform_real_distribution<double> yawPick(0, 2 * std::numbers::pi);
    std::vector<double> toResults, toBelts;
    int missed = 0;
    for (int i = 0; i < figures; ++i) {
        // A fresh drawing on the first keyframe each time.
        const int key = storyboard->keyAt(board->currentKeyframe());
        SketchKeyframe blank = storyboard->keyframe(board->currentKeyframe());
        blank.strokes.clear();
        blank.joints.reset();
        undo->push(new SetDrawingCommand(
            storyboard, key, [] { return u"Clear"_qs; }, blank));
        QTest::qWait(400);
        SketchSynthesizer synthesizer{quint32(random()), DrawingStyle{}};
        SketchCamera camera;
        camera.yaw = yawPick(random);
        camera.pitch = 0.15;
        const SynthesisedKeyframe drawn =
            synthesizer.draw(db->keyframePose(rowPick(random)), camera);
        std::vector<Stroke> strokes = drawn.strokes;
        const Stroke last = strokes.back();
        strokes.pop_back();
        draw(canvas, strokes);
        QTest::qWait(400); // the strokes before the last are read and searched meanwhile
        const std::vector<int> before = shownResults(window);
        QElapsedTimer clock;
        draw(canvas, {last});
        clock.start();
        const double results = waitFor(clock, [&] { return shownResults(window) != before; });
        const double belts = results < 0 ? -1 : waitFor(clock, [&] { return beltsInView(window); });
        if (results < 0 || belts < 0) {
            ++missed;
            continue;
        }
        toResults.push_back(results);
        toBelts.push_back(belts);
    }

    // Live follow: Generate once, then move a keyframe's wrists as a drag of Adjust joints does.
    std::vector<double> toWarp, toOutput;
    std::printf("generating...\n");
    const bool generated = window.generate();
    CompositionDocks *docks = window.compositionDocks();
    auto settled = [&] {
        return QTest::qWaitFor([&] { return !docks->evaluator()->isBusy(); }, 20000);
    };
    if (generated && settled() && window.composition() && !window.composition()->segments.empty()) {
        const int warp = window.composition()->segments.front().warpNode;
        auto drawings = [&] {
            const GraphNode *node = docks->graph()->node(warp);
            return node ? node->doubleListParameter(u"drawings"_qs) : QList<double>();
        };
        const std::vector<KeyframeReading> &readings = window.sketchSearch()->readings();
        const int index = board->currentKeyframe();
        if (warp > 0 && size_t(index) < readings.size() && readings[size_t(index)].figure) {
            const SketchJoints read = readings[size_t(index)].figure->joints;
            for (int i = 0; i < figures; ++i) {
                SketchJoints joints = read;
                const Eigen::Vector2d head = joints[toIndex(StickJoint::Head)];
                const double lift = 10.0 + 5.0 * i;
                joints[toIndex(StickJoint::LeftWrist)] = head + Eigen::Vector2d(-30, lift);
                joints[toIndex(StickJoint::RightWrist)] = head + Eigen::Vector2d(30, lift);
                const QList<double> was = drawings();
                const double played = docks->output() ? fingerprint(docks->output()->motion) : 0;
                QElapsedTimer clock;
                clock.start();
                undo->push(new SetJointsCommand(
                    storyboard, storyboard->keyAt(index), [] { return u"Move joints"_qs; },
                    joints));
                const double taken = waitFor(clock, [&] { return drawings() != was; });
                const double shown = taken < 0 ? -1 : waitFor(clock, [&] {
                    return !docks->evaluator()->isBusy() && docks->output() &&
                           fingerprint(docks->output()->motion) != played;
                });
                if (taken < 0 || shown < 0) {
                    ++missed;
                    continue;
                }
                toWarp.push_back(taken);
                toOutput.push_back(shown);
                QTest::qWait(300);
            }
        }
    }

    std::printf("\n%s, %d figures drawn, %d edits; %d timed out\n\n", qPrintable(library),
                int(toResults.size()), int(toWarp.size()), missed);
    std::printf("| %-46s | %9s | %9s |\n", "from the user's action until", "median ms", "worst ms");
    std::printf("|%s|%s|%s|\n", std::string(48, '-').c_str(), std::string(11, '-').c_str(),
                std::string(11, '-').c_str());
    auto row = [](const char *what, const std::vector<double> &v) {
        std::printf("| %-46s | %9.0f | %9.0f |\n", what, median(v), worst(v));
    };
    row("pen-up: the result list shows new results", toResults);
    row("pen-up: the belts in view are built", toBelts);
    row("joints moved: the Warp holds the drawing", toWarp);
    row("joints moved: the Output plays the bent motion", toOutput);
    return 0;
}

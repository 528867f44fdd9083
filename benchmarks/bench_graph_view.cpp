// What showing a large node graph costs the window: the Node Graph panel (its scene's cards
// and curves) and the Output timeline given a chain of N Mirror nodes, the graph's evaluation,
// which runs off the GUI thread (GraphEvaluator), the longest the event loop waited meanwhile,
// and the panel's redraw after one edit. Prints a table; per-node time should stay flat as N
// grows. Runs on the offscreen platform.
// Run: build/benchmarks/bench_graph_view [LARGEST_N]
#include "NodeEditor.h"
#include "NodeEditorPanel.h"
#include "OutputTimeline.h"
#include "demo/DemoPerformances.h"
#include "graph/GraphEvaluator.h"
#include "graph/MotionGraph.h"
#include "motion/Motion.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <QUndoStack>

#include <cstdio>

using namespace ms;

namespace {

double since(QElapsedTimer &timer)
{
    const double ms = double(timer.nsecsElapsed()) / 1e6;
    timer.restart();
    return ms;
}

} // namespace

int main(int argc, char *argv[])
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const int largest = argc > 1 ? std::max(250, QString::fromLocal8Bit(argv[1]).toInt()) : 4000;
    const Motion clip = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    std::printf("The graph's views given a chain of N Mirror nodes (ms)\n\n| N | Node Graph panel "
                "| Output timeline | evaluation (worker) | longest event-loop wait meanwhile "
                "| panel after moving one node | panel µs/node |\n"
                "|---|---|---|---|---|---|---|\n");
    for (int n = 250; n <= largest; n *= 2) {
        MotionGraph graph([&clip](const QString &, int) { return Result<Motion>(clip); });
        int previous = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"walk.bvh"_qs}});
        for (int i = 0; i < n; ++i) {
            const int mirror = *graph.addNode(NodeKind::Mirror, QPointF(220.0 * (i + 1), 0));
            (void)graph.connect({previous, mirror, 0});
            previous = mirror;
        }
        (void)graph.connect({previous, *graph.addNode(NodeKind::Output), 0});
        QUndoStack stack;
        GraphEvaluator evaluator;
        evaluator.setGraph(&graph);
        NodeEditorPanel panel;
        OutputTimeline timeline;
        panel.setUndoStack(&stack);
        panel.setEvaluator(&evaluator);
        timeline.setUndoStack(&stack);
        timeline.setEvaluator(&evaluator);
        QElapsedTimer timer;
        timer.start();
        panel.setGraph(&graph);
        QCoreApplication::processEvents();
        const double shown = since(timer);
        timeline.setGraph(&graph);
        const double timelineShown = since(timer);
        // The event loop goes on while the worker evaluates: how long did it wait at most?
        QElapsedTimer turn;
        turn.start();
        double longestWait = 0;
        QTimer tick;
        QObject::connect(&tick, &QTimer::timeout,
                         [&] { longestWait = std::max(longestWait, since(turn)); });
        tick.start(0);
        evaluator.request();
        while (evaluator.isBusy())
            QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
        tick.stop();
        const double evaluated = since(timer);
        (void)graph.setPosition(previous, QPointF(10, 10));
        panel.editor()->sync();
        evaluator.finish();
        const double synced = since(timer);
        std::printf("| %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", n, shown, timelineShown,
                    evaluated, longestWait, synced, 1000 * shown / n);
        panel.setGraph(nullptr);
        timeline.setGraph(nullptr);
    }
    return 0;
}

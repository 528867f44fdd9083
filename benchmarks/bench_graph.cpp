// How the node graph scales with its size: a chain of N Mirror nodes between a Clip and the
// Output, built edge by edge as a project file is read, evaluated, then evaluated again after
// one parameter change near the clip (which every node after it must follow). Prints a table;
// time per node should stay flat as N grows.
// Run: build/benchmarks/bench_graph [LARGEST_N]
#include "demo/DemoPerformances.h"
#include "graph/MotionGraph.h"
#include "motion/Motion.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cstdio>

using namespace ms;

namespace {

struct Timing
{
    double build = 0, buildBackwards = 0, evaluate = 0, reevaluate = 0;
};

// The same chain with its edges made from the Output back, as a file may list them: each
// edge's cycle check then walks the whole chain already built below it.
double buildBackwards(int n)
{
    QElapsedTimer timer;
    timer.start();
    MotionGraph graph;
    std::vector<int> ids{*graph.addNode(NodeKind::Clip)};
    for (int i = 0; i < n; ++i)
        ids.push_back(*graph.addNode(NodeKind::Mirror));
    ids.push_back(*graph.addNode(NodeKind::Output));
    for (size_t i = ids.size() - 1; i > 0; --i)
        (void)graph.connect({ids[i - 1], ids[i], 0});
    return double(timer.nsecsElapsed()) / 1e6;
}

Timing chain(int n, const Motion &clip)
{
    Timing t;
    QElapsedTimer timer;
    timer.start();
    MotionGraph graph([&clip](const QString &, int) { return Result<Motion>(clip); });
    const int source = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"walk.bvh"_qs}});
    int previous = source;
    std::vector<int> mirrors;
    for (int i = 0; i < n; ++i) {
        const int mirror = *graph.addNode(NodeKind::Mirror);
        (void)graph.connect({previous, mirror, 0});
        mirrors.push_back(mirror);
        previous = mirror;
    }
    const int output = *graph.addNode(NodeKind::Output);
    (void)graph.connect({previous, output, 0});
    t.build = double(timer.nsecsElapsed()) / 1e6;
    t.buildBackwards = buildBackwards(n);
    timer.restart();
    const GraphEvaluation first = graph.evaluate();
    t.evaluate = double(timer.nsecsElapsed()) / 1e6;
    if (!first.ok())
        std::printf("evaluation failed: %s\n", qPrintable(first.error));
    (void)graph.setParameter(source, u"out"_qs, clip.frameCount() / 2);
    timer.restart();
    (void)graph.evaluate();
    t.reevaluate = double(timer.nsecsElapsed()) / 1e6;
    return t;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const int largest = argc > 1 ? std::max(250, QString::fromLocal8Bit(argv[1]).toInt()) : 4000;
    const Motion clip = DemoPerformances::perform(u"walk"_qs, u"normal"_qs);
    std::printf("A chain of N Mirror nodes on a %d-frame clip (ms; per node in µs)\n\n",
                clip.frameCount());
    std::printf("| N | build | build, edges from the Output back | evaluate | evaluate after an "
                "edit | build back µs/node | evaluate µs/node |\n|---|---|---|---|---|---|---|\n");
    for (int n = 250; n <= largest; n *= 2) {
        const Timing t = chain(n, clip);
        std::printf("| %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", n, t.build,
                    t.buildBackwards, t.evaluate, t.reevaluate, 1000 * t.buildBackwards / n,
                    1000 * t.evaluate / n);
    }
    return 0;
}

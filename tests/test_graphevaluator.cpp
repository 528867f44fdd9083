// The graph evaluated off the GUI thread (issue 21): GraphEvaluator evaluates a copy on a worker
// while the event loop goes on, and the graph takes the copy's results back on its own thread;
// an edit made meanwhile keeps what still holds and is evaluated next; cancel() stops a run
// and leaves the graph outdated; finish() waits here. MotionGraph's side: a result computed
// elsewhere is taken only for a node fed as it was, and an evaluation told to stop computes
// nothing more.
#include "DemoGraphs.h"
#include "graph/GraphEvaluator.h"
#include "graph/MotionGraph.h"

#include <QSemaphore>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QTimer>

#include <atomic>

using namespace ms;

namespace {

// A Clip loader that holds every read until the test lets it go, and says on which thread it
// was called: an evaluation that cannot end before the test has looked at it.
struct HeldLoader
{
    QSemaphore gate;
    std::atomic<QThread *> calledOn = nullptr;
    std::atomic<int> calls = 0;

    ClipLoader loader()
    {
        return [this](const QString &path, int take) {
            calledOn = QThread::currentThread();
            ++calls;
            gate.acquire();
            return test::demoLoader()(path, take);
        };
    }
};

struct Chain
{
    int clip = 0, mirror = 0, cut = 0, output = 0;
};

// Clip (walk) -> Mirror -> Cut [first, last] -> Output.
Chain makeChain(MotionGraph &graph, int first = 0, int last = -1)
{
    Chain c;
    c.clip = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"walk"_qs}});
    c.mirror = *graph.addNode(NodeKind::Mirror);
    c.cut = *graph.addNode(NodeKind::Cut, {}, {{u"first"_qs, first}, {u"last"_qs, last}});
    c.output = *graph.addNode(NodeKind::Output);
    (void)graph.connect({c.clip, c.mirror, 0});
    (void)graph.connect({c.mirror, c.cut, 0});
    (void)graph.connect({c.cut, c.output, 0});
    return c;
}

bool settle(const GraphEvaluator &evaluator)
{
    return QTest::qWaitFor([&] { return !evaluator.isBusy(); }, 20000);
}

} // namespace

class TestGraphEvaluator : public QObject
{
    Q_OBJECT

private slots:
    void evaluatesOffTheGuiThread();
    void anEditMeanwhileKeepsWhatStillHolds();
    void cancelLeavesTheGraphOutdated();
    void finishWaitsHere();
    void aResultIsTakenOnlyWhereItHolds();
    void aStoppedEvaluationComputesNothingMore();
    void aGraphPastItsMemoryBudgetSaysSo();
};

void TestGraphEvaluator::evaluatesOffTheGuiThread()
{
    HeldLoader held;
    MotionGraph graph(held.loader());
    const Chain c = makeChain(graph);
    GraphEvaluator evaluator;
    evaluator.setGraph(&graph);
    QSignalSpy evaluated(&evaluator, &GraphEvaluator::evaluated);
    evaluator.request();
    QVERIFY(evaluator.isBusy());
    QCOMPARE(evaluated.size(), 0); // never inside the call
    // The clip is being read on a worker, and the event loop here goes on meanwhile.
    QTRY_COMPARE(held.calls.load(), 1);
    QVERIFY(held.calledOn.load() != QThread::currentThread());
    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
    timer.start(5);
    QTRY_VERIFY(ticks >= 3);
    QVERIFY(evaluator.isBusy());
    QVERIFY(graph.outdatedNodes().contains(c.output));
    QVERIFY(!graph.lastEvaluation(c.output).ok());
    held.gate.release();
    QVERIFY(settle(evaluator));
    QCOMPARE(evaluated.size(), 1);
    QVERIFY(graph.outdatedNodes().isEmpty());
    QVERIFY(graph.lastEvaluation(c.output).ok());
    QCOMPARE(graph.lastEvaluation(c.output).result->motion.frameCount(),
             test::demoLoader()(u"walk"_qs, 0)->frameCount());
    // The copy did the work: the graph took its results without computing any.
    QCOMPARE(graph.evaluationCount(c.clip), 1);
    QVERIFY(graph.evaluate().ok());
    QCOMPARE(graph.evaluationCount(c.clip), 1);
    QCOMPARE(held.calls.load(), 1);
}

void TestGraphEvaluator::anEditMeanwhileKeepsWhatStillHolds()
{
    HeldLoader held;
    MotionGraph graph(held.loader());
    const Chain c = makeChain(graph);
    GraphEvaluator evaluator;
    evaluator.setGraph(&graph);
    evaluator.request();
    QTRY_COMPARE(held.calls.load(), 1);
    // The cut is edited while the first evaluation runs, as a drag on the timeline would.
    QVERIFY(graph.setParameter(c.cut, u"last"_qs, 19));
    evaluator.request();
    held.gate.release(4);
    QVERIFY(settle(evaluator));
    QVERIFY(graph.outdatedNodes().isEmpty());
    QCOMPARE(graph.lastEvaluation(c.output).result->motion.frameCount(), 20);
    // The clip was read once: the second run started from the first one's results.
    QCOMPARE(held.calls.load(), 1);
    QCOMPARE(graph.evaluationCount(c.clip), 1);
    QCOMPARE(graph.evaluationCount(c.mirror), 1);
    QCOMPARE(graph.evaluationCount(c.cut), 1); // the first run's cut, of the old "last", dropped
}

void TestGraphEvaluator::cancelLeavesTheGraphOutdated()
{
    HeldLoader held;
    MotionGraph graph(held.loader());
    const Chain c = makeChain(graph);
    GraphEvaluator evaluator;
    evaluator.setGraph(&graph);
    QSignalSpy canceled(&evaluator, &GraphEvaluator::canceled);
    QSignalSpy evaluated(&evaluator, &GraphEvaluator::evaluated);
    QSignalSpy busy(&evaluator, &GraphEvaluator::busyChanged);
    evaluator.request();
    QTRY_COMPARE(held.calls.load(), 1);
    QCOMPARE(evaluator.nodesTotal(), 4);
    evaluator.cancel();
    QVERIFY(!evaluator.isBusy());
    QCOMPARE(canceled.size(), 1);
    QCOMPARE(busy.size(), 2); // busy, then not
    held.gate.release(4);
    QTest::qWait(100); // the stopped run ends on its worker, and hands nothing on
    QCOMPARE(evaluated.size(), 0);
    QVERIFY(graph.outdatedNodes().contains(c.output));
    QVERIFY(!graph.lastEvaluation(c.output).ok());
    // Asked again, it evaluates.
    held.gate.release(4);
    evaluator.request();
    QVERIFY(settle(evaluator));
    QVERIFY(graph.lastEvaluation(c.output).ok());
}

void TestGraphEvaluator::finishWaitsHere()
{
    MotionGraph graph(test::demoLoader());
    const Chain c = makeChain(graph, 5, 24);
    GraphEvaluator evaluator;
    evaluator.setGraph(&graph);
    QSignalSpy evaluated(&evaluator, &GraphEvaluator::evaluated);
    evaluator.request();
    evaluator.finish();
    QVERIFY(!evaluator.isBusy());
    QCOMPARE(evaluated.size(), 1);
    QCOMPARE(graph.lastEvaluation(c.output).result->motion.frameCount(), 20);
    QTest::qWait(50); // and nothing comes twice
    QCOMPARE(evaluated.size(), 1);
}

void TestGraphEvaluator::aResultIsTakenOnlyWhereItHolds()
{
    MotionGraph graph(test::demoLoader());
    const Chain c = makeChain(graph, 0, 29);
    MotionGraph copy = graph;
    // Meanwhile the cut is changed and the graph evaluated here.
    QVERIFY(graph.setParameter(c.cut, u"last"_qs, 9));
    QVERIFY(graph.evaluate().ok());
    const auto own = graph.lastEvaluation(c.output).result;
    copy.evaluateAll();
    graph.adoptResults(copy);
    // The copy's cut, and the output it fed, were of the old parameters: not taken.
    QCOMPARE(graph.lastEvaluation(c.output).result, own);
    QCOMPARE(graph.lastEvaluation(c.output).result->motion.frameCount(), 10);
    QVERIFY(graph.outdatedNodes().isEmpty());

    // A graph never evaluated takes everything of a copy as it is.
    MotionGraph fresh(test::demoLoader());
    const Chain f = makeChain(fresh, 0, 29);
    MotionGraph evaluated = fresh;
    evaluated.evaluateAll();
    QCOMPARE(fresh.outdatedNodes().size(), 4);
    fresh.adoptResults(evaluated);
    QVERIFY(fresh.outdatedNodes().isEmpty());
    QCOMPARE(fresh.lastEvaluation(f.output).result, evaluated.lastEvaluation(f.output).result);
    // An edit outdates the node and what it feeds, not what feeds it.
    QVERIFY(fresh.setParameter(f.cut, u"first"_qs, 3));
    QCOMPARE(fresh.outdatedNodes(), (QSet<int>{f.cut, f.output}));
}

void TestGraphEvaluator::aStoppedEvaluationComputesNothingMore()
{
    MotionGraph graph(test::demoLoader());
    const Chain c = makeChain(graph);
    EvaluationProgress progress;
    progress.stop = true;
    graph.evaluateAll(&progress);
    QCOMPARE(progress.done.load(), 0);
    QCOMPARE(progress.total.load(), 4);
    QCOMPARE(graph.evaluationCount(c.clip), 0);
    EvaluationProgress whole;
    graph.evaluateAll(&whole);
    QCOMPARE(whole.done.load(), 4);
    QCOMPARE(graph.evaluationCount(c.output), 1);
}

// A chain over a clip keeps one motion per node: past the budget a node is refused with the
// reason, rather than the results eating the machine's memory (a project of 5,000 Mirror
// nodes over two Bandai clips held 4 GB before).
void TestGraphEvaluator::aGraphPastItsMemoryBudgetSaysSo()
{
    auto chain = [](MotionGraph &graph, std::vector<int> &mirrors) {
        int previous = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"walk"_qs}});
        for (int i = 0; i < 8; ++i) {
            mirrors.push_back(*graph.addNode(NodeKind::Mirror));
            (void)graph.connect({previous, mirrors.back(), 0});
            previous = mirrors.back();
        }
        const int output = *graph.addNode(NodeKind::Output);
        (void)graph.connect({previous, output, 0});
    };
    MotionGraph whole(test::demoLoader());
    std::vector<int> wholeMirrors;
    chain(whole, wholeMirrors);
    QVERIFY(whole.evaluate().ok());
    const qint64 each = whole.lastEvaluation(wholeMirrors[0]).result->motion.memoryBytes();
    QVERIFY(each > 0);
    QVERIFY(whole.resultBytes() >= 10 * each); // the clip, eight mirrors, the output

    MotionGraph tight(test::demoLoader());
    std::vector<int> mirrors;
    chain(tight, mirrors);
    tight.setResultBudget(4 * each + each / 2); // the clip and three mirrors
    const GraphEvaluation out = tight.evaluate();
    QVERIFY(!out.ok());
    QCOMPARE(out.errorNode, mirrors[3]);
    QVERIFY2(out.error.contains(u"MB of memory"_qs), qPrintable(out.error));
    QVERIFY(tight.lastEvaluation(mirrors[2]).ok());
    QVERIFY(tight.resultBytes() <= tight.resultBudget());
}

QTEST_GUILESS_MAIN(TestGraphEvaluator)
#include "test_graphevaluator.moc"

// The node graph: typed ports, cycles refused, evaluation cached per node, errors on the node
// that caused them, JSON round trips, and results equal to the core/compose operations called
// directly, on Bandai Namco and CMU clips.

#include "TestData.h"
#include "TestPoses.h"
#include "compose/MotionCut.h"
#include "compose/MotionMirror.h"
#include "compose/MotionSequence.h"
#include "compose/MotionSpeed.h"
#include "compose/RouteBend.h"
#include "compose/TimeWarp.h"
#include "compose/TransitionQuality.h"
#include "graph/ClipLoader.h"
#include "graph/GraphJson.h"
#include "graph/MotionGraph.h"
#include "graph/OutputSegments.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

using namespace ms;

namespace {

const QString kWalk =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_walk_normal_001.bvh"_qs;
const QString kPunch =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_punch_normal_001.bvh"_qs;
const QString kKick =
    u"bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/dataset-1_kick_normal_001.bvh"_qs;
const QString kCmuWalk = u"cmu-asfamc/subjects/02/02_01.amc"_qs;

// Motions by name, counting how often the graph asks for each.
struct FakeLibrary
{
    QHash<QString, Motion> motions;
    QHash<QString, int> reads;
    ClipLoader loader()
    {
        return [this](const QString &path, int take) -> Result<Motion> {
            ++reads[path];
            if (!motions.contains(path) || take != 0)
                return Result<Motion>::failure(u"%1: no such file"_qs.arg(path));
            return motions[path];
        };
    }
};

bool sameMotion(const Motion &a, const Motion &b)
{
    if (a.frameCount() != b.frameCount() || a.jointCount() != b.jointCount() ||
        a.fps() != b.fps() || a.skeleton().signature() != b.skeleton().signature())
        return false;
    for (int f = 0; f < a.frameCount(); ++f)
        for (int j = 0; j < a.jointCount(); ++j)
            if (!a.rotation(f, j).coeffs().isApprox(b.rotation(f, j).coeffs(), 1e-12) ||
                (a.translation(f, j) - b.translation(f, j)).norm() > 1e-9)
                return false;
    return true;
}

int add(MotionGraph &graph, NodeKind kind, const QVariantMap &parameters = {})
{
    const Result<int> id = graph.addNode(kind, {}, parameters);
    if (!id)
        qFatal("%s", qPrintable(id.error()));
    return *id;
}

void wire(MotionGraph &graph, int from, int to, int port = 0)
{
    const Status s = graph.connect({from, to, port});
    if (!s)
        qFatal("%s", qPrintable(s.error()));
}

} // namespace

class TestGraph : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void cyclesAreRefused();
    void portsAreTyped();
    void parametersAreChecked();
    void evaluationIsCached();
    void errorsStayOnTheirNode();
    void evaluationEqualsComposeOperations();
    void marksFollowTheComposition();
    void jsonRoundTrip();
    void jsonProblemsAreNamed_data();
    void jsonProblemsAreNamed();
    void clipCacheReadsEachFileOnce();
    void aLongChainIsWalkedWithoutRecursion();
    void aWarpGivesWayRatherThanOutrunItsClip();
    void aRouteNodeWalksTheRoute();

private:
    FakeLibrary m_library;
};

void TestGraph::initTestCase()
{
    for (const QString &name : {kWalk, kPunch, kKick, kCmuWalk}) {
        const QString path = test::dataFile(name);
        MS_REQUIRE_DATA(path);
        Result<Motion> motion = MotionFile::loadFirst(path);
        QVERIFY2(motion.ok(), qPrintable(motion.error()));
        m_library.motions.insert(QFileInfo(name).fileName(), *motion);
    }
}

void TestGraph::cyclesAreRefused()
{
    MotionGraph graph;
    const int speed = add(graph, NodeKind::Speed), mirror = add(graph, NodeKind::Mirror);
    const int cutNode = add(graph, NodeKind::Cut);
    wire(graph, speed, mirror);
    wire(graph, mirror, cutNode);
    const Status loop = graph.connect({cutNode, speed, 0});
    QVERIFY(!loop);
    QVERIFY2(loop.error().contains(u"cycle"_qs), qPrintable(loop.error()));
    const Status self = graph.connect({speed, speed, 0});
    QVERIFY(!self);
    QVERIFY2(self.error().contains(u"cycle"_qs), qPrintable(self.error()));
    QCOMPARE(graph.edges().size(), size_t(2));
    QVERIFY(graph.reaches(speed, cutNode) && !graph.reaches(cutNode, speed));
    // Without the edge in the way, the same connection is fine.
    QVERIFY(graph.disconnect({speed, mirror, 0}));
    QVERIFY(graph.connect({cutNode, speed, 0}));
}

void TestGraph::portsAreTyped()
{
    MotionGraph graph;
    const int clip = add(graph, NodeKind::Clip), blend = add(graph, NodeKind::Blend);
    const int output = add(graph, NodeKind::Output), join = add(graph, NodeKind::Concatenate);
    QCOMPARE(graph.node(clip)->inputCount(), 0);
    QCOMPARE(graph.node(blend)->inputCount(), 2);
    QCOMPARE(graph.node(output)->outputCount(), 0);
    QCOMPARE(graph.node(blend)->inputType(1), graph.node(clip)->outputType(0));

    const Status fromOutput = graph.connect({output, blend, 0});
    QVERIFY2(!fromOutput && fromOutput.error().contains(u"no output"_qs),
             qPrintable(fromOutput.error()));
    const Status intoClip = graph.connect({blend, clip, 0});
    QVERIFY2(!intoClip && intoClip.error().contains(u"no input"_qs), qPrintable(intoClip.error()));
    const Status pastPorts = graph.connect({clip, blend, 2});
    QVERIFY2(!pastPorts && pastPorts.error().contains(u"no input 3"_qs),
             qPrintable(pastPorts.error()));
    QVERIFY(!graph.connect({clip, 99, 0}));
    wire(graph, clip, blend, 0);
    const Status twice = graph.connect({clip, blend, 0});
    QVERIFY2(!twice && twice.error().contains(u"already fed"_qs), qPrintable(twice.error()));
    wire(graph, clip, blend, 1); // one output may feed many inputs

    // A Concatenate node has as many ports as it is told, and a blend length per junction.
    QVERIFY(graph.setParameter(join, u"inputs"_qs, 4));
    QCOMPARE(graph.node(join)->intListParameter(u"blends"_qs), (QList<int>{10, 10, 10}));
    wire(graph, clip, join, 3);
    QVERIFY(graph.setParameter(join, u"inputs"_qs, 2));
    QCOMPARE(graph.node(join)->intListParameter(u"blends"_qs), QList<int>{10});
    QVERIFY(!graph.edgeInto(join, 3));
    QCOMPARE(graph.node(join)->inputName(1), u"clip 2"_qs);
}

void TestGraph::parametersAreChecked()
{
    MotionGraph graph;
    const int blend = add(graph, NodeKind::Blend);
    QCOMPARE(graph.node(blend)->intParameter(u"frames"_qs), 10);
    for (const QVariant &bad : {QVariant(-1), QVariant(2.5), QVariant(u"ten"_qs)}) {
        const Status s = graph.setParameter(blend, u"frames"_qs, bad);
        QVERIFY(!s);
        QVERIFY2(s.error().contains(u"frames"_qs), qPrintable(s.error()));
    }
    QVERIFY(graph.setParameter(blend, u"frames"_qs, 12.0)); // a whole number as a double is fine
    QCOMPARE(graph.node(blend)->parameters.value(u"frames"_qs).typeId(), int(QMetaType::Int));
    const Status unknown = graph.setParameter(blend, u"speed"_qs, 2);
    QVERIFY2(!unknown && unknown.error().contains(u"no parameter"_qs), qPrintable(unknown.error()));
    QVERIFY(!graph.addNode(NodeKind::Speed, {}, {{u"factor"_qs, u"fast"_qs}}));
    QVERIFY(graph.addNode(NodeKind::Output));
    const Result<int> second = graph.addNode(NodeKind::Output);
    QVERIFY2(!second && second.error().contains(u"already has an Output"_qs),
             qPrintable(second.error()));
    QVERIFY(!graph.addNode(NodeKind::Mirror, {}, {}, blend)); // ids are unique
    QVERIFY(graph.removeNode(blend));
    QVERIFY(!graph.node(blend));
}

void TestGraph::evaluationIsCached()
{
    m_library.reads.clear();
    MotionGraph graph(m_library.loader());
    const int walk =
        add(graph, NodeKind::Clip,
            {{u"path"_qs, QFileInfo(kWalk).fileName()}, {u"in"_qs, 0}, {u"out"_qs, 80}});
    const int punch = add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kPunch).fileName()}});
    const int blend = add(graph, NodeKind::Blend, {{u"frames"_qs, 10}});
    const int mirror = add(graph, NodeKind::Mirror), output = add(graph, NodeKind::Output);
    wire(graph, walk, blend, 0);
    wire(graph, punch, blend, 1);
    wire(graph, blend, mirror);
    wire(graph, mirror, output);
    auto counts = [&] {
        return QList<int>{graph.evaluationCount(walk), graph.evaluationCount(punch),
                          graph.evaluationCount(blend), graph.evaluationCount(mirror),
                          graph.evaluationCount(output)};
    };

    const GraphEvaluation first = graph.evaluate();
    QVERIFY2(first.ok(), qPrintable(first.error));
    QCOMPARE(counts(), (QList<int>{1, 1, 1, 1, 1}));
    QVERIFY(graph.evaluate().result == first.result); // the very same result, not recomputed
    QCOMPARE(counts(), (QList<int>{1, 1, 1, 1, 1}));
    QCOMPARE(m_library.reads.value(QFileInfo(kWalk).fileName()), 1);

    // Moving a node or setting a parameter to the value it has changes nothing.
    QVERIFY(graph.setPosition(blend, {100, 40}));
    QVERIFY(graph.setParameter(blend, u"frames"_qs, 10));
    graph.evaluate();
    QCOMPARE(counts(), (QList<int>{1, 1, 1, 1, 1}));

    QVERIFY(graph.setParameter(blend, u"frames"_qs, 20));
    graph.evaluate();
    QCOMPARE(counts(), (QList<int>{1, 1, 2, 2, 2}));
    QVERIFY(graph.setParameter(walk, u"out"_qs, 70));
    graph.evaluate();
    QCOMPARE(counts(), (QList<int>{2, 1, 3, 3, 3}));
    QCOMPARE(m_library.reads.value(QFileInfo(kPunch).fileName()), 1);
    // Evaluating a node upstream does not touch what is downstream of it.
    graph.evaluate(walk);
    QCOMPARE(counts(), (QList<int>{2, 1, 3, 3, 3}));
    // Rewiring counts as a change of the node's inputs.
    QVERIFY(graph.disconnect({mirror, output, 0}));
    wire(graph, blend, output);
    graph.evaluate();
    QCOMPARE(counts(), (QList<int>{2, 1, 3, 3, 4}));
    graph.invalidate(punch);
    graph.evaluate();
    QCOMPARE(counts(), (QList<int>{2, 2, 4, 3, 5}));
}

void TestGraph::errorsStayOnTheirNode()
{
    MotionGraph graph(m_library.loader());
    const int missing = add(graph, NodeKind::Clip, {{u"path"_qs, u"gone.bvh"_qs}});
    const int walk = add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kWalk).fileName()}});
    const int blend = add(graph, NodeKind::Blend), output = add(graph, NodeKind::Output);
    wire(graph, missing, blend, 0);
    wire(graph, walk, blend, 1);
    wire(graph, blend, output);

    GraphEvaluation e = graph.evaluate();
    QVERIFY(!e.ok());
    QCOMPARE(e.errorNode, missing);
    QVERIFY2(e.error.contains(u"node %1 (clip)"_qs.arg(missing)) &&
                 e.error.contains(u"no such file"_qs),
             qPrintable(e.error));
    QVERIFY(!graph.nodeError(missing).isEmpty());
    QVERIFY(graph.nodeError(blend).isEmpty() && graph.nodeError(walk).isEmpty());
    QCOMPARE(graph.evaluationCount(blend), 0); // it waits for its input, it does not run

    // A range the clip does not have.
    QVERIFY(graph.setParameter(missing, u"path"_qs, QFileInfo(kPunch).fileName()));
    QVERIFY(graph.setParameter(missing, u"out"_qs, 100000));
    e = graph.evaluate();
    QCOMPARE(e.errorNode, missing);
    QVERIFY2(e.error.contains(u"cannot cut"_qs), qPrintable(e.error));

    // Clips of two skeletons: the blend is where it fails.
    QVERIFY(graph.setParameter(missing, u"out"_qs, -1));
    QVERIFY(graph.setParameter(walk, u"path"_qs, QFileInfo(kCmuWalk).fileName()));
    e = graph.evaluate();
    QCOMPARE(e.errorNode, blend);
    QVERIFY2(e.error.contains(u"different skeletons"_qs), qPrintable(e.error));
    QVERIFY(graph.nodeError(missing).isEmpty());

    // An input left open, a speed the resampler refuses, no Output, a clip with no path.
    QVERIFY(graph.disconnect({walk, blend, 1}));
    e = graph.evaluate();
    QCOMPARE(e.errorNode, blend);
    QVERIFY2(e.error.contains(u"not connected"_qs), qPrintable(e.error));
    MotionGraph other(m_library.loader());
    const int clip = add(other, NodeKind::Clip, {{u"path"_qs, QFileInfo(kWalk).fileName()}});
    const int speed = add(other, NodeKind::Speed, {{u"factor"_qs, 0.0}});
    wire(other, clip, speed);
    QVERIFY(!other.evaluate().ok() && other.evaluate().error.contains(u"Output"_qs));
    QCOMPARE(other.evaluate(speed).errorNode, speed);
    QVERIFY(graph.evaluate(add(graph, NodeKind::Clip)).error.contains(u"no clip"_qs));
    QVERIFY(!MotionGraph().evaluate(clip).ok()); // no loader: a message, not a crash
}

void TestGraph::evaluationEqualsComposeOperations()
{
    MotionGraph graph(m_library.loader());
    const QString walkName = QFileInfo(kWalk).fileName(), kickName = QFileInfo(kKick).fileName(),
                  punchName = QFileInfo(kPunch).fileName();
    const int walk =
        add(graph, NodeKind::Clip, {{u"path"_qs, walkName}, {u"in"_qs, 20}, {u"out"_qs, 120}});
    const int run = add(graph, NodeKind::Clip, {{u"path"_qs, kickName}, {u"in"_qs, 10}});
    const int punch = add(graph, NodeKind::Clip, {{u"path"_qs, punchName}, {u"out"_qs, 150}});
    const int trim = add(graph, NodeKind::Cut, {{u"first"_qs, 5}, {u"last"_qs, 60}});
    const int fast = add(graph, NodeKind::Speed, {{u"factor"_qs, 1.5}});
    const int flip = add(graph, NodeKind::Mirror);
    const int join =
        add(graph, NodeKind::Concatenate, {{u"inputs"_qs, 3}, {u"blends"_qs, QVariantList{12, 6}}});
    const int output = add(graph, NodeKind::Output);
    wire(graph, run, trim);
    wire(graph, trim, fast);
    wire(graph, fast, flip);
    wire(graph, walk, join, 0);
    wire(graph, flip, join, 1);
    wire(graph, punch, join, 2);
    wire(graph, join, output);
    const GraphEvaluation e = graph.evaluate();
    QVERIFY2(e.ok(), qPrintable(e.error));

    const Motion walkClip = *cut(m_library.motions[walkName], 20, 120);
    const Motion &runSource = m_library.motions[kickName];
    const Motion runClip = *cut(runSource, 10, runSource.frameCount() - 1);
    const Motion middle = *mirrored(*speedChanged(*cut(runClip, 5, 60), 1.5));
    const Motion punchClip = *cut(m_library.motions[punchName], 0, 150);
    const GraphEvaluation flipped = graph.evaluate(flip);
    QVERIFY(flipped.ok() && sameMotion(flipped.result->motion, middle));
    const Result<ComposedMotion> direct = concatenated({walkClip, middle, punchClip}, {12, 6});
    QVERIFY(direct.ok());
    QVERIFY(sameMotion(e.result->motion, direct->motion));
    QCOMPARE(e.result->clipStarts, direct->clipStarts);
    QCOMPARE(e.result->transitions.size(), direct->transitions.size());
    for (size_t i = 0; i < direct->transitions.size(); ++i) {
        QCOMPARE(e.result->transitions[i].start, direct->transitions[i].start);
        QCOMPARE(e.result->transitions[i].length, direct->transitions[i].length);
    }
}

// A blend inside a concatenation still shows on the output's timeline, where it plays.
void TestGraph::marksFollowTheComposition()
{
    MotionGraph graph(m_library.loader());
    const int a =
        add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kWalk).fileName()}, {u"out"_qs, 59}});
    const int b =
        add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kKick).fileName()}, {u"out"_qs, 59}});
    const int c =
        add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kPunch).fileName()}, {u"out"_qs, 59}});
    const int blend = add(graph, NodeKind::Blend, {{u"frames"_qs, 10}});
    const int join = add(graph, NodeKind::Concatenate, {{u"blends"_qs, QVariantList{5}}});
    wire(graph, a, blend, 0);
    wire(graph, b, blend, 1);
    wire(graph, c, join, 1);
    wire(graph, blend, join, 0);
    const GraphEvaluation e = graph.evaluate(join);
    QVERIFY2(e.ok(), qPrintable(e.error));
    QCOMPARE(e.result->motion.frameCount(), 60 + 60 + 60 - 10 - 5);
    QCOMPARE(e.result->clipStarts, (std::vector<int>{0, 50, 105}));
    QCOMPARE(e.result->transitions.size(), size_t(2));
    QCOMPARE(e.result->transitions[0].start, 50);
    QCOMPARE(e.result->transitions[0].length, 10);
    QCOMPARE(e.result->transitions[1].start, 105);
    QCOMPARE(e.result->transitions[1].length, 5);
}

void TestGraph::jsonRoundTrip()
{
    MotionGraph graph(m_library.loader());
    int previous = add(graph, NodeKind::Clip,
                       {{u"path"_qs, QFileInfo(kWalk).fileName()}, {u"in"_qs, 3}, {u"out"_qs, 90}});
    for (NodeKind kind : {NodeKind::Cut, NodeKind::Speed, NodeKind::Mirror}) {
        const int n = add(graph, kind);
        wire(graph, previous, n);
        previous = n;
    }
    QVERIFY(graph.setParameter(previous - 1, u"factor"_qs, 0.75));
    const int punch = add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kPunch).fileName()}});
    const int blend = add(graph, NodeKind::Blend, {{u"frames"_qs, 8}});
    const int join =
        add(graph, NodeKind::Concatenate, {{u"inputs"_qs, 3}, {u"blends"_qs, QVariantList{4, 9}}});
    const int output = add(graph, NodeKind::Output);
    wire(graph, previous, blend, 0);
    wire(graph, punch, blend, 1);
    wire(graph, blend, join, 0);
    wire(graph, punch, join, 1);
    wire(graph, previous, join, 2);
    wire(graph, join, output);
    for (const GraphNode &n : graph.nodes())
        QVERIFY(graph.setPosition(n.id, {n.id * 37.5, -n.id * 12.25}));

    const QJsonObject json = GraphJson::write(graph);
    // Through the bytes a project file would hold.
    const QJsonObject reread = QJsonDocument::fromJson(QJsonDocument(json).toJson()).object();
    Result<MotionGraph> read = GraphJson::read(reread, m_library.loader());
    QVERIFY2(read.ok(), qPrintable(read.error()));
    QCOMPARE(GraphJson::write(*read), json);
    QCOMPARE(read->edges(), graph.edges());
    QCOMPARE(read->nodes().size(), graph.nodes().size());
    for (const GraphNode &n : graph.nodes()) {
        const GraphNode *m = read->node(n.id);
        QVERIFY(m);
        QCOMPARE(int(m->kind), int(n.kind));
        QCOMPARE(m->position, n.position);
        QCOMPARE(m->parameters, n.parameters);
    }
    const GraphEvaluation a = graph.evaluate(), b = read->evaluate();
    QVERIFY2(a.ok() && b.ok(), qPrintable(a.error + b.error));
    QVERIFY(sameMotion(a.result->motion, b.result->motion));
}

void TestGraph::jsonProblemsAreNamed_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message");
    const QByteArray head = R"({"format":"motionsketch-graph","version":1,)";
    QTest::newRow("not a graph") << QByteArray(R"({"format":"motionsketch-sketch"})")
                                 << u"not a motionsketch-graph"_qs;
    QTest::newRow("future version")
        << QByteArray(R"({"format":"motionsketch-graph","version":7,"nodes":[],"edges":[]})")
        << u"version 7"_qs;
    QTest::newRow("no lists") << head + R"("nodes":{}})" << u"must be lists"_qs;
    QTest::newRow("unknown kind") << head + R"("nodes":[{"id":4,"kind":"teleport"}],"edges":[]})"
                                  << u"node 4 is of no known kind"_qs;
    QTest::newRow("no id") << head + R"("nodes":[{"kind":"mirror"}],"edges":[]})"
                           << u"node 1 in the list"_qs;
    QTest::newRow("duplicate id")
        << head + R"("nodes":[{"id":2,"kind":"mirror"},{"id":2,"kind":"cut"}],"edges":[]})"
        << u"already is a node 2"_qs;
    QTest::newRow("bad parameter")
        << head + R"("nodes":[{"id":3,"kind":"blend","parameters":{"frames":"many"}}],"edges":[]})"
        << u"node 3 (blend): \"frames\" must be a whole number"_qs;
    QTest::newRow("unknown parameter")
        << head + R"("nodes":[{"id":3,"kind":"mirror","parameters":{"axis":1}}],"edges":[]})"
        << u"no parameter \"axis\""_qs;
    QTest::newRow("bad position") << head +
                                         R"("nodes":[{"id":1,"kind":"cut","x":"left"}],"edges":[]})"
                                  << u"\"x\" and \"y\""_qs;
    const QByteArray two = head + R"("nodes":[{"id":1,"kind":"mirror"},{"id":2,"kind":"cut"}],)";
    QTest::newRow("edge to nowhere")
        << two + R"("edges":[{"from":1,"to":9,"port":0}]})" << u"edge 1: there is no node 9"_qs;
    QTest::newRow("edge port") << two + R"("edges":[{"from":1,"to":2,"port":1}]})"
                               << u"no input 2"_qs;
    QTest::newRow("edge fields") << two + R"("edges":[{"from":1,"to":2}]})" << u"edge 1 needs"_qs;
    QTest::newRow("cycle")
        << two + R"("edges":[{"from":1,"to":2,"port":0},{"from":2,"to":1,"port":0}]})"
        << u"edge 2: connecting node 2 (cut) to node 1 (mirror) would make a cycle"_qs;
    QTest::newRow("two outputs")
        << head + R"("nodes":[{"id":1,"kind":"output"},{"id":2,"kind":"output"}],"edges":[]})"
        << u"already has an Output"_qs;
}

void TestGraph::jsonProblemsAreNamed()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    const QJsonDocument doc = QJsonDocument::fromJson(json);
    QVERIFY2(doc.isObject(), json.constData());
    const Result<MotionGraph> read = GraphJson::read(doc.object());
    QVERIFY(!read);
    QVERIFY2(read.error().contains(message), qPrintable(read.error()));
    QVERIFY(read.error().startsWith(u"graph: "_qs));
}

void TestGraph::clipCacheReadsEachFileOnce()
{
    const QString walk = test::dataFile(kWalk);
    MS_REQUIRE_DATA(walk);
    ClipCache cache(QFileInfo(walk).absolutePath());
    MotionGraph graph(cache.loader());
    const QString name = QFileInfo(walk).fileName();
    const int a = add(graph, NodeKind::Clip, {{u"path"_qs, name}, {u"out"_qs, 40}});
    const int b = add(graph, NodeKind::Clip, {{u"path"_qs, walk}, {u"in"_qs, 41}});
    const int join = add(graph, NodeKind::Concatenate, {{u"blends"_qs, QVariantList{0}}});
    wire(graph, a, join, 0);
    wire(graph, b, join, 1);
    const GraphEvaluation e = graph.evaluate(join);
    QVERIFY2(e.ok(), qPrintable(e.error));
    QCOMPARE(cache.filesRead(), 1); // a relative and an absolute path to one file
    QCOMPARE(e.result->motion.frameCount(), m_library.motions[name].frameCount());
    const Result<Motion> noTake = cache.load(name, 3);
    QVERIFY2(!noTake && noTake.error().contains(u"no take 4"_qs), qPrintable(noTake.error()));
    QVERIFY(!cache.load(u"nowhere.bvh"_qs, 0));
    cache.forget(name);
    QVERIFY(cache.load(name, 0));
    QCOMPARE(cache.filesRead(), 2);
}

// A legal graph thousands of nodes long (a project of the user's, or a hostile one): built edge
// by edge from the Output back, as a file may list them, evaluated, shown node by node and its
// output's segments found, on a thread whose stack a recursion per node overflows; every node
// is computed once.
void TestGraph::aLongChainIsWalkedWithoutRecursion()
{
    constexpr int kLength = 5000;
    if (m_library.motions.isEmpty())
        QSKIP("needs the motion data");
    const Motion clip = *cut(m_library.motions.begin().value(), 0, 9);
    bool ok = false;
    QString why;
    std::unique_ptr<QThread> worker(QThread::create([&] {
        FakeLibrary library;
        library.motions.insert(u"clip"_qs, clip);
        MotionGraph graph(library.loader());
        std::vector<int> ids{*graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"clip"_qs}})};
        for (int i = 0; i < kLength; ++i)
            ids.push_back(*graph.addNode(NodeKind::Mirror));
        ids.push_back(*graph.addNode(NodeKind::Output));
        for (size_t i = ids.size() - 1; i > 0; --i)
            if (const Status connected = graph.connect({ids[i - 1], ids[i], 0}); !connected) {
                why = connected.error();
                return;
            }
        graph.evaluateAll();
        const std::optional<OutputSegments> segments = outputSegments(graph);
        if (!segments || segments->segments.size() != 1 || segments->frames != clip.frameCount()) {
            why = u"the chain's output is not the clip's one segment"_qs;
            return;
        }
        for (const int id : ids)
            if (graph.evaluationCount(id) != 1) {
                why = u"node %1 computed %2 times"_qs.arg(id).arg(graph.evaluationCount(id));
                return;
            }
        ok = graph.lastEvaluation(ids.back()).ok();
    }));
    worker->setStackSize(128 * 1024);
    worker->start();
    QVERIFY(worker->wait(300000));
    QVERIFY2(ok, qPrintable(why));
}

// A boxer standing still before the punch, two keys seven frames apart, the second drawn as
// the punch's reach: no timing the Warp may play (at half the clip's speed at most) moves the
// fist out that far without it outrunning the fastest the standing clip moves. The Warp
// follows those drawings less, says so, and no joint moves faster than in the clip (or than
// the Warp barely bent); the fist still goes some of the way.
void TestGraph::aWarpGivesWayRatherThanOutrunItsClip()
{
    const QString name = QFileInfo(kPunch).fileName();
    if (!m_library.motions.contains(name))
        QSKIP("needs the motion data");
    const Motion &punch = m_library.motions[name];
    const HumanoidMap map = *HumanoidMap::detect(punch);
    auto stick = [&](const Motion &m, int f) { return map.stickPose(worldPositions(m, f)); };
    auto wrist = [](const StickPose &p) {
        return (p[size_t(toIndex(StickJoint::RightWrist))] - p[size_t(toIndex(StickJoint::Neck))])
            .norm();
    };
    int reach = 0;
    for (int f = 0; f < punch.frameCount(); ++f)
        if (wrist(stick(punch, f)) > wrist(stick(punch, reach)))
            reach = f;
    QList<double> drawings;
    for (const int frame : {5, reach})
        test::drawnExactly(stick(punch, frame), 1.2, 0.1, true).appendTo(drawings);
    MotionGraph graph(m_library.loader());
    const int clip =
        add(graph, NodeKind::Clip, {{u"path"_qs, name}, {u"in"_qs, 0}, {u"out"_qs, 18}});
    const int warp = add(graph, NodeKind::Warp,
                         {{u"keys"_qs, QVariant::fromValue(QList<int>{5, 12})},
                          {u"times"_qs, QVariant::fromValue(QList<int>{0, 7})},
                          {u"timing"_qs, 1},
                          {u"follow"_qs, 1.0},
                          {u"drawings"_qs, QVariant::fromValue(drawings)}});
    wire(graph, clip, warp);
    // The same Warp barely bent: holding the standing boxer's planted feet moves him a little
    // faster than he moves himself, which no giving way of the drawings can slow.
    QVariantMap parameters = graph.node(warp)->parameters;
    parameters.insert(u"follow"_qs, 1e-6);
    const int barely = add(graph, NodeKind::Warp, parameters);
    wire(graph, clip, barely);
    const GraphEvaluation standing = graph.evaluate(clip);
    const GraphEvaluation played = graph.evaluate(warp);
    const GraphEvaluation unbent = graph.evaluate(barely);
    QVERIFY2(standing.ok() && played.ok() && unbent.ok(), qPrintable(played.error));
    const Motion &out = played.result->motion;
    const double peak =
        std::max(largestStep(standing.result->motion), 1.05 * largestStep(unbent.result->motion));
    QVERIFY2(largestStep(out) <= peak * (1 + TimeMap::kOverPeak),
             qPrintable(u"%1 against %2"_qs.arg(largestStep(out)).arg(peak)));
    const QStringList gaveWay = played.result->notes.filter(
        QRegularExpression(u"^keyframe 2 follows its drawing \\d+%: closer"_qs));
    QVERIFY2(!gaveWay.isEmpty(), qPrintable(played.result->notes.join(u'\n')));
    qInfo("%s", qPrintable(played.result->notes.join(u"; "_qs)));
    // The fist still goes out some of the way.
    const double was = wrist(stick(standing.result->motion, 12));
    const double now = wrist(stick(out, played.result->keyFrames.at(1).frame));
    qInfo("the fist %.1f from the neck, %.1f as drawn, %.1f as played", was,
          wrist(stick(punch, reach)), now);
    QVERIFY2(now > was + 0.1 * (wrist(stick(punch, reach)) - was),
             qPrintable(u"%1 against %2"_qs.arg(now).arg(was)));
}

// A walk through a Route node travels the route with its pinned keyframe at its pin, and what
// cannot be a route is refused on the node.
void TestGraph::aRouteNodeWalksTheRoute()
{
    MotionGraph graph(m_library.loader());
    const int clip = add(graph, NodeKind::Clip, {{u"path"_qs, QFileInfo(kWalk).fileName()}});
    const int warp = add(graph, NodeKind::Warp,
                         {{u"keys"_qs, QVariantList{20, 80}},
                          {u"times"_qs, QVariantList{0, 60}},
                          {u"keyframes"_qs, QVariantList{0, 3}}});
    const FloorRoute route{{1, 2}, {7, 2}};
    const int bend = add(graph, NodeKind::Route,
                         {{u"points"_qs, QVariantList{1, 2, 7, 2}},
                          {u"keyframes"_qs, QVariantList{3}},
                          {u"at"_qs, QVariantList{0.5}}});
    const int output = add(graph, NodeKind::Output);
    wire(graph, clip, warp);
    wire(graph, warp, bend);
    wire(graph, bend, output);
    const GraphEvaluation e = graph.evaluate();
    QVERIFY2(e.ok(), qPrintable(e.error));
    const ComposedMotion &out = *e.result;
    QCOMPARE(out.keyFrames.size(), size_t(2));
    QCOMPARE(out.keyFrames[1].keyframe, 3);
    const RouteBend::Deviation d = RouteBend::deviation(out.motion, route);
    const double pin = RouteBend::distanceFromPin(out.motion, out.keyFrames[1].frame, route, 3);
    qInfo("deviation rms %.3f m, largest %.3f m; keyframe 4 %.3f m from its pin", d.rms, d.most,
          pin);
    QVERIFY(d.frames > 0 && d.rms <= 0.15 && d.most <= 0.4);
    QVERIFY(pin <= 0.2);
    // Only the root moves: the marks and the pose about the root stay the Warp's.
    const GraphEvaluation warped = graph.lastEvaluation(warp);
    QCOMPARE(out.keyFrames, warped.result->keyFrames);
    QCOMPARE(out.motion.frameCount(), warped.result->motion.frameCount());
    QVERIFY(out.motion.rotation(40, 5).isApprox(warped.result->motion.rotation(40, 5), 1e-9));

    // A route longer than the walk: it walks on along its own cycle to the end (or, asked
    // not to, stops where its clip does), and the output timeline's clip plays for as long.
    const FloorRoute longer{{1, 2}, {21, 2}};
    QVERIFY(graph.setParameter(bend, u"points"_qs, QVariantList{1, 2, 21, 2}));
    const GraphEvaluation on = graph.evaluate();
    QVERIFY2(on.ok(), qPrintable(on.error));
    const RouteBend::Deviation walked = RouteBend::deviation(on.result->motion, longer);
    QVERIFY(graph.setParameter(bend, u"walk"_qs, 0));
    const GraphEvaluation off = graph.evaluate();
    QVERIFY2(off.ok(), qPrintable(off.error));
    const RouteBend::Deviation stopped = RouteBend::deviation(off.result->motion, longer);
    qInfo("20 m: walked on %.1f m (%d frames more), rms %.3f m; as captured %.1f m", walked.reached,
          on.result->walkedOn.length, walked.rms, stopped.reached);
    QVERIFY(walked.reached >= 19.75 && walked.rms <= 0.15 && walked.most <= 0.4);
    QVERIFY(stopped.reached < 16); // (slid along by the pin at 10 m)
    QCOMPARE(on.result->motion.frameCount(),
             off.result->motion.frameCount() + on.result->walkedOn.length);
    QVERIFY(!on.result->notes.filter(u"the walk goes on"_qs).isEmpty());
    QVERIFY(graph.setParameter(bend, u"walk"_qs, 1));
    QVERIFY(graph.evaluate().ok());
    const std::optional<OutputSegments> timeline = outputSegments(graph);
    QVERIFY(timeline);
    QCOMPARE(timeline->frames, on.result->motion.frameCount());
    QCOMPARE(timeline->segments.back().end, timeline->frames);
    QVERIFY(!graph.setParameter(bend, u"walk"_qs, 2));
    QVERIFY(graph.setParameter(bend, u"points"_qs, QVariantList{1, 2, 7, 2}));

    // A keyframe that does not play is said, not silently dropped.
    QVERIFY(graph.setParameter(bend, u"keyframes"_qs, QVariantList{7}));
    const GraphEvaluation missing = graph.evaluate();
    QVERIFY2(missing.ok(), qPrintable(missing.error));
    QVERIFY2(!missing.result->notes.filter(u"keyframe 8 is pinned to the route"_qs).isEmpty(),
             qPrintable(missing.result->notes.join(u'\n')));

    // What is no route: refused where it is set, or on the node that has it.
    const Status far = graph.setParameter(bend, u"at"_qs, QVariantList{1.5});
    QVERIFY2(!far && far.error().contains(u"at most 1"_qs), qPrintable(far.error()));
    QVERIFY(graph.setParameter(bend, u"at"_qs, QVariantList{0.5, 0.7}));
    GraphEvaluation bad = graph.evaluate();
    QVERIFY(!bad.ok() && bad.errorNode == bend);
    QVERIFY2(bad.error.contains(u"1 pinned keyframes need as many places"_qs),
             qPrintable(bad.error));
    QVERIFY(graph.setParameter(bend, u"at"_qs, QVariantList{0.5}));
    QVERIFY(graph.setParameter(bend, u"points"_qs, QVariantList{1, 2, 7}));
    bad = graph.evaluate();
    QVERIFY2(!bad.ok() && bad.error.contains(u"even count"_qs), qPrintable(bad.error));
    QVERIFY(graph.setParameter(bend, u"points"_qs, QVariantList{}));
    bad = graph.evaluate();
    QVERIFY2(!bad.ok() && bad.error.contains(u"no points"_qs), qPrintable(bad.error));

    // And it is kept in a project's graph as it is.
    QVERIFY(graph.setParameter(bend, u"points"_qs, QVariantList{1, 2, 7, 2.5}));
    const Result<MotionGraph> back = GraphJson::read(GraphJson::write(graph));
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->node(bend)->parameters, graph.node(bend)->parameters);
}

QTEST_GUILESS_MAIN(TestGraph)
#include "test_graph.moc"

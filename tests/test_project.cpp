// The project file (issue 7, part 6): a project composed over a small Bandai index read back
// equal, the database found after the project and the database moved together, a moved
// database reported and relocated, every problem named, and truncated, mutated and oversized
// files refused without a crash (fuzz_project goes on from here).

#include "CliRun.h"
#include "JsonMutation.h"
#include "ProjectSamples.h"
#include "TestData.h"
#include "database/MotionDatabase.h"
#include "database/MotionIndexer.h"
#include "graph/AutoComposer.h"
#include "graph/GraphJson.h"
#include "models/SegmentsModel.h"
#include "project/ProjectDocument.h"
#include "project/ProjectFile.h"
#include "project/Storyboard.h"
#include "sketch/PoseLifter.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace ms;

namespace {

const QString kProjectDir = QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/projects");
const QString kSketch =
    QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/walk_then_punch.json");
const QStringList kClips = {
    u"dataset-1_walk_normal_001.bvh"_qs,  u"dataset-1_walk_happy_001.bvh"_qs,
    u"dataset-1_walk_old_001.bvh"_qs,     u"dataset-1_run_normal_001.bvh"_qs,
    u"dataset-1_punch_normal_001.bvh"_qs, u"dataset-1_punch_normal_002.bvh"_qs,
    u"dataset-1_kick_normal_001.bvh"_qs,  u"dataset-1_bow_normal_001.bvh"_qs};

QJsonObject objectOf(const QByteArray &json)
{
    return QJsonDocument::fromJson(json).object();
}

QByteArray bytesOf(const QJsonObject &o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

bool rename(const QString &from, const QString &to)
{
    QDir().mkpath(QFileInfo(to).absolutePath());
    return QDir().rename(from, to);
}

} // namespace

class TestProject : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void roundTripOfAComposedProject();
    void characterAndExportOptionsAreKept();
    void theProjectAndItsDatabaseMoveTogether();
    void aMovedDatabaseIsReportedAndRelocated();
    void relocationMovesWhatWasInside();
    void theSegmentsFollowTheSketch();
    void invalidProjectsNameTheProblem_data();
    void invalidProjectsNameTheProblem();
    void truncatedProjects();
    void mutatedProjectsNeverCrash();
    void oversizedProjectsAreRefusedQuickly();
    void checkedInProjects();
    void composeCommandSavesAProject();
    void theDocumentWritesWhatItHolds();

private:
    QString composedJson() const;

    QTemporaryDir m_dir;
    QString m_studio, m_mocap, m_projectPath;
    std::optional<MotionDatabase> m_database;
    std::optional<Project> m_project; // composed over the database
    int m_composedFrames = 0;
};

void TestProject::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_studio = m_dir.filePath(u"studio"_qs);
    m_mocap = m_studio + u"/mocap"_qs;
    m_projectPath = m_studio + u"/walk_then_punch.msproj"_qs;
    QVERIFY(QDir().mkpath(m_mocap));
    // The data-free tests run without it; the composed project needs a few Bandai clips.
    const QString root = test::dataRoot();
    if (root.isEmpty())
        return;
    const QString source =
        root + u"/bandai-namco/dataset/Bandai-Namco-Research-Motiondataset-1/data/"_qs;
    for (const QString &clip : kClips)
        if (!QFile::copy(source + clip, m_mocap + u'/' + clip))
            return;
    IndexOptions options;
    options.labelPattern = u"^dataset-\\d+_(?<label>[^_]+)_"_qs;
    const Result<IndexSummary> indexed = MotionIndexer::index(m_mocap, options);
    QVERIFY2(indexed.ok(), qPrintable(indexed.error()));
    QCOMPARE(indexed->motions, int(kClips.size()));
    Result<MotionDatabase> db = MotionDatabase::open(m_mocap);
    QVERIFY2(db.ok(), qPrintable(db.error()));
    m_database = std::move(*db);

    const Result<Sketch> sketch = SketchFile::read(kSketch);
    QVERIFY2(sketch.ok(), qPrintable(sketch.error()));
    const PoseLifter lifter(*m_database);
    const Result<std::vector<Query>> queries = SketchQuery::queries(*sketch, lifter);
    QVERIFY2(queries.ok(), qPrintable(queries.error()));
    SearchOptions search;
    search.top = 5;
    std::vector<std::vector<SearchResult>> results;
    AutoComposeOptions composing; // as the app composes: on the sketch's timing
    for (const Query &q : *queries) {
        results.push_back(SearchEngine::search(*m_database, q, search));
        composing.keyTimes.push_back(q.times());
        composing.drawings.push_back(q.drawings());
    }
    // Every keyframe of this sketch is read: the sketch keyframes of each segment are its own.
    composing.sketchKeyframes = sketch->effectiveSegments();
    ClipCache clips(m_mocap);
    const Result<Composition> composition =
        AutoComposer::compose(*m_database, results, clips.loader(), composing);
    QVERIFY2(composition.ok(), qPrintable(composition.error()));
    m_composedFrames = composition->motion->motion.frameCount();

    Project project;
    project.setSketch(*sketch);
    project.setDatabase(m_mocap);
    for (size_t s = 0; s < results.size(); ++s)
        project.setResults(int(s), *m_database, results[s]);
    project.applyComposition(*m_database, *composition);
    project.setCurrentSegment(1);
    project.setPlayheadFrame(57);
    QCOMPARE(project.segmentCount(), 2);
    QVERIFY(project.segments()[1].chosen.has_value());
    m_project = std::move(project);
}

QString TestProject::composedJson() const
{
    return QString::fromUtf8(ProjectFile::toJson(*m_project, m_projectPath));
}

void TestProject::roundTripOfAComposedProject()
{
    if (!m_project)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QVERIFY(m_project->isModified());
    const Status written = ProjectFile::write(*m_project, m_projectPath);
    QVERIFY2(written.ok(), qPrintable(written.error()));
    m_project->markSaved(m_projectPath);
    QVERIFY(!m_project->isModified());

    const Result<OpenedProject> opened = ProjectFile::read(m_projectPath);
    QVERIFY2(opened.ok(), qPrintable(opened.error()));
    const Project &back = opened->project;
    const QString difference = test::projectDifference(*m_project, back);
    QVERIFY2(difference.isEmpty(), qPrintable(difference));
    QCOMPARE(ProjectFile::toJson(back, m_projectPath),
             ProjectFile::toJson(*m_project, m_projectPath));
    QVERIFY(opened->missingDatabase.isEmpty());
    QCOMPARE(back.filePath(), m_projectPath);
    QVERIFY(!back.isModified());
    QCOMPARE(back.currentSegment(), 1);
    QCOMPARE(back.playheadFrame(), 57);

    // The folder is stored relative to the project, the default catalog not at all.
    const QJsonObject json = objectOf(ProjectFile::toJson(back, m_projectPath));
    QCOMPARE(json[u"format"_qs].toString(), u"motionsketch-project"_qs);
    QCOMPARE(json[u"version"_qs].toInt(), 1);
    QCOMPARE(json[u"database"_qs][u"folder"_qs].toString(), u"mocap"_qs);
    QCOMPARE(json[u"database"_qs][u"absolute_folder"_qs].toString(), m_mocap);
    QVERIFY(!json[u"database"_qs].toObject().contains(u"catalog"_qs));
    QCOMPARE(json[u"segments"_qs].toArray().size(), 2);
    QCOMPARE(json[u"segments"_qs][0][u"results"_qs].toArray().size(), 5);

    // The choices name the database's motions, and the graph plays the composed motion.
    for (const ProjectSegment &segment : back.segments()) {
        const std::optional<SearchResult> result = segment.chosen->toSearch(*m_database);
        QVERIFY(result.has_value());
        QCOMPARE(m_database->motion(result->motion).path, segment.chosen->path);
        QVERIFY(segment.chosen->rank >= 1 && segment.chosen->rank <= 5);
        QCOMPARE(segment.results[size_t(segment.chosen->rank - 1)], *segment.chosen);
    }
    qInfo("segment 1: %s (rank %d), segment 2: %s (rank %d); %lld bytes",
          qPrintable(back.segments()[0].chosen->path), back.segments()[0].chosen->rank,
          qPrintable(back.segments()[1].chosen->path), back.segments()[1].chosen->rank,
          QFileInfo(m_projectPath).size());
    ClipCache clips(back.databaseFolder());
    MotionGraph graph = back.graph();
    graph.setLoader(clips.loader());
    const GraphEvaluation played = graph.evaluate();
    QVERIFY2(played.ok(), qPrintable(played.error));
    QCOMPARE(played.result->motion.frameCount(), m_composedFrames);

    if (qEnvironmentVariableIsSet("MOTIONSKETCH_UPDATE_PROJECT_SEEDS")) {
        // The checked-in seeds of fuzz_project: this project with its database somewhere else.
        Project seed = back;
        seed.setDatabase(u"/srv/mocap/bandai"_qs);
        QVERIFY(ProjectFile::write(seed, kProjectDir + u"/walk_then_punch.msproj"_qs).ok());
        QVERIFY(ProjectFile::write(test::sampleProject(u"/srv/mocap/bandai"_qs, {}, 3),
                                   kProjectDir + u"/sample.msproj"_qs)
                    .ok());
    }
}

// The character and how the composition was last exported come back as saved; the rig file
// is found relative to the project when both moved; a project without them reads as before.
void TestProject::characterAndExportOptionsAreKept()
{
    QTemporaryDir dir;
    const QString rig = dir.filePath(u"rigs/hero.fbx"_qs);
    QVERIFY(QDir().mkpath(dir.filePath(u"rigs"_qs)));
    QFile touchRig(rig);
    QVERIFY(touchRig.open(QIODevice::WriteOnly));
    touchRig.close();
    Project project;
    project.setCharacter({rig, {}, 0, 12});
    ExportOptions options;
    options.fps = 24;
    options.units = ExportOptions::Units::Meters;
    options.root = RootMotion::InPlace;
    options.rootBone = true;
    project.setExportOptions(options);
    const QString path = dir.filePath(u"hero.msproj"_qs);
    QVERIFY(ProjectFile::write(project, path).ok());
    const Result<OpenedProject> back = ProjectFile::read(path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->project.character().file, QFileInfo(rig).absoluteFilePath());
    QCOMPARE(back->project.character().referenceFrame, 12);
    QVERIFY(back->project.exportOptions() == options);

    Project fromDatabase;
    fromDatabase.setCharacter({{}, u"cmu/02_01.amc"_qs, 0});
    QVERIFY(ProjectFile::write(fromDatabase, path).ok());
    const Result<OpenedProject> clip = ProjectFile::read(path);
    QVERIFY2(clip.ok(), qPrintable(clip.error()));
    QCOMPARE(clip->project.character().databaseClip, u"cmu/02_01.amc"_qs);
    QVERIFY(clip->project.character().file.isEmpty());
    QVERIFY(clip->project.exportOptions() == ExportOptions());

    // Moved together, the rig is found beside the project again.
    QTemporaryDir moved;
    QVERIFY(ProjectFile::write(project, path).ok());
    QVERIFY(QDir().rename(dir.filePath(u"rigs"_qs), moved.filePath(u"rigs"_qs)));
    QVERIFY(QFile::rename(path, moved.filePath(u"hero.msproj"_qs)));
    const Result<OpenedProject> there = ProjectFile::read(moved.filePath(u"hero.msproj"_qs));
    QVERIFY2(there.ok(), qPrintable(there.error()));
    QCOMPARE(there->project.character().file,
             QFileInfo(moved.filePath(u"rigs/hero.fbx"_qs)).absoluteFilePath());

    const Result<OpenedProject> bad = ProjectFile::parse(
        R"({"format": "motionsketch-project", "version": 1, "sketch": {"format":
        "motionsketch-sketch", "version": 1, "keyframes": []}, "export": {"root": "up"}})",
        path);
    QVERIFY(!bad.ok());
    QVERIFY2(bad.error().contains(u"export options"_qs), qPrintable(bad.error()));
}

void TestProject::theProjectAndItsDatabaseMoveTogether()
{
    if (!m_project)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QVERIFY(ProjectFile::write(*m_project, m_projectPath).ok());
    const QString moved = m_dir.filePath(u"backup/2024/studio"_qs);
    QVERIFY(rename(m_studio, moved));
    const Result<OpenedProject> opened = ProjectFile::read(moved + u"/walk_then_punch.msproj"_qs);
    QVERIFY(rename(moved, m_studio));
    QVERIFY2(opened.ok(), qPrintable(opened.error()));
    QVERIFY(opened->missingDatabase.isEmpty());
    QCOMPARE(opened->project.databaseFolder(), moved + u"/mocap"_qs);
    QVERIFY(opened->project.catalogPath().isEmpty());

    // Moved alone, the project still finds the database where it was.
    const QString alone = m_dir.filePath(u"elsewhere/copy.msproj"_qs);
    QVERIFY(QDir().mkpath(QFileInfo(alone).absolutePath()));
    QVERIFY(QFile::copy(m_projectPath, alone));
    const Result<OpenedProject> copy = ProjectFile::read(alone);
    QVERIFY2(copy.ok(), qPrintable(copy.error()));
    QVERIFY(copy->missingDatabase.isEmpty());
    QCOMPARE(copy->project.databaseFolder(), m_mocap);
    // And saved there, it keeps the way to it.
    QCOMPARE(objectOf(ProjectFile::toJson(copy->project, alone))[u"database"_qs][u"folder"_qs]
                 .toString(),
             u"../studio/mocap"_qs);
}

void TestProject::aMovedDatabaseIsReportedAndRelocated()
{
    if (!m_project)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    QVERIFY(ProjectFile::write(*m_project, m_projectPath).ok());
    const QString archive = m_dir.filePath(u"archive/mocap"_qs);
    QVERIFY(rename(m_mocap, archive));
    Result<OpenedProject> opened = ProjectFile::read(m_projectPath);
    QVERIFY2(opened.ok(), qPrintable(opened.error()));
    // "Where did it go?": the folder the project expected.
    QCOMPARE(opened->missingDatabase, m_mocap);
    QCOMPARE(opened->project.databaseFolder(), m_mocap);
    QVERIFY(!opened->project.isModified());

    opened->project.relocateDatabase(archive);
    QCOMPARE(opened->project.databaseFolder(), archive);
    QVERIFY(opened->project.isModified());
    // Everything but the folder is as it was.
    Project expected = *m_project;
    expected.setDatabase(archive);
    QVERIFY2(test::projectDifference(expected, opened->project).isEmpty(),
             qPrintable(test::projectDifference(expected, opened->project)));
    // The relocated database opens and holds the chosen clips.
    const Result<MotionDatabase> db = MotionDatabase::open(opened->project.databaseFolder());
    QVERIFY2(db.ok(), qPrintable(db.error()));
    for (const ProjectSegment &segment : opened->project.segments())
        QVERIFY(segment.chosen->toSearch(*db).has_value());

    QVERIFY(ProjectFile::write(opened->project, m_projectPath).ok());
    const Result<OpenedProject> again = ProjectFile::read(m_projectPath);
    QVERIFY(rename(archive, m_mocap));
    QVERIFY2(again.ok(), qPrintable(again.error()));
    QVERIFY(again->missingDatabase.isEmpty());
    QCOMPARE(again->project.databaseFolder(), archive);
    QCOMPARE(
        objectOf(ProjectFile::toJson(again->project, m_projectPath))[u"database"_qs][u"folder"_qs]
            .toString(),
        u"../archive/mocap"_qs);
    // Gone back: the stored relative path no longer leads there, and that is said too.
    const Result<OpenedProject> gone = ProjectFile::read(m_projectPath);
    QVERIFY2(gone.ok(), qPrintable(gone.error()));
    QCOMPARE(gone->missingDatabase, archive);
}

void TestProject::relocationMovesWhatWasInside()
{
    Project project = test::sampleProject(u"/data/old/mocap"_qs, {});
    project.setDatabase(u"/data/old/mocap"_qs, u"/data/old/mocap/custom/index.sqlite"_qs);
    MotionGraph graph;
    const int inside =
        *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"/data/old/mocap/a/x.bvh"_qs}});
    const int outside = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"/home/me/y.bvh"_qs}});
    const int relative = *graph.addNode(NodeKind::Clip, {}, {{u"path"_qs, u"a/z.bvh"_qs}});
    project.setGraph(graph);
    const quint64 before = project.revision();
    project.relocateDatabase(u"/mnt/new/mocap"_qs);
    QVERIFY(project.revision() > before);
    QCOMPARE(project.databaseFolder(), u"/mnt/new/mocap"_qs);
    QCOMPARE(project.catalogPath(), u"/mnt/new/mocap/custom/index.sqlite"_qs);
    QCOMPARE(project.graph().node(inside)->stringParameter(u"path"_qs), u"a/x.bvh"_qs);
    QCOMPARE(project.graph().node(outside)->stringParameter(u"path"_qs), u"/home/me/y.bvh"_qs);
    QCOMPARE(project.graph().node(relative)->stringParameter(u"path"_qs), u"a/z.bvh"_qs);

    // A catalog of the user's cache stays where it is; a custom one is stored and read back.
    project.setDatabase(u"/data/old/mocap"_qs, u"/home/me/.cache/c.sqlite"_qs);
    project.relocateDatabase(u"/mnt/new/mocap"_qs);
    QCOMPARE(project.catalogPath(), u"/home/me/.cache/c.sqlite"_qs);
    const QString path = m_dir.filePath(u"catalog.msproj"_qs);
    const QJsonObject json = objectOf(ProjectFile::toJson(project, path));
    QCOMPARE(json[u"database"_qs][u"absolute_catalog"_qs].toString(),
             u"/home/me/.cache/c.sqlite"_qs);
    const Result<OpenedProject> back = ProjectFile::parse(bytesOf(json), path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QCOMPARE(back->project.catalogPath(), u"/home/me/.cache/c.sqlite"_qs);
    QCOMPARE(back->missingDatabase, u"/mnt/new/mocap"_qs);
}

void TestProject::theSegmentsFollowTheSketch()
{
    Project project = test::sampleProject(m_mocap, {}, 2);
    QCOMPARE(project.segmentCount(), 2);
    QVERIFY(!project.isModified());
    Sketch sketch = project.sketch();
    sketch.segments = {{0, 1}, {2}, {3, 4}};
    project.setSketch(sketch);
    QVERIFY(project.isModified());
    QCOMPARE(project.segmentCount(), 3);
    QVERIFY(project.segments()[0].chosen && project.segments()[1].chosen);
    QVERIFY(!project.segments()[2].chosen);
    sketch.segments.clear();
    project.setSketch(sketch);
    QCOMPARE(project.segmentCount(), 1);
    QCOMPARE(project.currentSegment(), 0);
    // Out of range: ignored, not a crash.
    project.setChosen(5, std::nullopt);
    project.setResults(-1, {});
    project.setCurrentSegment(9);
    QCOMPARE(project.currentSegment(), 0);
    // An empty project is a valid file too (saved before anything was drawn).
    const Result<OpenedProject> empty = ProjectFile::parse(ProjectFile::toJson(Project(), {}), {});
    QVERIFY2(empty.ok(), qPrintable(empty.error()));
    QCOMPARE(empty->project.segmentCount(), 1);
    QVERIFY(empty->project.databaseFolder().isEmpty());
    QVERIFY(empty->missingDatabase.isEmpty());
}

void TestProject::invalidProjectsNameTheProblem_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message");
    const QJsonObject base = objectOf(ProjectFile::toJson(test::sampleProject(m_mocap, {}, 3), {}));
    auto with = [&](const std::function<void(QJsonObject &)> &edit) {
        QJsonObject o = base;
        edit(o);
        return bytesOf(o);
    };
    auto segment = [](QJsonObject &o, int s, const std::function<void(QJsonObject &)> &edit) {
        QJsonArray segments = o[u"segments"_qs].toArray();
        QJsonObject one = segments[s].toObject();
        edit(one);
        segments[s] = one;
        o[u"segments"_qs] = segments;
    };
    auto result = [&](QJsonObject &o, const QString &key, const QJsonValue &value) {
        segment(o, 1, [&](QJsonObject &s) {
            QJsonArray results = s[u"results"_qs].toArray();
            QJsonObject r = results[2].toObject();
            if (value.isUndefined())
                r.remove(key);
            else
                r[key] = value;
            results[2] = r;
            s[u"results"_qs] = results;
        });
    };
    QTest::newRow("not an object") << QByteArray("[1, 2]") << u"top level is not an object"_qs;
    QTest::newRow("not JSON") << QByteArray("{\"format\": ") << u"not JSON: line 1"_qs;
    QTest::newRow("empty") << QByteArray(" \n") << u"the file is empty"_qs;
    QTest::newRow("a sketch file")
        << SketchFile::toJson(Sketch{}) << u"not a MotionSketch project"_qs;
    QTest::newRow("version") << with([](QJsonObject &o) { o[u"version"_qs] = 2; })
                             << u"project version 2 is not one this program reads"_qs;
    QTest::newRow("no sketch") << with([](QJsonObject &o) { o.remove(u"sketch"_qs); })
                               << u"no \"sketch\" object"_qs;
    QTest::newRow("sketch keyframes") << with([](QJsonObject &o) {
        QJsonObject s = o[u"sketch"_qs].toObject();
        s[u"keyframes"_qs] = 3;
        o[u"sketch"_qs] = s;
    }) << u"sketch: no \"keyframes\" list"_qs;
    QTest::newRow("sketch point") << with([](QJsonObject &o) {
        QJsonObject s = o[u"sketch"_qs].toObject();
        QJsonArray k = s[u"keyframes"_qs].toArray();
        QJsonObject k1 = k[1].toObject();
        k1[u"strokes"_qs] =
            QJsonArray{QJsonObject{{u"points"_qs, QJsonArray{QJsonArray{1, u"x"_qs}}}}};
        k[1] = k1;
        s[u"keyframes"_qs] = k;
        o[u"sketch"_qs] = s;
    }) << u"sketch: keyframe 1, stroke 0, point 0"_qs;
    QTest::newRow("graph kind") << with([](QJsonObject &o) {
        QJsonObject g = o[u"graph"_qs].toObject();
        QJsonArray nodes = g[u"nodes"_qs].toArray();
        QJsonObject n = nodes[0].toObject();
        n[u"kind"_qs] = u"teleport"_qs;
        nodes[0] = n;
        g[u"nodes"_qs] = nodes;
        o[u"graph"_qs] = g;
    }) << u"graph: node 1 is of no known kind (\"teleport\")"_qs;
    QTest::newRow("graph cycle") << with([](QJsonObject &o) {
        QJsonObject g = o[u"graph"_qs].toObject();
        QJsonArray edges = g[u"edges"_qs].toArray();
        edges.append(QJsonObject{{u"from"_qs, 3}, {u"to"_qs, 3}, {u"port"_qs, 0}});
        g[u"edges"_qs] = edges;
        o[u"graph"_qs] = g;
    }) << u"graph: edge 4"_qs;
    QTest::newRow("graph not an object")
        << with([](QJsonObject &o) { o[u"graph"_qs] = 1; }) << u"\"graph\" is not an object"_qs;
    QTest::newRow("segment count") << with([](QJsonObject &o) {
        QJsonArray segments = o[u"segments"_qs].toArray();
        segments.append(QJsonObject{});
        o[u"segments"_qs] = segments;
    }) << u"3 segments of choices, but the sketch has 2 segments"_qs;
    QTest::newRow("chosen path") << with([&](QJsonObject &o) {
        segment(o, 0, [](QJsonObject &s) {
            QJsonObject c = s[u"chosen"_qs].toObject();
            c.remove(u"path"_qs);
            s[u"chosen"_qs] = c;
        });
    }) << u"segment 1, chosen result: no \"path\""_qs;
    QTest::newRow("start frame") << with([&](QJsonObject &o) {
        result(o, u"start_frame"_qs, -1);
    }) << u"segment 2, result 3: \"start_frame\" is not a whole number"_qs;
    QTest::newRow("end frame") << with([&](QJsonObject &o) { result(o, u"end_frame"_qs, 2.5); })
                               << u"segment 2, result 3: \"end_frame\" is not a whole number"_qs;
    QTest::newRow("no end frame") << with([&](QJsonObject &o) {
        result(o, u"end_frame"_qs, QJsonValue(QJsonValue::Undefined));
    }) << u"\"end_frame\" is not a whole number"_qs;
    QTest::newRow("span") << with([&](QJsonObject &o) { result(o, u"end_frame"_qs, 0); })
                          << u"segment 2, result 3: the matched span ends (frame 0) before it "
                             u"starts (frame 30)"_qs;
    QTest::newRow("cost") << with([&](QJsonObject &o) { result(o, u"cost"_qs, u"cheap"_qs); })
                          << u"\"cost\" is not a finite number"_qs;
    QTest::newRow("take") << with([&](QJsonObject &o) { result(o, u"take"_qs, -2); })
                          << u"\"take\" is not a whole number of at least 0"_qs;
    QTest::newRow("matches") << with([&](QJsonObject &o) {
        result(o, u"matches"_qs, QJsonArray{QJsonArray{0, 1}, QJsonArray{1}});
    }) << u"segment 2, result 3, match 2: not a pair"_qs;
    QTest::newRow("path type") << with([&](QJsonObject &o) { result(o, u"path"_qs, 7); })
                               << u"\"path\" is not a text"_qs;
    QTest::newRow("long path") << with([&](QJsonObject &o) {
        result(o, u"path"_qs, QString(5000, u'a'));
    }) << u"\"path\" is 5000 characters long (at most 4096)"_qs;
    QTest::newRow("results") << with([&](QJsonObject &o) {
        segment(o, 0, [](QJsonObject &s) {
            QJsonArray many;
            for (int i = 0; i < 1001; ++i)
                many.append(QJsonObject{
                    {u"path"_qs, u"a.bvh"_qs}, {u"start_frame"_qs, 0}, {u"end_frame"_qs, 0}});
            s[u"results"_qs] = many;
        });
    }) << u"segment 1: 1001 results (at most 1000)"_qs;
    QTest::newRow("current segment") << with([](QJsonObject &o) {
        o[u"ui"_qs] = QJsonObject{{u"current_segment"_qs, 5}};
    }) << u"ui: current segment 5 does not exist"_qs;
    QTest::newRow("playhead") << with([](QJsonObject &o) {
        o[u"ui"_qs] = QJsonObject{{u"playhead_frame"_qs, -3}};
    }) << u"ui: the playhead frame"_qs;
    QTest::newRow("database folder") << with([](QJsonObject &o) {
        o[u"database"_qs] = QJsonObject{{u"folder"_qs, 12}};
    }) << u"database: \"folder\" is not a text"_qs;
    QTest::newRow("absolute folder") << with([](QJsonObject &o) {
        o[u"database"_qs] = QJsonObject{{u"absolute_folder"_qs, u"mocap"_qs}};
    }) << u"database: an \"absolute_\" path is relative"_qs;
    QTest::newRow("catalog alone") << with([](QJsonObject &o) {
        o[u"database"_qs] = QJsonObject{{u"catalog"_qs, u"c.sqlite"_qs}};
    }) << u"database: a catalog but no folder"_qs;
}

void TestProject::invalidProjectsNameTheProblem()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    const Result<OpenedProject> opened = ProjectFile::parse(json, {}, u"bad.msproj"_qs);
    QVERIFY(!opened.ok());
    QVERIFY2(opened.error().startsWith(u"bad.msproj: "_qs) && opened.error().contains(message),
             qPrintable(opened.error()));
}

void TestProject::truncatedProjects()
{
    QList<QByteArray> wholes{
        ProjectFile::toJson(test::sampleProject(m_mocap, m_projectPath, 5), m_projectPath)};
    if (m_project)
        wholes << composedJson().toUtf8();
    qint64 cuts = 0;
    for (const QByteArray &whole : wholes) {
        QVERIFY(ProjectFile::parse(whole, m_projectPath).ok());
        const qsizetype end = whole.trimmed().size();
        for (qsizetype n = 0; n < end; ++n) {
            const Result<OpenedProject> p =
                ProjectFile::parse(whole.left(n), m_projectPath, u"cut.msproj"_qs);
            QVERIFY2(!p.ok(), qPrintable(QString::number(n)));
            QVERIFY2(p.error().startsWith(u"cut.msproj: not JSON: line "_qs) ||
                         p.error() == u"cut.msproj: the file is empty"_qs,
                     qPrintable(QString::number(n) + u": "_qs + p.error()));
            ++cuts;
        }
    }
    qInfo("%lld truncations refused", cuts);
}

void TestProject::mutatedProjectsNeverCrash()
{
    std::mt19937 random(20240917);
    QList<QByteArray> seeds{
        ProjectFile::toJson(test::sampleProject(m_mocap, m_projectPath, 4), m_projectPath)};
    if (m_project)
        seeds << composedJson().toUtf8();
    int accepted = 0;
    constexpr int kRounds = 3000;
    for (int round = 0; round < kRounds; ++round) {
        const QByteArray json = test::mutatedJson(seeds[int(random() % seeds.size())], random);
        const Result<OpenedProject> p = ProjectFile::parse(json, m_projectPath);
        if (!p) {
            QVERIFY(!p.error().isEmpty());
            continue;
        }
        ++accepted;
        // What is accepted is written so that it reads back the same.
        const QByteArray again = ProjectFile::toJson(p->project, m_projectPath);
        const Result<OpenedProject> back = ProjectFile::parse(again, m_projectPath);
        QVERIFY2(back.ok(), qPrintable(back.error()));
        QVERIFY2(test::projectDifference(p->project, back->project).isEmpty(),
                 qPrintable(test::projectDifference(p->project, back->project)));
    }
    qInfo("%d of %d mutated projects were still valid", accepted, kRounds);
}

void TestProject::oversizedProjectsAreRefusedQuickly()
{
    // Larger than a project can be: refused by its size, unread.
    const QString big = m_dir.filePath(u"big.msproj"_qs);
    QFile file(big);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QVERIFY(file.resize(ProjectFile::kMaxBytes + 1)); // sparse
    file.close();
    const Result<OpenedProject> huge = ProjectFile::read(big);
    QVERIFY(!huge.ok());
    QVERIFY2(huge.error().contains(u"a project file holds at most 96 MB"_qs),
             qPrintable(huge.error()));
    QFile::remove(big);

    // Millions of empty lists fit in the size but are no project: the census refuses them
    // before QJsonDocument would spend gigabytes.
    QByteArray lists = "{\"format\":\"motionsketch-project\",\"version\":1,\"x\":[";
    for (int i = 0; i < 4'000'000; ++i)
        lists += "[],";
    lists += "[]]}";
    QElapsedTimer timer;
    timer.start();
    const Result<OpenedProject> many = ProjectFile::parse(lists, {});
    QVERIFY(!many.ok());
    QVERIFY2(many.error().contains(u"more than a project holds"_qs), qPrintable(many.error()));
    // The time is reported, not asserted (speed belongs to benchmarks).
    qInfo("%lld MB of empty lists refused in %lld ms", qint64(lists.size() >> 20), timer.elapsed());

    // Missing and folder.
    QVERIFY(ProjectFile::read(m_dir.filePath(u"none.msproj"_qs))
                .error()
                .endsWith(u": no such file"_qs));
    QVERIFY(ProjectFile::read(m_dir.path()).error().endsWith(u": a folder, not a project file"_qs));
    const Status nowhere =
        ProjectFile::write(Project(), m_dir.filePath(u"no/such/folder/x.msproj"_qs));
    QVERIFY(!nowhere.ok());
    QVERIFY2(nowhere.error().contains(u"x.msproj"_qs), qPrintable(nowhere.error()));
}

void TestProject::checkedInProjects()
{
    const QStringList names = QDir(kProjectDir).entryList({u"*.msproj"_qs}, QDir::Files);
    QVERIFY(names.size() >= 2);
    for (const QString &name : names) {
        const Result<OpenedProject> opened = ProjectFile::read(kProjectDir + u'/' + name);
        QVERIFY2(opened.ok(), qPrintable(opened.error()));
        QVERIFY(!opened->project.sketch().keyframes.empty());
        QVERIFY(opened->project.segments()[0].chosen.has_value());
    }
}

// motionsketch-cli compose --project: the composition as the app would have it after "Generate".
void TestProject::composeCommandSavesAProject()
{
    if (!m_project)
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const QString out = m_dir.filePath(u"cli.bvh"_qs);
    const QString path = m_dir.filePath(u"cli.msproj"_qs);
    const test::CliRun r =
        test::runCli({u"compose"_qs, u"--db"_qs, m_mocap, u"--sketch"_qs, kSketch, u"--out"_qs, out,
                      u"--project"_qs, path, u"--json"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonObject o = objectOf(r.out);
    QCOMPARE(o[u"project"_qs].toString(), path);
    const Result<OpenedProject> opened = ProjectFile::read(path);
    QVERIFY2(opened.ok(), qPrintable(opened.error()));
    QVERIFY(opened->missingDatabase.isEmpty());
    QCOMPARE(opened->project.databaseFolder(), m_mocap);
    QCOMPARE(SketchFile::toJson(opened->project.sketch()), SketchFile::toJson(m_project->sketch()));
    // The same search and composition as this test's own.
    QCOMPARE(opened->project.segments(), m_project->segments());
    QCOMPARE(GraphJson::write(opened->project.graph()), GraphJson::write(m_project->graph()));
    for (int s = 0; s < 2; ++s)
        QCOMPARE(opened->project.segments()[size_t(s)].chosen->path,
                 o[u"segments"_qs][s][u"path"_qs].toString());

    const test::CliRun nowhere =
        test::runCli({u"compose"_qs, u"--db"_qs, m_mocap, u"--sketch"_qs, kSketch, u"--out"_qs, out,
                      u"--project"_qs, m_dir.filePath(u"no/such/x.msproj"_qs)});
    QCOMPARE(nowhere.status, 1);
    QVERIFY2(nowhere.err.contains("x.msproj"), nowhere.err.constData());
}

// The window's document written as a project: the storyboard, the graph, each segment's results
// and choice (a pin over the composer's pick, ranked by its place among the results), the
// character and the export options, with the revision and modified state it is given.
void TestProject::theDocumentWritesWhatItHolds()
{
    if (!m_database)
        QSKIP("needs the Bandai clips (MOTIONSKETCH_DATA)");
    ProjectDocument document;
    document.storyboard()->reset(m_project->sketch());
    document.setDatabase(m_mocap);
    auto graph = std::make_unique<MotionGraph>(m_project->graph());
    document.setGraph(std::move(graph));
    ProjectCharacter rig;
    rig.file = m_dir.filePath(u"hero.fbx"_qs);
    document.setCharacter(rig);
    ExportOptions options;
    options.root = RootMotion::InPlace;
    document.setExportOptions(options);
    SegmentsModel results;
    results.setSegments(m_project->sketch().effectiveSegments());
    for (int s = 0; s < m_project->segmentCount(); ++s) {
        std::vector<SearchResult> found;
        for (const ProjectResult &r : m_project->segments()[size_t(s)].results)
            found.push_back(*r.toSearch(*m_database));
        results.setResults(s, found);
    }
    const SearchResult second = results.results(1)[1];
    document.setPin(1, second);

    const Project written = document.toProject(&*m_database, &results, 42, true);
    QCOMPARE(SketchFile::toJson(written.sketch()), SketchFile::toJson(m_project->sketch()));
    QCOMPARE(written.graph().nodes().size(), m_project->graph().nodes().size());
    QCOMPARE(written.segments()[0].results, m_project->segments()[0].results);
    QVERIFY(!written.segments()[0].chosen); // no pin, no composition
    QVERIFY(written.segments()[1].chosen);
    QCOMPARE(written.segments()[1].chosen->rank, 2);
    QCOMPARE(written.segments()[1].chosen->startFrame, second.startFrame);
    QCOMPARE(written.character().file, rig.file);
    QCOMPARE(written.exportOptions().root, RootMotion::InPlace);
    QCOMPARE(written.databaseFolder(), m_mocap);
    QCOMPARE(written.revision(), quint64(42));
    QVERIFY(written.isModified());
    QVERIFY(!document.toProject(&*m_database, &results, 43, false).isModified());
    // Without a database nothing can be said of results or choices.
    QVERIFY(!document.toProject(nullptr, &results, 44, true).segments()[1].chosen);
    // A pin goes with the graph it came with.
    document.setGraph(nullptr);
    QVERIFY(document.toProject(&*m_database, &results, 45, true).graph().nodes().empty());
    QVERIFY(!document.toProject(&*m_database, &results, 45, true).segments()[1].chosen);
}

QTEST_GUILESS_MAIN(TestProject)
#include "test_project.moc"

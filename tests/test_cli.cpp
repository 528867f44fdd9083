// motionsketch-cli as a user and a pipeline script run it: JSON out, one-line errors, exit codes.

#include "CliRun.h"
#include "TestData.h"
#include "compose/MotionAlign.h"
#include "compose/RouteBend.h"
#include "database/Catalog.h"
#include "database/MotionDatabase.h"
#include "humanoid/HumanoidMap.h"
#include "io/BvhWriter.h"
#include "io/MotionFile.h"
#include "motion/ForwardKinematics.h"
#include "motion/Units.h"
#include "project/ProjectFile.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchRecognizer.h"

#include <QDir>
#include <QFileInfo>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;

namespace {
using Run = test::CliRun;
constexpr auto cli = test::runCli;
} // namespace

class TestCli : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void infoJson();
    void infoOnRealFiles_data();
    void infoOnRealFiles();
    void convertRoundTrip();
    void userErrors_data();
    void userErrors();
    void helpIsAnAnswer();
    void indexSuggestsLabels();
    void recognizeFigure();
    void recognizePartialFigure();
    void recognizeNonFigure();
    void recognizeBrokenSketch_data();
    void recognizeBrokenSketch();
    void searchBySketch();
    void composeOptions();
    void composeFollowsAPath();
    void composeAcrossSkeletons();
    void convertOntoARig();
    void exportAnEditedProject();
    void messagesInTheUsersLanguage();

private:
    QTemporaryDir m_dir;
    QString m_walk;
    QString m_emptySketch; // a sketch file with no keyframes
};

void TestCli::initTestCase()
{
    QVERIFY(QFileInfo(QStringLiteral(MOTIONSKETCH_CLI_PATH)).isExecutable());
    m_walk = m_dir.filePath(u"walk.bvh"_qs);
    QVERIFY(BvhWriter::writeFile(test::syntheticWalk(45, 30), m_walk).ok());
    m_emptySketch = m_dir.filePath(u"empty-sketch.json"_qs);
    QFile empty(m_emptySketch);
    QVERIFY(empty.open(QIODevice::WriteOnly));
    empty.write(R"({"format": "motionsketch-sketch", "version": 1, "keyframes": []})");
}

void TestCli::infoJson()
{
    const Run r = cli({u"info"_qs, m_walk, u"--json"_qs});
    QCOMPARE(r.status, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonObject m = o[u"motions"_qs].toArray().first().toObject();
    QCOMPARE(m[u"frames"_qs].toInt(), 45);
    QCOMPARE(m[u"fps"_qs].toDouble(), 30.0);
    QCOMPARE(m[u"joints"_qs].toInt(), 19);
    QVERIFY(std::abs(m[u"duration"_qs].toDouble() - 44.0 / 30) < 1e-9);
    const QJsonObject h = m[u"humanoid"_qs].toObject();
    QVERIFY(h[u"ok"_qs].toBool());
    QCOMPARE(h[u"map"_qs].toObject()[u"LeftElbow"_qs].toString(), u"LeftForeArm"_qs);
    // Without --json a person reads it.
    const Run text = cli({u"info"_qs, m_walk});
    QCOMPARE(text.status, 0);
    QVERIFY(text.out.contains("19 joints, 45 frames at 30 fps"));
}

void TestCli::infoOnRealFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("humanoid");
    QTest::newRow("cmu bvh") << u"assimp-samples/01_01.bvh"_qs << true;
    QTest::newRow("amc") << u"cmu-asfamc/subjects/01/01_02.amc"_qs << true;
    QTest::newRow("fbx") << u"assimp-samples/huesitos.fbx"_qs << false;
    QTest::newRow("spider") << u"assimp-samples/spider.fbx"_qs << false;
}

void TestCli::infoOnRealFiles()
{
    QFETCH(QString, file);
    QFETCH(bool, humanoid);
    const QString path = test::dataFile(file);
    MS_REQUIRE_DATA(path);
    const Run r = cli({u"--json"_qs, u"info"_qs, path});
    QCOMPARE(r.status, 0);
    const QJsonObject m =
        QJsonDocument::fromJson(r.out).object()[u"motions"_qs].toArray().first().toObject();
    QVERIFY(m[u"joints"_qs].toInt() > 0);
    const QJsonObject h = m[u"humanoid"_qs].toObject();
    if (humanoid)
        QVERIFY(h[u"ok"_qs].toBool());
    else if (file.contains(u"spider"_qs))
        QVERIFY2(h[u"error"_qs].toString().startsWith(u"not a humanoid"_qs), r.out.constData());
}

void TestCli::convertRoundTrip()
{
    for (const char *suffix : {"fbx", "glb", "bvh"}) {
        const QString out = m_dir.filePath(u"converted."_qs + QString::fromLatin1(suffix));
        const Run r = cli({u"convert"_qs, m_walk, out, u"--json"_qs});
        QVERIFY2(r.status == 0, r.err.constData());
        QCOMPARE(QJsonDocument::fromJson(r.out).object()[u"frames"_qs].toInt(), 45);
        const Run info = cli({u"info"_qs, out, u"--json"_qs});
        QVERIFY2(info.status == 0, info.err.constData());
        const QJsonObject m =
            QJsonDocument::fromJson(info.out).object()[u"motions"_qs].toArray().first().toObject();
        QCOMPARE(m[u"frames"_qs].toInt(), 45);
    }
    const QString resampled = m_dir.filePath(u"60.bvh"_qs);
    QCOMPARE(cli({u"convert"_qs, m_walk, resampled, u"--fps"_qs, u"60"_qs}).status, 0);
    const Run info = cli({u"info"_qs, resampled, u"--json"_qs});
    const QJsonObject m =
        QJsonDocument::fromJson(info.out).object()[u"motions"_qs].toArray().first().toObject();
    QCOMPARE(m[u"frames"_qs].toInt(), 89);
    QCOMPARE(m[u"fps"_qs].toDouble(), 60.0);
}

void TestCli::userErrors_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("no command") << QStringList() << u"usage"_qs;
    QTest::newRow("unknown command") << QStringList{u"fly"_qs} << u"unknown command"_qs;
    QTest::newRow("missing file") << QStringList{u"info"_qs, u"/no/such/file.bvh"_qs}
                                  << u"no such file"_qs;
    QTest::newRow("info without file") << QStringList{u"info"_qs} << u"info takes one FILE"_qs;
    QTest::newRow("bad output format")
        << QStringList{u"convert"_qs, u"in.bvh"_qs, u"out.xyz"_qs} << u"cannot write"_qs;
    QTest::newRow("bad fps") << QStringList{u"convert"_qs, u"a.bvh"_qs, u"b.bvh"_qs, u"--fps"_qs,
                                            u"-3"_qs}
                             << u"--fps"_qs;
    // A frame time of 10⁹ s: written, it was a BVH no reader would take back.
    QTest::newRow("recognize nothing")
        << QStringList{u"recognize"_qs, u"--sketch"_qs, m_emptySketch} << u"no keyframes"_qs;
    QTest::newRow("fps near 0") << QStringList{u"convert"_qs, m_walk, u"b.bvh"_qs, u"--fps"_qs,
                                               u"0.000000001"_qs}
                                << u"--fps takes a frame rate from 1 to 1000"_qs;
    QTest::newRow("unreadable format")
        << QStringList{u"info"_qs, u"/etc/hostname"_qs} << u"hostname"_qs;
    QTest::newRow("convert onto its own input")
        << QStringList{u"convert"_qs, m_walk, m_walk} << u"is the file being converted"_qs;
    // Refused before any file is read, so the paths need not exist.
    const QStringList compose = {u"compose"_qs, u"--db"_qs,  u"db"_qs,     u"--sketch"_qs,
                                 u"s.json"_qs,  u"--out"_qs, u"out.bvh"_qs};
    QTest::newRow("negative weight") << compose + QStringList{u"--transition-weight"_qs, u"-1"_qs}
                                     << u"--transition-weight takes a number"_qs;
    QTest::newRow("weight not a number")
        << compose + QStringList{u"--transition-weight"_qs, u"smooth"_qs} << u"(got \"smooth\")"_qs;
    QTest::newRow("weight nan") << compose + QStringList{u"--transition-weight"_qs, u"nan"_qs}
                                << u"--transition-weight"_qs;
    QTest::newRow("negative margin")
        << compose + QStringList{u"--margin"_qs, u"-0.5"_qs} << u"--margin takes seconds"_qs;
    QTest::newRow("huge margin") << compose + QStringList{u"--margin"_qs, u"1e9"_qs}
                                 << u"--margin takes seconds"_qs;
    QTest::newRow("margin without value")
        << compose + QStringList{u"--margin"_qs} << u"missing its value"_qs;
    // The delivery options, the same for convert, compose and export.
    const QStringList convert = {u"convert"_qs, u"a.bvh"_qs, u"b.fbx"_qs};
    QTest::newRow("unknown root motion")
        << compose + QStringList{u"--root"_qs, u"sideways"_qs}
        << u"--root takes keep, origin or in-place (got \"sideways\")"_qs;
    QTest::newRow("unknown unit") << convert + QStringList{u"--units"_qs, u"ft"_qs}
                                  << u"--units takes cm, m or as-is (got \"ft\")"_qs;
    QTest::newRow("unknown up axis")
        << convert + QStringList{u"--up"_qs, u"x"_qs} << u"--up takes y or z (got \"x\")"_qs;
    QTest::newRow("range without end")
        << convert + QStringList{u"--frames"_qs, u"10"_qs} << u"--frames takes a range"_qs;
    QTest::newRow("range backwards")
        << convert + QStringList{u"--frames"_qs, u"50-10"_qs} << u"(got \"50-10\")"_qs;
    QTest::newRow("root bone alone")
        << convert + QStringList{u"--root-bone"_qs} << u"--root-bone goes with --root in-place"_qs;
    QTest::newRow("rig without value")
        << compose + QStringList{u"--rig"_qs} << u"--rig needs a value"_qs;
    QTest::newRow("rig not found") << compose + QStringList{u"--rig"_qs, u"/no/such/rig.fbx"_qs}
                                   << u"--rig /no/such/rig.fbx: /no/such/rig.fbx: no such file"_qs;
}

// Asked for, the usage goes to stdout with success (what help2man makes the manual page
// from, and what a pager reads); without a command it is an error on stderr.
// index over a library whose clips have no label says which pattern its file names suggest
// (on stderr, and in --json as suggested_label_pattern), and says nothing once given one.
void TestCli::indexSuggestsLabels()
{
    const QString folder = m_dir.filePath(u"unlabelled"_qs);
    QVERIFY(QDir().mkpath(folder));
    for (const QString &name : {u"walk_fast_01"_qs, u"walk_slow_02"_qs, u"run_fast_03"_qs,
                                u"run_slow_04"_qs, u"jump_high_05"_qs, u"jump_low_06"_qs})
        QVERIFY(BvhWriter::writeFile(test::syntheticWalk(20, 30), folder + u'/' + name + u".bvh"_qs)
                    .ok());
    const Run plain = cli({u"index"_qs, u"--db"_qs, folder});
    QCOMPARE(plain.status, 0);
    QVERIFY2(plain.err.contains("--label-pattern '^(?<label>[^_]+)'"), plain.err.constData());
    const Run json = cli({u"--json"_qs, u"index"_qs, u"--db"_qs, folder});
    QCOMPARE(json.status, 0);
    QCOMPARE(QJsonDocument::fromJson(json.out).object()[u"suggested_label_pattern"_qs].toString(),
             u"^(?<label>[^_]+)"_qs);
    const Run labelled = cli({u"--json"_qs, u"index"_qs, u"--db"_qs, folder, u"--label-pattern"_qs,
                              u"^(?<label>[^_]+)"_qs});
    QCOMPARE(labelled.status, 0);
    QVERIFY(
        !QJsonDocument::fromJson(labelled.out).object().contains(u"suggested_label_pattern"_qs));
    QVERIFY(!labelled.err.contains("hint"));
}

void TestCli::helpIsAnAnswer()
{
    for (const QString &ask : {u"--help"_qs, u"-h"_qs, u"help"_qs}) {
        const Run help = cli({ask});
        QCOMPARE(help.status, 0);
        QVERIFY(help.err.isEmpty());
        for (const char *verb : {"info", "convert", "index", "search", "recognize", "compose",
                                 "export", "demo-library", "--fps"})
            QVERIFY2(help.out.contains(verb), verb);
    }
    const Run none = cli({});
    QCOMPARE(none.status, 1);
    QVERIFY(none.out.isEmpty());
    QVERIFY(none.err.contains("usage"));
}

void TestCli::userErrors()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = cli(args);
    QCOMPARE(r.status, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QVERIFY(r.out.isEmpty());
    if (!args.isEmpty())
        QCOMPARE(r.err.count('\n'), 1); // one line, for scripts and logs
}

namespace {
// The hand-drawn sketches the recogniser is tested with.
QString sketchFile(const char *name)
{
    return QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches/") +
           QString::fromLatin1(name);
}

// A file's bytes (empty when it cannot be read).
QByteArray contentsOf(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}
} // namespace

void TestCli::recognizeFigure()
{
    const Run r = cli(
        {u"recognize"_qs, u"--sketch"_qs, sketchFile("standing_circle_head.json"), u"--json"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonArray keyframes = o[u"keyframes"_qs].toArray();
    QCOMPARE(keyframes.size(), 1);
    const QJsonObject k = keyframes.first().toObject();
    QVERIFY2(k[u"recognised"_qs].toBool(), r.out.constData());
    QCOMPARE(k[u"index"_qs].toInt(), 0);
    // The 11 joints a drawing has (shoulders and hips are the Neck and the Pelvis), on the
    // canvas: the figure stands between y 50 and 350.
    const QJsonObject joints = k[u"joints"_qs].toObject();
    QCOMPARE(joints.size(), 11);
    for (const QString &name : joints.keys()) {
        const QJsonArray xy = joints[name].toArray();
        QVERIFY2(xy.size() == 2 && xy[0].isDouble() && xy[1].isDouble(), qPrintable(name));
        QVERIFY2(xy[1].toDouble() >= 40 && xy[1].toDouble() <= 360, qPrintable(name));
    }
    QVERIFY(joints.contains(u"Head"_qs) && joints.contains(u"RightAnkle"_qs));
    QVERIFY(!joints.contains(u"LeftShoulder"_qs));
    QVERIFY(k[u"confidence"_qs].toDouble() > 0 && k[u"confidence"_qs].toDouble() <= 1);
    QVERIFY(k[u"head_drawn"_qs].toBool());
    QCOMPARE(k[u"facing"_qs].toString(), u"unknown"_qs);
    QVERIFY(k[u"guesses"_qs].isArray());
    QCOMPARE(k[u"figure"_qs].toString(), u"whole"_qs);
    QVERIFY(!k.contains(u"missing"_qs));
    // Without a database there are no 3D readings, and it says how to get them.
    QVERIFY(!k.contains(u"hypotheses"_qs));
    QVERIFY2(k[u"lift"_qs].toString().contains(u"--db"_qs), r.out.constData());
    QVERIFY(o[u"recognise_ms_per_keyframe"_qs].toDouble() >= 0);
}

// A figure drawn without its legs is a partial figure, and the JSON names what is missing.
void TestCli::recognizePartialFigure()
{
    const Run r =
        cli({u"recognize"_qs, u"--sketch"_qs, sketchFile("partial_upper_body.json"), u"--json"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonArray keyframes = QJsonDocument::fromJson(r.out).object()[u"keyframes"_qs].toArray();
    QCOMPARE(keyframes.size(), 2);
    for (const QJsonValue &v : keyframes) {
        const QJsonObject k = v.toObject();
        QVERIFY2(k[u"recognised"_qs].toBool(), r.out.constData());
        QCOMPARE(k[u"figure"_qs].toString(), u"partial"_qs);
        QCOMPARE(k[u"missing"_qs].toArray(), QJsonArray{u"legs"_qs});
    }
    const Run one =
        cli({u"recognize"_qs, u"--sketch"_qs, sketchFile("partial_one_arm.json"), u"--json"_qs});
    QCOMPARE(QJsonDocument::fromJson(one.out)
                 .object()[u"keyframes"_qs]
                 .toArray()
                 .first()[u"missing"_qs]
                 .toArray(),
             QJsonArray{u"arm"_qs});
    const Run text = cli({u"recognize"_qs, u"--sketch"_qs, sketchFile("partial_upper_body.json")});
    QCOMPARE(text.status, 0);
    QVERIFY2(text.out.contains("partial figure: upper body only"), text.out.constData());
}

void TestCli::recognizeNonFigure()
{
    const Run r =
        cli({u"--json"_qs, u"recognize"_qs, u"--sketch"_qs, sketchFile("not_figure_one_leg.json")});
    // Not a figure is an answer, not an error.
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonObject k =
        QJsonDocument::fromJson(r.out).object()[u"keyframes"_qs].toArray().first().toObject();
    QVERIFY2(!k[u"recognised"_qs].toBool(true), r.out.constData());
    QVERIFY2(k[u"reason"_qs].toString().contains(u"leg"_qs), r.out.constData());
    QVERIFY(!k.contains(u"joints"_qs));
    // Without --json a person reads it.
    const Run text = cli({u"recognize"_qs, u"--sketch"_qs, sketchFile("not_figure_scribble.json")});
    QCOMPARE(text.status, 0);
    QVERIFY2(text.out.contains("not recognised"), text.out.constData());
}

void TestCli::recognizeBrokenSketch_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("cut short") << QByteArray(R"({"format":"motionsketch-sketch","version":1,)"
                                             R"("keyframes":[{"strokes":[{"points":[[1,)")
                               << u"not JSON"_qs;
    QTest::newRow("not a sketch") << QByteArray(R"({"format":"something-else","keyframes":[]})")
                                  << u"broken.json"_qs;
    QTest::newRow("bad point") << QByteArray(R"({"format":"motionsketch-sketch","version":1,)"
                                             R"("keyframes":[{"strokes":[{"points":[[1,"x"]]}]}]})")
                               << u"point"_qs;
}

void TestCli::recognizeBrokenSketch()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    const QString path = m_dir.filePath(u"broken.json"_qs);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(content);
    f.close();
    const Run r = cli({u"recognize"_qs, u"--sketch"_qs, path, u"--json"_qs});
    QCOMPARE(r.status, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY(r.out.isEmpty());
}

// The paper's scenario against the whole Bandai Namco data: a walk, then a guard and a punch.
void TestCli::searchBySketch()
{
    const QString bandai = test::bandaiFolder();
    MS_REQUIRE_DATA(bandai);
    // A catalog of its own, so that the data folder is left as it is.
    const QString catalog = m_dir.filePath(u"bandai.sqlite"_qs);
    const Run index =
        cli({u"index"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog, u"--label-pattern"_qs,
             u"^dataset-\\d+_(?<label>[^_]+)_"_qs, u"--json"_qs});
    QVERIFY2(index.status == 0, index.err.constData());
    QCOMPARE(QJsonDocument::fromJson(index.out).object()[u"motions"_qs].toInt(), 3076);

    const Run r = cli({u"search"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog, u"--sketch"_qs,
                       sketchFile("walk_then_punch.json"), u"--json"_qs, u"--top"_qs, u"10"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QVERIFY(o[u"elapsed_ms"_qs].toDouble() >= 0);
    const QJsonArray segments = o[u"segments"_qs].toArray();
    QCOMPARE(segments.size(), 2);
    const QList<QJsonArray> keyframes = {QJsonArray{0, 1, 2}, QJsonArray{3, 4}};
    for (qsizetype s = 0; s < segments.size(); ++s) {
        const QJsonObject segment = segments[s].toObject();
        QCOMPARE(segment[u"keyframes"_qs].toArray(), keyframes[s]);
        const QJsonArray results = segment[u"results"_qs].toArray();
        QCOMPARE(results.size(), 10);
        QStringList top;
        double previous = -1;
        for (qsizetype i = 0; i < results.size(); ++i) {
            const QJsonObject x = results[i].toObject();
            const QString where = u"segment %1, result %2"_qs.arg(s).arg(i);
            QCOMPARE(x[u"rank"_qs].toInt(), int(i) + 1);
            const QString path = x[u"path"_qs].toString();
            // Relative to the database folder, and there.
            QVERIFY2(QFileInfo(path).isRelative() && QFileInfo::exists(bandai + u'/' + path),
                     qPrintable(where + u": "_qs + path));
            QVERIFY2(x[u"cost"_qs].isDouble() && x[u"cost"_qs].toDouble() >= previous,
                     qPrintable(where));
            previous = x[u"cost"_qs].toDouble();
            const int start = x[u"start_frame"_qs].toInt(-1), end = x[u"end_frame"_qs].toInt(-1);
            QVERIFY2(start >= 0 && end >= start, qPrintable(where));
            QCOMPARE(x[u"fps"_qs].toDouble(), 30.0);
            const QJsonArray matches = x[u"matches"_qs].toArray();
            QVERIFY2(!matches.isEmpty() && matches.size() <= keyframes[s].size(),
                     qPrintable(where));
            int lastQuery = -1, lastFrame = -1;
            for (const QJsonValue &m : matches) {
                const int q = m[u"query"_qs].toInt(-1), frame = m[u"frame"_qs].toInt(-1);
                QVERIFY2(q > lastQuery && q < keyframes[s].size(), qPrintable(where));
                QVERIFY2(frame >= lastFrame && frame >= start && frame <= end, qPrintable(where));
                lastQuery = q;
                lastFrame = frame;
            }
            if (i < 5)
                top << x[u"label"_qs].toString() + u" ("_qs + QFileInfo(path).baseName() + u')';
        }
        // Which clips come first is being tuned; for now the report shows them.
        qInfo("segment %d top 5: %s", int(s) + 1, qPrintable(top.join(u", "_qs)));
    }
    QVERIFY2(!r.out.contains("trail_cost"), "no trail drawn, no trail cost");

    // A trail drawn from the walker's pelvis: every result says how far it strays from it.
    Result<Sketch> walk = SketchFile::read(sketchFile("walk_then_punch.json"));
    QVERIFY2(walk.ok(), qPrintable(walk.error()));
    const Result<RecognizedFigure> walker = SketchRecognizer::recognize(walk->keyframes[0].strokes);
    QVERIFY2(walker.ok(), qPrintable(walker.error()));
    const Eigen::Vector2d pelvis = walker->joints[toIndex(StickJoint::Pelvis)];
    walk->keyframes[0].trails.push_back(
        {StickJoint::Pelvis,
         {pelvis, pelvis + Eigen::Vector2d(60, 4), pelvis + Eigen::Vector2d(120, 12)}});
    const QString trailed = m_dir.filePath(u"walk_with_trail.json"_qs);
    QVERIFY(SketchFile::write(*walk, trailed).ok());
    const Run withTrail = cli({u"search"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog,
                               u"--sketch"_qs, trailed, u"--json"_qs, u"--top"_qs, u"10"_qs});
    QVERIFY2(withTrail.status == 0, withTrail.err.constData());
    const QJsonArray trailSegments =
        QJsonDocument::fromJson(withTrail.out).object()[u"segments"_qs].toArray();
    QCOMPARE(trailSegments.size(), 2);
    for (const QJsonValue &x : trailSegments[0][u"results"_qs].toArray()) {
        const double cost = x[u"trail_cost"_qs].toDouble(-1);
        QVERIFY2(cost >= 0 && cost <= 4, withTrail.out.constData());
    }
    // The punch's segment has no trail.
    for (const QJsonValue &x : trailSegments[1][u"results"_qs].toArray())
        QVERIFY(!x.toObject().contains(u"trail_cost"_qs));
    const Run shown = cli({u"search"_qs, u"--db"_qs, bandai, u"--catalog"_qs, catalog,
                           u"--sketch"_qs, trailed, u"--top"_qs, u"3"_qs});
    QVERIFY2(shown.status == 0 && shown.out.contains("  trail "), shown.out.constData());

    // With the database the recogniser's figures get ranked 3D readings.
    const Run lifted = cli({u"recognize"_qs, u"--sketch"_qs, sketchFile("walk_then_punch.json"),
                            u"--db"_qs, bandai, u"--catalog"_qs, catalog, u"--json"_qs});
    QVERIFY2(lifted.status == 0, lifted.err.constData());
    const QJsonArray frames =
        QJsonDocument::fromJson(lifted.out).object()[u"keyframes"_qs].toArray();
    QCOMPARE(frames.size(), 5);
    for (const QJsonValue &k : frames) {
        QVERIFY(k[u"recognised"_qs].toBool());
        const QJsonArray hypotheses = k[u"hypotheses"_qs].toArray();
        QVERIFY2(!hypotheses.isEmpty() && hypotheses.size() <= 4, lifted.out.constData());
        const QJsonObject best = hypotheses.first().toObject();
        QCOMPARE(best[u"rank"_qs].toInt(), 1);
        QCOMPARE(best[u"pose"_qs].toObject().size(), 15);
        QVERIFY(best[u"view"_qs].toObject().contains(u"yaw_deg"_qs));
        QVERIFY(best[u"residual"_qs].toDouble() >= 0);
    }
}

// compose's λ, margin and whole actions reach the composer: on the demo library (no outside
// data needed) the margin widens the clips around their matched spans, whole actions widen
// them further to where the body is quietest, and a heavy λ trades search cost for smoother
// junctions.
// A route drawn on the floor in the sketch file: the composed walk -> punch travels it, from its
// first point and along it, where without it the motion goes where its clips went.
void TestCli::composeFollowsAPath()
{
    const QString library = m_dir.filePath(u"demo"_qs);
    const QString catalog = m_dir.filePath(u"demo.sqlite"_qs);
    QVERIFY(cli({u"demo-library"_qs, library}).status == 0);
    QVERIFY(cli({u"index"_qs, u"--db"_qs, library, u"--catalog"_qs, catalog}).status == 0);
    QFile sample(sketchFile("walk_then_punch.json"));
    QVERIFY(sample.open(QIODevice::ReadOnly));
    QJsonObject sketch = QJsonDocument::fromJson(sample.readAll()).object();
    const FloorRoute route{{2, -1}, {12, -1}};
    sketch[u"path"_qs] = QJsonObject{
        {u"units"_qs, u"m"_qs}, {u"points"_qs, QJsonArray{QJsonArray{2, -1}, QJsonArray{12, -1}}}};
    const QString routed = m_dir.filePath(u"routed.json"_qs);
    QFile file(routed);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(sketch).toJson());
    file.close();
    const QString out = m_dir.filePath(u"routed.bvh"_qs), plain = m_dir.filePath(u"plain.bvh"_qs);
    const QString project = m_dir.filePath(u"routed.msproj"_qs);
    const Run r = cli({u"--json"_qs, u"compose"_qs, u"--db"_qs, library, u"--catalog"_qs, catalog,
                       u"--sketch"_qs, routed, u"--out"_qs, out, u"--project"_qs, project});
    QVERIFY2(r.status == 0, r.err.constData());
    // The route is the project's too: its graph bends the motion (a Route node), so that the
    // project exports the very file compose wrote.
    const QString exported = m_dir.filePath(u"routed-exported.bvh"_qs);
    const Run e = cli({u"export"_qs, project, u"--out"_qs, exported});
    QVERIFY2(e.status == 0, e.err.constData());
    QVERIFY(!contentsOf(out).isEmpty());
    QCOMPARE(contentsOf(exported), contentsOf(out));
    const QJsonObject path = QJsonDocument::fromJson(r.out).object()[u"path"_qs].toObject();
    qInfo("along the route: deviation rms %.3f m, largest %.3f m, %d frames on it",
          path[u"deviation_rms"_qs].toDouble(), path[u"deviation_max"_qs].toDouble(),
          path[u"frames_on_route"_qs].toInt());
    QCOMPARE(path[u"route_length"_qs].toDouble(), 10.0);
    // The demo walk travels half of it: it walks on along its own cycle to the end.
    QVERIFY2(path[u"reached"_qs].toDouble() >= 9.75, r.out.constData());
    QVERIFY2(r.err.contains("the walk goes on"), r.err.constData());
    QVERIFY(path[u"frames_on_route"_qs].toInt() > 0);
    QVERIFY(path[u"deviation_rms"_qs].toDouble() <= 0.15);
    QVERIFY(path[u"deviation_max"_qs].toDouble() <= 0.4);
    // What the file holds, read back: on the route from its first point; without the path the
    // same composition starts elsewhere.
    QVERIFY(cli({u"compose"_qs, u"--db"_qs, library, u"--catalog"_qs, catalog, u"--sketch"_qs,
                 sketchFile("walk_then_punch.json"), u"--out"_qs, plain})
                .status == 0);
    for (const auto &[name, near] : {std::pair{out, true}, std::pair{plain, false}}) {
        const Result<Motion> m = MotionFile::loadFirst(name);
        QVERIFY2(m.ok(), qPrintable(m.error()));
        const RouteBend::Deviation d = RouteBend::deviation(*m, route);
        const Eigen::Vector3d start =
            PlacementReader(*m).at(*m, 0).position * lengthUnitOf(*m).meters;
        const double off = (Eigen::Vector2d(start.x(), start.z()) - route[0]).norm();
        qInfo("%s: starts %.2f m from the route's start, deviation rms %.2f m",
              qPrintable(QFileInfo(name).fileName()), off, d.rms);
        QCOMPARE(off < 0.2, near);
        QCOMPARE(d.rms <= 0.15, near);
    }

    // The punch (the last keyframe) pinned at 85% of the route: its pose stands there, where
    // unpinned it stood a walk's length from the start.
    const auto pinDistance = [&](const QJsonArray &pins) {
        QJsonObject pinned = sketch;
        QJsonObject withPins = pinned[u"path"_qs].toObject();
        withPins[u"pins"_qs] = pins;
        pinned[u"path"_qs] = withPins;
        QFile f(m_dir.filePath(u"pinned.json"_qs));
        if (!f.open(QIODevice::WriteOnly))
            return -1.0;
        f.write(QJsonDocument(pinned).toJson());
        f.close();
        const Run run = cli({u"--json"_qs, u"compose"_qs, u"--db"_qs, library, u"--catalog"_qs,
                             catalog, u"--sketch"_qs, f.fileName(), u"--out"_qs, out});
        if (run.status != 0)
            qWarning("%s", run.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(run.out).object();
        const int frame = o[u"keyframe_frames"_qs][4].toInt(-1);
        const Result<Motion> m = MotionFile::loadFirst(out);
        return m ? RouteBend::distanceFromPin(*m, frame, route, 8.5) : -1.0;
    };
    const double pinned = pinDistance({QJsonObject{{u"keyframe"_qs, 4}, {u"at"_qs, 0.85}}});
    const double unpinned = pinDistance({});
    qInfo("the punch stands %.2f m from its pin (%.2f m unpinned)", pinned, unpinned);
    QVERIFY(pinned >= 0 && pinned <= 0.2);
    QVERIFY(unpinned > 1);
}

void TestCli::composeOptions()
{
    const QString library = m_dir.filePath(u"demo"_qs);
    const QString catalog = m_dir.filePath(u"demo.sqlite"_qs);
    const Run written = cli({u"demo-library"_qs, library});
    QVERIFY2(written.status == 0, written.err.constData());
    const Run index = cli({u"index"_qs, u"--db"_qs, library, u"--catalog"_qs, catalog});
    QVERIFY2(index.status == 0, index.err.constData());
    const QString out = m_dir.filePath(u"composed.bvh"_qs);
    const auto compose = [&](const QStringList &options) {
        const Run r = cli(QStringList{u"--json"_qs, u"compose"_qs, u"--db"_qs, library,
                                      u"--catalog"_qs, catalog, u"--sketch"_qs,
                                      sketchFile("walk_then_punch.json"), u"--out"_qs, out} +
                          options);
        if (r.status != 0)
            qWarning("%s", r.err.constData());
        return QJsonDocument::fromJson(r.out).object();
    };

    // The margins as captured: on the sketch's timing a later segment's clip starts where its
    // first keyframe lands on time; and alone, not widened further to whole actions.
    const QStringList captured = {u"--follow-timing"_qs, u"off"_qs, u"--whole-actions"_qs,
                                  u"off"_qs};
    const QJsonObject plain = compose(captured);
    QCOMPARE(plain[u"segments"_qs].toArray().size(), 2);
    // By default each clip reaches out to where its step or gesture begins and ends: never
    // shorter than the widened span, here longer, and the motion with it.
    const QJsonObject whole = compose({u"--follow-timing"_qs, u"off"_qs});
    int longer = 0;
    for (qsizetype s = 0; s < 2; ++s) {
        const QJsonObject p = plain[u"segments"_qs][s].toObject();
        const QJsonObject w = whole[u"segments"_qs][s].toObject();
        QCOMPARE(w[u"path"_qs], p[u"path"_qs]);
        QVERIFY(w[u"clip_first"_qs].toInt() <= p[u"clip_first"_qs].toInt());
        QVERIFY(w[u"clip_last"_qs].toInt() >= p[u"clip_last"_qs].toInt());
        QVERIFY(w[u"clip_first"_qs].toInt() >= p[u"clip_first"_qs].toInt() - 30);
        QVERIFY(w[u"clip_last"_qs].toInt() <= p[u"clip_last"_qs].toInt() + 30);
        longer += w[u"clip_last"_qs].toInt() - w[u"clip_first"_qs].toInt() >
                  p[u"clip_last"_qs].toInt() - p[u"clip_first"_qs].toInt();
    }
    QVERIFY(longer >= 1);
    QVERIFY(whole[u"frames"_qs].toInt() > plain[u"frames"_qs].toInt());
    const QJsonObject tight = compose(captured + QStringList{u"--margin"_qs, u"0"_qs});
    const QJsonObject wide = compose(captured + QStringList{u"--margin"_qs, u"2"_qs});
    QVERIFY(!tight.isEmpty() && !wide.isEmpty());
    for (qsizetype s = 0; s < 2; ++s) {
        const QJsonObject t = tight[u"segments"_qs][s].toObject();
        const QJsonObject p = plain[u"segments"_qs][s].toObject();
        const QJsonObject w = wide[u"segments"_qs][s].toObject();
        QCOMPARE(t[u"clip_first"_qs].toInt(), t[u"start_frame"_qs].toInt());
        QCOMPARE(t[u"clip_last"_qs].toInt(), t[u"end_frame"_qs].toInt());
        // The same clips (the margin does not change which): each wider than the one before.
        QCOMPARE(w[u"path"_qs], p[u"path"_qs]);
        QVERIFY(p[u"clip_last"_qs].toInt() - p[u"clip_first"_qs].toInt() >
                t[u"clip_last"_qs].toInt() - t[u"clip_first"_qs].toInt());
        QVERIFY(w[u"clip_last"_qs].toInt() - w[u"clip_first"_qs].toInt() >
                p[u"clip_last"_qs].toInt() - p[u"clip_first"_qs].toInt());
    }
    QVERIFY(tight[u"frames"_qs].toInt() < plain[u"frames"_qs].toInt());
    QVERIFY(wide[u"frames"_qs].toInt() > plain[u"frames"_qs].toInt());

    // The optimum of search + λ·transition: a larger λ can only buy smoother junctions with
    // worse matches, and here it does.
    const QJsonObject searchOnly = compose({u"--transition-weight"_qs, u"0"_qs});
    const QJsonObject smooth = compose({u"--transition-weight"_qs, u"50"_qs});
    QVERIFY(!searchOnly.isEmpty() && !smooth.isEmpty());
    QVERIFY(smooth[u"transition_cost"_qs].toDouble() <
            searchOnly[u"transition_cost"_qs].toDouble());
    QVERIFY(smooth[u"search_cost"_qs].toDouble() > searchOnly[u"search_cost"_qs].toDouble());
    QVERIFY(smooth[u"segments"_qs] != searchOnly[u"segments"_qs]);

    // The sketch's keyframes (0, 0.5, 1, 2 and 2.3 s) play at their times, 30 fps from the
    // first one's frame; as captured they do not, and the motion is the clips' own.
    const QJsonObject timed = compose({});
    QCOMPARE(timed[u"follow_timing"_qs].toBool(), true);
    const QJsonArray frames = timed[u"keyframe_frames"_qs].toArray();
    QCOMPARE(frames.size(), 5);
    const int first = frames[0].toInt();
    const QList<double> seconds = {0, 0.5, 1.0, 2.0, 2.3};
    // A keyframe that would need a joint to move faster than its clip ever does plays late,
    // and the notes say which (numbered as the sketch numbers its keyframes).
    const QString notes = timed[u"notes"_qs].toVariant().toStringList().join(u'\n');
    int late = 0;
    for (qsizetype k = 0; k < 5; ++k) {
        if (notes.contains(u"keyframe %1 plays"_qs.arg(k + 1))) {
            QVERIFY(frames[k].toInt() > first + seconds[k] * 30);
            ++late;
            continue;
        }
        QVERIFY2(std::abs(frames[k].toInt() - (first + seconds[k] * 30)) <= 1,
                 qPrintable(u"keyframe %1 at %2"_qs.arg(k + 1).arg(frames[k].toInt())));
    }
    QVERIFY2(late <= 1, qPrintable(notes));
    const QJsonArray asCaptured = plain[u"keyframe_frames"_qs].toArray();
    QCOMPARE(asCaptured.size(), 5);
    QVERIFY(asCaptured != frames);
    const Run refused = cli({u"compose"_qs, u"--db"_qs, library, u"--catalog"_qs, catalog,
                             u"--sketch"_qs, sketchFile("walk_then_punch.json"), u"--out"_qs, out,
                             u"--follow-timing"_qs, u"maybe"_qs});
    QCOMPARE(refused.status, 1);
    QVERIFY2(refused.err.contains("--follow-timing"), refused.err.constData());

    // The drawn poses: followed by default, each segment saying how far its poses were bent;
    // at 0 not at all.
    QCOMPARE(timed[u"follow_drawing"_qs].toDouble(), 1.0);
    const QJsonObject asDrawnNot = compose({u"--follow-drawing"_qs, u"0"_qs});
    for (qsizetype s = 0; s < 2; ++s) {
        QVERIFY(timed[u"segments"_qs][s][u"largest_pose_change_degrees"_qs].toDouble() > 1);
        QCOMPARE(asDrawnNot[u"segments"_qs][s][u"largest_pose_change_degrees"_qs].toDouble(), 0.0);
    }
    for (const QString &bad : {u"1.5"_qs, u"-0.1"_qs, u"most"_qs}) {
        const Run no = cli({u"compose"_qs, u"--db"_qs, library, u"--catalog"_qs, catalog,
                            u"--sketch"_qs, sketchFile("walk_then_punch.json"), u"--out"_qs, out,
                            u"--follow-drawing"_qs, bad});
        QCOMPARE(no.status, 1);
        QVERIFY2(no.err.contains("--follow-drawing"), no.err.constData());
    }
}

QTEST_GUILESS_MAIN(TestCli)
// A Japanese animator's shell gets the CLI's messages in Japanese; the JSON stays as it is.
// A database of two skeletons (CMU's ASF/AMC subject 02, walks among other takes, beside Bandai
// punches in BVH): each segment gets its own kind of clip, put on the first segment's skeleton,
// instead of an error or a punch in the walk's place.
void TestCli::composeAcrossSkeletons()
{
    const QString data = test::dataRoot();
    const QString cmu = data + u"/cmu-asfamc/subjects/02"_qs;
    const QString bandai = test::bandaiFolder();
    if (data.isEmpty() || bandai.isEmpty() || !QFileInfo::exists(cmu))
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const QString library = m_dir.filePath(u"mixed"_qs);
    QVERIFY(QDir().mkpath(library + u"/cmu"_qs) && QDir().mkpath(library + u"/bandai"_qs));
    for (const QFileInfo &f : QDir(cmu).entryInfoList(QDir::Files))
        QVERIFY(QFile::copy(f.filePath(), library + u"/cmu/"_qs + f.fileName()));
    const QString punches = bandai + u"/Bandai-Namco-Research-Motiondataset-1/data/"_qs;
    for (const char *take : {"dataset-1_punch_normal_001.bvh", "dataset-1_punch_normal_002.bvh"})
        QVERIFY(QFile::copy(punches + QString::fromLatin1(take),
                            library + u"/bandai/"_qs + QString::fromLatin1(take)));
    QCOMPARE(cli({u"index"_qs, u"--db"_qs, library}).status, 0);

    for (const char *top : {"1", "3"}) {
        const QString out = m_dir.filePath(u"mixed.bvh"_qs);
        const Run r = cli({u"--json"_qs, u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs,
                           sketchFile("walk_then_punch.json"), u"--out"_qs, out, u"--top"_qs,
                           QString::fromLatin1(top)});
        QVERIFY2(r.status == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonArray segments = o[u"segments"_qs].toArray();
        QCOMPARE(segments.size(), 2);
        const QString walk = segments[0][u"path"_qs].toString();
        const QString punch = segments[1][u"path"_qs].toString();
        // 02_01 and 02_02 are subject 02's walks.
        QVERIFY2(walk == u"cmu/02_01.amc" || walk == u"cmu/02_02.amc", qPrintable(walk));
        QVERIFY2(punch.contains(u"punch"_qs), qPrintable(punch));
        QCOMPARE(o[u"character"_qs][u"path"_qs].toString(), walk);
        // Written on the walk's skeleton, at its rate, the punch retargeted onto it.
        const Result<Motion> written = MotionFile::loadFirst(out);
        QVERIFY2(written.ok(), qPrintable(written.error()));
        const Result<Motion> walkClip = MotionFile::loadFirst(library + u'/' + walk);
        QCOMPARE(written->jointCount(), walkClip->jointCount());
        QCOMPARE(written->fps(), walkClip->fps());
    }
    // A source clip of the library is never written over.
    const QString clip = library + u"/bandai/dataset-1_punch_normal_001.bvh"_qs;
    const QByteArray clipBytes = [&] {
        QFile f(clip);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }();
    const Run over = cli({u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs,
                          sketchFile("walk_then_punch.json"), u"--out"_qs, clip});
    QCOMPARE(over.status, 1);
    QVERIFY2(over.err.contains("a clip of the motion database"), over.err.constData());
    {
        QFile f(clip);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), clipBytes);
    }
    // What is reported written is the file, after the export options; frames and fps stay the
    // composition's, which the segments' frames count in.
    const QString at24 = m_dir.filePath(u"mixed24.bvh"_qs);
    const Run resampled =
        cli({u"--json"_qs, u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs,
             sketchFile("walk_then_punch.json"), u"--out"_qs, at24, u"--fps"_qs, u"24"_qs});
    QVERIFY2(resampled.status == 0, resampled.err.constData());
    const QJsonObject report = QJsonDocument::fromJson(resampled.out).object();
    const Result<Motion> file = MotionFile::loadFirst(at24);
    QVERIFY2(file.ok(), qPrintable(file.error()));
    QCOMPARE(report[u"written"_qs][u"fps"_qs].toDouble(), 24.0);
    QCOMPARE(report[u"written"_qs][u"frames"_qs].toInt(), file->frameCount());
    QCOMPARE(report[u"fps"_qs].toDouble(), 120.0);
    // --exclude as search has it: without 02_02, the other walk.
    const Run without =
        cli({u"--json"_qs, u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs,
             sketchFile("walk_then_punch.json"), u"--out"_qs, m_dir.filePath(u"mixed2.bvh"_qs),
             u"--exclude"_qs, library + u"/cmu/02_02.amc"_qs});
    QVERIFY2(without.status == 0, without.err.constData());
    QCOMPARE(QJsonDocument::fromJson(without.out)[u"segments"_qs][0][u"path"_qs].toString(),
             u"cmu/02_01.amc"_qs);
    QVERIFY2(!without.err.contains("warning"), without.err.constData());
    // One that names nothing in the database is said, not silently ignored.
    const Run typo =
        cli({u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs, sketchFile("walk_then_punch.json"),
             u"--out"_qs, m_dir.filePath(u"mixed3.bvh"_qs), u"--exclude"_qs, u"cmu/02_99.amc"_qs});
    QCOMPARE(typo.status, 0);
    QVERIFY2(typo.err.contains("warning: --exclude cmu/02_99.amc matches no clip"),
             typo.err.constData());
    // An index left unfinished (a stopped run) is said too: its results are partial.
    {
        Catalog catalog;
        QVERIFY(catalog.open(MotionDatabase::catalogPathFor(library)).ok());
        QVERIFY(catalog.setMeta(u"complete"_qs, u"0"_qs).ok());
    }
    const Run partial = cli(
        {u"search"_qs, u"--db"_qs, library, u"--sketch"_qs, sketchFile("walk_then_punch.json")});
    QCOMPARE(partial.status, 0);
    QVERIFY2(partial.err.contains("is unfinished"), partial.err.constData());
    // A sketch of no keyframes says so, not "no keyframe could be read ()".
    const QString empty = m_dir.filePath(u"no-keyframes.json"_qs);
    {
        QFile f(empty);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"motionsketch-sketch","version":1,"keyframes":[]})");
    }
    const Run none = cli({u"search"_qs, u"--db"_qs, library, u"--sketch"_qs, empty});
    QVERIFY(none.status != 0);
    QVERIFY2(none.err.contains("no keyframes") && !none.err.contains("()"), none.err.constData());
}

// convert --rig: a Bandai walk on the CMU skeleton (a rig of other proportions and names), in
// place, in metres; the rig keeps its bone names and its size.
void TestCli::convertOntoARig()
{
    const QString data = test::dataRoot();
    const QString rig = data + u"/assimp-samples/01_01.bvh"_qs;
    const QString walk =
        test::bandaiFolder() +
        u"/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh"_qs;
    if (data.isEmpty() || !QFileInfo::exists(rig) || !QFileInfo::exists(walk))
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");
    const QString out = m_dir.filePath(u"on-rig.fbx"_qs);
    const Run r = cli({u"--json"_qs, u"convert"_qs, walk, out, u"--rig"_qs, rig, u"--root"_qs,
                       u"in-place"_qs, u"--units"_qs, u"m"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const Result<Motion> written = MotionFile::loadFirst(out);
    const Result<Motion> rigMotion = MotionFile::loadFirst(rig);
    const Result<Motion> source = MotionFile::loadFirst(walk);
    QVERIFY(written.ok() && rigMotion.ok() && source.ok());
    QCOMPARE(written->jointCount(), rigMotion->jointCount());
    for (const Joint &j : rigMotion->skeleton().joints())
        QVERIFY2(written->skeleton().indexOf(j.name) >= 0, qPrintable(j.name));
    QCOMPARE(written->frameCount(), source->frameCount());
    const LengthUnit unit = lengthUnitOf(*written);
    QVERIFY(unit.declared && std::abs(unit.meters - 1.0) < 1e-6);
    // The rig's own height (CMU's actor, 1.5 m standing), not the Bandai actor's.
    const double rigHeight = standingHeight(*rigMotion) * lengthUnitOf(*rigMotion).meters;
    QVERIFY2(std::abs(standingHeight(*written) - rigHeight) < 0.1 * rigHeight,
             qPrintable(QString::number(standingHeight(*written))));
    const HumanoidMap map = *HumanoidMap::detect(*written);
    const Eigen::Vector3d start = worldPositions(*written, 0)[map.joint(StickJoint::Pelvis)];
    double travel = 0;
    for (int f = 0; f < written->frameCount(); ++f) {
        Eigen::Vector3d d = worldPositions(*written, f)[map.joint(StickJoint::Pelvis)] - start;
        d.y() = 0;
        travel = std::max(travel, d.norm());
    }
    QVERIFY2(travel < 0.01, qPrintable(QString::number(travel)));

    // --rig-frame: another frame of the rig file as its reference pose changes what the joints
    // that follow no limb keep (here the CMU rig's clavicles and spine curve); one the file
    // does not have is refused.
    const QString other = m_dir.filePath(u"on-rig-frame.bvh"_qs);
    const QString first = m_dir.filePath(u"on-rig-first.bvh"_qs);
    QCOMPARE(cli({u"convert"_qs, walk, first, u"--rig"_qs, rig}).status, 0);
    QCOMPARE(
        cli({u"convert"_qs, walk, other, u"--rig"_qs, rig, u"--rig-frame"_qs, u"1200"_qs}).status,
        0);
    const Result<Motion> a = MotionFile::loadFirst(first), b = MotionFile::loadFirst(other);
    QVERIFY(a.ok() && b.ok());
    QVERIFY(test::maxJointError(*a, *b) > 1e-3);
    const Run refused =
        cli({u"convert"_qs, walk, other, u"--rig"_qs, rig, u"--rig-frame"_qs, u"99999"_qs});
    QCOMPARE(refused.status, 1);
    QVERIFY2(refused.err.contains("has no frame 99999"), refused.err.constData());
}

// export PROJECT: the composition as it was edited (a clip trimmed in the graph after
// compose --project), on the project's character, with its export options unless overridden.
void TestCli::exportAnEditedProject()
{
    const QString library = m_dir.filePath(u"demo-export"_qs);
    QVERIFY(cli({u"demo-library"_qs, library}).status == 0);
    QVERIFY(cli({u"index"_qs, u"--db"_qs, library}).status == 0);
    const QString projectPath = m_dir.filePath(u"edited.msproj"_qs);
    const QString composed = m_dir.filePath(u"composed-for-export.bvh"_qs);
    const Run r = cli({u"--json"_qs, u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs,
                       sketchFile("walk_then_punch.json"), u"--out"_qs, composed, u"--project"_qs,
                       projectPath, u"--root"_qs, u"origin"_qs});
    QVERIFY2(r.status == 0, r.err.constData());
    const int composedFrames = QJsonDocument::fromJson(r.out)[u"frames"_qs].toInt();

    // Exported as saved: the same motion compose wrote, with the project's root option.
    const QString same = m_dir.filePath(u"exported-same.bvh"_qs);
    const Run plain = cli({u"export"_qs, projectPath, u"--out"_qs, same});
    QVERIFY2(plain.status == 0, plain.err.constData());
    QVERIFY(!contentsOf(composed).isEmpty());
    QCOMPARE(contentsOf(same), contentsOf(composed));

    // Trim the first clip by 10 frames, as the Output timeline does, and export again.
    Result<OpenedProject> opened = ProjectFile::read(projectPath);
    QVERIFY2(opened.ok(), qPrintable(opened.error()));
    Project &project = opened->project;
    int clip = -1;
    for (const GraphNode &node : project.graph().nodes())
        if (node.kind == NodeKind::Clip && clip < 0)
            clip = node.id;
    const int out = project.graph().node(clip)->intParameter(u"out"_qs);
    QVERIFY(project.graphForEditing().setParameter(clip, u"out"_qs, out - 10).ok());
    project.touch();
    QVERIFY(ProjectFile::write(project, projectPath).ok());
    const QString edited = m_dir.filePath(u"exported-edited.glb"_qs);
    const Run e =
        cli({u"--json"_qs, u"export"_qs, projectPath, u"--out"_qs, edited, u"--fps"_qs, u"60"_qs});
    QVERIFY2(e.status == 0, e.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(e.out).object();
    QCOMPARE(o[u"fps"_qs].toDouble(), 60.0);
    QCOMPARE(o[u"export"_qs][u"root"_qs].toString(), u"origin"_qs);
    // 10 frames fewer at 30 fps, then twice as many frames at 60.
    QCOMPARE(o[u"frames"_qs].toInt(), 2 * (composedFrames - 10) - 1);

    const Run empty = cli({u"export"_qs, m_dir.filePath(u"none.msproj"_qs), u"--out"_qs, edited});
    QCOMPARE(empty.status, 1);

    // Neither straight nor through a link to its folder does an export or a composition go
    // over a clip of the library.
    const QString link = m_dir.filePath(u"demo-export-link"_qs);
    QVERIFY(QFile::link(library, link));
    const QString clipPath = library + u"/walk_normal.bvh"_qs;
    QFile clipFile(clipPath);
    QVERIFY(clipFile.open(QIODevice::ReadOnly));
    const QByteArray clipBytes = clipFile.readAll();
    clipFile.close();
    for (const QString &target : {clipPath, link + u"/walk_normal.bvh"_qs}) {
        const Run exported = cli({u"export"_qs, projectPath, u"--out"_qs, target});
        QCOMPARE(exported.status, 1);
        QVERIFY2(exported.err.contains("a clip of the project's motion database"),
                 exported.err.constData());
        const Run composedOver = cli({u"compose"_qs, u"--db"_qs, library, u"--sketch"_qs,
                                      sketchFile("walk_then_punch.json"), u"--out"_qs, target});
        QCOMPARE(composedOver.status, 1);
        QVERIFY2(composedOver.err.contains("a clip of the motion database"),
                 composedOver.err.constData());
    }
    QVERIFY(clipFile.open(QIODevice::ReadOnly));
    QCOMPARE(clipFile.readAll(), clipBytes);
}

void TestCli::messagesInTheUsersLanguage()
{
    const Run english = cli({u"frobnicate"_qs});
    QVERIFY(english.status != 0);
    QVERIFY2(english.err.contains("unknown command \"frobnicate\""), english.err.constData());
    const test::CliRun japanese = test::runCliIn(u"ja"_qs, {u"frobnicate"_qs});
    QCOMPARE(japanese.status, english.status);
    QVERIFY2(QString::fromUtf8(japanese.err).contains(u"不明なコマンド \"frobnicate\""_qs),
             japanese.err.constData());
    const test::CliRun json = test::runCliIn(u"ja"_qs, {u"info"_qs, m_walk, u"--json"_qs});
    QCOMPARE(json.status, 0);
    QCOMPARE(json.out, cli({u"info"_qs, m_walk, u"--json"_qs}).out);
}

#include "test_cli.moc"

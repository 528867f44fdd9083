// The sketch file: round trip, defaults, every validation error with its place, hostile and
// huge files, and the hand-drawn sketches of tests/data/sketches (also the fuzz seeds).

#include "JsonMutation.h"
#include "sketch/SketchFile.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <random>
#include <sys/resource.h>
#include <sys/stat.h>

using namespace ms;

namespace {

const QString kSketchDir = QStringLiteral(MOTIONSKETCH_SOURCE_DIR "/tests/data/sketches");

const QStringList kSketchJointNames = {u"Head"_qs,       u"Neck"_qs,       u"Pelvis"_qs,
                                       u"LeftElbow"_qs,  u"RightElbow"_qs, u"LeftWrist"_qs,
                                       u"RightWrist"_qs, u"LeftKnee"_qs,   u"RightKnee"_qs,
                                       u"LeftAnkle"_qs,  u"RightAnkle"_qs};

QByteArray withKeyframes(const QByteArray &keyframes, const QByteArray &more = {})
{
    return R"({"format":"motionsketch-sketch","version":1,"keyframes":[)" + keyframes + "]" + more +
           "}";
}

// One keyframe, one stroke of these points.
QByteArray withPoints(const QByteArray &points, const QByteArray &more = {})
{
    return withKeyframes(R"({"strokes":[{"points":[)" + points + "]}]}", more);
}

QByteArray elevenJoints(const QByteArray &leaveOut = {})
{
    QByteArray out = "{";
    int i = 0;
    for (const QString &name : kSketchJointNames) {
        if (name.toUtf8() == leaveOut)
            continue;
        out += (i > 0 ? "," : "") + ("\"" + name.toUtf8() + "\":[" + QByteArray::number(i) + "," +
                                     QByteArray::number(2 * i) + "]");
        ++i;
    }
    return out + "}";
}

StrokePoint point(double x, double y, double time = -1, double pressure = -1)
{
    StrokePoint p;
    p.position = {x, y};
    p.time = time;
    p.pressure = pressure;
    return p;
}

Sketch sample()
{
    Sketch s;
    s.canvasWidth = 640.5;
    s.canvasHeight = 480;
    SketchKeyframe k0;
    k0.time = 0.25;
    k0.strokes.push_back({{point(10.123, 20.5), point(11, 22.004), point(-3.5, 1e5)}, Pen::Body});
    k0.strokes.push_back(
        {{point(1, 2, 0, 0.5), point(3, 4, 16.7, 0.55), point(5, 6, 33.3, 1)}, Pen::Left});
    k0.strokes.push_back({{point(1, 2, -1, 0.5), point(7, 8, 12.5)}, Pen::Body});
    SketchJoints all;
    for (int j = 0; j < kStickJointCount; ++j)
        all[size_t(j)] = {100 + j * 7.25, 300 - j * 3.5};
    k0.joints = all;
    SketchKeyframe k1;
    k1.time = 0.8;
    k1.strokes.push_back({{point(0, 0)}, Pen::Left});
    SketchJoints sketched = all;
    sketched[toIndex(StickJoint::LeftShoulder)] = sketched[toIndex(StickJoint::Neck)];
    sketched[toIndex(StickJoint::RightShoulder)] = sketched[toIndex(StickJoint::Neck)];
    sketched[toIndex(StickJoint::LeftHip)] = sketched[toIndex(StickJoint::Pelvis)];
    sketched[toIndex(StickJoint::RightHip)] = sketched[toIndex(StickJoint::Pelvis)];
    k1.joints = sketched;
    SketchKeyframe k2;
    k2.time = 2;
    k2.strokes.push_back({{point(-999999.5, 999999.99), point(0.001, -0.004)}, Pen::Body});
    k2.anyLimbs.rightArm = k2.anyLimbs.legs = true;
    k2.trails = {{StickJoint::RightWrist, {{120.25, 80}, {160, 70.5}, {200, 90}}},
                 {StickJoint::Pelvis, {{100, 200}, {300, 210}}}};
    SketchKeyframe k3; // nothing drawn yet
    k3.time = 2.5;
    s.keyframes = {k0, k1, k2, k3};
    s.segments = {{0, 1}, {3, 2}};
    s.path.points = {{0, 0}, {2.5, 0}, {2.5, -4.125}};
    s.path.pins = {{3, 0.85}, {0, 0}};
    return s;
}

// The first difference beyond print precision, or nothing.
QString difference(const Sketch &a, const Sketch &b)
{
    auto near = [](double x, double y, double tolerance) {
        return std::abs(x - y) <= tolerance * 1.0001;
    };
    auto nearPoint = [&](const Eigen::Vector2d &p, const Eigen::Vector2d &q) {
        return near(p.x(), q.x(), 0.005) && near(p.y(), q.y(), 0.005);
    };
    if (!near(a.canvasWidth, b.canvasWidth, 0.005) || !near(a.canvasHeight, b.canvasHeight, 0.005))
        return u"canvas"_qs;
    if (a.keyframes.size() != b.keyframes.size())
        return u"keyframe count"_qs;
    if (a.segments != b.segments)
        return u"segments"_qs;
    if (a.path != b.path)
        return u"path"_qs;
    for (size_t k = 0; k < a.keyframes.size(); ++k) {
        const SketchKeyframe &x = a.keyframes[k], &y = b.keyframes[k];
        const QString where = u"keyframe %1"_qs.arg(k);
        if (!near(x.time, y.time, 0.0005))
            return where + u" time"_qs;
        if (x.strokes.size() != y.strokes.size())
            return where + u" stroke count"_qs;
        if (x.joints.has_value() != y.joints.has_value())
            return where + u" joints present"_qs;
        if (x.anyLimbs != y.anyLimbs)
            return where + u" any limbs"_qs;
        if (x.trails.size() != y.trails.size())
            return where + u" trail count"_qs;
        for (size_t t = 0; t < x.trails.size(); ++t) {
            if (x.trails[t].joint != y.trails[t].joint ||
                x.trails[t].points.size() != y.trails[t].points.size())
                return where + u" trail %1"_qs.arg(t);
            for (size_t i = 0; i < x.trails[t].points.size(); ++i)
                if (!nearPoint(x.trails[t].points[i], y.trails[t].points[i]))
                    return where + u" trail %1 point %2"_qs.arg(t).arg(i);
        }
        if (x.joints)
            for (int j = 0; j < kStickJointCount; ++j)
                if (!nearPoint((*x.joints)[size_t(j)], (*y.joints)[size_t(j)]))
                    return where + u" joint "_qs + stickJointName(StickJoint(j));
        for (size_t s = 0; s < x.strokes.size(); ++s) {
            const Stroke &p = x.strokes[s], &q = y.strokes[s];
            if (p.pen != q.pen)
                return where + u" stroke %1 pen"_qs.arg(s);
            if (p.points.size() != q.points.size())
                return where + u" stroke %1 size"_qs.arg(s);
            for (size_t i = 0; i < p.points.size(); ++i) {
                const StrokePoint &m = p.points[i], &n = q.points[i];
                const QString at = where + u" stroke %1 point %2"_qs.arg(s).arg(i);
                if (!nearPoint(m.position, n.position))
                    return at + u" position"_qs;
                if ((m.time < 0) != (n.time < 0) || (m.time >= 0 && !near(m.time, n.time, 0.05)))
                    return at + u" time"_qs;
                if ((m.pressure < 0) != (n.pressure < 0) ||
                    (m.pressure >= 0 && !near(m.pressure, n.pressure, 0.0005)))
                    return at + u" pressure"_qs;
            }
        }
    }
    return {};
}

// Peak resident memory in MB since the last reset; Linux lets a process reset its own peak.
void resetPeakMemory()
{
    QFile clear(u"/proc/self/clear_refs"_qs);
    if (clear.open(QIODevice::WriteOnly))
        clear.write("5");
}

qint64 peakMemoryMB()
{
    QFile status(u"/proc/self/status"_qs);
    if (status.open(QIODevice::ReadOnly))
        for (const QByteArray &line : status.readAll().split('\n'))
            if (line.startsWith("VmHWM:"))
                return line.mid(6).trimmed().split(' ').first().toLongLong() / 1024;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024;
}

QStringList sketchFiles()
{
    QStringList files;
    for (const QString &name : QDir(kSketchDir).entryList({u"*.json"_qs}, QDir::Files))
        files << kSketchDir + u"/"_qs + name;
    return files;
}

} // namespace

class TestSketchFile : public QObject
{
    Q_OBJECT
private slots:
    void roundTrip();
    void aPipeIsRefusedAtOnce();
    void writeAndRead();
    void defaults();
    void invalidFilesNameTheProblem_data();
    void invalidFilesNameTheProblem();
    void tenMillionPointsAreRejectedQuickly();
    void pointLimitIsExact();
    void valuesBeyondASketchAreRejected();
    void oversizedFileIsNotRead();
    void truncatedFiles();
    void directoryAndMissingFile();
    void nonUtf8Bytes();
    void mutatedFilesNeverCrash();
    void handDrawnSketches();
};

void TestSketchFile::roundTrip()
{
    const Sketch s = sample();
    const QByteArray json = SketchFile::toJson(s);
    const Result<Sketch> back = SketchFile::parse(json, u"sample.json"_qs);
    QVERIFY2(back.ok(), qPrintable(back.error() + u"\n"_qs + QString::fromUtf8(json)));
    const QString diff = difference(s, *back);
    QVERIFY2(diff.isEmpty(), qPrintable(diff + u"\n"_qs + QString::fromUtf8(json)));
    // What was read prints the same again.
    QCOMPARE(SketchFile::toJson(*back), json);

    // Unknown time and pressure are left out; a pressure without a time gets -1 there.
    QVERIFY2(json.contains("[10.12,20.5],[11,22],[-3.5,100000]"), json.constData());
    QVERIFY2(json.contains("[1,2,0,0.5],[3,4,16.7,0.55],[5,6,33.3,1]"), json.constData());
    QVERIFY2(json.contains("[1,2,-1,0.5],[7,8,12.5]"), json.constData());
    QVERIFY2(json.contains("[-999999.5,999999.99],[0,0]"), json.constData());
    QVERIFY(json.contains(R"({"pen":"left","points")"));
    QVERIFY(json.contains(R"("segments":[[0,1],[3,2]])"));
    QVERIFY2(
        json.contains(
            R"("path":{"units":"m","points":[[0,0],[2.5,0],[2.5,-4.125]],"pins":[{"keyframe":3,"at":0.85},{"keyframe":0,"at":0}]})"),
        json.constData());
    QVERIFY2(json.contains(R"("any":["right_arm","legs"])"), json.constData());
    QCOMPARE(json.count("\"any\""), 1); // only where a limb is marked
    QVERIFY2(
        json.contains(
            R"("trails":[{"joint":"RightWrist","points":[[120.25,80],[160,70.5],[200,90]]},{"joint":"Pelvis","points":[[100,200],[300,210]]}])"),
        json.constData());
    QCOMPARE(json.count("\"trails\""), 1); // only where a trail is drawn
    // Full joints when the shoulders and hips have width, the 11 sketch joints otherwise.
    QCOMPARE(json.count("\"LeftShoulder\""), 1);
    QCOMPARE(json.count("\"Head\""), 2);
    // Readable: a line per stroke, not one line for everything, and no exponents.
    QVERIFY(json.count('\n') >= 8);
    QVERIFY(!json.contains("e+") && !json.contains("e-"));
    QVERIFY(QJsonDocument::fromJson(json).isObject());

    // Trails the reader would refuse (made in code) are not written: too short, from a knee,
    // a second of a joint.
    Sketch odd;
    odd.keyframes.resize(1);
    odd.keyframes[0].trails = {{StickJoint::Pelvis, {{1, 1}}},
                               {StickJoint::LeftKnee, {{1, 1}, {2, 2}}},
                               {StickJoint::LeftWrist, {{1, 1}, {2, 2}}},
                               {StickJoint::LeftWrist, {{5, 5}, {6, 6}}}};
    const Result<Sketch> oddBack = SketchFile::parse(SketchFile::toJson(odd));
    QVERIFY2(oddBack.ok(), qPrintable(oddBack.error()));
    QCOMPARE(oddBack->keyframes[0].trails.size(), size_t(1));
    QCOMPARE(oddBack->keyframes[0].trails[0].points[0], Eigen::Vector2d(1, 1));

    // An empty sketch is a valid file too (a new document saved before drawing).
    const Result<Sketch> empty = SketchFile::parse(SketchFile::toJson(Sketch{}));
    QVERIFY2(empty.ok(), qPrintable(empty.error()));
    QVERIFY(empty->keyframes.empty());
}

void TestSketchFile::writeAndRead()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(u"story.json"_qs);
    const Status written = SketchFile::write(sample(), path);
    QVERIFY2(written.ok(), qPrintable(written.error()));
    const Result<Sketch> back = SketchFile::read(path);
    QVERIFY2(back.ok(), qPrintable(back.error()));
    QVERIFY2(difference(sample(), *back).isEmpty(), qPrintable(difference(sample(), *back)));

    // Overwriting replaces the whole file.
    Sketch small;
    small.keyframes.resize(1);
    QVERIFY(SketchFile::write(small, path).ok());
    const Result<Sketch> again = SketchFile::read(path);
    QVERIFY2(again.ok(), qPrintable(again.error()));
    QCOMPARE(again->keyframes.size(), size_t(1));

    const QString nowhere = dir.filePath(u"no/such/folder/story.json"_qs);
    const Status failed = SketchFile::write(sample(), nowhere);
    QVERIFY(!failed.ok());
    QVERIFY2(failed.error().startsWith(nowhere), qPrintable(failed.error()));
    // A read error names the file by its name.
    QFile bad(dir.filePath(u"bad.json"_qs));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{}");
    bad.close();
    const Result<Sketch> badRead = SketchFile::read(bad.fileName());
    QVERIFY2(badRead.error().startsWith(u"bad.json: "_qs), qPrintable(badRead.error()));
}

void TestSketchFile::defaults()
{
    const QByteArray json = withKeyframes(R"({"strokes":[{"points":[[1,2],[3,4,-5],[5,6,7,-1]]}]},)"
                                          R"({"strokes":[],"joints":)" +
                                              elevenJoints() +
                                              R"(},)"
                                              R"({"strokes":[{"pen":"body","points":[[0,0]]}]})",
                                          R"(,"expected":[{"Head":[1,2]}],"future":{"x":[1,2,3]})");
    const Result<Sketch> s = SketchFile::parse(json, u"defaults.json"_qs);
    QVERIFY2(s.ok(), qPrintable(s.error()));
    QCOMPARE(s->canvasWidth, 400.0);
    QCOMPARE(s->canvasHeight, 400.0);
    QCOMPARE(s->keyframes.size(), size_t(3));
    QCOMPARE(s->keyframes[0].time, 0.0);
    QCOMPARE(s->keyframes[1].time, 0.5);
    QCOMPARE(s->keyframes[2].time, 1.0);
    QVERIFY(s->segments.empty());
    QCOMPARE(s->effectiveSegments(), (std::vector<std::vector<int>>{{0, 1, 2}}));
    const Stroke &stroke = s->keyframes[0].strokes[0];
    QCOMPARE(stroke.pen, Pen::Body);
    QCOMPARE(stroke.points[0].time, -1.0);
    QCOMPARE(stroke.points[0].pressure, -1.0);
    QCOMPARE(stroke.points[1].time, -1.0); // negative: unknown
    QCOMPARE(stroke.points[2].time, 7.0);
    QCOMPARE(stroke.points[2].pressure, -1.0);
    QCOMPARE(s->keyframes[2].strokes[0].pen, Pen::Body);
    QVERIFY(!s->keyframes[0].joints);
    QVERIFY(s->keyframes[1].strokes.empty());

    // The 11 sketch joints: shoulders at the Neck, hips at the Pelvis.
    QVERIFY(s->keyframes[1].joints);
    const SketchJoints &j = *s->keyframes[1].joints;
    auto at = [&](StickJoint joint) { return j[toIndex(joint)]; };
    QCOMPARE(at(StickJoint::Head), Eigen::Vector2d(0, 0));
    QCOMPARE(at(StickJoint::Neck), Eigen::Vector2d(1, 2));
    QCOMPARE(at(StickJoint::Pelvis), Eigen::Vector2d(2, 4));
    QCOMPARE(at(StickJoint::LeftShoulder), at(StickJoint::Neck));
    QCOMPARE(at(StickJoint::RightShoulder), at(StickJoint::Neck));
    QCOMPARE(at(StickJoint::LeftHip), at(StickJoint::Pelvis));
    QCOMPARE(at(StickJoint::RightHip), at(StickJoint::Pelvis));
    QCOMPARE(at(StickJoint::RightAnkle), Eigen::Vector2d(10, 20));

    // Times given for some keyframes only: the others keep their index's default.
    const Result<Sketch> mixed = SketchFile::parse(
        withKeyframes(R"({"strokes":[]},{"time":3,"strokes":[]},{"strokes":[]})"));
    QVERIFY2(mixed.ok(), qPrintable(mixed.error()));
    QCOMPARE(mixed->keyframes[1].time, 3.0);
    QCOMPARE(mixed->keyframes[2].time, 1.0);
}

void TestSketchFile::invalidFilesNameTheProblem_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QStringList>("parts");
    auto row = [](const char *name, const QByteArray &json, const QStringList &parts) {
        QTest::newRow(name) << json << parts;
    };
    const QByteArray ok = withPoints("[1,2]");
    const QByteArray fine = R"({"strokes":[{"points":[[1,2]]}]})";

    row("empty", "", {u"the file is empty"_qs});
    row("blank", " \n\t", {u"the file is empty"_qs});
    row("truncated JSON", ok.left(ok.size() - 3), {u"not JSON: line 1, column"_qs, u"offset"_qs});
    row("syntax error on line 3", "{\n\"format\": \"motionsketch-sketch\",\n\"version\": 1,,\n}",
        {u"not JSON: line 3, column"_qs});
    row("top level array", "[1, 2]", {u"the top level is not an object"_qs});
    row("no format", R"({"version":1,"keyframes":[]})", {u"no \"format\" tag"_qs});
    row("wrong format", R"({"format":"motionsketch-project","version":1,"keyframes":[]})",
        {u"\"format\" is \"motionsketch-project\", not \"motionsketch-sketch\""_qs});
    row("format not text", R"({"format":7,"version":1,"keyframes":[]})",
        {u"\"format\" is not text"_qs});
    row("no version", R"({"format":"motionsketch-sketch","keyframes":[]})", {u"no \"version\""_qs});
    row("newer version", R"({"format":"motionsketch-sketch","version":2,"keyframes":[]})",
        {u"version 2: written by a newer MotionSketch"_qs});
    row("version zero", R"({"format":"motionsketch-sketch","version":0,"keyframes":[]})",
        {u"\"version\" must be a whole number"_qs});
    row("version text", R"({"format":"motionsketch-sketch","version":"1","keyframes":[]})",
        {u"\"version\" must be a whole number"_qs});
    row("version fraction", R"({"format":"motionsketch-sketch","version":1.5,"keyframes":[]})",
        {u"\"version\" must be a whole number"_qs});
    row("canvas not object", withKeyframes("", R"(,"canvas":[400,400])"),
        {u"\"canvas\" is not an object"_qs});
    row("canvas zero width", withKeyframes("", R"(,"canvas":{"width":0,"height":400})"),
        {u"canvas: \"width\" must be a number from 1"_qs});
    row("canvas height text", withKeyframes("", R"(,"canvas":{"width":400,"height":"big"})"),
        {u"canvas: \"height\""_qs});
    row("no keyframes", R"({"format":"motionsketch-sketch","version":1})",
        {u"no \"keyframes\" list"_qs});
    row("keyframes not a list", R"({"format":"motionsketch-sketch","version":1,"keyframes":{}})",
        {u"no \"keyframes\" list"_qs});
    QByteArray many;
    for (int k = 0; k <= SketchFile::kMaxKeyframes; ++k)
        many += (k > 0 ? "," : "") + QByteArray(R"({"strokes":[]})");
    row("too many keyframes", withKeyframes(many),
        {u"257 keyframes: a sketch holds at most 256"_qs});
    row("keyframe not object", withKeyframes(fine + ",7"), {u"keyframe 1: not an object"_qs});
    row("time text", withKeyframes(fine + R"(,{"time":"soon","strokes":[]})"),
        {u"keyframe 1: \"time\" is not a number"_qs});
    row("time infinite", withKeyframes(R"({"time":1e999,"strokes":[]})"),
        {u"not JSON: line 1, column"_qs, u"1e999 is not a finite number"_qs});
    row("time NaN", withKeyframes(R"({"time":NaN,"strokes":[]})"),
        {u"not JSON: line 1"_qs, u"NaN is not a finite number"_qs});
    row("time -Infinity", withKeyframes(R"({"time":-Infinity,"strokes":[]})"),
        {u"not JSON: line 1"_qs, u"Infinity is not a finite number"_qs});
    row("time out of range", withKeyframes(fine + R"(,{"time":1e7,"strokes":[]})"),
        {u"keyframe 1: time 10000000 s is out of range"_qs});
    row("no strokes", withKeyframes(fine + R"(,{"time":1})"),
        {u"keyframe 1: no \"strokes\" list"_qs});
    row("stroke not object", withKeyframes(R"({"strokes":[{"points":[[1,2]]},[[1,2]]]})"),
        {u"keyframe 0, stroke 1: not an object"_qs});
    row("no points", withKeyframes(R"({"strokes":[{"pen":"left"}]})"),
        {u"keyframe 0, stroke 0: no \"points\" list"_qs});
    row("stroke with no points",
        withKeyframes(fine + "," + fine + R"(,{"strokes":[{"points":[]}]})"),
        {u"keyframe 2, stroke 0: a stroke with no points"_qs});
    row("point a number", withPoints("[1,2],3"),
        {u"keyframe 0, stroke 0, point 1: not an array of 2 to 4 numbers"_qs});
    row("point of one number", withPoints("[1,2],[3,4],[5]"),
        {u"keyframe 0, stroke 0, point 2: not an array of 2 to 4 numbers"_qs});
    row("point of five numbers", withPoints("[1,2,3,0.5,9]"),
        {u"keyframe 0, stroke 0, point 0: not an array of 2 to 4 numbers"_qs});
    row("point with text", withPoints(R"([1,"2"])"),
        {u"keyframe 0, stroke 0, point 0: not an array of 2 to 4 numbers"_qs});
    row("point with null", withPoints("[1,null]"),
        {u"keyframe 0, stroke 0, point 0: not an array of 2 to 4 numbers"_qs});
    row("point an object", withPoints(R"({"x":1,"y":2})"),
        {u"keyframe 0, stroke 0, point 0: not an array of 2 to 4 numbers"_qs});
    row("coordinate huge",
        withKeyframes(fine + R"(,{"strokes":[{"points":[[1,2]]},{"points":[[1,2],[3,2e6]]}]})"),
        {u"keyframe 1, stroke 1, point 1: coordinate 2000000 is out of range"_qs});
    row("coordinate very negative", withPoints("[-1e300,0]"),
        {u"keyframe 0, stroke 0, point 0: coordinate -1e+300 is out of range"_qs});
    row("coordinate infinite", withPoints("[1,2],[1e400,0]"),
        {u"not JSON"_qs, u"1e400 is not a finite number"_qs});
    row("point time absurd", withPoints("[1,2,1e12]"),
        {u"keyframe 0, stroke 0, point 0: time 1e+12 ms is out of range"_qs});
    row("pressure above 1", withPoints("[1,2,0,0.5],[1,2,3,1.5]"),
        {u"keyframe 0, stroke 0, point 1: pressure 1.5 is out of range"_qs});
    row("unknown pen", withKeyframes(R"({"strokes":[{"pen":"right","points":[[1,2]]}]})"),
        {u"keyframe 0, stroke 0: unknown pen \"right\""_qs});
    row("pen not text", withKeyframes(R"({"strokes":[{"pen":1,"points":[[1,2]]}]})"),
        {u"keyframe 0, stroke 0: unknown pen"_qs});
    row("any not a list", withKeyframes(R"({"strokes":[],"any":"legs"})"),
        {u"keyframe 0: \"any\" is not a list of limbs"_qs});
    row("any unknown limb", withKeyframes(fine + R"(,{"strokes":[],"any":["legs","tail"]})"),
        {u"keyframe 1, any: unknown limb \"tail\""_qs});
    row("joints not object", withKeyframes(R"({"strokes":[],"joints":[1,2]})"),
        {u"keyframe 0: \"joints\" is not an object"_qs});
    row("joint missing",
        withKeyframes(fine + R"(,{"strokes":[],"joints":)" + elevenJoints("LeftWrist") + "}"),
        {u"keyframe 1, joints: no LeftWrist"_qs});
    row("neck missing", withKeyframes(R"({"strokes":[],"joints":)" + elevenJoints("Neck") + "}"),
        {u"keyframe 0, joints: no Neck"_qs});
    QByteArray nose = elevenJoints();
    nose.insert(1, R"("Nose":[1,2],)");
    row("unknown joint", withKeyframes(R"({"strokes":[],"joints":)" + nose + "}"),
        {u"keyframe 0, joints: unknown joint \"Nose\""_qs});
    QByteArray badHead = elevenJoints();
    badHead.replace(R"("Head":[0,0])", R"("Head":[0,0,0])");
    row("joint of three numbers", withKeyframes(R"({"strokes":[],"joints":)" + badHead + "}"),
        {u"keyframe 0, joint Head: not an array of 2 numbers"_qs});
    QByteArray farNeck = elevenJoints();
    farNeck.replace(R"("Neck":[1,2])", R"("Neck":[1,5e6])");
    row("joint out of range", withKeyframes(R"({"strokes":[],"joints":)" + farNeck + "}"),
        {u"keyframe 0, joint Neck: coordinate 5000000 is out of range"_qs});
    const QByteArray three = fine + "," + fine + "," + fine;
    row("segments not a list", withKeyframes(three, R"(,"segments":{"a":[0]})"),
        {u"\"segments\" is not a list"_qs});
    row("segment not a list", withKeyframes(three, R"(,"segments":[[0],1])"),
        {u"segment 1: not a list"_qs});
    row("empty segment", withKeyframes(three, R"(,"segments":[[0,1],[]])"),
        {u"segment 1 is empty"_qs});
    row("segment index too big", withKeyframes(three, R"(,"segments":[[0,1],[5]])"),
        {u"segment 1: keyframe 5 does not exist (the sketch has 3 keyframes"_qs});
    row("segment index negative", withKeyframes(three, R"(,"segments":[[-1]])"),
        {u"segment 0: keyframe -1 does not exist"_qs});
    row("segment index fraction", withKeyframes(three, R"(,"segments":[[0.5]])"),
        {u"segment 0: an entry is not a keyframe number"_qs});
    row("segment index text", withKeyframes(three, R"(,"segments":[["0"]])"),
        {u"segment 0: an entry is not a keyframe number"_qs});
    row("keyframe in two segments", withKeyframes(three, R"(,"segments":[[0,1],[2,1]])"),
        {u"segment 1: keyframe 1 is already in segment 0"_qs});
    row("keyframe twice in a segment", withKeyframes(three, R"(,"segments":[[0,0]])"),
        {u"segment 0: keyframe 0 appears twice"_qs});
    row("path not an object", withKeyframes(three, R"(,"path":[[0,0],[1,0]])"),
        {u"\"path\" is not an object"_qs});
    row("path without points", withKeyframes(three, R"(,"path":{"units":"m"})"),
        {u"path: no \"points\" list"_qs});
    row("path of one point", withKeyframes(three, R"(,"path":{"points":[[0,0]]})"),
        {u"path: a route needs at least two points"_qs});
    row("path in feet", withKeyframes(three, R"(,"path":{"units":"ft","points":[[0,0],[1,0]]})"),
        {u"path: units must be \"m\""_qs});
    row("path point not a pair", withKeyframes(three, R"(,"path":{"points":[[0,0],[1]]})"),
        {u"path: point 1 is not [x, z]"_qs});
    row("path point far away", withKeyframes(three, R"(,"path":{"points":[[0,0],[1e6,0]]})"),
        {u"path: point 1 is more than 10000 m"_qs});
    row("pin on no keyframe",
        withKeyframes(three, R"(,"path":{"points":[[0,0],[1,0]],"pins":[{"keyframe":3,"at":1}]})"),
        {u"path: a pin names no keyframe of the sketch (it has 3"_qs});
    row("pin past the route",
        withKeyframes(three,
                      R"(,"path":{"points":[[0,0],[1,0]],"pins":[{"keyframe":2,"at":1.5}]})"),
        {u"path: keyframe 2's pin is not at 0..1"_qs});
    row("keyframe pinned twice",
        withKeyframes(
            three,
            R"(,"path":{"points":[[0,0],[1,0]],"pins":[{"keyframe":1,"at":0},{"keyframe":1,"at":1}]})"),
        {u"path: keyframe 1 is pinned twice"_qs});
    row("trails not a list", withKeyframes(R"({"strokes":[],"trails":{}})"),
        {u"keyframe 0: \"trails\" is not a list"_qs});
    row("trail from a knee",
        withKeyframes(R"({"strokes":[],"trails":[{"joint":"LeftKnee","points":[[0,0],[1,1]]}]})"),
        {u"keyframe 0, trail 0: \"LeftKnee\" is no joint a trail is drawn from"_qs});
    row("trail of one point",
        withKeyframes(R"({"strokes":[],"trails":[{"joint":"Pelvis","points":[[0,0]]}]})"),
        {u"keyframe 0, trail 0: no \"points\" list of at least two points"_qs});
    row("two trails of a joint",
        withKeyframes(R"({"strokes":[],"trails":[{"joint":"Pelvis","points":[[0,0],[1,1]]},)"
                      R"({"joint":"Pelvis","points":[[0,0],[2,2]]}]})"),
        {u"keyframe 0, trail 1: a second trail of Pelvis"_qs});
    row("trail point not a pair",
        withKeyframes(R"({"strokes":[],"trails":[{"joint":"LeftAnkle","points":[[0,0],[1]]}]})"),
        {u"keyframe 0, trail 0, point 1: not an array of 2 numbers"_qs});
    row("trail point far away",
        withKeyframes(
            R"({"strokes":[],"trails":[{"joint":"LeftAnkle","points":[[0,0],[1e9,0]]}]})"),
        {u"keyframe 0, trail 0, point 1: coordinate"_qs, u"out of range"_qs});
    row("deeply nested", withKeyframes("", ",\"x\":" + QByteArray(5000, '[')), {u"not JSON"_qs});
}

void TestSketchFile::invalidFilesNameTheProblem()
{
    QFETCH(QByteArray, json);
    QFETCH(QStringList, parts);
    const Result<Sketch> s = SketchFile::parse(json, u"bad.json"_qs);
    QVERIFY(!s.ok());
    QVERIFY2(s.error().startsWith(u"bad.json: "_qs), qPrintable(s.error()));
    for (const QString &part : parts)
        QVERIFY2(s.error().contains(part), qPrintable(s.error()));
    // Without a name the message starts with the problem.
    const Result<Sketch> unnamed = SketchFile::parse(json);
    QCOMPARE(u"bad.json: "_qs + unnamed.error(), s.error());
}

void TestSketchFile::tenMillionPointsAreRejectedQuickly()
{
    // 60 MB of points, under the file size limit: only counting points can stop it before
    // QJsonDocument spends gigabytes on ten million arrays.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(u"huge.json"_qs);
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QByteArray chunk;
        for (int i = 0; i < 100'000; ++i)
            chunk += "[1,2],";
        f.write(R"({"format":"motionsketch-sketch","version":1,"keyframes":[)");
        for (int k = 0; k < 10; ++k) {
            f.write(k == 0 ? R"({"strokes":[{"points":[)" : R"(,{"strokes":[{"points":[)");
            for (int c = 0; c < 10; ++c)
                f.write(c < 9 ? chunk : chunk.left(chunk.size() - 1));
            f.write("]}]}");
        }
        f.write("]}");
        QVERIFY(f.size() < SketchFile::kMaxBytes);
    }
    resetPeakMemory();
    const qint64 before = peakMemoryMB();
    QElapsedTimer timer;
    timer.start();
    const Result<Sketch> s = SketchFile::read(path);
    const qint64 ms = timer.elapsed();
    const qint64 peak = peakMemoryMB();
    QVERIFY(!s.ok());
    QVERIFY2(s.error() == u"huge.json: 10000000 points: a sketch holds at most 1000000"_qs,
             qPrintable(s.error()));
    qInfo("rejected in %lld ms, peak memory %lld MB (%lld MB before)", ms, peak, before);
    QVERIFY2(ms < 10'000, qPrintable(QString::number(ms)));
    // The file itself (60 MB) and little else.
    QVERIFY2(peak - before < 300, qPrintable(QString::number(peak - before)));
}

void TestSketchFile::pointLimitIsExact()
{
    QByteArray points;
    points.reserve(SketchFile::kMaxPoints * 6 + 16);
    for (int i = 0; i < SketchFile::kMaxPoints; ++i)
        points += "[1,2],";
    points.chop(1);
    resetPeakMemory();
    const qint64 before = peakMemoryMB();
    const Result<Sketch> most = SketchFile::parse(withPoints(points));
    QVERIFY2(most.ok(), qPrintable(most.error()));
    QCOMPARE(most->pointCount(), SketchFile::kMaxPoints);
    qInfo("a sketch of %d points: peak %lld MB above the start", SketchFile::kMaxPoints,
          peakMemoryMB() - before);
    const Result<Sketch> over = SketchFile::parse(withPoints(points + ",[3,4]"));
    QVERIFY(!over.ok());
    QCOMPARE(over.error(), u"1000001 points: a sketch holds at most 1000000"_qs);
    // Escaped keys are the same keys: they must not slip points past the count.
    QByteArray escaped = withPoints(points + ",[3,4]");
    escaped.replace("\"points\"", "\"po\\u0069nts\"");
    const Result<Sketch> sneaky = SketchFile::parse(escaped);
    QCOMPARE(sneaky.error(), u"1000001 points: a sketch holds at most 1000000"_qs);
}

void TestSketchFile::valuesBeyondASketchAreRejected()
{
    // One "point" of eight million numbers, or a forward-compatible key full of them: either
    // would cost QJsonDocument hundreds of megabytes.
    QByteArray numbers;
    numbers.reserve(16'000'001);
    for (int i = 0; i < 8'000'000; ++i)
        numbers += "1,";
    numbers.chop(1);
    const Result<Sketch> point = SketchFile::parse(withPoints("[" + numbers + "]"));
    QVERIFY(!point.ok());
    QVERIFY2(point.error().startsWith(u"8000009 values: more than a sketch"_qs),
             qPrintable(point.error()));
    const Result<Sketch> extra = SketchFile::parse(withPoints("[1,2]", ",\"x\":[" + numbers + "]"));
    QVERIFY(!extra.ok());
    QVERIFY2(extra.error().contains(u"values: more than a sketch"_qs), qPrintable(extra.error()));
}

void TestSketchFile::oversizedFileIsNotRead()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(u"big.json"_qs);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QVERIFY(f.resize(SketchFile::kMaxBytes + 1)); // sparse: costs no disk
    f.close();
    resetPeakMemory();
    const qint64 before = peakMemoryMB();
    const Result<Sketch> s = SketchFile::read(path);
    QVERIFY(!s.ok());
    QVERIFY2(s.error() == path + u": 64.0 MB: a sketch file holds at most 64 MB"_qs,
             qPrintable(s.error()));
    QVERIFY(peakMemoryMB() - before < 32);
    const Result<Sketch> parsed = SketchFile::parse(QByteArray(SketchFile::kMaxBytes + 1, ' '));
    QVERIFY2(parsed.error().contains(u"a sketch file holds at most 67108864"_qs),
             qPrintable(parsed.error()));
}

void TestSketchFile::truncatedFiles()
{
    QFile file(kSketchDir + u"/walking_bent.json"_qs);
    QVERIFY(file.open(QIODevice::ReadOnly));
    for (const QByteArray &whole : {SketchFile::toJson(sample()), file.readAll()}) {
        QVERIFY(SketchFile::parse(whole).ok());
        const qsizetype end = whole.trimmed().size();
        for (qsizetype n = 0; n < end; ++n) {
            const Result<Sketch> s = SketchFile::parse(whole.left(n), u"cut.json"_qs);
            QVERIFY2(!s.ok(), qPrintable(QString::number(n)));
            QVERIFY2(s.error().startsWith(u"cut.json: not JSON: line "_qs) ||
                         s.error() == u"cut.json: the file is empty"_qs,
                     qPrintable(QString::number(n) + u": "_qs + s.error()));
        }
    }
}

void TestSketchFile::directoryAndMissingFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const Result<Sketch> folder = SketchFile::read(dir.path());
    QVERIFY(!folder.ok());
    QCOMPARE(folder.error(), dir.path() + u": a folder, not a sketch file"_qs);
    const QString missing = dir.filePath(u"nothing.json"_qs);
    const Result<Sketch> none = SketchFile::read(missing);
    QVERIFY(!none.ok());
    QCOMPARE(none.error(), missing + u": no such file"_qs);
    const Result<Sketch> empty = SketchFile::read(QString());
    QVERIFY(!empty.ok());
}

void TestSketchFile::nonUtf8Bytes()
{
    // Latin-1 text in a description, a stray byte outside strings, UTF-16 with its BOM.
    const QByteArray latin1 = withPoints("[1,2]", ",\"description\":\"caf\xe9\"");
    const Result<Sketch> a = SketchFile::parse(latin1, u"latin1.json"_qs);
    QVERIFY(!a.ok());
    QVERIFY2(a.error().startsWith(u"latin1.json: not JSON: line 1, column"_qs),
             qPrintable(a.error()));
    QVERIFY2(a.error().contains(u"UTF8"_qs, Qt::CaseInsensitive), qPrintable(a.error()));

    QByteArray stray = withPoints("[1,2]");
    stray.insert(stray.indexOf("[[") + 1, "\xff\xfe");
    const Result<Sketch> b = SketchFile::parse(stray, u"stray.json"_qs);
    QVERIFY(!b.ok());
    QVERIFY2(b.error().startsWith(u"stray.json: not JSON: line 1, column"_qs),
             qPrintable(b.error()));

    const QString text = QString::fromUtf8(withPoints("[1,2]"));
    QByteArray utf16("\xff\xfe", 2);
    utf16.append(reinterpret_cast<const char *>(text.utf16()), text.size() * 2);
    const Result<Sketch> c = SketchFile::parse(utf16, u"utf16.json"_qs);
    QVERIFY(!c.ok());
    QVERIFY2(c.error().startsWith(u"utf16.json: not JSON"_qs), qPrintable(c.error()));

    // Valid UTF-8 beyond ASCII, and a UTF-8 byte order mark, are fine.
    const Result<Sketch> d = SketchFile::parse(
        "\xef\xbb\xbf" + withPoints("[1,2]", ",\"description\":\"caf\xc3\xa9 \xe7\x8c\xab\""));
    QVERIFY2(d.ok(), qPrintable(d.error()));
}

void TestSketchFile::mutatedFilesNeverCrash()
{
    // A few thousand cheap mutations of real files in every test run; fuzz_sketch goes on
    // from here. Whatever is accepted must be written so that it reads back.
    std::mt19937 random(20240611);
    QList<QByteArray> seeds{SketchFile::toJson(sample())};
    for (const QString &path : sketchFiles()) {
        QFile f(path);
        if (f.open(QIODevice::ReadOnly))
            seeds << f.readAll();
    }
    int accepted = 0;
    for (int round = 0; round < 3000; ++round) {
        const QByteArray json = ms::test::mutatedJson(seeds[int(random() % seeds.size())], random);
        const Result<Sketch> s = SketchFile::parse(json);
        if (!s) {
            QVERIFY(!s.error().isEmpty());
            continue;
        }
        ++accepted;
        const Result<Sketch> again = SketchFile::parse(SketchFile::toJson(*s));
        QVERIFY2(again.ok(), qPrintable(again.error()));
        QVERIFY2(difference(*s, *again).isEmpty(), qPrintable(difference(*s, *again)));
    }
    qInfo("%d of 3000 mutated files were still valid sketches", accepted);
}

void TestSketchFile::handDrawnSketches()
{
    const QStringList files = sketchFiles();
    QVERIFY2(files.size() >= 21, qPrintable(QString::number(files.size())));
    int figures = 0, notFigures = 0;
    for (const QString &path : files) {
        const QString name = QFileInfo(path).fileName();
        const Result<Sketch> s = SketchFile::read(path);
        QVERIFY2(s.ok(), qPrintable(s.error()));
        QCOMPARE(s->canvasWidth, 400.0);
        QCOMPARE(s->canvasHeight, 400.0);
        // Small by design: one drawing style per file (walk_then_punch chains two of them).
        QVERIFY2(!s->keyframes.empty() && s->keyframes.size() <= 5, qPrintable(name));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY2(root.value(u"description"_qs).isString(), qPrintable(name));
        const QJsonArray expected = root.value(u"expected"_qs).toArray();
        QVERIFY2(size_t(expected.size()) == s->keyframes.size(), qPrintable(name));
        for (size_t k = 0; k < s->keyframes.size(); ++k) {
            const SketchKeyframe &keyframe = s->keyframes[k];
            const QString where = u"%1 keyframe %2"_qs.arg(name).arg(k);
            QVERIFY2(!keyframe.strokes.empty() && !keyframe.joints, qPrintable(where));
            double top = 1e9, bottom = -1e9;
            for (const Stroke &stroke : keyframe.strokes) {
                QVERIFY2(stroke.points.size() <= 60, qPrintable(where)); // drawn, not dumped
                for (const StrokePoint &p : stroke.points) {
                    QVERIFY2(p.position.x() >= 0 && p.position.x() <= 400 && p.position.y() >= 0 &&
                                 p.position.y() <= 400,
                             qPrintable(where));
                    top = std::min(top, p.position.y());
                    bottom = std::max(bottom, p.position.y());
                }
            }
            const QJsonObject truth = expected[qsizetype(k)].toObject();
            if (truth.contains(u"reason"_qs)) {
                QVERIFY2(truth.size() == 1 && !truth.value(u"reason"_qs).toString().isEmpty(),
                         qPrintable(where));
                ++notFigures;
                continue;
            }
            ++figures;
            // A partial figure names the limbs not drawn and gives the joints of the others.
            const bool partial = truth.contains(u"missing"_qs);
            QVERIFY2(!partial || !truth.value(u"missing"_qs).toArray().isEmpty(),
                     qPrintable(where));
            QVERIFY2((bottom - top > 200 || partial) && bottom - top < 340, qPrintable(where));
            if (!partial)
                QCOMPARE(truth.size(), qsizetype(kSketchJointNames.size()));
            for (const QString &joint : kSketchJointNames) {
                if (partial && !truth.contains(joint))
                    continue;
                const QJsonArray xy = truth.value(joint).toArray();
                QVERIFY2(xy.size() == 2 && xy[0].isDouble() && xy[1].isDouble(),
                         qPrintable(where + u" "_qs + joint));
                const Eigen::Vector2d q(xy[0].toDouble(), xy[1].toDouble());
                // Every drawn joint is on or near a line (gaps are at most 10 px); the head
                // is the centre of its circle.
                double nearest = 1e9;
                for (const Stroke &stroke : keyframe.strokes)
                    for (const StrokePoint &p : stroke.points)
                        nearest = std::min(nearest, (p.position - q).norm());
                const double allowed = joint == u"Head"_qs ? 40 : 14;
                QVERIFY2(nearest <= allowed || (joint == u"Head"_qs && name == u"no_head.json"_qs),
                         qPrintable(where + u" "_qs + joint +
                                    u" %1 px from the strokes"_qs.arg(nearest)));
            }
            // Left-pen strokes end at the joints labelled Left.
            for (const Stroke &stroke : keyframe.strokes) {
                if (stroke.pen != Pen::Left)
                    continue;
                QString closest;
                double best = 1e9;
                for (const QString &joint : kSketchJointNames) {
                    const QJsonArray xy = truth.value(joint).toArray();
                    const double d = (stroke.points.back().position -
                                      Eigen::Vector2d(xy[0].toDouble(), xy[1].toDouble()))
                                         .norm();
                    if (d < best) {
                        best = d;
                        closest = joint;
                    }
                }
                QVERIFY2(closest.startsWith(u"Left"_qs), qPrintable(where + u" "_qs + closest));
            }
        }
    }
    QVERIFY(figures >= 19);
    QCOMPARE(notFigures, 6);
}

// A named pipe given as the sketch (a script's mistake) would be waited on for ever.
void TestSketchFile::aPipeIsRefusedAtOnce()
{
    QTemporaryDir dir;
    const QString pipe = dir.filePath(u"sketch.json"_qs);
    QCOMPARE(::mkfifo(QFile::encodeName(pipe).constData(), 0644), 0);
    const Result<Sketch> read = SketchFile::read(pipe);
    QVERIFY(!read.ok());
    QVERIFY2(read.error().contains(u"not a regular file"_qs), qPrintable(read.error()));
}

QTEST_GUILESS_MAIN(TestSketchFile)
#include "test_sketchfile.moc"

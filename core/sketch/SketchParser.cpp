#include "sketch/SketchParser.h"

#include "sketch/SketchCensus.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchFormat.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <vector>

namespace ms {

namespace {

// Far beyond any canvas; the bound keeps printed coordinates free of exponents and the
// geometry that recognition does on them (squared lengths, areas) well conditioned.
constexpr double kMaxCoordinate = 1e6;
constexpr double kMaxCanvas = 1e6;
constexpr double kMaxKeyframeTime = 1e6; // seconds: eleven days of storyboard
constexpr double kMaxPointTime = 1e9;    // milliseconds
constexpr double kDefaultKeyframeSpacing = 0.5;
// What a sketch within kMaxPoints can legitimately hold: each point is an array of at most
// four numbers, each stroke an object with a list, each keyframe an object with a time, a
// list, a joints object of 15 two-number arrays. Anything beyond is not a sketch, and
// QJsonDocument would spend some 16 bytes per number and 150 per array on it.
constexpr qint64 kMaxValues = 7LL * SketchFile::kMaxPoints + 100LL * SketchFile::kMaxKeyframes;

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchFile)
};

// Qt says "illegal number" for 1e999 and NaN; say which number and why.
QString describeParseError(const QByteArray &json, const QJsonParseError &error)
{
    const qsizetype offset = std::clamp<qsizetype>(error.offset, 0, json.size());
    int line = 1;
    qsizetype lineStart = 0;
    for (qsizetype i = 0; i < offset; ++i)
        if (json[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    const QString where =
        Tr::tr("line %1, column %2 (offset %3)").arg(line).arg(offset - lineStart + 1).arg(offset);
    if (error.error == QJsonParseError::IllegalNumber) {
        auto numeric = [&](qsizetype i) {
            const char c = json[i];
            return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                   c == '+' || c == '-' || c == '.';
        };
        qsizetype begin = offset;
        if ((begin >= json.size() || !numeric(begin)) && begin > 0 && numeric(begin - 1))
            --begin;
        if (begin < json.size() && numeric(begin)) {
            qsizetype stop = begin;
            while (begin > 0 && numeric(begin - 1) && offset - begin < 40)
                --begin;
            while (stop < json.size() && numeric(stop) && stop - begin < 40)
                ++stop;
            const QByteArray token = json.mid(begin, stop - begin);
            const QByteArray lower = token.toLower();
            double v = 0;
            const char *first = token.constData() + (token.startsWith('-') ? 1 : 0);
            const auto parsed = std::from_chars(first, token.constData() + token.size(), v);
            if (parsed.ec == std::errc::result_out_of_range || lower.contains("nan") ||
                lower.contains("inf"))
                return Tr::tr("not JSON: %1: %2 is not a finite number")
                    .arg(where, QString::fromLatin1(token));
        }
    }
    return Tr::tr("not JSON: %1: %2").arg(where, error.errorString());
}

QString number(double v)
{
    return QString::number(v, 'g', 10);
}

} // namespace

// Where in the file a problem is, spelt out only when there is one: building the text for
// each of a million points would cost more than reading them.
struct SketchParser::Location
{
    explicit Location(int keyframe_, int stroke_ = -1) : keyframe(keyframe_), stroke(stroke_) {}

    int keyframe = -1;
    int stroke = -1;
    int point = -1;
    int trail = -1;
    QString joint;

    QString text() const
    {
        if (trail >= 0 && point >= 0)
            return Tr::tr("keyframe %1, trail %2, point %3").arg(keyframe).arg(trail).arg(point);
        if (trail >= 0)
            return Tr::tr("keyframe %1, trail %2").arg(keyframe).arg(trail);
        if (!joint.isEmpty())
            return Tr::tr("keyframe %1, joint %2").arg(keyframe).arg(joint);
        if (point >= 0)
            return Tr::tr("keyframe %1, stroke %2, point %3").arg(keyframe).arg(stroke).arg(point);
        if (stroke >= 0)
            return Tr::tr("keyframe %1, stroke %2").arg(keyframe).arg(stroke);
        return Tr::tr("keyframe %1").arg(keyframe);
    }
};

bool SketchParser::fail(const QString &message)
{
    m_error = message;
    return false;
}

bool SketchParser::coordinate(double v, const Location &at)
{
    if (!std::isfinite(v))
        return fail(Tr::tr("%1: coordinate %2 is not finite").arg(at.text(), number(v)));
    if (std::abs(v) > kMaxCoordinate)
        return fail(Tr::tr("%1: coordinate %2 is out of range (at most %3 pixels from the origin)")
                        .arg(at.text(), number(v), number(kMaxCoordinate)));
    return true;
}

bool SketchParser::readHeader(const QJsonObject &root)
{
    const QJsonValue format = root.value(u"format"_qs);
    if (format.isUndefined())
        return fail(Tr::tr("not a MotionSketch sketch: no \"format\" tag"));
    if (format.toString() != sketchformat::kFormatTag) {
        const QString shown = format.isString() ? u"\""_qs + format.toString().left(40) + u"\""_qs
                                                : Tr::tr("not text");
        return fail(Tr::tr("not a MotionSketch sketch: \"format\" is %1, not \"%2\"")
                        .arg(shown, sketchformat::kFormatTag));
    }
    const QJsonValue version = root.value(u"version"_qs);
    if (version.isUndefined())
        return fail(Tr::tr("no \"version\""));
    const double v = version.toDouble(-1);
    if (!version.isDouble() || v < 1 || v != std::floor(v))
        return fail(Tr::tr("\"version\" must be a whole number from 1"));
    if (v > sketchformat::kVersion)
        return fail(
            Tr::tr("version %1: written by a newer MotionSketch (this one reads version %2)")
                .arg(number(v))
                .arg(sketchformat::kVersion));
    return true;
}

bool SketchParser::readCanvas(const QJsonObject &root)
{
    const QJsonValue canvas = root.value(u"canvas"_qs);
    if (canvas.isUndefined())
        return true;
    if (!canvas.isObject())
        return fail(Tr::tr("\"canvas\" is not an object"));
    const QJsonObject object = canvas.toObject();
    for (const auto &[name, target] : {std::pair{u"width"_qs, &m_sketch.canvasWidth},
                                       std::pair{u"height"_qs, &m_sketch.canvasHeight}}) {
        const QJsonValue size = object.value(name);
        if (size.isUndefined())
            continue;
        const double v = size.toDouble(-1);
        if (!size.isDouble() || !(v >= 1 && v <= kMaxCanvas))
            return fail(Tr::tr("canvas: \"%1\" must be a number from 1 to %2")
                            .arg(name, number(kMaxCanvas)));
        *target = v;
    }
    return true;
}

bool SketchParser::readPoint(const QJsonValue &value, const Location &at, StrokePoint &point)
{
    const QJsonArray array = value.toArray();
    bool numbers = value.isArray() && array.size() >= 2 && array.size() <= 4;
    for (qsizetype i = 0; numbers && i < array.size(); ++i)
        numbers = array.at(i).isDouble();
    if (!numbers)
        return fail(Tr::tr("%1: not an array of 2 to 4 numbers ([x, y], [x, y, milliseconds] or "
                           "[x, y, milliseconds, pressure])")
                        .arg(at.text()));
    point.position = {array.at(0).toDouble(), array.at(1).toDouble()};
    if (!coordinate(point.position.x(), at) || !coordinate(point.position.y(), at))
        return false;
    // A negative time or pressure means "unknown", as in StrokePoint; it is how a file gives
    // pressure without time.
    if (array.size() >= 3) {
        const double t = array.at(2).toDouble();
        if (!std::isfinite(t) || t > kMaxPointTime)
            return fail(Tr::tr("%1: time %2 ms is out of range (at most %3)")
                            .arg(at.text(), number(t), number(kMaxPointTime)));
        point.time = t >= 0 ? t : -1;
    }
    if (array.size() == 4) {
        const double p = array.at(3).toDouble();
        if (!std::isfinite(p) || p > 1)
            return fail(
                Tr::tr("%1: pressure %2 is out of range (0 to 1)").arg(at.text(), number(p)));
        point.pressure = p >= 0 ? p : -1;
    }
    return true;
}

bool SketchParser::readStroke(const QJsonValue &value, Location at, Stroke &stroke)
{
    const auto where = [&] { return at.text(); };
    if (!value.isObject())
        return fail(Tr::tr("%1: not an object").arg(where()));
    const QJsonObject object = value.toObject();
    const QJsonValue pen = object.value(u"pen"_qs);
    if (pen == QJsonValue(u"left"_qs))
        stroke.pen = Pen::Left;
    else if (pen.isUndefined() || pen == QJsonValue(u"body"_qs))
        stroke.pen = Pen::Body;
    else
        return fail(Tr::tr("%1: unknown pen %2 (\"body\" or \"left\")")
                        .arg(where(), pen.isString() ? u"\""_qs + pen.toString().left(40) + u"\""_qs
                                                     : Tr::tr("(not text)")));
    const QJsonValue points = object.value(u"points"_qs);
    if (!points.isArray())
        return fail(Tr::tr("%1: no \"points\" list").arg(where()));
    const QJsonArray array = points.toArray();
    if (array.isEmpty())
        return fail(Tr::tr("%1: a stroke with no points").arg(where()));
    // The census has bounded the total, so this reserves only what is really there.
    stroke.points.resize(size_t(array.size()));
    for (qsizetype i = 0; i < array.size(); ++i) {
        at.point = int(i);
        if (!readPoint(array.at(i), at, stroke.points[size_t(i)]))
            return false;
    }
    return true;
}

bool SketchParser::readJoints(const QJsonValue &value, int keyframe, SketchJoints &joints)
{
    if (!value.isObject())
        return fail(Tr::tr("keyframe %1: \"joints\" is not an object").arg(keyframe));
    const QJsonObject object = value.toObject();
    std::array<bool, kStickJointCount> given{};
    for (auto it = object.begin(); it != object.end(); ++it) {
        int index = -1;
        for (int j = 0; j < kStickJointCount && index < 0; ++j)
            if (stickJointName(static_cast<StickJoint>(j)) == it.key())
                index = j;
        if (index < 0)
            return fail(Tr::tr("keyframe %1, joints: unknown joint \"%2\"")
                            .arg(keyframe)
                            .arg(it.key().left(40)));
        Location at(keyframe);
        at.joint = it.key();
        const QJsonArray xy = it.value().toArray();
        if (!it.value().isArray() || xy.size() != 2 || !xy.at(0).isDouble() || !xy.at(1).isDouble())
            return fail(Tr::tr("%1: not an array of 2 numbers").arg(at.text()));
        joints[size_t(index)] = {xy.at(0).toDouble(), xy.at(1).toDouble()};
        if (!coordinate(joints[size_t(index)].x(), at) ||
            !coordinate(joints[size_t(index)].y(), at))
            return false;
        given[size_t(index)] = true;
    }
    for (int j = 0; j < kStickJointCount; ++j) {
        if (given[size_t(j)])
            continue;
        const StickJoint joint = static_cast<StickJoint>(j);
        const StickJoint source = sketchformat::derivedFrom(joint);
        if (source == joint || !given[size_t(toIndex(source))])
            return fail(
                Tr::tr("keyframe %1, joints: no %2").arg(keyframe).arg(stickJointName(joint)));
        joints[size_t(j)] = joints[size_t(toIndex(source))];
    }
    return true;
}

bool SketchParser::readKeyframe(const QJsonValue &value, int index, SketchKeyframe &keyframe)
{
    const QString where = Location(index).text();
    if (!value.isObject())
        return fail(Tr::tr("%1: not an object").arg(where));
    const QJsonObject object = value.toObject();
    const QJsonValue time = object.value(u"time"_qs);
    keyframe.time = index * kDefaultKeyframeSpacing;
    if (!time.isUndefined()) {
        if (!time.isDouble())
            return fail(Tr::tr("%1: \"time\" is not a number").arg(where));
        const double t = time.toDouble();
        if (!std::isfinite(t))
            return fail(Tr::tr("%1: time %2 is not finite").arg(where, number(t)));
        if (std::abs(t) > kMaxKeyframeTime)
            return fail(Tr::tr("%1: time %2 s is out of range (at most %3)")
                            .arg(where, number(t), number(kMaxKeyframeTime)));
        keyframe.time = t;
    }
    const QJsonValue strokes = object.value(u"strokes"_qs);
    if (!strokes.isArray())
        return fail(Tr::tr("%1: no \"strokes\" list").arg(where));
    const QJsonArray array = strokes.toArray();
    keyframe.strokes.resize(size_t(array.size()));
    for (qsizetype s = 0; s < array.size(); ++s)
        if (!readStroke(array.at(s), Location(index, int(s)), keyframe.strokes[size_t(s)]))
            return false;
    const QJsonValue joints = object.value(u"joints"_qs);
    if (!joints.isUndefined()) {
        keyframe.joints.emplace();
        if (!readJoints(joints, index, *keyframe.joints))
            return false;
    }
    return readAnyLimbs(object.value(u"any"_qs), index, keyframe.anyLimbs) &&
           readTrails(object.value(u"trails"_qs), index, keyframe.trails);
}

// "trails": [{"joint": "RightWrist", "points": [[x, y], ...]}, ...], at most one per joint.
bool SketchParser::readTrails(const QJsonValue &value, int keyframe, std::vector<Trail> &trails)
{
    if (value.isUndefined())
        return true;
    if (!value.isArray())
        return fail(Tr::tr("keyframe %1: \"trails\" is not a list").arg(keyframe));
    const QJsonArray list = value.toArray();
    for (qsizetype t = 0; t < list.size(); ++t) {
        Location at(keyframe);
        at.trail = int(t);
        if (!list.at(t).isObject())
            return fail(Tr::tr("%1: not an object with \"joint\" and \"points\"").arg(at.text()));
        const QJsonObject object = list.at(t).toObject();
        const QString name = object.value(u"joint"_qs).toString();
        Trail trail;
        int index = -1;
        for (const StickJoint joint : kTrailJoints)
            if (stickJointName(joint) == name) {
                trail.joint = joint;
                index = trailJointIndex(joint);
            }
        if (index < 0)
            return fail(Tr::tr("%1: \"%2\" is no joint a trail is drawn from (Pelvis, LeftWrist, "
                               "RightWrist, LeftAnkle or RightAnkle)")
                            .arg(at.text(), name.left(40)));
        for (const Trail &earlier : trails)
            if (earlier.joint == trail.joint)
                return fail(Tr::tr("%1: a second trail of %2").arg(at.text(), name));
        const QJsonValue points = object.value(u"points"_qs);
        if (!points.isArray() || points.toArray().size() < 2)
            return fail(Tr::tr("%1: no \"points\" list of at least two points").arg(at.text()));
        const QJsonArray array = points.toArray();
        // The trails may hold as many points as the strokes (SketchCensus bounds those).
        m_trailPoints += array.size();
        if (m_trailPoints > SketchFile::kMaxPoints)
            return fail(Tr::tr("%1: the trails hold more than %2 points")
                            .arg(at.text())
                            .arg(SketchFile::kMaxPoints));
        for (qsizetype i = 0; i < array.size(); ++i) {
            at.point = int(i);
            const QJsonArray xy = array.at(i).toArray();
            if (!array.at(i).isArray() || xy.size() != 2 || !xy.at(0).isDouble() ||
                !xy.at(1).isDouble())
                return fail(Tr::tr("%1: not an array of 2 numbers").arg(at.text()));
            const Eigen::Vector2d p(xy.at(0).toDouble(), xy.at(1).toDouble());
            if (!coordinate(p.x(), at) || !coordinate(p.y(), at))
                return false;
            trail.points.push_back(p);
        }
        trails.push_back(std::move(trail));
    }
    return true;
}

bool SketchParser::readAnyLimbs(const QJsonValue &value, int keyframe, AnyLimbs &any)
{
    if (value.isUndefined())
        return true;
    if (!value.isArray())
        return fail(Tr::tr("keyframe %1: \"any\" is not a list of limbs").arg(keyframe));
    for (const QJsonValue &limb : value.toArray()) {
        const QString name = limb.toString();
        if (name == QLatin1String(sketchformat::kAnyLeftArm))
            any.leftArm = true;
        else if (name == QLatin1String(sketchformat::kAnyRightArm))
            any.rightArm = true;
        else if (name == QLatin1String(sketchformat::kAnyLegs))
            any.legs = true;
        else
            return fail(Tr::tr("keyframe %1, any: unknown limb \"%2\" (left_arm, right_arm or "
                               "legs)")
                            .arg(keyframe)
                            .arg(limb.isString() ? name : Tr::tr("not a name")));
    }
    return true;
}

bool SketchParser::readSegments(const QJsonValue &value)
{
    if (value.isUndefined())
        return true;
    if (!value.isArray())
        return fail(Tr::tr("\"segments\" is not a list of lists of keyframe numbers"));
    const QJsonArray segments = value.toArray();
    const int keyframes = int(m_sketch.keyframes.size());
    std::vector<int> owner(size_t(keyframes), -1);
    for (qsizetype s = 0; s < segments.size(); ++s) {
        if (!segments.at(s).isArray())
            return fail(Tr::tr("segment %1: not a list of keyframe numbers").arg(s));
        const QJsonArray members = segments.at(s).toArray();
        if (members.isEmpty())
            return fail(Tr::tr("segment %1 is empty").arg(s));
        if (members.size() > keyframes)
            return fail(Tr::tr("segment %1: %2 entries, but the sketch has %3 keyframes")
                            .arg(s)
                            .arg(members.size())
                            .arg(keyframes));
        std::vector<int> segment;
        segment.reserve(size_t(members.size()));
        for (const QJsonValue &member : members) {
            const double k = member.toDouble(-1);
            if (!member.isDouble() || k != std::floor(k))
                return fail(Tr::tr("segment %1: an entry is not a keyframe number").arg(s));
            if (k < 0 || k >= keyframes)
                return fail(Tr::tr("segment %1: keyframe %2 does not exist (the sketch has %3 "
                                   "keyframes, numbered from 0)")
                                .arg(s)
                                .arg(number(k))
                                .arg(keyframes));
            const int index = int(k);
            if (owner[size_t(index)] == int(s))
                return fail(Tr::tr("segment %1: keyframe %2 appears twice").arg(s).arg(index));
            if (owner[size_t(index)] >= 0)
                return fail(Tr::tr("segment %1: keyframe %2 is already in segment %3")
                                .arg(s)
                                .arg(index)
                                .arg(owner[size_t(index)]));
            owner[size_t(index)] = int(s);
            segment.push_back(index);
        }
        m_sketch.segments.push_back(std::move(segment));
    }
    return true;
}

// "path": {"points": [[x, z], ...], "units": "m", "pins": [{"keyframe": k, "at": t}]}.
bool SketchParser::readPath(const QJsonValue &value)
{
    if (value.isUndefined())
        return true;
    if (!value.isObject())
        return fail(Tr::tr("\"path\" is not an object with \"points\""));
    const QJsonObject path = value.toObject();
    const QJsonValue units = path.value(u"units"_qs);
    if (!units.isUndefined() && units.toString() != u"m"_qs)
        return fail(Tr::tr("path: units must be \"m\" (metres on the output's floor)"));
    const QJsonValue points = path.value(u"points"_qs);
    if (!points.isArray())
        return fail(Tr::tr("path: no \"points\" list"));
    const QJsonArray list = points.toArray();
    if (list.size() < 2)
        return fail(Tr::tr("path: a route needs at least two points"));
    if (list.size() > SketchFile::kMaxPathPoints)
        return fail(Tr::tr("path: %1 points, a route holds at most %2")
                        .arg(list.size())
                        .arg(SketchFile::kMaxPathPoints));
    FloorPath out;
    for (qsizetype i = 0; i < list.size(); ++i) {
        const QJsonArray xz = list.at(i).toArray();
        if (!list.at(i).isArray() || xz.size() != 2 || !xz.at(0).isDouble() || !xz.at(1).isDouble())
            return fail(Tr::tr("path: point %1 is not [x, z]").arg(i));
        const Eigen::Vector2d p(xz.at(0).toDouble(), xz.at(1).toDouble());
        if (!p.allFinite() || p.cwiseAbs().maxCoeff() > SketchFile::kFarthestPathPoint)
            return fail(Tr::tr("path: point %1 is more than %2 m from the origin")
                            .arg(i)
                            .arg(SketchFile::kFarthestPathPoint));
        out.points.push_back(p);
    }
    const QJsonValue pins = path.value(u"pins"_qs);
    if (!pins.isUndefined() && !pins.isArray())
        return fail(Tr::tr("path: \"pins\" is not a list"));
    const int keyframes = int(m_sketch.keyframes.size());
    for (const QJsonValue &entry : pins.toArray()) {
        const QJsonObject pin = entry.toObject();
        const double k = pin.value(u"keyframe"_qs).toDouble(-1);
        const double at = pin.value(u"at"_qs).toDouble(-1);
        if (!entry.isObject() || k != std::floor(k) || k < 0 || k >= keyframes)
            return fail(Tr::tr("path: a pin names no keyframe of the sketch (it has %1, "
                               "numbered from 0)")
                            .arg(keyframes));
        if (!(at >= 0 && at <= 1))
            return fail(Tr::tr("path: keyframe %1's pin is not at 0..1 of the route").arg(int(k)));
        for (const FloorPath::Pin &earlier : out.pins)
            if (earlier.keyframe == int(k))
                return fail(Tr::tr("path: keyframe %1 is pinned twice").arg(int(k)));
        out.pins.push_back({int(k), at});
    }
    m_sketch.path = std::move(out);
    return true;
}

Result<Sketch> SketchParser::run(const QByteArray &json)
{
    if (json.size() > SketchFile::kMaxBytes)
        return Result<Sketch>::failure(Tr::tr("%1 bytes: a sketch file holds at most %2")
                                           .arg(json.size())
                                           .arg(SketchFile::kMaxBytes));
    if (json.trimmed().isEmpty())
        return Result<Sketch>::failure(Tr::tr("the file is empty"));
    const SketchCensus census = SketchCensus::of(json);
    if (census.points > SketchFile::kMaxPoints)
        return Result<Sketch>::failure(Tr::tr("%1 points: a sketch holds at most %2")
                                           .arg(census.points)
                                           .arg(SketchFile::kMaxPoints));
    if (census.values > kMaxValues)
        return Result<Sketch>::failure(Tr::tr("%1 values: more than a sketch of %2 points holds")
                                           .arg(census.values)
                                           .arg(SketchFile::kMaxPoints));

    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        return Result<Sketch>::failure(describeParseError(json, error));
    if (!doc.isObject())
        return Result<Sketch>::failure(Tr::tr("not a sketch file: the top level is not an object"));
    const QJsonObject root = doc.object();
    if (!readHeader(root) || !readCanvas(root))
        return Result<Sketch>::failure(m_error);

    const QJsonValue keyframes = root.value(u"keyframes"_qs);
    if (!keyframes.isArray())
        return Result<Sketch>::failure(Tr::tr("no \"keyframes\" list"));
    const QJsonArray array = keyframes.toArray();
    if (array.size() > SketchFile::kMaxKeyframes)
        return Result<Sketch>::failure(Tr::tr("%1 keyframes: a sketch holds at most %2")
                                           .arg(array.size())
                                           .arg(SketchFile::kMaxKeyframes));
    m_sketch.keyframes.resize(size_t(array.size()));
    for (qsizetype k = 0; k < array.size(); ++k)
        if (!readKeyframe(array.at(k), int(k), m_sketch.keyframes[size_t(k)]))
            return Result<Sketch>::failure(m_error);
    if (!readSegments(root.value(u"segments"_qs)) || !readPath(root.value(u"path"_qs)))
        return Result<Sketch>::failure(m_error);
    return std::move(m_sketch);
}

} // namespace ms

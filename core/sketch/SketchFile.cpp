#include "sketch/SketchFile.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <QSaveFile>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

namespace ms {

namespace {

constexpr int kVersion = 1;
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

// Printing precision: a hundredth of a pixel is below any pen's resolution, a tenth of a
// millisecond below any tablet's clock, a millisecond below any storyboard's timing.
constexpr int kPixelDecimals = 2;
constexpr int kKeyframeTimeDecimals = 3;
constexpr int kPointTimeDecimals = 1;
constexpr int kPressureDecimals = 3;

const QString kFormatTag = u"motionsketch-sketch"_qs;

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchFile)
};

// Joints a file may leave out, and where they then sit: a sketch has no shoulder or hip
// width (DESIGN.md, "Canonical stick figure").
StickJoint derivedFrom(StickJoint joint)
{
    switch (joint) {
    case StickJoint::LeftShoulder:
    case StickJoint::RightShoulder:
        return StickJoint::Neck;
    case StickJoint::LeftHip:
    case StickJoint::RightHip:
        return StickJoint::Pelvis;
    default:
        return joint;
    }
}

// What the file really holds, counted on the raw bytes before QJsonDocument builds a tree of
// it: that tree costs about 150 bytes per array, so a 60 MB file of points would take
// gigabytes. The scan does not validate; on text that is not JSON its counts are meaningless
// but bounded, and QJsonDocument then reports the syntax error.
struct Census
{
    qint64 points = 0; // elements of keyframes[].strokes[].points
    qint64 values = 0; // every value: containers, numbers, strings, literals
};

enum class Place : unsigned char { Other, Root, Keyframes, Keyframe, Strokes, Stroke, Points };

struct Frame
{
    Place place = Place::Other;
    bool object = false;
};

bool isDelimiter(char c)
{
    switch (c) {
    case ',':
    case ':':
    case '[':
    case ']':
    case '{':
    case '}':
    case '"':
    case ' ':
    case '\t':
    case '\n':
    case '\r':
        return true;
    default:
        return false;
    }
}

QString decodedKey(const char *begin, const char *end)
{
    const QByteArray raw(begin, end - begin);
    if (!raw.contains('\\'))
        return QString::fromUtf8(raw);
    // Escaped keys ("po\u0069nts") are legal JSON and must count like plain ones, or they
    // would smuggle points past the census.
    const QJsonDocument doc = QJsonDocument::fromJson("[\"" + raw + "\"]");
    return doc.array().at(0).toString();
}

Census takeCensus(const QByteArray &json)
{
    // The points list is the sixth container down; deeper levels are only counted, not
    // remembered, so that "[[[[..." cannot grow the stack.
    constexpr size_t kTracked = 8;
    Census census;
    std::vector<Frame> stack;
    stack.reserve(kTracked);
    qint64 untracked = 0;
    QString key;
    bool expectKey = false;

    auto top = [&]() -> Place {
        return untracked > 0 || stack.empty() ? Place::Other : stack.back().place;
    };
    auto value = [&]() {
        ++census.values;
        if (top() == Place::Points)
            ++census.points;
    };
    auto open = [&](bool object) {
        value();
        Place place = Place::Other;
        const Place parent = top();
        if (stack.empty() && untracked == 0 && object)
            place = Place::Root;
        else if (parent == Place::Root && !object && key == u"keyframes"_qs)
            place = Place::Keyframes;
        else if (parent == Place::Keyframes && object)
            place = Place::Keyframe;
        else if (parent == Place::Keyframe && !object && key == u"strokes"_qs)
            place = Place::Strokes;
        else if (parent == Place::Strokes && object)
            place = Place::Stroke;
        else if (parent == Place::Stroke && !object && key == u"points"_qs)
            place = Place::Points;
        if (untracked > 0 || stack.size() >= kTracked)
            ++untracked;
        else
            stack.push_back({place, object});
        expectKey = object;
    };
    auto close = [&]() {
        if (untracked > 0)
            --untracked;
        else if (!stack.empty())
            stack.pop_back();
        expectKey = false;
    };
    auto inObject = [&]() { return untracked == 0 && !stack.empty() && stack.back().object; };

    const qsizetype n = json.size();
    qsizetype i = 0;
    while (i < n) {
        const char c = json[i];
        if (c == '"') {
            const qsizetype begin = ++i;
            while (i < n && json[i] != '"')
                i += json[i] == '\\' ? 2 : 1;
            i = std::min(i, n);
            if (expectKey && inObject())
                key = decodedKey(json.constData() + begin, json.constData() + i);
            else
                value();
            ++i;
            continue;
        }
        switch (c) {
        case '{':
        case '[':
            open(c == '{');
            break;
        case '}':
        case ']':
            close();
            break;
        case ',':
            expectKey = inObject();
            break;
        case ':':
            expectKey = false;
            break;
        case ' ':
        case '\t':
        case '\n':
        case '\r':
            break;
        default:
            value();
            while (i < n && !isDelimiter(json[i]))
                ++i;
            continue;
        }
        ++i;
    }
    return census;
}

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

// Where in the file a problem is, spelt out only when there is one: building the text for
// each of a million points would cost more than reading them.
struct Location
{
    explicit Location(int keyframe_, int stroke_ = -1) : keyframe(keyframe_), stroke(stroke_) {}

    int keyframe = -1;
    int stroke = -1;
    int point = -1;
    QString joint;

    QString text() const
    {
        if (!joint.isEmpty())
            return Tr::tr("keyframe %1, joint %2").arg(keyframe).arg(joint);
        if (point >= 0)
            return Tr::tr("keyframe %1, stroke %2, point %3").arg(keyframe).arg(stroke).arg(point);
        if (stroke >= 0)
            return Tr::tr("keyframe %1, stroke %2").arg(keyframe).arg(stroke);
        return Tr::tr("keyframe %1").arg(keyframe);
    }
};

class Parser
{
public:
    Result<Sketch> run(const QByteArray &json);

private:
    bool fail(const QString &message)
    {
        m_error = message;
        return false;
    }
    bool readHeader(const QJsonObject &root);
    bool readCanvas(const QJsonObject &root);
    bool readKeyframe(const QJsonValue &value, int index, SketchKeyframe &keyframe);
    bool readStroke(const QJsonValue &value, Location at, Stroke &stroke);
    bool readPoint(const QJsonValue &value, const Location &at, StrokePoint &point);
    bool readJoints(const QJsonValue &value, int keyframe, SketchJoints &joints);
    bool readSegments(const QJsonValue &value);
    bool coordinate(double v, const Location &at);

    Sketch m_sketch;
    QString m_error;
};

bool Parser::coordinate(double v, const Location &at)
{
    if (!std::isfinite(v))
        return fail(Tr::tr("%1: coordinate %2 is not finite").arg(at.text(), number(v)));
    if (std::abs(v) > kMaxCoordinate)
        return fail(Tr::tr("%1: coordinate %2 is out of range (at most %3 pixels from the origin)")
                        .arg(at.text(), number(v), number(kMaxCoordinate)));
    return true;
}

bool Parser::readHeader(const QJsonObject &root)
{
    const QJsonValue format = root.value(u"format"_qs);
    if (format.isUndefined())
        return fail(Tr::tr("not a MotionSketch sketch: no \"format\" tag"));
    if (format.toString() != kFormatTag) {
        const QString shown = format.isString() ? u"\""_qs + format.toString().left(40) + u"\""_qs
                                                : Tr::tr("not text");
        return fail(Tr::tr("not a MotionSketch sketch: \"format\" is %1, not \"%2\"")
                        .arg(shown, kFormatTag));
    }
    const QJsonValue version = root.value(u"version"_qs);
    if (version.isUndefined())
        return fail(Tr::tr("no \"version\""));
    const double v = version.toDouble(-1);
    if (!version.isDouble() || v < 1 || v != std::floor(v))
        return fail(Tr::tr("\"version\" must be a whole number from 1"));
    if (v > kVersion)
        return fail(
            Tr::tr("version %1: written by a newer MotionSketch (this one reads version %2)")
                .arg(number(v))
                .arg(kVersion));
    return true;
}

bool Parser::readCanvas(const QJsonObject &root)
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

bool Parser::readPoint(const QJsonValue &value, const Location &at, StrokePoint &point)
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

bool Parser::readStroke(const QJsonValue &value, Location at, Stroke &stroke)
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

bool Parser::readJoints(const QJsonValue &value, int keyframe, SketchJoints &joints)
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
        const StickJoint source = derivedFrom(joint);
        if (source == joint || !given[size_t(toIndex(source))])
            return fail(
                Tr::tr("keyframe %1, joints: no %2").arg(keyframe).arg(stickJointName(joint)));
        joints[size_t(j)] = joints[size_t(toIndex(source))];
    }
    return true;
}

bool Parser::readKeyframe(const QJsonValue &value, int index, SketchKeyframe &keyframe)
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
    return true;
}

bool Parser::readSegments(const QJsonValue &value)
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

Result<Sketch> Parser::run(const QByteArray &json)
{
    if (json.size() > SketchFile::kMaxBytes)
        return Result<Sketch>::failure(Tr::tr("%1 bytes: a sketch file holds at most %2")
                                           .arg(json.size())
                                           .arg(SketchFile::kMaxBytes));
    if (json.trimmed().isEmpty())
        return Result<Sketch>::failure(Tr::tr("the file is empty"));
    const Census census = takeCensus(json);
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
    if (!readSegments(root.value(u"segments"_qs)))
        return Result<Sketch>::failure(m_error);
    return std::move(m_sketch);
}

// Fixed decimals without trailing zeros: "12.5", "400", "0.003".
void appendNumber(QByteArray &out, double value, int decimals)
{
    if (!std::isfinite(value)) {
        // JSON has no NaN; null makes the reader name the place instead of misreading it.
        out.append("null");
        return;
    }
    char buffer[64];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    std::string_view text(buffer, size_t(result.ptr - buffer));
    if (text.find('.') != std::string_view::npos) {
        while (text.back() == '0')
            text.remove_suffix(1);
        if (text.back() == '.')
            text.remove_suffix(1);
    }
    if (text == "-0")
        text = "0";
    out.append(text.data(), qsizetype(text.size()));
}

void appendXY(QByteArray &out, const Eigen::Vector2d &p)
{
    out.append('[');
    appendNumber(out, p.x(), kPixelDecimals);
    out.append(',');
    appendNumber(out, p.y(), kPixelDecimals);
    out.append(']');
}

bool shouldersAndHipsDerived(const SketchJoints &joints)
{
    auto same = [&](StickJoint a) { return joints[toIndex(a)] == joints[toIndex(derivedFrom(a))]; };
    return same(StickJoint::LeftShoulder) && same(StickJoint::RightShoulder) &&
           same(StickJoint::LeftHip) && same(StickJoint::RightHip);
}

} // namespace

Result<Sketch> SketchFile::read(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return Result<Sketch>::failure(Tr::tr("%1: no such file").arg(path));
    if (info.isDir())
        return Result<Sketch>::failure(Tr::tr("%1: a folder, not a sketch file").arg(path));
    // A pipe or a device would be waited on or read for ever.
    if (!info.isFile())
        return Result<Sketch>::failure(
            Tr::tr("%1: not a regular file (a pipe or a device), not a sketch file").arg(path));
    if (info.size() > kMaxBytes)
        return Result<Sketch>::failure(Tr::tr("%1: %2 MB: a sketch file holds at most %3 MB")
                                           .arg(path)
                                           .arg(QString::number(info.size() / 1048576.0, 'f', 1))
                                           .arg(kMaxBytes / 1048576));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Result<Sketch>::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    // Read no more than the limit even if the file grew since it was measured.
    const QByteArray json = file.read(kMaxBytes + 1);
    if (json.size() > kMaxBytes)
        return Result<Sketch>::failure(
            Tr::tr("%1: larger than %2 MB").arg(path).arg(kMaxBytes / 1048576));
    return parse(json, info.fileName());
}

Result<Sketch> SketchFile::parse(const QByteArray &json, const QString &name)
{
    Result<Sketch> sketch = Parser().run(json);
    if (!sketch && !name.isEmpty())
        return Result<Sketch>::failure(Tr::tr("%1: %2").arg(name, sketch.error()));
    return sketch;
}

QByteArray SketchFile::toJson(const Sketch &sketch)
{
    QByteArray out;
    out.reserve(128 + qsizetype(sketch.pointCount()) * 16);
    out.append("{\"format\":\"");
    out.append(kFormatTag.toUtf8());
    out.append("\",\"version\":");
    out.append(QByteArray::number(kVersion));
    out.append(",\"canvas\":{\"width\":");
    appendNumber(out, sketch.canvasWidth, kPixelDecimals);
    out.append(",\"height\":");
    appendNumber(out, sketch.canvasHeight, kPixelDecimals);
    out.append("},\n\"keyframes\":[");
    for (size_t k = 0; k < sketch.keyframes.size(); ++k) {
        const SketchKeyframe &keyframe = sketch.keyframes[k];
        out.append(k == 0 ? "\n{\"time\":" : ",\n{\"time\":");
        appendNumber(out, keyframe.time, kKeyframeTimeDecimals);
        out.append(",\"strokes\":[");
        for (size_t s = 0; s < keyframe.strokes.size(); ++s) {
            const Stroke &stroke = keyframe.strokes[s];
            out.append(s == 0 ? "\n " : ",\n ");
            out.append(stroke.pen == Pen::Left ? "{\"pen\":\"left\",\"points\":["
                                               : "{\"points\":[");
            for (size_t i = 0; i < stroke.points.size(); ++i) {
                const StrokePoint &point = stroke.points[i];
                if (i > 0)
                    out.append(',');
                out.append('[');
                appendNumber(out, point.position.x(), kPixelDecimals);
                out.append(',');
                appendNumber(out, point.position.y(), kPixelDecimals);
                // Unknown values are left out; a known pressure needs a time before it, and
                // -1 says "unknown" there.
                if (point.time >= 0 || point.pressure >= 0) {
                    out.append(',');
                    appendNumber(out, point.time >= 0 ? point.time : -1, kPointTimeDecimals);
                }
                if (point.pressure >= 0) {
                    out.append(',');
                    appendNumber(out, point.pressure, kPressureDecimals);
                }
                out.append(']');
            }
            out.append("]}");
        }
        out.append(']');
        if (keyframe.joints) {
            const SketchJoints &joints = *keyframe.joints;
            // Shoulders at the Neck and hips at the Pelvis, as the recogniser places them,
            // need not be spelt out.
            const bool compact = shouldersAndHipsDerived(joints);
            out.append(",\n \"joints\":{");
            bool first = true;
            for (int j = 0; j < kStickJointCount; ++j) {
                const StickJoint joint = static_cast<StickJoint>(j);
                if (compact && derivedFrom(joint) != joint)
                    continue;
                if (!first)
                    out.append(',');
                first = false;
                out.append('"');
                out.append(stickJointName(joint).toUtf8());
                out.append("\":");
                appendXY(out, joints[size_t(j)]);
            }
            out.append('}');
        }
        out.append('}');
    }
    out.append("]");
    if (!sketch.segments.empty()) {
        out.append(",\n\"segments\":[");
        for (size_t s = 0; s < sketch.segments.size(); ++s) {
            if (s > 0)
                out.append(',');
            out.append('[');
            for (size_t i = 0; i < sketch.segments[s].size(); ++i) {
                if (i > 0)
                    out.append(',');
                out.append(QByteArray::number(sketch.segments[s][i]));
            }
            out.append(']');
        }
        out.append(']');
    }
    out.append("}\n");
    return out;
}

Status SketchFile::write(const Sketch &sketch, const QString &path)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Status::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    file.write(toJson(sketch));
    if (!file.commit())
        return Status::failure(Tr::tr("%1: %2").arg(path, file.errorString()));
    return {};
}

} // namespace ms

#include "sketch/SketchFile.h"

#include "sketch/SketchFormat.h"
#include "sketch/SketchParser.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <algorithm>

#include <charconv>
#include <cmath>
#include <string_view>

namespace ms {

namespace {

// Printing precision: a hundredth of a pixel is below any pen's resolution, a tenth of a
// millisecond below any tablet's clock, a millisecond below any storyboard's timing.
constexpr int kPixelDecimals = 2;
constexpr int kKeyframeTimeDecimals = 3;
constexpr int kPointTimeDecimals = 1;
constexpr int kPressureDecimals = 3;

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchFile)
};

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
    auto same = [&](StickJoint a) {
        return joints[toIndex(a)] == joints[toIndex(sketchformat::derivedFrom(a))];
    };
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
    Result<Sketch> sketch = SketchParser().run(json);
    if (!sketch && !name.isEmpty())
        return Result<Sketch>::failure(Tr::tr("%1: %2").arg(name, sketch.error()));
    return sketch;
}

QByteArray SketchFile::toJson(const Sketch &sketch)
{
    QByteArray out;
    out.reserve(128 + qsizetype(sketch.pointCount()) * 16);
    out.append("{\"format\":\"");
    out.append(sketchformat::kFormatTag.toUtf8());
    out.append("\",\"version\":");
    out.append(QByteArray::number(sketchformat::kVersion));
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
                if (compact && sketchformat::derivedFrom(joint) != joint)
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
        if (keyframe.anyLimbs.any()) {
            QByteArrayList limbs;
            const AnyLimbs &any = keyframe.anyLimbs;
            for (const auto &[on, name] : {std::pair{any.leftArm, sketchformat::kAnyLeftArm},
                                           std::pair{any.rightArm, sketchformat::kAnyRightArm},
                                           std::pair{any.legs, sketchformat::kAnyLegs}})
                if (on)
                    limbs << '"' + QByteArray(name) + '"';
            out.append(",\n \"any\":[" + limbs.join(',') + ']');
        }
        // Only what the reader takes: a trail of at least two points from a joint trails are
        // drawn from, the first of each joint (one made in code need not be so).
        std::vector<const Trail *> trails;
        for (const Trail &trail : keyframe.trails)
            if (trail.points.size() >= 2 && trailJointIndex(trail.joint) >= 0 &&
                std::none_of(trails.begin(), trails.end(),
                             [&](const Trail *t) { return t->joint == trail.joint; }))
                trails.push_back(&trail);
        if (!trails.empty()) {
            out.append(",\n \"trails\":[");
            for (size_t t = 0; t < trails.size(); ++t) {
                out.append(t == 0 ? "{\"joint\":\"" : ",{\"joint\":\"");
                out.append(stickJointName(trails[t]->joint).toUtf8());
                out.append("\",\"points\":[");
                for (size_t i = 0; i < trails[t]->points.size(); ++i) {
                    if (i > 0)
                        out.append(',');
                    appendXY(out, trails[t]->points[i]);
                }
                out.append("]}");
            }
            out.append(']');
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
    if (!sketch.path.empty()) {
        out.append(",\n\"path\":{\"units\":\"m\",\"points\":[");
        for (size_t i = 0; i < sketch.path.points.size(); ++i) {
            if (i > 0)
                out.append(',');
            out.append('[' + QByteArray::number(sketch.path.points[i].x(), 'g', 10) + ',' +
                       QByteArray::number(sketch.path.points[i].y(), 'g', 10) + ']');
        }
        out.append(']');
        if (!sketch.path.pins.empty()) {
            out.append(",\"pins\":[");
            for (size_t i = 0; i < sketch.path.pins.size(); ++i) {
                if (i > 0)
                    out.append(',');
                out.append("{\"keyframe\":" + QByteArray::number(sketch.path.pins[i].keyframe) +
                           ",\"at\":" + QByteArray::number(sketch.path.pins[i].at, 'g', 10) + '}');
            }
            out.append(']');
        }
        out.append('}');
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

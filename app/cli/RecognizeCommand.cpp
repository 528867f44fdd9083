#include "cli/Cli.h"

#include "database/MotionDatabase.h"
#include "sketch/SketchFile.h"
#include "sketch/SketchQuery.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>

#include <cmath>
#include <numbers>
#include <optional>

namespace ms {

namespace {

// Dividing by a power of ten (rather than multiplying by its inverse) gives the double that
// prints as the short decimal.
double rounded(double v, double unit)
{
    const double inverse = std::round(1 / unit);
    return std::round(v * inverse) / inverse;
}

QJsonObject readingJson(const KeyframeReading &reading)
{
    QJsonObject out;
    if (!reading.figure) {
        out[u"recognised"_qs] = false;
        out[u"reason"_qs] = reading.reason;
        return out;
    }
    const RecognizedFigure &figure = *reading.figure;
    out[u"recognised"_qs] = true;
    out[u"confidence"_qs] = rounded(figure.confidence, 1e-3);
    QJsonObject joints;
    for (StickJoint j : kSketchJoints) {
        const Eigen::Vector2d p = figure.joints[toIndex(j)];
        joints[stickJointName(j)] = QJsonArray{rounded(p.x(), 0.01), rounded(p.y(), 0.01)};
    }
    out[u"joints"_qs] = joints;
    out[u"sides_known"_qs] =
        QJsonObject{{u"arms"_qs, figure.armSidesKnown}, {u"legs"_qs, figure.legSidesKnown}};
    out[u"facing"_qs] = figure.facing < 0   ? u"left"_qs
                        : figure.facing > 0 ? u"right"_qs
                                            : u"unknown"_qs;
    out[u"head_drawn"_qs] = figure.headDrawn;
    out[u"guesses"_qs] = QJsonArray::fromStringList(figure.guesses);
    out[u"figure"_qs] = figure.partial() ? u"partial"_qs : u"whole"_qs;
    if (figure.partial())
        out[u"missing"_qs] = QJsonArray::fromStringList(figure.missingLimbs());
    QJsonArray hypotheses;
    for (size_t h = 0; h < reading.lifts.size(); ++h) {
        const LiftedPose &lifted = reading.lifts[h];
        QJsonObject pose;
        for (int j = 0; j < kStickJointCount; ++j) {
            const Eigen::Vector3d p = lifted.pose[j];
            pose[stickJointName(static_cast<StickJoint>(j))] =
                QJsonArray{rounded(p.x(), 1e-4), rounded(p.y(), 1e-4), rounded(p.z(), 1e-4)};
        }
        hypotheses.append(QJsonObject{
            {u"rank"_qs, int(h) + 1},
            {u"residual"_qs, rounded(lifted.residual, 1e-5)},
            {u"view"_qs,
             QJsonObject{{u"yaw_deg"_qs, rounded(lifted.yaw * 180 / std::numbers::pi, 0.1)},
                         {u"pitch_deg"_qs, rounded(lifted.pitch * 180 / std::numbers::pi, 0.1)}}},
            {u"pose"_qs, pose}});
    }
    if (!reading.lifts.empty())
        out[u"hypotheses"_qs] = hypotheses;
    else if (!reading.reason.isEmpty())
        out[u"lift"_qs] = reading.reason;
    return out;
}

} // namespace

int Cli::recognize(const QStringList &arguments)
{
    QStringList args = arguments;
    QString sketchPath, folder, catalog;
    if (!takeOption(args, u"--sketch"_qs, sketchPath) || !takeOption(args, u"--db"_qs, folder) ||
        !takeOption(args, u"--catalog"_qs, catalog))
        return fail(QCoreApplication::translate("Cli", "an option is missing its value"));
    if (sketchPath.isEmpty() || !args.isEmpty())
        return fail(QCoreApplication::translate(
            "Cli", "usage: recognize --sketch FILE [--db DIR] (3D hypotheses need a database)"));
    const Result<Sketch> sketch = SketchFile::read(sketchPath);
    if (!sketch)
        return fail(sketch.error());
    if (sketch->keyframes.empty())
        return fail(QCoreApplication::translate("Cli", "%1: the sketch has no keyframes to read")
                        .arg(sketchPath));
    std::optional<PoseLifter> lifter;
    if (!folder.isEmpty()) {
        const Result<MotionDatabase> db = openDatabase(folder, catalog);
        if (!db)
            return fail(db.error());
        lifter.emplace(*db);
    } else {
        lifter.emplace(std::vector<StickPose>{}, std::vector<int>{});
    }
    SketchQueryOptions options;
    options.lift = true;
    QJsonArray keyframes;
    QStringList partial; // per keyframe, what the window would say of a partial figure
    QElapsedTimer timer;
    double recognizeMs = 0, liftMs = 0;
    for (size_t k = 0; k < sketch->keyframes.size(); ++k) {
        const SketchKeyframe &keyframe = sketch->keyframes[k];
        timer.start();
        KeyframeReading reading;
        if (keyframe.joints) {
            reading = SketchQuery::read(keyframe, *lifter, options);
        } else {
            Result<RecognizedFigure> figure = SketchRecognizer::recognize(keyframe.strokes);
            recognizeMs += timer.nsecsElapsed() * 1e-6;
            timer.start();
            if (figure) {
                reading.figure = *figure;
                reading.figure->leaveOut(keyframe.anyLimbs);
                reading.lifts = lifter->lift(*reading.figure, options.hypotheses);
            } else {
                reading.reason = figure.error();
            }
        }
        liftMs += timer.nsecsElapsed() * 1e-6;
        if (reading.figure && reading.lifts.empty() && folder.isEmpty())
            reading.reason = QCoreApplication::translate("Cli", "give --db DIR for 3D hypotheses");
        partial << (reading.figure ? reading.figure->partialDescription() : QString());
        QJsonObject json = readingJson(reading);
        json[u"index"_qs] = int(k);
        json[u"time"_qs] = keyframe.time;
        keyframes.append(json);
    }
    const double n = std::max<size_t>(1, sketch->keyframes.size());
    if (json()) {
        printJson({{u"keyframes"_qs, keyframes},
                   {u"recognise_ms_per_keyframe"_qs, rounded(recognizeMs / n, 1e-3)},
                   {u"lift_ms_per_keyframe"_qs, rounded(liftMs / n, 1e-3)}});
        return 0;
    }
    for (const QJsonValue &v : keyframes) {
        const QJsonObject k = v.toObject();
        out()
            << QCoreApplication::translate("Cli", "keyframe %1: ").arg(k[u"index"_qs].toInt() + 1);
        if (!k[u"recognised"_qs].toBool()) {
            out() << QCoreApplication::translate("Cli", "not recognised: %1\n")
                         .arg(k[u"reason"_qs].toString());
            continue;
        }
        out() << QCoreApplication::translate("Cli",
                                             "stick figure (confidence %1), %2 3D readings\n")
                     .arg(k[u"confidence"_qs].toDouble(), 0, 'f', 2)
                     .arg(k[u"hypotheses"_qs].toArray().size());
        if (const QString &note = partial[k[u"index"_qs].toInt()]; !note.isEmpty())
            out() << "  " << QCoreApplication::translate("Cli", "partial figure: %1\n").arg(note);
        for (const QJsonValue &g : k[u"guesses"_qs].toArray())
            out() << "  " << QCoreApplication::translate("Cli", "guessed: %1\n").arg(g.toString());
    }
    out() << QCoreApplication::translate("Cli",
                                         "%1 ms to recognise and %2 ms to lift per keyframe\n")
                 .arg(recognizeMs / n, 0, 'f', 2)
                 .arg(liftMs / n, 0, 'f', 2);
    out().flush();
    return 0;
}

} // namespace ms

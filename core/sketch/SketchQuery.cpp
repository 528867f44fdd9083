#include "sketch/SketchQuery.h"

#include "sketch/TrailAgreement.h"
#include "sketch/ViewAgreement.h"

#include <QCoreApplication>

#include <memory>

namespace ms {

namespace {

// Joints the user placed by hand, as a figure the lifter can take.
RecognizedFigure placedFigure(const SketchJoints &joints)
{
    RecognizedFigure figure;
    figure.joints = joints;
    figure.confidence = 1;
    figure.headDrawn = true;
    figure.figureHeight = sketchFigureHeight(joints);
    return figure;
}

} // namespace

DrawnPose KeyframeReading::drawnPose() const
{
    DrawnPose pose;
    if (!figure)
        return pose;
    const SketchJoints &joints = figure->joints;
    const double height = sketchFigureHeight(joints);
    if (!(height > 0))
        return pose;
    const Eigen::Vector2d pelvis = joints[size_t(toIndex(StickJoint::Pelvis))];
    for (const StickJoint j : kSketchJoints) {
        const size_t k = size_t(toIndex(j));
        const Eigen::Vector2d p = (joints[k] - pelvis) / height;
        pose.joints[k] = {p.x(), -p.y()}; // y up
        pose.weights[k] = figure->guessed[k] ? DrawnPose::kGuessed
                          : placedByHand     ? DrawnPose::kPlacedByHand
                                             : DrawnPose::kRead;
    }
    // Joints placed by hand start from the recogniser's labels, which need not be the
    // figure's left and right either.
    pose.armSidesKnown = figure->armSidesKnown;
    pose.legSidesKnown = figure->legSidesKnown;
    return pose;
}

KeyframeReading SketchQuery::read(const SketchKeyframe &keyframe, const PoseLifter &lifter,
                                  const SketchQueryOptions &options)
{
    KeyframeReading reading;
    if (keyframe.joints) {
        reading.figure = placedFigure(*keyframe.joints);
        reading.placedByHand = true;
    } else {
        Result<RecognizedFigure> figure = SketchRecognizer::recognize(keyframe.strokes);
        if (!figure) {
            reading.reason = figure.error();
            return reading;
        }
        reading.figure = std::move(*figure);
    }
    reading.figure->leaveOut(keyframe.anyLimbs);
    if (options.lift) {
        reading.lifts = lifter.lift(*reading.figure, options.hypotheses, options.excludeMotion);
        for (const LiftedPose &lifted : reading.lifts)
            reading.hypotheses.push_back(lifted.features);
        if (reading.hypotheses.empty())
            reading.reason = QCoreApplication::translate("SketchQuery",
                                                         "no example pose to lift the figure with");
    } else {
        reading.hypotheses = PoseLifter::flatFeatures(*reading.figure);
    }
    return reading;
}

std::vector<std::vector<int>>
SketchQuery::readKeyframes(const Sketch &sketch, const std::vector<KeyframeReading> &readings)
{
    std::vector<std::vector<int>> out;
    for (const std::vector<int> &segment : sketch.effectiveSegments()) {
        out.emplace_back();
        for (const int k : segment)
            if (k >= 0 && size_t(k) < readings.size() && !readings[size_t(k)].hypotheses.empty())
                out.back().push_back(k);
    }
    return out;
}

bool SketchQuery::sameDrawing(const SketchKeyframe &a, const SketchKeyframe &b)
{
    if (a.joints.has_value() != b.joints.has_value() || a.strokes.size() != b.strokes.size() ||
        a.anyLimbs != b.anyLimbs)
        return false;
    if (a.joints && *a.joints != *b.joints)
        return false;
    for (size_t s = 0; s < a.strokes.size(); ++s) {
        const Stroke &p = a.strokes[s], &q = b.strokes[s];
        if (p.pen != q.pen || p.points.size() != q.points.size())
            return false;
        for (size_t i = 0; i < p.points.size(); ++i)
            if (p.points[i].position != q.points[i].position ||
                p.points[i].time != q.points[i].time ||
                p.points[i].pressure != q.points[i].pressure)
                return false;
    }
    return true;
}

bool SketchQuery::sameQueries(const Sketch &a, const Sketch &b)
{
    if (a.keyframes.size() != b.keyframes.size() || a.segments != b.segments ||
        a.canvasWidth != b.canvasWidth || a.canvasHeight != b.canvasHeight)
        return false;
    for (size_t k = 0; k < a.keyframes.size(); ++k)
        if (a.keyframes[k].time != b.keyframes[k].time ||
            a.keyframes[k].trails != b.keyframes[k].trails ||
            !sameDrawing(a.keyframes[k], b.keyframes[k]))
            return false;
    return true;
}

Result<std::vector<Query>> SketchQuery::queries(const Sketch &sketch, const PoseLifter &lifter,
                                                const SketchQueryOptions &options,
                                                std::vector<KeyframeReading> *readings,
                                                const EarlierReadings *earlier)
{
    using R = Result<std::vector<Query>>;
    if (sketch.keyframes.empty())
        return R::failure(
            QCoreApplication::translate("SketchQuery", "the sketch has no keyframes to search"));
    std::vector<KeyframeReading> all;
    for (size_t k = 0; k < sketch.keyframes.size(); ++k) {
        const SketchKeyframe &keyframe = sketch.keyframes[k];
        const KeyframeReading *known = nullptr;
        if (earlier) {
            const std::vector<SketchKeyframe> &before = earlier->sketch.keyframes;
            const size_t count = std::min(before.size(), earlier->readings.size());
            // Most often the same keyframe, else one moved (a keyframe added before it).
            if (k < count && sameDrawing(before[k], keyframe))
                known = &earlier->readings[k];
            for (size_t j = 0; !known && j < count; ++j)
                if (sameDrawing(before[j], keyframe))
                    known = &earlier->readings[j];
        }
        all.push_back(known ? *known : read(keyframe, lifter, options));
    }
    std::vector<Query> queries;
    const std::vector<std::vector<int>> segments = sketch.effectiveSegments();
    const std::vector<std::vector<int>> read = readKeyframes(sketch, all);
    for (size_t s = 0; s < segments.size(); ++s) {
        Query query;
        std::vector<RecognizedFigure> figures;
        std::vector<double> floors;
        std::vector<std::vector<Trail>> trails;
        for (const int k : read[s]) {
            trails.push_back(sketch.keyframes[size_t(k)].trails);
            query.keyframes.push_back({sketch.keyframes[size_t(k)].time, all[size_t(k)].hypotheses,
                                       all[size_t(k)].drawnPose()});
            figures.push_back(*all[size_t(k)].figure);
            floors.push_back(all[size_t(k)].lifts.empty() ? 0.0 : all[size_t(k)].lifts[0].residual);
        }
        if (query.keyframes.empty()) {
            QString why;
            if (!segments[s].empty() && segments[s][0] >= 0 && segments[s][0] < int(all.size()))
                why = all[size_t(segments[s][0])].reason;
            if (readings)
                *readings = std::move(all);
            if (why.isEmpty())
                return R::failure(QCoreApplication::translate(
                                      "SketchQuery", "segment %1 has no keyframe to search")
                                      .arg(s + 1));
            return R::failure(QCoreApplication::translate(
                                  "SketchQuery", "segment %1: no keyframe could be read (%2)")
                                  .arg(s + 1)
                                  .arg(why));
        }
        if (options.lift && options.viewAgreement) {
            std::shared_ptr<const TrailAgreement> trailAgreement;
            if (options.trails)
                trailAgreement = std::make_shared<const TrailAgreement>(trails, figures);
            if (trailAgreement && trailAgreement->empty())
                trailAgreement.reset(); // no trail drawn (that it could take)
            // A trail is drawn looking down on where the body goes (a route seen from below
            // the floor is drawn by no one), and only that tells a turn to the left from its
            // mirror image, a turn to the right seen from below (bench_trails).
            const bool fromAbove = options.viewsFromAbove || trailAgreement;
            query.rescore = [agreement =
                                 std::make_shared<const ViewAgreement>(figures, floors, fromAbove),
                             trailAgreement](const MotionDatabase &database,
                                             std::vector<SearchResult> &results) {
                const std::vector<ViewAgreement::Judgement> judged =
                    agreement->judge(database, results);
                for (size_t i = 0; i < results.size(); ++i) {
                    results[i].cost += ViewAgreement::kWeight * judged[i].cost;
                    if (trailAgreement) {
                        results[i].trailCost =
                            trailAgreement->cost(database, results[i], judged[i].seen);
                        results[i].cost += TrailAgreement::kWeight * results[i].trailCost;
                    }
                }
            };
        }
        queries.push_back(std::move(query));
    }
    if (readings)
        *readings = std::move(all);
    return queries;
}

} // namespace ms

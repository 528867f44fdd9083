#include "sketch/SketchRecognizer.h"

#include "sketch/FigureReading.h"
#include "sketch/HeadFinder.h"
#include "sketch/Ink.h"
#include "sketch/JointPlacement.h"

#include <Eigen/Geometry>

#include <QCoreApplication>

#include <algorithm>
#include <initializer_list>
#include <optional>

namespace ms {

using Eigen::Vector2d;

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchRecognizer)
};

// The strokes as lines to read, and the figure's size, which sets every tolerance.
struct Drawing
{
    std::vector<std::vector<Vector2d>> lines;
    std::vector<Pen> pens;
    double scale = 0;
};

// The figure's size is measured on the strokes that carry the drawing: a dot or a slip far away
// (a fraction of the ink) must not stretch it.
Result<double> figureSize(const std::vector<Stroke> &strokes)
{
    std::vector<double> inkLengths;
    double totalInk = 0;
    for (const Stroke &s : strokes) {
        double length = 0;
        for (size_t i = 1; i < s.points.size(); ++i) {
            const Vector2d step = s.points[i].position - s.points[i - 1].position;
            if (step.allFinite())
                length += std::min(step.norm(), 1e7);
        }
        inkLengths.push_back(length);
        totalInk += length;
    }
    Eigen::AlignedBox2d box;
    for (size_t k = 0; k < strokes.size(); ++k)
        if (inkLengths[k] >= 0.02 * totalInk || totalInk <= 0)
            for (const StrokePoint &p : strokes[k].points)
                if (p.position.allFinite())
                    box.extend(p.position);
    if (box.isEmpty())
        return Result<double>::failure(Tr::tr("nothing is drawn"));
    const double scale = std::max(box.sizes().x(), box.sizes().y());
    if (scale < 10)
        return Result<double>::failure(Tr::tr("the drawing is too small to read"));
    return scale;
}

// Each stroke resampled and smoothed, without the points that are no use (not finite, or on
// top of the last) and without dots: an eye, a slip of the pen.
Drawing linesOf(const std::vector<Stroke> &strokes, double scale)
{
    Drawing drawing;
    drawing.scale = scale;
    for (const Stroke &s : strokes) {
        std::vector<Vector2d> raw;
        for (const StrokePoint &p : s.points)
            if (p.position.allFinite() && (raw.empty() || (p.position - raw.back()).norm() > 1e-6))
                raw.push_back(p.position);
        if (raw.size() < 2)
            continue;
        std::vector<Vector2d> points = ink::resampled(raw, scale / 120);
        if (ink::length(points) < 0.025 * scale)
            continue;
        drawing.lines.push_back(std::move(points));
        drawing.pens.push_back(s.pen);
    }
    return drawing;
}

// A reading that leaves limbs out: with a loop taken for the head, what is left may be a
// figure without its arms (hands on the hips drawn as one loop).
bool partial(const FigureFit::Candidate &c)
{
    return c.arms.size() < 2 || c.legs.empty();
}

// Whether a reading is no figure: too costly, or leaving ink over. Ink drawn over the figure's
// own lines again (a line gone over) is no ink left over, and costs nothing here. A partial
// reading may leave less: ink beside a figure read without a limb is most likely that limb.
// Besides: what else the reading costs (taking a less head-like line for the head, or none).
bool refused(const FigureFit::Candidate &c, bool headDrawn, const RecognitionWeights &w,
             double besides = 0)
{
    const double cost = c.cost + besides - w.unexplainedInk * c.retraced;
    return c.cost > w.worstReading ||
           c.unexplained > (partial(c) ? w.mostUnexplainedByAPart : w.mostUnexplained) ||
           cost > (headDrawn ? w.refusedReading : w.refusedHeadless);
}

// The reading kept over the heads tried, and what is said when it is no figure.
struct Chosen
{
    std::optional<FigureReading> reading;
    double score = 0;
    std::optional<DrawnHead> head;
    int facing = 0;
    QString reason = Tr::tr("the strokes do not make a stick figure");
};

// The drawing read with choice's line as the head (and its nose left out). The first reading
// stands (its reason too, when it is no figure) until a figure that scores better comes; a
// figure too poor to keep gives way to any better one. A less head-like head costs: likeliest
// is the likeness of the most head-like line.
void readWithHead(const Drawing &drawing, const HeadFinder &heads, const HeadChoice &choice,
                  double likeliest, const RecognitionWeights &weights, Chosen &chosen)
{
    int facing = 0;
    const int tick = heads.noseTick(choice, facing);
    std::vector<std::vector<Vector2d>> lines;
    std::vector<Pen> pens;
    for (int k = 0; k < int(drawing.lines.size()); ++k)
        if (k != choice.ink && k != tick) {
            lines.push_back(drawing.lines[size_t(k)]);
            pens.push_back(drawing.pens[size_t(k)]);
        }
    if (lines.empty()) {
        if (!chosen.reading)
            chosen.reason =
                choice.head ? Tr::tr("only a head is drawn") : Tr::tr("no lines for a body found");
        return;
    }
    QString why = Tr::tr("the strokes do not make a stick figure");
    FigureReading r = FigureReading::best(lines, pens, drawing.scale, choice.head, why, weights);
    const double score =
        r.figure ? r.figure->cost + weights.headLikenessCost * (likeliest - choice.likeness) : 0;
    if (chosen.reading) {
        const std::optional<FigureFit::Candidate> &kept = chosen.reading->figure;
        const bool keptRefused = kept && refused(*kept, bool(chosen.head), weights);
        // A refused reading gives way to any that is not, or that costs less.
        if (!(r.figure && (!kept || score < chosen.score ||
                           (keptRefused && (!refused(*r.figure, bool(choice.head), weights) ||
                                            r.figure->cost < kept->cost)))))
            return;
    }
    chosen.score = score;
    chosen.reason = why;
    chosen.head = choice.head;
    chosen.facing = facing;
    chosen.reading = std::move(r);
}

bool isMissing(const RecognizedFigure &figure, StickJoint joint)
{
    return figure.missing[size_t(toIndex(joint))];
}

} // namespace

bool RecognizedFigure::partial() const
{
    return std::find(missing.begin(), missing.end(), true) != missing.end();
}

void RecognizedFigure::leaveOut(const AnyLimbs &limbs)
{
    using J = StickJoint;
    const auto drop = [this](std::initializer_list<J> limb) {
        for (const J j : limb) {
            missing[size_t(toIndex(j))] = true;
            guessed[size_t(toIndex(j))] = true;
        }
    };
    if (limbs.leftArm)
        drop({J::LeftElbow, J::LeftWrist});
    if (limbs.rightArm)
        drop({J::RightElbow, J::RightWrist});
    if (limbs.legs)
        drop({J::LeftKnee, J::RightKnee, J::LeftAnkle, J::RightAnkle});
}

QStringList RecognizedFigure::missingLimbs() const
{
    QStringList limbs;
    const bool left = isMissing(*this, StickJoint::LeftWrist);
    const bool right = isMissing(*this, StickJoint::RightWrist);
    if (left && right)
        limbs << u"arms"_qs;
    else if (left || right)
        limbs << (!armSidesKnown ? u"arm"_qs : left ? u"left_arm"_qs : u"right_arm"_qs);
    if (isMissing(*this, StickJoint::LeftAnkle) || isMissing(*this, StickJoint::RightAnkle))
        limbs << u"legs"_qs;
    return limbs;
}

QString RecognizedFigure::partialDescription() const
{
    const QStringList limbs = missingLimbs();
    if (limbs.isEmpty())
        return {};
    const bool legs = limbs.contains(u"legs"_qs);
    if (legs && limbs.size() == 1)
        return Tr::tr("upper body only, the legs are not searched");
    if (limbs.contains(u"arms"_qs))
        return legs ? Tr::tr("the trunk and head only, no limb is searched")
                    : Tr::tr("the arms are not searched");
    const QString arm = limbs.contains(u"left_arm"_qs)    ? Tr::tr("the left arm")
                        : limbs.contains(u"right_arm"_qs) ? Tr::tr("the right arm")
                                                          : Tr::tr("one arm");
    return legs ? Tr::tr("upper body only, the legs and %1 are not searched").arg(arm)
                : Tr::tr("%1 is not searched").arg(arm);
}

Result<RecognizedFigure> SketchRecognizer::recognize(const std::vector<Stroke> &strokes)
{
    using R = Result<RecognizedFigure>;
    const RecognitionWeights weights;
    const Result<double> scale = figureSize(strokes);
    if (!scale)
        return R::failure(scale.error());
    const Drawing drawing = linesOf(strokes, *scale);

    const HeadFinder heads(drawing.lines, drawing.scale);
    std::vector<HeadChoice> choices = heads.candidates(weights.headCandidates);
    if (choices.empty() && heads.onlyAHead())
        return R::failure(Tr::tr("only a head is drawn"));
    if (choices.empty())
        choices.push_back({});

    Chosen chosen;
    for (const HeadChoice &choice : choices)
        readWithHead(drawing, heads, choice, choices.front().likeness, weights, chosen);
    // No head at all, when the best reading with a head-like stroke taken for the head is no
    // figure, a poor one (ink unexplained) or a partial one (an arm missing): a loop can be arms
    // (hands on the hips, raised arms joined) on a figure drawn without a head. Not when that
    // stroke is all there is: "only a head is drawn" tells the user more than any reading of it as
    // a body.
    if (choices.front().head && chosen.reading &&
        (!chosen.reading->figure || chosen.reading->figure->cost > weights.poorReading ||
         refused(*chosen.reading->figure, bool(chosen.head), weights) ||
         partial(*chosen.reading->figure)))
        readWithHead(drawing, heads, {}, choices.front().likeness, weights, chosen);

    // A reading this poor (an arm taken for a leg, most of the ink unexplained) is no
    // figure: better the reason than a wrong skeleton.
    if (!chosen.reading || !chosen.reading->figure ||
        chosen.reading->figure->cost > weights.worstReading)
        return R::failure(chosen.reason);
    const FigureFit::Candidate &read = *chosen.reading->figure;
    if (read.unexplained > weights.mostUnexplained)
        return R::failure(Tr::tr("strokes are left over: draw one stick figure per keyframe"));
    // A partial reading this poor is a figure with a limb too few ("no second leg found").
    // Read without a head, it answers for the head-like loop it took for a limb too.
    if (refused(read, bool(chosen.head), weights, chosen.score - read.cost))
        return R::failure(partial(read) ? chosen.reason
                          : chosen.head || choices.front().head
                              ? Tr::tr("the strokes hardly make a stick figure")
                              : Tr::tr("without a head the strokes hardly make a stick figure: "
                                       "draw the head"));
    RecognizedFigure figure = JointPlacement(*chosen.reading->graph, drawing.scale, weights)
                                  .place(*chosen.reading->figure, chosen.head);
    figure.facing = chosen.facing;
    return figure;
}

} // namespace ms

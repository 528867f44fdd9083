#pragma once

#include "search/SearchResult.h"
#include "sketch/DrawingView.h"
#include "sketch/Sketch.h"
#include "sketch/SketchRecognizer.h"

#include <array>
#include <vector>

namespace ms {

class MotionDatabase;

// How well one view of a result's matched poses explains a segment's drawings. The search
// compares each keyframe's 3D hypotheses on its own, so keyframe after keyframe a walk drawn
// from the side can match poses read from different views, or a pose and its depth flip. But
// a storyboard is drawn from one viewpoint: the poses a motion really passes through should
// all look like their drawings from one camera, the body turning in front of it as the motion
// turns (MotionDatabase::keyframeHeading). Judging that on the motion's own poses (not
// on the lifter's examples) is analysis by synthesis, affordable for the few best results.
// On bench_sketch (306 queries) it lifts P@10 from 0.474 to 0.519 (strict labels) and from
// 0.596 to 0.633 (merged). Measured on the way there: a view per keyframe instead of one for
// all gained 0.03 instead of 0.04; bone directions instead of joint places, no better.
// With the figure turning as the clip turns (bench_sketch draws what one camera saw), keeping
// each pose in its own body frame gave P@10 0.543 strict, 0.651 merged; turned back by the
// heading, 0.572 and 0.691: a drawn turn tells a turning walk from a straight one.
// A storyboard may also cut to another camera between keyframes; when none of the best results
// is explained from one view nearly as well as from a view per keyframe, every result is judged
// with a view per keyframe (issue 23).
class ViewAgreement
{
public:
    // drawings[i]: query keyframe i's figure; floors[i]: the least residual any database pose
    // seen from any view reaches on it (the lifter's best fit), the drawing's own roughness.
    // fromAbove: only views from above or level are considered (a query with trails: an
    // orthographic drawing seen from below is the mirror image of one seen from above and
    // from the other side, the scene turned half round).
    ViewAgreement(const std::vector<RecognizedFigure> &drawings, const std::vector<double> &floors,
                  bool fromAbove = false);

    // Mean over the query keyframes of the shape residual (0..1) of each drawing against its
    // matched pose, divided by the drawing's floor, all seen from the one view that explains
    // them best. A keyframe the result left unmatched counts as a residual of kUnmatched.
    double cost(const MotionDatabase &database, const SearchResult &result) const;

    // The same with each keyframe seen from the view that explains it best: a storyboard that
    // cuts to another camera between keyframes.
    double costFromEachView(const MotionDatabase &database, const SearchResult &result) const;

    // How one query keyframe's matched pose is seen: from which view and under which
    // left/right reading of its drawing (what a trail drawn from a joint is compared in).
    struct Seen
    {
        int keyframe = -1;     // in the query
        int frame = 0;         // the matched frame of the result's motion
        int referenceRow = -1; // the keyframe whose body frame the scene is turned to
        DrawingView view;
        bool swapArms = false, swapLegs = false;
    };
    struct Judgement
    {
        double cost = 0;        // cost() or costFromEachView()
        std::vector<Seen> seen; // each matched keyframe, as that cost saw it
    };
    // For each result, cost() with its views, or costFromEachView() when the best kJudges
    // results say the drawings were made from several cameras.
    std::vector<Judgement> judge(const MotionDatabase &database,
                                 const std::vector<SearchResult> &results) const;
    // Adds kWeight times the judged cost to each result's cost (Query::rescore).
    void rescore(const MotionDatabase &database, std::vector<SearchResult> &results) const;

    struct Fits
    {
        double oneView = 0, eachView = 0;
        std::vector<Seen> seenInOne, seenInEach;
    };
    // Whether results that fit as `best` do were drawn from one camera: one of them fits one
    // view for all its keyframes no more than kCutRatio times worse than a view each. (A
    // storyboard that cuts between cameras has no motion whose poses one camera explains.)
    static bool drawnFromOneView(const std::vector<Fits> &best);
    static constexpr int kJudges = 20;
    // On bench_sketch's storyboards (default hand), a camera per keyframe against one camera
    // per query, P@10 strict / merged: always one view 0.472 / 0.598 against 0.574 / 0.692;
    // a view each always, 0.574 / 0.672 against 0.535 / 0.649; judged at 1.3, 0.562 / 0.657
    // against 0.571 / 0.691 (1.2: 0.565 / 0.663, 0.570 / 0.690; 1.8: 0.536 / 0.637,
    // 0.573 / 0.691; a per-key view with a penalty per camera change, 0.528 / 0.640 at best
    // where one camera kept 0.573 / 0.690: it penalised the results that fit the cuts).
    static constexpr double kCutRatio = 1.3;
    static constexpr double kRatioFloor = 0.5; // floor units: near-perfect fits say nothing

    // Against search costs of about 0.3-0.6, bench_sketch's P@10 (strict, merged): 0.519,
    // 0.633 at 0.2; 0.519, 0.632 at 0.3; 0.512, 0.625 at 1. Without the floor the best was
    // 0.514, 0.630, but a rough hand drawing was then judged as if it were exact.
    static constexpr double kWeight = 0.2;
    static constexpr double kUnmatched = 0.2;
    // Keeps a drawing that happens to fit one pose exactly from outweighing all others (the
    // hand-drawn walk_then_punch sample's keyframes have floors of 0.034-0.047).
    static constexpr double kMinFloor = 0.005;

private:
    Fits fits(const MotionDatabase &database, const SearchResult &result) const;

    // Each keyframe's drawing under each left/right reading (PoseLifter::sideDrawings), of
    // unit norm.
    // One left/right reading of a drawing, scaled to unit norm, and the joints it does not
    // draw (PoseLifter::sideHiddenJoints: a partial figure's missing limbs).
    struct Drawing
    {
        std::array<Eigen::Vector2d, kSketchJointCount> joints;
        std::vector<int> hidden;
        bool swapArms = false, swapLegs = false;
    };
    std::vector<std::vector<Drawing>> m_drawings;
    std::vector<double> m_floors;
    bool m_fromAbove = false;
};

} // namespace ms

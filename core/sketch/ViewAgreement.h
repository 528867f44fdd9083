#pragma once

#include "search/SearchResult.h"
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
class ViewAgreement
{
public:
    // drawings[i]: query keyframe i's figure; floors[i]: the least residual any database pose
    // seen from any view reaches on it (the lifter's best fit), the drawing's own roughness.
    ViewAgreement(const std::vector<RecognizedFigure> &drawings, const std::vector<double> &floors);

    // Mean over the query keyframes of the shape residual (0..1) of each drawing against its
    // matched pose, divided by the drawing's floor, all seen from the one view that explains
    // them best. A keyframe the result left unmatched counts as a residual of kUnmatched.
    double cost(const MotionDatabase &database, const SearchResult &result) const;

    // Adds kWeight times cost() to each result's cost (Query::rescore).
    void rescore(const MotionDatabase &database, std::vector<SearchResult> &results) const;

    // Against search costs of about 0.3-0.6, bench_sketch's P@10 (strict, merged): 0.519,
    // 0.633 at 0.2; 0.519, 0.632 at 0.3; 0.512, 0.625 at 1. Without the floor the best was
    // 0.514, 0.630, but a rough hand drawing was then judged as if it were exact.
    static constexpr double kWeight = 0.2;
    static constexpr double kUnmatched = 0.2;
    // Keeps a drawing that happens to fit one pose exactly from outweighing all others (the
    // hand-drawn walk_then_punch sample's keyframes have floors of 0.034-0.047).
    static constexpr double kMinFloor = 0.005;

private:
    // Each keyframe's drawing under each left/right reading (PoseLifter::sideDrawings), of
    // unit norm.
    using Drawing = std::array<Eigen::Vector2d, kSketchJointCount>;
    std::vector<std::vector<Drawing>> m_drawings;
    std::vector<double> m_floors;
};

} // namespace ms

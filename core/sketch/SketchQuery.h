#pragma once

#include "Result.h"
#include "compose/DrawnPose.h"
#include "search/Query.h"
#include "sketch/PoseLifter.h"
#include "sketch/Sketch.h"

#include <optional>
#include <vector>

namespace ms {

// What the search makes of one keyframe drawing.
struct KeyframeReading
{
    std::optional<RecognizedFigure> figure; // absent when the drawing could not be read
    QString reason;                         // why not
    std::vector<LiftedPose> lifts;
    std::vector<FeatureVector> hypotheses; // the features the query uses
    bool placedByHand = false;             // the joints are the user's (Adjust joints)

    // The pose as a Warp follows it (DrawnPose); nothing drawn when the drawing was not read.
    DrawnPose drawnPose() const;
};

struct SketchQueryOptions
{
    int hypotheses = 4;        // 3D readings kept per keyframe
    bool lift = true;          // false: 2D features of the flat drawing (the benchmark's baseline)
    int excludeMotion = -1;    // keep this motion's poses out of the lifter (leave-one-out)
    bool viewAgreement = true; // re-rank the best results by ViewAgreement (lifted queries)
    bool trails = true;        // ... and by the trails drawn (TrailAgreement), with it
    // Views from above or level only, as a query with trails is always judged (a benchmark's
    // baseline for trails).
    bool viewsFromAbove = false;
};

// Readings made of a sketch before: a keyframe drawn exactly so again need not be read again
// (an edit changes one keyframe of a storyboard; reading one costs ~17 ms over Bandai's 3076
// clips, most of what a search after a stroke costs).
struct EarlierReadings
{
    Sketch sketch;                         // what was read
    std::vector<KeyframeReading> readings; // one per keyframe of it
};

// Sketch -> search queries: every keyframe recognised (or taken from the joints the user
// placed), lifted to 3D hypotheses, and grouped by segment with the sketch's timing.
class SketchQuery
{
public:
    static KeyframeReading read(const SketchKeyframe &keyframe, const PoseLifter &lifter,
                                const SketchQueryOptions &options = {});

    // One query per segment of the sketch. A keyframe that cannot be read is left out of its
    // segment (readings says why); a segment left with no keyframe is an error. Lifted
    // queries carry a ViewAgreement of their drawings as Query::rescore.
    // The keyframes of each segment that were read: those its query searches, in its order.
    static std::vector<std::vector<int>>
    readKeyframes(const Sketch &sketch, const std::vector<KeyframeReading> &readings);

    // Whether a keyframe's figure is drawn exactly as another's (strokes, placed joints, "any"
    // limbs): read alike, whatever trails it has.
    static bool sameDrawing(const SketchKeyframe &a, const SketchKeyframe &b);
    // Whether two sketches ask the same searches: their keyframes drawn alike at the same
    // times with the same trails, in the same segments (the route on the floor is no part of a
    // query).
    static bool sameQueries(const Sketch &a, const Sketch &b);

    // earlier: readings to take for keyframes drawn as one of its keyframes was (the same
    // options and lifter assumed).
    static Result<std::vector<Query>> queries(const Sketch &sketch, const PoseLifter &lifter,
                                              const SketchQueryOptions &options = {},
                                              std::vector<KeyframeReading> *readings = nullptr,
                                              const EarlierReadings *earlier = nullptr);
};

} // namespace ms

#include "models/MotionBelt.h"

#include "analysis/MotionAnalysis.h"
#include "database/MotionDatabase.h"
#include "models/PoseKeyframe.h"

namespace ms {

MotionBelt MotionBelt::fromSummary(const MotionSummary &summary)
{
    MotionBelt belt;
    belt.poses = summary.poses;
    belt.frames = summary.keyframes;
    belt.frameCount = summary.frames;
    belt.fps = summary.fps > 0 ? summary.fps : 30;
    belt.chooseViews();
    return belt;
}

MotionBelt MotionBelt::ofDatabaseMotion(const MotionDatabase &database, int motion)
{
    MotionBelt belt;
    if (motion < 0 || motion >= database.motionCount())
        return belt;
    const DatabaseMotion &clip = database.motion(motion);
    belt.frameCount = clip.frames;
    belt.fps = clip.fps > 0 ? clip.fps : 30;
    if (!database.hasPoses())
        return belt;
    belt.frames = clip.keyframes;
    belt.poses.reserve(clip.keyframes.size());
    for (size_t k = 0; k < clip.keyframes.size(); ++k)
        belt.poses.push_back(database.keyframePose(clip.firstKeyframe + int(k)));
    belt.chooseViews();
    return belt;
}

void MotionBelt::chooseViews()
{
    views.clear();
    views.reserve(poses.size());
    for (const StickPose &pose : poses)
        views.push_back(PoseKeyframe::bestView(pose));
}

} // namespace ms

#include "search/Query.h"

#include "analysis/MotionAnalysis.h"
#include "humanoid/HumanoidMap.h"
#include "motion/Motion.h"

#include <QCoreApplication>

namespace ms {

Result<Query> Query::fromMotion(const Motion &motion, const std::vector<int> &frames)
{
    if (frames.empty())
        return Result<Query>::failure(QCoreApplication::translate("Query", "no frames given"));
    for (int f : frames)
        if (f < 0 || f >= motion.frameCount())
            return Result<Query>::failure(
                QCoreApplication::translate("Query", "frame %1 is outside 0-%2")
                    .arg(f)
                    .arg(motion.frameCount() - 1));
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return Result<Query>::failure(map.error());
    const std::vector<StickPose> poses = bodyFramePoses(motion, *map);
    Query query;
    for (int f : frames)
        query.keyframes.push_back({f / motion.fps(), {poseFeatures(poses[f])}, {}});
    return query;
}

} // namespace ms

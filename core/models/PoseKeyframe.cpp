#include "models/PoseKeyframe.h"

#include "analysis/MotionAnalysis.h"
#include "database/MotionDatabase.h"
#include "humanoid/HumanoidMap.h"
#include "io/MotionFile.h"
#include "models/FrameNumbering.h"
#include "sketch/SketchSynthesizer.h"

#include <QCoreApplication>
#include <QDir>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

namespace {

using S = StickJoint;

constexpr double kHeadRadius = 0.06;  // body heights: the drawn head touches the neck
constexpr double kPointSpacing = 4;   // pixels between a stroke's points, as a pen records
constexpr double kFill = 0.8;         // of the canvas the figure may take
constexpr double kMillisPerPoint = 8; // a brisk hand

// How long the figure's bones look from yaw (SketchCamera's right axis: x cos - z sin).
double spread(const StickPose &pose, double yaw)
{
    double length = 0;
    for (const auto &[from, to] : kSketchBones) {
        const Eigen::Vector3d d = pose[toIndex(to)] - pose[toIndex(from)];
        length += std::hypot(d.x() * std::cos(yaw) - d.z() * std::sin(yaw), d.y());
    }
    return length;
}

void addLine(Stroke &stroke, const Eigen::Vector2d &from, const Eigen::Vector2d &to)
{
    const int steps = std::max(1, int(std::ceil((to - from).norm() / kPointSpacing)));
    for (int s = stroke.points.empty() ? 0 : 1; s <= steps; ++s) {
        StrokePoint p;
        p.position = from + (to - from) * (double(s) / steps);
        p.time = kMillisPerPoint * double(stroke.points.size());
        stroke.points.push_back(p);
    }
}

Stroke chain(const SketchJoints &j, std::initializer_list<S> joints, Pen pen)
{
    Stroke stroke;
    stroke.pen = pen;
    const S *previous = nullptr;
    for (const S &joint : joints) {
        if (previous)
            addLine(stroke, j[toIndex(*previous)], j[toIndex(joint)]);
        previous = &joint;
    }
    return stroke;
}

Stroke circle(const Eigen::Vector2d &center, double radius)
{
    Stroke stroke;
    const int steps = std::max(12, int(std::ceil(2 * std::numbers::pi * radius / kPointSpacing)));
    for (int s = 0; s <= steps; ++s) {
        const double a = 2 * std::numbers::pi * s / steps;
        StrokePoint p;
        p.position = center + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
        p.time = kMillisPerPoint * s;
        stroke.points.push_back(p);
    }
    return stroke;
}

} // namespace

double PoseKeyframe::bestView(const StickPose &bodyPose)
{
    double best = 0, bestYaw = 0;
    for (int k = 0; k < 8; ++k) {
        const double yaw = k * std::numbers::pi / 8; // a view and its opposite show the same spread
        const double s = spread(bodyPose, yaw);
        if (s > best + 1e-9) {
            best = s;
            bestYaw = yaw;
        }
    }
    return bestYaw;
}

SketchKeyframe PoseKeyframe::fromPose(const StickPose &bodyPose, const QSizeF &canvas)
{
    // Projected at one pixel per body height first, to learn the figure's extent.
    SketchCamera camera;
    camera.yaw = bestView(bodyPose);
    camera.figureHeight = 1;
    camera.center = {0, 0};
    const SketchJoints unit = SketchSynthesizer::project(bodyPose, camera);
    Eigen::Vector2d low = unit[0], high = unit[0];
    for (const Eigen::Vector2d &p : unit) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    const Eigen::Vector2d head = unit[toIndex(S::Head)];
    low = low.cwiseMin(head - Eigen::Vector2d::Constant(kHeadRadius));
    high = high.cwiseMax(head + Eigen::Vector2d::Constant(kHeadRadius));
    const Eigen::Vector2d extent = (high - low).cwiseMax(Eigen::Vector2d::Constant(1e-3));
    camera.figureHeight =
        kFill * std::min(canvas.width() / extent.x(), canvas.height() / extent.y());
    camera.center = Eigen::Vector2d(canvas.width(), canvas.height()) / 2 -
                    camera.figureHeight * (low + high) / 2;
    const SketchJoints j = SketchSynthesizer::project(bodyPose, camera);

    SketchKeyframe keyframe;
    keyframe.strokes.push_back(chain(j, {S::Pelvis, S::Neck}, Pen::Body));
    keyframe.strokes.push_back(circle(j[toIndex(S::Head)], kHeadRadius * camera.figureHeight));
    keyframe.strokes.push_back(chain(j, {S::Neck, S::LeftElbow, S::LeftWrist}, Pen::Left));
    keyframe.strokes.push_back(chain(j, {S::Neck, S::RightElbow, S::RightWrist}, Pen::Body));
    keyframe.strokes.push_back(chain(j, {S::Pelvis, S::LeftKnee, S::LeftAnkle}, Pen::Left));
    keyframe.strokes.push_back(chain(j, {S::Pelvis, S::RightKnee, S::RightAnkle}, Pen::Body));
    keyframe.joints = j;
    return keyframe;
}

Result<StickPose> PoseKeyframe::poseOf(const FrameReference &reference,
                                       const MotionDatabase *database)
{
    using R = Result<StickPose>;
    if (database && !reference.database.isEmpty() &&
        QDir(reference.database) == QDir(database->folder()) && database->hasPoses()) {
        const int motion = database->indexOf(reference.motion, reference.take);
        if (motion >= 0) {
            const DatabaseMotion &clip = database->motion(motion);
            const auto k = std::find(clip.keyframes.begin(), clip.keyframes.end(), reference.frame);
            if (k != clip.keyframes.end())
                return database->keyframePose(clip.firstKeyframe + int(k - clip.keyframes.begin()));
        }
    }
    const Result<std::vector<Motion>> motions = MotionFile::load(reference.filePath());
    if (!motions)
        return R::failure(motions.error());
    if (reference.take < 0 || reference.take >= int(motions->size()))
        return R::failure(QCoreApplication::translate("PoseKeyframe", "%1 has no take %2")
                              .arg(QDir::toNativeSeparators(reference.filePath()))
                              .arg(reference.take + 1));
    const Motion &motion = (*motions)[size_t(reference.take)];
    if (reference.frame >= motion.frameCount())
        return R::failure(QCoreApplication::translate("PoseKeyframe", "%1 has no frame %2")
                              .arg(QDir::toNativeSeparators(reference.filePath()))
                              .arg(FrameNumbering::text(reference.frame)));
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map)
        return R::failure(map.error());
    return bodyFramePoses(motion, *map)[size_t(reference.frame)];
}

} // namespace ms

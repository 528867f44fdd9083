#include "sketch/PoseLifter.h"

#include "database/MotionDatabase.h"
#include "sketch/DrawingView.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

int at(StickJoint j)
{
    return toIndex(j);
}

// The head joint where the database has it: the drawn head's direction, the rig's length.
void placeHead(StickPose &pose, double headLength)
{
    const Vector3d neck = pose[at(StickJoint::Neck)];
    const Vector3d up = pose[at(StickJoint::Head)] - neck;
    pose[at(StickJoint::Head)] =
        neck + (up.norm() > 1e-9 ? Vector3d(up.normalized()) : Vector3d::UnitY()) * headLength;
}

constexpr double kRigHeadLength = 0.05; // Bandai and CMU rigs: neck to head joint

struct Fit
{
    double residual;
    int example, view, reading;
    double scale;
};

} // namespace

std::vector<std::array<int, kStickJointCount>>
PoseLifter::sideReadings(const RecognizedFigure &figure)
{
    std::vector<std::array<int, kStickJointCount>> out;
    for (const auto &[arms, legs] : sideSwaps(figure)) {
        std::array<int, kStickJointCount> map;
        for (int j = 0; j < kStickJointCount; ++j)
            map[j] = toIndex(readingOf(static_cast<StickJoint>(j), arms, legs));
        out.push_back(map);
    }
    return out;
}

std::vector<std::pair<bool, bool>> PoseLifter::sideSwaps(const RecognizedFigure &figure)
{
    std::vector<std::pair<bool, bool>> out;
    // Limbs not drawn look alike whichever side they are taken for.
    const bool bothArmsMissing = figure.missing[size_t(at(StickJoint::LeftWrist))] &&
                                 figure.missing[size_t(at(StickJoint::RightWrist))];
    const bool bothLegsMissing = figure.missing[size_t(at(StickJoint::LeftAnkle))] &&
                                 figure.missing[size_t(at(StickJoint::RightAnkle))];
    for (int arms = 0; arms < (figure.armSidesKnown || bothArmsMissing ? 1 : 2); ++arms)
        for (int legs = 0; legs < (figure.legSidesKnown || bothLegsMissing ? 1 : 2); ++legs)
            out.emplace_back(arms == 1, legs == 1);
    return out;
}

std::vector<PoseLifter::SideDrawing> PoseLifter::sideDrawings(const RecognizedFigure &figure)
{
    const Vector2d pelvis = figure.joints[at(StickJoint::Pelvis)];
    std::vector<SideDrawing> out;
    for (const std::array<int, kStickJointCount> &map : sideReadings(figure)) {
        SideDrawing d;
        for (int k = 0; k < kSketchJointCount; ++k) {
            const int drawn = map[at(kSketchJoints[k])];
            const Vector2d p = figure.joints[drawn] - pelvis;
            d[k] = figure.missing[size_t(drawn)] ? Vector2d::Zero()
                                                 : Vector2d(p.x(), -p.y()); // y up, like the camera
        }
        out.push_back(d);
    }
    return out;
}

std::vector<std::vector<int>> PoseLifter::sideHiddenJoints(const RecognizedFigure &figure)
{
    std::vector<std::vector<int>> out;
    for (const std::array<int, kStickJointCount> &map : sideReadings(figure)) {
        out.emplace_back();
        for (int k = 0; k < kSketchJointCount; ++k)
            if (figure.missing[size_t(map[at(kSketchJoints[k])])])
                out.back().push_back(k);
    }
    return out;
}

PoseLifter::PoseLifter(const MotionDatabase &database, int maxExamples)
{
    if (!database.hasPoses() || database.keyframeCount() == 0)
        return;
    const int rows = database.keyframeCount();
    const double stride = std::max(1.0, double(rows) / std::max(1, maxExamples));
    for (double r = 0; r < rows; r += stride) {
        const int row = int(r);
        addExample(database.keyframePose(row), database.motionOfKeyframe(row));
    }
}

PoseLifter::PoseLifter(std::vector<StickPose> examples, std::vector<int> motions)
{
    for (size_t i = 0; i < examples.size(); ++i)
        addExample(examples[i], i < motions.size() ? motions[i] : -1);
}

void PoseLifter::addExample(const StickPose &pose, int motion)
{
    // Its mirror image too: a drawing can be read with left and right swapped, and the
    // database may hold only one side of a gesture.
    for (const StickPose &p : {pose, mirrorImage(pose)}) {
        m_examples.push_back(asDrawn(p));
        m_headLengths.push_back((p[at(StickJoint::Head)] - p[at(StickJoint::Neck)]).norm());
        m_motions.push_back(motion);
    }
}

std::vector<LiftedPose> PoseLifter::lift(const RecognizedFigure &figure, int maxHypotheses,
                                         int excludeMotion) const
{
    const Vector2d pelvis2d = figure.joints[at(StickJoint::Pelvis)];
    auto drawn = [&](int joint) {
        const Vector2d p = figure.joints[joint] - pelvis2d;
        return Vector2d(p.x(), -p.y()); // y up, like the camera
    };
    const std::vector<std::array<int, kStickJointCount>> maps = sideReadings(figure);
    const std::vector<SideDrawing> drawings = sideDrawings(figure);
    // A partial figure is fitted on what is drawn.
    const std::vector<std::vector<int>> hidden = sideHiddenJoints(figure);
    double drawnNorm = 0;
    for (int k = 0; k < kSketchJointCount; ++k)
        drawnNorm += drawings[0][k].squaredNorm();
    if (drawnNorm <= 0)
        return {};

    const std::vector<DrawingView> cameras = DrawingView::ring(16, {-0.05, 0.3});
    // The best few fits, kept sorted; they are then lifted and thinned out.
    const size_t keep = size_t(std::max(8, 6 * maxHypotheses));
    std::vector<Fit> best;
    double worstKept = 1;
    const std::vector<StickPose> &examples = m_examples;
    for (size_t e = 0; e < examples.size(); ++e) {
        if (excludeMotion >= 0 && m_motions[e] == excludeMotion)
            continue;
        const StickPose &pose = examples[e];
        for (size_t v = 0; v < cameras.size(); ++v) {
            const DrawingView &view = cameras[v];
            std::array<Vector2d, kSketchJointCount> projected;
            double total = 0;
            for (int k = 0; k < kSketchJointCount; ++k) {
                const Vector3d &p = pose[at(kSketchJoints[k])];
                projected[k] = {view.right.dot(p), view.up.dot(p)};
                total += projected[k].squaredNorm();
            }
            for (size_t r = 0; r < drawings.size(); ++r) {
                double norm = total;
                for (const int k : hidden[r])
                    norm -= projected[size_t(k)].squaredNorm();
                if (norm <= 1e-12)
                    continue;
                double dot = 0;
                for (int k = 0; k < kSketchJointCount; ++k)
                    dot += drawings[r][k].dot(projected[k]);
                if (dot <= 0)
                    continue;
                // 1 - cos^2 of the angle between drawing and projection: scale-free shape error.
                const double residual = 1 - dot * dot / (drawnNorm * norm);
                if (best.size() >= keep && residual >= worstKept)
                    continue;
                const Fit fit{residual, int(e), int(v), int(r), dot / norm};
                best.insert(std::upper_bound(
                                best.begin(), best.end(), fit,
                                [](const Fit &a, const Fit &b) { return a.residual < b.residual; }),
                            fit);
                if (best.size() > keep)
                    best.pop_back();
                worstKept = best.back().residual;
            }
        }
    }

    std::vector<LiftedPose> out;
    for (const Fit &fit : best) {
        const DrawingView &view = cameras[size_t(fit.view)];
        const StickPose &example = examples[size_t(fit.example)];
        const std::array<int, kStickJointCount> &map = maps[size_t(fit.reading)];
        // The drawing in body heights on the picture plane, then each bone given the depth
        // the example's bone has, with the example's length where the drawing is shorter.
        // A limb not drawn is the example's, seen from the view.
        std::array<Vector2d, kStickJointCount> plane;
        for (int j = 0; j < kStickJointCount; ++j)
            plane[j] = figure.missing[size_t(map[j])]
                           ? Vector2d(view.right.dot(example[j]), view.up.dot(example[j]))
                           : Vector2d(drawn(map[j]) / fit.scale);
        std::array<double, kStickJointCount> depth{};
        for (const auto &[parent, child] : kSketchBones) {
            const Vector3d bone = example[at(child)] - example[at(parent)];
            const double drawnLength = (plane[at(child)] - plane[at(parent)]).norm();
            const double length = bone.norm();
            const double dz = std::sqrt(std::max(0.0, length * length - drawnLength * drawnLength));
            depth[at(child)] = depth[at(parent)] + (bone.dot(view.toward) >= 0 ? dz : -dz);
        }
        LiftedPose lifted;
        for (int j = 0; j < kStickJointCount; ++j) {
            const StickJoint joint = static_cast<StickJoint>(j);
            const int from = joint == StickJoint::LeftShoulder || joint == StickJoint::RightShoulder
                                 ? at(StickJoint::Neck)
                             : joint == StickJoint::LeftHip || joint == StickJoint::RightHip
                                 ? at(StickJoint::Pelvis)
                                 : j;
            lifted.pose[j] = plane[from].x() * view.right + plane[from].y() * view.up +
                             depth[from] * view.toward;
        }
        placeHead(lifted.pose, m_headLengths[size_t(fit.example)]);
        const double height = bodyHeight(lifted.pose);
        if (!(height > 1e-6))
            continue;
        for (Vector3d &p : lifted.pose)
            p /= height;
        // Readings that differ by less than this are one hypothesis.
        bool distinct = true;
        for (const LiftedPose &kept : out) {
            double difference = 0;
            for (int j = 0; j < kStickJointCount; ++j)
                difference += (kept.pose[j] - lifted.pose[j]).norm();
            if (difference / kStickJointCount < 0.06) {
                distinct = false;
                break;
            }
        }
        if (!distinct)
            continue;
        // The search takes the example's features: on bench_sketch they retrieve better than
        // those of the lifted drawing (P@10 0.49 against 0.40, 126 queries), since the
        // example is a whole real pose while the drawing carries the hand's errors.
        lifted.example = m_examples[size_t(fit.example)];
        placeHead(lifted.example, m_headLengths[size_t(fit.example)]);
        lifted.features = poseFeatures(lifted.example);
        leaveOutLimbs(lifted.features, figure.missing[size_t(map[at(StickJoint::LeftWrist)])],
                      figure.missing[size_t(map[at(StickJoint::RightWrist)])],
                      figure.missing[size_t(map[at(StickJoint::LeftAnkle)])],
                      figure.missing[size_t(map[at(StickJoint::RightAnkle)])]);
        lifted.residual = fit.residual;
        lifted.yaw = view.yaw;
        lifted.pitch = view.pitch;
        out.push_back(lifted);
        if (int(out.size()) >= maxHypotheses)
            break;
    }
    return out;
}

std::vector<FeatureVector> PoseLifter::flatFeatures(const RecognizedFigure &figure)
{
    std::vector<FeatureVector> out;
    const Vector2d pelvis = figure.joints[at(StickJoint::Pelvis)];
    const double height = std::max(figure.figureHeight, 1e-6);
    for (const std::array<int, kStickJointCount> &map : sideReadings(figure)) {
        StickPose pose;
        for (int j = 0; j < kStickJointCount; ++j) {
            const Vector2d p = (figure.joints[map[j]] - pelvis) / height;
            // Facing the viewer: the figure's left is the viewer's right.
            pose[j] = Vector3d(p.x(), -p.y(), 0);
        }
        placeHead(pose, kRigHeadLength);
        out.push_back(poseFeatures(pose));
    }
    return out;
}

} // namespace ms

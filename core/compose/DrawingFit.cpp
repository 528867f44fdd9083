#include "compose/DrawingFit.h"

#include "sketch/DrawingView.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

struct Fitted
{
    double residual = 0; // weighted squared distances left after the best scale and offset
    DrawingFit::Key key;
};

// The best scale and offset of the drawing onto the picture, in closed form (Procrustes
// without the rotation: the view gives it).
Fitted fitted(const std::array<Vector2d, kStickJointCount> &picture, const DrawnPose &drawing)
{
    Fitted out;
    out.key.drawing = drawing;
    double weight = 0;
    Vector2d pc = Vector2d::Zero(), dc = Vector2d::Zero();
    for (size_t k = 0; k < size_t(kStickJointCount); ++k) {
        weight += drawing.weights[k];
        pc += drawing.weights[k] * picture[k];
        dc += drawing.weights[k] * drawing.joints[k];
    }
    if (weight <= 0)
        return out;
    pc /= weight;
    dc /= weight;
    double pp = 0, dp = 0, dd = 0;
    for (size_t k = 0; k < size_t(kStickJointCount); ++k) {
        const double w = drawing.weights[k];
        const Vector2d p = picture[k] - pc, d = drawing.joints[k] - dc;
        pp += w * p.squaredNorm();
        dp += w * d.dot(p);
        dd += w * d.squaredNorm();
    }
    // A picture seen edge-on or turned the other way round has no positive scale.
    const double scale = pp > 1e-12 && dp > 0 ? dp / pp : 0;
    out.residual = dd - scale * dp;
    out.key.scale = scale;
    double sum = 0;
    int counted = 0;
    for (size_t k = 0; k < size_t(kStickJointCount); ++k)
        if (drawing.weights[k] > 0) {
            sum += (scale * (picture[k] - pc) - (drawing.joints[k] - dc)).norm();
            ++counted;
        }
    out.key.error = sum / std::max(1, counted);
    return out;
}

std::vector<DrawnPose> readings(const DrawnPose &drawing)
{
    std::vector<DrawnPose> out;
    for (int arms = 0; arms < (drawing.armSidesKnown ? 1 : 2); ++arms)
        for (int legs = 0; legs < (drawing.legSidesKnown ? 1 : 2); ++legs)
            out.push_back(drawing.withSidesSwapped(arms, legs));
    return out;
}

struct Scene
{
    std::vector<StickPose> poses; // as drawn, pelvis at the origin
    std::vector<std::vector<DrawnPose>> readings;

    // The view's fit, its summed residual in `total`.
    DrawingFit fit(double yaw, double pitch, double *total) const
    {
        const DrawingView view = DrawingView::at(yaw, pitch);
        DrawingFit out;
        out.yaw = yaw;
        out.pitch = pitch;
        out.right = view.right;
        out.up = view.up;
        out.toward = view.toward;
        double sum = 0;
        for (size_t i = 0; i < poses.size(); ++i) {
            std::array<Vector2d, kStickJointCount> picture;
            for (size_t k = 0; k < size_t(kStickJointCount); ++k)
                picture[k] = out.project(poses[i][k]);
            Fitted best;
            best.residual = -1;
            for (const DrawnPose &reading : readings[i]) {
                Fitted f = fitted(picture, reading);
                // A reading the view shows turned round (no positive scale) fits worst.
                if (f.key.scale <= 0 && reading.drawn())
                    f.residual = 1e9;
                if (best.residual < 0 || f.residual < best.residual)
                    best = f;
            }
            sum += std::max(0.0, best.residual);
            out.keys.push_back(best.key);
        }
        if (total)
            *total = sum;
        return out;
    }
};

DrawingFit bestOf(const Scene &scene)
{
    // Around the whole figure, then closer in about the best: the view is what places every
    // drawn joint, so it is worth a fine look (the poses are few).
    double best = 1e300, bestYaw = 0, bestPitch = 0;
    constexpr int kYaws = 48;
    for (const double pitch : {-0.35, -0.17, 0.0, 0.17, 0.35, 0.52, 0.7})
        for (int k = 0; k < kYaws; ++k) {
            double total = 0;
            const double yaw = k * 2 * std::numbers::pi / kYaws;
            scene.fit(yaw, pitch, &total);
            if (total < best) {
                best = total;
                bestYaw = yaw;
                bestPitch = pitch;
            }
        }
    for (double step = std::numbers::pi / kYaws; step > 0.002; step /= 2) {
        bool moved = true;
        while (moved) {
            moved = false;
            for (const auto &[dy, dp] : {std::pair(1, 0), {-1, 0}, {0, 1}, {0, -1}}) {
                const double yaw = bestYaw + dy * step;
                const double pitch = std::clamp(bestPitch + dp * step, -1.3, 1.3);
                double total = 0;
                scene.fit(yaw, pitch, &total);
                if (total < best - 1e-12) {
                    best = total;
                    bestYaw = yaw;
                    bestPitch = pitch;
                    moved = true;
                }
            }
        }
    }
    return scene.fit(bestYaw, bestPitch, nullptr);
}

Scene sceneOf(const std::vector<StickPose> &poses, const std::vector<DrawnPose> &drawings)
{
    Scene scene;
    const size_t n = std::min(poses.size(), drawings.size());
    for (size_t i = 0; i < n; ++i) {
        StickPose drawn = asDrawn(poses[i], bodyHeight(poses[i]));
        const Vector3d pelvis = drawn[size_t(toIndex(StickJoint::Pelvis))];
        for (Vector3d &p : drawn)
            p -= pelvis;
        scene.poses.push_back(drawn);
        scene.readings.push_back(readings(drawings[i]));
    }
    return scene;
}

} // namespace

DrawingFit DrawingFit::best(const std::vector<StickPose> &poses,
                            const std::vector<DrawnPose> &drawings)
{
    return bestOf(sceneOf(poses, drawings));
}

std::vector<DrawingFit> DrawingFit::each(const std::vector<StickPose> &poses,
                                         const std::vector<DrawnPose> &drawings)
{
    std::vector<DrawingFit> out;
    for (size_t i = 0; i < std::min(poses.size(), drawings.size()); ++i)
        out.push_back(best({poses[i]}, {drawings[i]}));
    return out;
}

} // namespace ms

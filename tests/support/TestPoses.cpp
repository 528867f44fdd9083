#include "TestPoses.h"

#include "analysis/BodyFrame.h"
#include "sketch/SketchQuery.h"
#include "sketch/SketchSynthesizer.h"

namespace ms::test {

namespace {

using S = StickJoint;
using Vec3 = Eigen::Vector3d;

// Poses built bone by bone with the mean bone lengths of the Bandai
// Namco keyframe poses (body heights; they add up to a body height of 1), so that limbs drawn
// straight have their elbows and knees where the recogniser's proportions put them.
// Directions are in the body frame: x the figure's left, y up, z forward.

struct Limbs
{
    Vec3 trunk{0, 1, 0};
    Vec3 upperArm[2]{{0.15, -1, 0}, {-0.15, -1, 0}}; // left, right
    Vec3 forearm[2]{{0.05, -1, 0.15}, {-0.05, -1, 0.15}};
    Vec3 thigh[2]{{0.04, -1, 0.02}, {-0.04, -1, 0.02}};
    Vec3 shin[2]{{0, -1, -0.04}, {0, -1, -0.04}};
};

StickPose build(const Limbs &l)
{
    StickPose p;
    auto set = [&](S joint, const Vec3 &v) { p[toIndex(joint)] = v; };
    const Vec3 neck = 0.32 * l.trunk.normalized();
    set(S::Pelvis, Vec3::Zero());
    set(S::Neck, neck);
    set(S::Head, neck + 0.05 * l.trunk.normalized());
    const S shoulders[2] = {S::LeftShoulder, S::RightShoulder},
            elbows[2] = {S::LeftElbow, S::RightElbow}, wrists[2] = {S::LeftWrist, S::RightWrist},
            hips[2] = {S::LeftHip, S::RightHip}, knees[2] = {S::LeftKnee, S::RightKnee},
            ankles[2] = {S::LeftAnkle, S::RightAnkle};
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1 : -1;
        const Vec3 shoulder = neck + Vec3(0.08 * x, -0.03, 0);
        const Vec3 elbow = shoulder + 0.19 * l.upperArm[side].normalized();
        const Vec3 hip(0.05 * x, -0.02, 0);
        const Vec3 knee = hip + 0.31 * l.thigh[side].normalized();
        set(shoulders[side], shoulder);
        set(elbows[side], elbow);
        set(wrists[side], elbow + 0.175 * l.forearm[side].normalized());
        set(hips[side], hip);
        set(knees[side], knee);
        set(ankles[side], knee + 0.32 * l.shin[side].normalized());
    }
    // Exactly body height 1, as the database keeps its poses.
    const double height = bodyHeight(p);
    for (Vec3 &v : p)
        v /= height;
    return p;
}

} // namespace

std::vector<NamedPose> madePoses()
{
    std::vector<NamedPose> out;
    out.push_back({"standing", build({})});
    Limbs l;
    l.trunk = {0, 1, 0.05};
    l.upperArm[0] = {0.1, -1, -0.35};
    l.forearm[0] = {0.05, -1, -0.1};
    l.upperArm[1] = {-0.1, -1, 0.35};
    l.forearm[1] = {-0.05, -0.6, 1};
    l.thigh[0] = {0.03, -1, 0.45};
    l.shin[0] = {0, -1, 0.15};
    l.thigh[1] = {-0.03, -1, -0.35};
    l.shin[1] = {0, -1, -0.7};
    out.push_back({"walking", build(l)});
    l = {};
    l.upperArm[0] = l.forearm[0] = {1, 0, 0};
    l.upperArm[1] = l.forearm[1] = {-1, 0, 0};
    out.push_back({"t-pose", build(l)});
    l = {};
    l.trunk = {0, 1, 0.1};
    l.upperArm[1] = l.forearm[1] = {-0.1, 0.05, 1};
    l.upperArm[0] = {0.3, -1, 0.6};
    l.forearm[0] = {-0.2, 1, 0.5};
    l.thigh[0] = {0.15, -1, 0.3};
    l.shin[0] = {0, -1, 0};
    l.thigh[1] = {-0.1, -1, -0.3};
    l.shin[1] = {0, -1, -0.3};
    out.push_back({"punch", build(l)});
    l = {};
    l.trunk = {0, 1, -0.3};
    l.thigh[1] = {0, 0.2, 1};
    l.shin[1] = {0, 0.3, 1};
    l.upperArm[0] = {0.8, -0.6, 0};
    l.forearm[0] = {0.6, -0.2, 0.5};
    l.upperArm[1] = {-0.8, -0.6, -0.1};
    l.forearm[1] = {-0.5, -0.8, 0.3};
    out.push_back({"kick", build(l)});
    l = {};
    l.trunk = {0, 1, 0.5};
    l.thigh[0] = {0.25, -0.15, 1};
    l.thigh[1] = {-0.25, -0.15, 1};
    l.shin[0] = {0.05, -1, -0.25};
    l.shin[1] = {-0.05, -1, -0.25};
    l.upperArm[0] = {0.1, 0, 1};
    l.upperArm[1] = {-0.1, 0, 1};
    l.forearm[0] = l.forearm[1] = {0, 0, 1};
    out.push_back({"squat", build(l)});
    l = {};
    l.upperArm[0] = {0.25, 1, 0};
    l.upperArm[1] = {-0.25, 1, 0};
    l.forearm[0] = {0.1, 1, 0.05};
    l.forearm[1] = {-0.1, 1, 0.05};
    out.push_back({"arms up", build(l)});
    l = {};
    l.trunk = {0, 0.5, 0.85};
    l.upperArm[0] = {0.1, -1, 0.1};
    l.upperArm[1] = {-0.1, -1, 0.1};
    l.forearm[0] = {0.05, -1, 0.2};
    l.forearm[1] = {-0.05, -1, 0.2};
    l.shin[0] = l.shin[1] = {0, -1, -0.05};
    out.push_back({"bow", build(l)});
    l = {};
    l.thigh[0] = {0.05, -0.1, 1};
    l.shin[0] = {0, -1, 0.1};
    l.upperArm[0] = {0.2, -1, 0};
    l.upperArm[1] = {-0.2, -1, 0};
    l.forearm[0] = {0.1, 0.2, 1};
    l.forearm[1] = {-0.1, 0.2, 1};
    out.push_back({"knee raise", build(l)});
    l = {};
    l.upperArm[0] = {0.8, 0.6, 0};
    l.upperArm[1] = {-0.8, 0.6, 0};
    l.forearm[0] = {0.5, 1, 0};
    l.forearm[1] = {-0.5, 1, 0};
    l.thigh[0] = l.shin[0] = {0.35, -1, 0};
    l.thigh[1] = l.shin[1] = {-0.35, -1, 0};
    out.push_back({"jumping jack", build(l)});
    l = {};
    l.upperArm[0] = {0.7, -0.7, -0.15};
    l.upperArm[1] = {-0.7, -0.7, -0.15};
    l.forearm[0] = {-0.8, -0.5, 0.2};
    l.forearm[1] = {0.8, -0.5, 0.2};
    out.push_back({"hands on hips", build(l)});
    l = {};
    l.trunk = {0, 0.35, 1};
    l.upperArm[0] = {0.05, -1, 0.2};
    l.upperArm[1] = {-0.05, -1, 0.2};
    l.forearm[0] = l.forearm[1] = {0, -1, 0.1};
    l.thigh[0] = {0.1, -1, 0.5};
    l.thigh[1] = {-0.1, -1, 0.5};
    l.shin[0] = l.shin[1] = {0, -1, -0.3};
    out.push_back({"pick up", build(l)});
    l = {};
    l.trunk = {0, 1, 0.25};
    l.thigh[0] = {0.02, -0.3, 1};
    l.shin[0] = {0, -1, -0.1};
    l.thigh[1] = {-0.02, -1, -0.4};
    l.shin[1] = {0, -0.3, -1};
    l.upperArm[0] = {0.1, -1, -0.6};
    l.forearm[0] = {0, -0.3, 1};
    l.upperArm[1] = {-0.1, -1, 0.5};
    l.forearm[1] = {0, 0.6, 1};
    out.push_back({"running", build(l)});
    l = {};
    l.upperArm[1] = {-0.9, 0.3, 0};
    l.forearm[1] = {-0.1, 1, 0};
    out.push_back({"wave", build(l)});
    l = {};
    l.thigh[0] = {0.15, 0, 1};
    l.thigh[1] = {-0.15, 0, 1};
    l.shin[0] = l.shin[1] = {0, -1, 0};
    l.upperArm[0] = {0.1, -1, 0.3};
    l.upperArm[1] = {-0.1, -1, 0.3};
    l.forearm[0] = {0, -0.2, 1};
    l.forearm[1] = {0, -0.2, 1};
    out.push_back({"sitting", build(l)});
    l = {};
    l.thigh[0] = {0.1, -0.5, 1};
    l.shin[0] = {0, -1, 0};
    l.thigh[1] = {-0.05, -1, -0.6};
    l.shin[1] = {0, -0.3, -1};
    l.upperArm[0] = {0.3, -1, 0.2};
    l.upperArm[1] = {-0.3, -1, 0.2};
    out.push_back({"lunge", build(l)});
    return out;
}

DrawnPose drawnExactly(const StickPose &world, double yaw, double pitch, bool sidesKnown)
{
    SketchCamera camera;
    camera.yaw = yaw;
    camera.pitch = pitch;
    RecognizedFigure figure;
    figure.joints = SketchSynthesizer::project(toBodyFrame(world, bodyHeight(world)), camera);
    figure.armSidesKnown = figure.legSidesKnown = sidesKnown;
    KeyframeReading reading;
    reading.figure = figure;
    return reading.drawnPose();
}

} // namespace ms::test

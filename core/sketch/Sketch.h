#pragma once

#include "analysis/JointPaths.h"
#include "humanoid/StickFigure.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace ms {

// What a pen stroke is for. A user who wants to tell left from right draws the figure's left
// limbs with the left-limb pen; everything else is Body (DESIGN.md: left and right cannot be
// told apart in a plain drawing).
enum class Pen { Body, Left };

struct StrokePoint
{
    Eigen::Vector2d position{0, 0}; // canvas pixels, y down
    double time = -1;               // milliseconds since the stroke began; < 0 when unknown
    double pressure = -1;           // 0..1; < 0 when the device gave none
};

struct Stroke
{
    std::vector<StrokePoint> points;
    Pen pen = Pen::Body;
};

// People draw the head as a circle sitting on the neck. Its centre is the sketch's Head: this
// many body heights from the neck, along the rig's neck-to-head direction (a rig's head joint
// sits at the base of the skull, about 0.05 from the neck in the Bandai and CMU rigs).
inline constexpr double kDrawnHeadDistance = 0.09;

// The 2D joints of a stick figure on the canvas (pixels, y down), in StickJoint order. A
// sketch has no shoulder or hip width: the shoulders are the Neck and the hips the Pelvis.
using SketchJoints = std::array<Eigen::Vector2d, kStickJointCount>;

// The joints a drawing has (the shoulders and hips coincide with the Neck and the Pelvis).
inline constexpr StickJoint kSketchJoints[] = {
    StickJoint::Head,       StickJoint::Neck,      StickJoint::Pelvis,     StickJoint::LeftElbow,
    StickJoint::RightElbow, StickJoint::LeftWrist, StickJoint::RightWrist, StickJoint::LeftKnee,
    StickJoint::RightKnee,  StickJoint::LeftAnkle, StickJoint::RightAnkle};
inline constexpr int kSketchJointCount = 11;

// The bones of a drawn figure, parents first.
inline constexpr std::pair<StickJoint, StickJoint> kSketchBones[] = {
    {StickJoint::Pelvis, StickJoint::Neck},      {StickJoint::Neck, StickJoint::Head},
    {StickJoint::Neck, StickJoint::LeftElbow},   {StickJoint::LeftElbow, StickJoint::LeftWrist},
    {StickJoint::Neck, StickJoint::RightElbow},  {StickJoint::RightElbow, StickJoint::RightWrist},
    {StickJoint::Pelvis, StickJoint::LeftKnee},  {StickJoint::LeftKnee, StickJoint::LeftAnkle},
    {StickJoint::Pelvis, StickJoint::RightKnee}, {StickJoint::RightKnee, StickJoint::RightAnkle},
};

// A drawn figure's size in pixels, measured as bodyHeight() measures a pose: legs (their
// mean), trunk and neck.
double sketchFigureHeight(const SketchJoints &joints);

// The joint a left/right reading puts in joint's place: the other side's elbows and wrists
// when the arms are swapped, knees and ankles when the legs are.
StickJoint readingOf(StickJoint joint, bool swapArms, bool swapLegs);

// Limbs a keyframe leaves to the search ("any"): drawn or not, they are not matched, as the
// limbs a partial figure does not draw are not. Left and right are those the canvas shows.
struct AnyLimbs
{
    bool leftArm = false, rightArm = false, legs = false;
    bool any() const { return leftArm || rightArm || legs; }
    bool operator==(const AnyLimbs &) const = default;
};

// A motion trail (issue 25): how one joint moves around the keyframe's moment, drawn in the
// keyframe's view as the line the joint travels along, in the direction it goes. Where the
// drawn joint sits along it tells what is past and what is to come: a trail drawn on from the
// hand is where the hand goes next. Joints: kTrailJoints.
struct Trail
{
    StickJoint joint = StickJoint::RightWrist;
    std::vector<Eigen::Vector2d> points; // canvas pixels, y down, in the order travelled
    bool operator==(const Trail &) const = default;
};

struct SketchKeyframe
{
    double time = 0; // seconds on the sketch timeline
    std::vector<Stroke> strokes;
    // Joints the user placed by hand (dragged after recognition). When present they are what
    // the search uses, and the strokes are only the picture.
    std::optional<SketchJoints> joints;
    AnyLimbs anyLimbs;
    std::vector<Trail> trails; // at most one per joint
};

// Where the motion goes over the floor (issue 25): the route drawn on a floor plan, in metres,
// x and z of the output's own floor (y up), and keyframes pinned to points along it.
struct FloorPath
{
    struct Pin
    {
        int keyframe = 0;
        double at = 0; // 0..1 of the route's length
        bool operator==(const Pin &) const = default;
    };
    std::vector<Eigen::Vector2d> points;
    std::vector<Pin> pins;
    bool empty() const { return points.empty(); }
    bool operator==(const FloorPath &) const = default;
};

// A storyboard of keyframe drawings (DESIGN.md, "Sketch file").
struct Sketch
{
    double canvasWidth = 400;
    double canvasHeight = 400;
    std::vector<SketchKeyframe> keyframes;
    FloorPath path;
    // Keyframe indices searched as separate queries; empty means one segment of everything.
    std::vector<std::vector<int>> segments;

    // segments, or the single segment of all keyframes when none are given.
    std::vector<std::vector<int>> effectiveSegments() const;
    int pointCount() const;
};

} // namespace ms

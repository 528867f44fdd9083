#pragma once

#include "sketch/Sketch.h"

#include <QtGlobal>

#include <random>

namespace ms {

// Where the drawer stands. yaw 0 looks at the figure's front, yaw pi/2 at its left side
// (the camera sits on the body's +x), pi at its back; pitch > 0 looks down from above.
// Projection is orthographic: the figure is drawn figureHeight pixels tall (its body height)
// with the pelvis at `centre`.
struct SketchCamera
{
    double yaw = 0;   // radians
    double pitch = 0; // radians
    double figureHeight = 300;
    Eigen::Vector2d center{200, 220};
};

enum class HeadStyle { Circle, OpenLoop, Scribble, None };

// How messy the hand is. Lengths are fractions of the figure height; chances are 0..1.
struct DrawingStyle
{
    double jitter = 0.006;     // high-frequency noise of each point
    double wobble = 0.012;     // slow sideways drift along a line
    double gap = 0.03;         // at most this far short of a joint
    double overshoot = 0.03;   // at most this far past a joint
    double splitChance = 0.3;  // a limb drawn as two strokes, broken at the elbow or knee
    double mergeChance = 0.35; // both legs as one inverted V, both arms as one line, ...
    // Relative likelihoods of the head styles, in HeadStyle order.
    std::array<double, 4> headStyles{0.55, 0.2, 0.15, 0.1};
    double pointSpacing = 4; // pixels between recorded points

    // Habits the defaults never show (all off there, so the default hand draws what it always
    // drew); secondHand() is a family of them.
    double proportionSpread = 0; // arms, legs, trunk and neck each drawn 1 +- this long
    double perspective = 0;      // the eye's distance in figure heights; 0: orthographic
    double smallest = 1;         // the figure drawn smallest..1 times the camera's height
    double offCentre = 0;        // and up to this (of the height) off the camera's centre
    double boneStrokeChance = 0; // every bone a stroke of its own
    double retraceChance = 0;    // a stroke drawn twice over, a little apart (a sketchy line)
    double ovalHeadChance = 0;   // a round head drawn as a tall oval
    double boxHeadChance = 0;    // ... or as a box
    double curvedLimbChance = 0; // a limb drawn as one curve, its middle joint rounded off

    // A second family of drawing habits, independent of the defaults in how strokes are split
    // and joined, head shapes, proportions, line quality, perspective and placement; kept out
    // of all tuning of the recogniser, lifter and view agreement (issue 23).
    static DrawingStyle secondHand();
};

// The limbs a drawing leaves out: a partial figure (an upper body, a figure with one arm).
struct LimbsLeftOut
{
    bool leftArm = false, rightArm = false, leftLeg = false, rightLeg = false;
    bool any() const { return leftArm || rightArm || leftLeg || rightLeg; }
};

// One drawn keyframe and the truth it was drawn from.
struct SynthesisedKeyframe
{
    std::vector<Stroke> strokes;
    SketchJoints joints;     // projected stick joints (shoulders at the Neck, hips at the Pelvis)
    double figureHeight = 0; // pixels, as drawn (the camera's, unless the style draws it smaller)
    HeadStyle head = HeadStyle::Circle;
    // How the hand drew it, for reports per drawing style.
    bool armsAsOneLine = false;   // both arms one stroke through the shoulders
    bool legsAsOneStroke = false; // both legs one inverted V
    bool trunkWithLeg = false;    // the trunk drawn on into a leg in one stroke
    bool neckLine = false;        // a line from the shoulders up to the head is drawn
    bool neckWithTrunk = false;   // ... as part of the trunk's stroke
    int limbsInTwoStrokes = 0;    // limbs broken at the elbow or knee
};

// Draws a 3D pose as a person would: random stroke order and direction, limbs split or
// merged into one stroke, wobble, jitter, gaps and overshoot at the joints, several head
// styles. Used by tests and the retrieval benchmark; the same seed draws the same strokes.
class SketchSynthesizer
{
public:
    explicit SketchSynthesizer(quint32 seed, DrawingStyle style = {});

    // bodyPose: body frame (x left, y up, z forward, pelvis at the origin, body height 1),
    // as MotionDatabase keeps keyframe poses.
    // leftOut: limbs not drawn (their joints are still given, where they would be).
    SynthesisedKeyframe draw(const StickPose &bodyPose, const SketchCamera &camera,
                             LimbsLeftOut leftOut = {});

    // A motion trail of joint as this hand draws it (issue 25): path, the points the joint
    // passes through in order, in the frame of the pose draw() drew as `figure` (pelvis at the
    // origin), projected as that figure was placed on the canvas.
    Trail drawTrail(StickJoint joint, const std::vector<Eigen::Vector3d> &path,
                    const SketchCamera &camera, const SynthesisedKeyframe &figure);

    // A line through `vertices` and a closed loop, by the same hand, for drawings that are no
    // figure (a house, a letter, a scribble); size: the drawing's height in pixels, to which
    // the hand's imperfections are in proportion.
    Stroke drawLine(const std::vector<Eigen::Vector2d> &vertices, double size);
    Stroke drawLoop(const Eigen::Vector2d &centre, double radius, double size);

    // The canvas position of every stick joint, shoulders at the Neck and hips at the Pelvis,
    // the Head where a drawn head's centre goes (kDrawnHeadDistance from the neck).
    static SketchJoints project(const StickPose &bodyPose, const SketchCamera &camera);

    // A number in [lo, hi) from the random source. Not std::uniform_real_distribution: its
    // output differs between standard libraries, and the benchmarks' drawings should be the
    // same on every platform.
    static double uniform(std::mt19937 &random, double lo = 0, double hi = 1);

private:
    DrawingStyle m_style;
    std::mt19937 m_random;
};

} // namespace ms

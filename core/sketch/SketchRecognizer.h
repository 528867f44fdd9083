#pragma once

#include "Result.h"
#include "sketch/Sketch.h"

#include <QStringList>

#include <vector>

namespace ms {

// A stick figure read from a drawing.
struct RecognizedFigure
{
    SketchJoints joints{};     // canvas pixels; shoulders at the Neck, hips at the Pelvis
    double confidence = 0;     // 0..1: how well the strokes fit a stick figure
    double unexplainedInk = 0; // the share of the body's ink that no part of the figure draws
    // Whether "Left" joints are really the figure's left (from the left-limb pen); otherwise
    // the left/right labels of each limb pair are arbitrary and the lifter tries both.
    bool armSidesKnown = false;
    bool legSidesKnown = false;
    // The image direction the face points, from a nose tick on the head: -1 left, +1 right,
    // 0 not drawn.
    int facing = 0;
    bool headDrawn = false;
    double figureHeight = 0; // pixels: legs + trunk + neck, as bodyHeight() measures
    QStringList guesses;     // what was placed by proportion rather than read ("left elbow")
    std::array<bool, kStickJointCount> guessed{}; // the joints those guesses placed
    // A partial figure (drawn without its legs, an arm or both arms): the joints of the limbs
    // not drawn, placed as the body hangs them (and guessed) so that it can be shown, and left
    // out of the search. One arm not drawn, without the left-limb pen, is the right one: the
    // drawn arm is labelled left, and the lifter tries it on either side.
    std::array<bool, kStickJointCount> missing{};

    bool partial() const;
    // The limbs the user left to the search ("any"), drawn or not, made missing.
    void leaveOut(const AnyLimbs &limbs);
    // The limbs not drawn, as recognize --json names them: "legs", "arms", "arm" (one, its
    // side not known), "left_arm", "right_arm".
    QStringList missingLimbs() const;
    // What the canvas says of a partial figure ("upper body only"); empty for a whole one.
    QString partialDescription() const;
};

// Strokes -> labelled 2D stick joints, whatever the stroke order and direction, however the
// limbs are split over strokes or merged into one, with gaps, overshoots and wobble, with a
// head drawn as a circle, an open loop, a scribble or not at all (DESIGN.md, "Sketch
// understanding"). Fails with the reason ("no second leg found") when the strokes are not a
// stick figure.
class SketchRecognizer
{
public:
    static Result<RecognizedFigure> recognize(const std::vector<Stroke> &strokes);
};

} // namespace ms

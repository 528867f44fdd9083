#pragma once

#include "compose/MotionSequence.h"
#include "motion/Motion.h"

#include <vector>

namespace ms {

// The largest distance any joint of the body (the body root and below, see PlacementReader)
// travels from one frame to the next in the clip: the yardstick a transition's jump is held
// against ("no worse than the clip's own fastest move").
double largestStep(const Motion &motion);
// The same for each step, frame f to f + 1: how fast the body moves through the clip.
std::vector<double> largestSteps(const Motion &motion);

// How a stretch of a composed motion holds together, in the motion's length units.
struct TransitionQuality
{
    int first = 0; // frames first..last, so steps first -> first + 1 ... last - 1 -> last
    int last = 0;
    double largestJump = 0; // the largest step of any joint of the body
    int jumpFrame = 0;      // the frame that step lands on
    // Horizontal travel of the feet while planted: an ankle near the clip's lowest ankle height
    // and moving slowly. Total over the stretch, and per step.
    double footSliding = 0;
    double footSlidingPerFrame = 0;
    int contactSteps = 0; // steps (per foot) in which a foot was planted
};

// Measures frames first..last (clamped to the motion). Contact thresholds are in body heights
// and per second, so they mean the same on every rig and frame rate.
TransitionQuality measureTransition(const Motion &motion, int first, int last);

// Each transition of a composed motion, from the last frame before it to the first after it
// (for a hard cut: the one step across the cut).
std::vector<TransitionQuality> transitionQuality(const ComposedMotion &composed);

// The shortest blend from a into b, of `shortest` to `longest` frames, in which no joint moves
// further in a frame than in either clip's own fastest frame: how long a junction of two given
// poses has to be to look continuous. -1 when none is, or the clips cannot be blended. (A longer
// blend than a continuous one need not be continuous too, so a lower bound is searched from,
// not applied afterwards.)
int shortestContinuousBlend(const Motion &a, const Motion &b, int longest, int shortest = 1);

} // namespace ms

#pragma once

#include <cstddef>

namespace ms {

// What reading a drawing as a stick figure weighs, in one place, so that tuning one of them is
// seen against the others. A reading's cost is the sum of the costs below (FigureFit); its
// confidence is exp(-cost). Lengths are in trunk lengths (neck to pelvis) where they are a
// limb's, in fractions of the figure's size (the drawing's larger side) otherwise. A change to
// any of them shows in test_recogniser's hand-drawn sketches and in bench_sketch's table.
struct RecognitionWeights
{
    // Proportions of the drawn stick figure, measured on the Bandai Namco keyframe poses with
    // the shoulders at the neck and the hips at the pelvis: neck-elbow 0.25, elbow-wrist 0.175,
    // pelvis-knee 0.33, knee-ankle 0.32, pelvis-neck 0.32 body heights.
    double elbowAlongArm = 0.59;
    double kneeAlongLeg = 0.51;

    // A reading that leaves ink unexplained is likely a wrong one: per fraction of the ink.
    double unexplainedInk = 3.0;
    // A trunk is drawn straight: a bent "trunk" is an arm that ends at the hip, and the trunk
    // is then the straight line beside it. Per part of the trunk's ink longer than its line.
    double bentTrunk = 2.0;
    // A limb far longer or shorter than the trunk is likely another line: outside its range
    // (in trunk lengths) its length costs this, per squared log ratio.
    double limbLength = 2.0;
    double shortestLeg = 0.45, longestLeg = 2.8;
    double shortestArm = 0.3, longestArm = 2.4;
    double shortestNeck = 0.0001, longestNeck = 0.6; // a neck line is short
    // What a reading with an arm not drawn costs against one with both: a partial figure (an
    // arm drawn over the trunk or behind the other still leaves a branch of its own at the
    // neck, and is read as drawn).
    double armNotDrawn = 0.2;
    double armNotDrawnWithoutAHead = 1.5;
    // A headless figure whose hand ends where a foot does (a closed shape: a house's corner).
    double handOnAFootWithoutAHead = 0.6;
    // A figure drawn without its legs (an upper body, with a head and both arms): dearer than
    // any whole reading that explains the ink as well, cheap enough to be taken over reading
    // the arms as legs.
    double legsNotDrawn = 0.1;
    // ... whose trunk goes on from the head through the neck: per 1 - the cosine of the angle
    // between them.
    double upperBodyAskew = 3.0;
    double upperBodyMostAskew = 0.44; // radians (25 degrees): beyond it, no upper body
    // ... whose trunk is at most this many head radii long (5 in the body's proportions), and
    // whose longer arm is at least this part of the trunk (1.3 in the body's proportions).
    double upperBodyLongestTrunk = 9;
    double upperBodyShortestArm = 0.65;
    // Legs hang below the body in most poses: per trunk length the neck is below the pelvis.
    double legsAboveBody = 0.6;
    // Legs are about twice the trunk (0.65 against 0.32); what a reading whose legs are not
    // costs, per squared log ratio. A light pull, to settle readings otherwise alike: a neck
    // taken where an arm drawn down the trunk crosses it makes the trunk short.
    double legsToTrunk = 2.0;
    double proportion = 0.1;
    // Arms do not outgrow the legs in most poses: per log ratio of the mean arm to a leg,
    // above 1.
    double armsOutgrowLegs = 0.5;
    // A neck line leaves the trunk upwards: times 1 + the cosine of its angle to the way down
    // the trunk (nothing straight up, twice this straight down).
    double neckDownwards = 0.3;
    // A drawn head sits on the neck: per figure size the neck's top is farther from the head's
    // outline than half the gap a drawer leaves at a joint.
    double headApart = 4.0;
    // ... and beyond it, on the trunk's line: per cosine of the angle between the way to the
    // head and the way down the trunk, above -0.5 (60 degrees off the line).
    double headOverTheTrunk = 1.0;
    // ... and the neck's top is no nearer its centre than half its radius: per radius nearer.
    double neckInsideTheHead = 2.0;

    // The cost above which the best reading is refused (confidence below about 0.1), and above
    // which it is poor enough to look for another.
    double worstReading = 2.3;
    double poorReading = 1.0;
    // What the chosen reading may cost at most, and the share of the ink it may leave
    // unexplained, to be taken for a figure: a house, two figures, letters or random lines
    // read as one figure cost more or leave more (bench_sketch's refusal table, default hand:
    // whole figures cost at most 0.46 and leave at most 0.14 of their ink; two figures leave
    // 0.48-0.57, random lines a median 0.39, a house costs a median 1.3).
    double refusedReading = 1.05;
    double mostUnexplained = 0.3;
    double mostUnexplainedByAPart = 0.1; // a partial figure's (limbs not drawn)
    // The most a reading without a drawn head may cost. A head is most of what tells a stick
    // figure from other lines; without one, lines that join as a body's would (a house: the
    // door for legs, the roof for arms) read well enough unless the body must fit closely.
    // Midway between the costliest headless figure read right (0.18: test_recognizer's
    // made-up and Bandai poses, 145 drawn without a head) and the cheapest house, random
    // lines or scribble of the refusal table taken for one (0.64), both in the default hand;
    // the headless readings it refuses there besides were all misread.
    double refusedHeadless = 0.4;

    // A hanging arm along the trunk, in trunk lengths from the neck (elbow 0.25, wrist 0.42 body
    // heights below the shoulder, trunk 0.32).
    double hangingElbow = 0.78;
    double hangingWrist = 1.3;
    // Where a head that was not drawn is assumed: its centre this many trunk lengths above the
    // neck.
    double headAboveNeck = 0.3;
    // A limb drawn nearly straight: how far a hand's wobble takes the ink off its line (of the
    // figure size), and how far along the limb the joint strays from its proportion.
    double fitWobble = 0.006;
    double fitSpread = 0.1;
    // A hook at a limb's end: at least this long (of the figure size), at most this part of the
    // limb, turning more than this (radians), and its ink this straight (off its line, of its
    // length).
    double hookShortest = 0.015;
    double hookLongest = 0.25;
    double hookTurn = 1.0;
    double hookStraightness = 0.3;

    // How many of the most head-like strokes are each tried as the head.
    size_t headCandidates = 2;
    // What taking a less head-like stroke for the head costs, per unit of likeness it lacks.
    double headLikenessCost = 0.5;

    // Reading the drawing again with joins of line ends left out: how much better a reading with
    // each join left out is taken to be, how many rounds at most, and the largest graph so read.
    double looseJoinBonus = 0.015;
    int maxLooseJoins = 8;
    size_t maxRereadEdges = 24;
};

} // namespace ms

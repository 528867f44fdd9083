#pragma once

#include "sketch/FigureFit.h"
#include "sketch/SketchRecognizer.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ms {

// The stick joints of a figure read off a stroke graph: neck and pelvis at the reading's
// nodes, hands and feet where the ink of their limbs stops, elbows and knees at the limbs'
// bends. What the drawing does not show is placed as the body's proportions put it (a straight
// limb's middle joint, a head not drawn: named in the figure's guesses; the limbs a partial
// figure leaves out, marked missing).
class JointPlacement
{
public:
    // The graph must outlive the placement.
    JointPlacement(const StrokeGraph &graph, double scale, const RecognitionWeights &weights = {});

    // Everything of the figure but its facing, which the head's nose tells; head is the drawn
    // one, if any.
    RecognizedFigure place(const FigureFit::Candidate &reading,
                           const std::optional<DrawnHead> &head) const;

    // The middle joint of a limb: its sharpest bend away from the ends, or, for a limb drawn
    // straight, the place the body's proportions put it (proportion along the limb), and then
    // guessed is set.
    Eigen::Vector2d middleJoint(const FigureFit::Branch &limb, double proportion,
                                bool &guessed) const;

private:
    // The joints of a pair of limbs, the figure's left one first, and what is said of each
    // when its middle joint is placed by proportion (untranslated).
    struct Pair
    {
        StickJoint middle[2], end[2];
        const char *guess[2];
    };
    static const Pair kArms, kLegs;

    void placeHead(RecognizedFigure &figure, const FigureFit::Candidate &reading,
                   const std::optional<DrawnHead> &head) const;
    void placeArms(RecognizedFigure &figure, const FigureFit::Candidate &reading) const;
    void hangMissingArm(RecognizedFigure &figure, const FigureFit::Candidate &reading,
                        StickJoint elbow, StickJoint wrist) const;
    void placeMissingLegs(RecognizedFigure &figure, const FigureFit::Candidate &reading) const;
    void placePair(RecognizedFigure &figure, const std::vector<FigureFit::Branch> &limbs,
                   const Pair &pair, double proportion, bool &sidesKnown) const;
    std::vector<Eigen::Vector2d> branchInk(const FigureFit::Branch &b, bool drawn = false) const;
    std::optional<Eigen::Vector2d> hookJoint(const std::vector<Eigen::Vector2d> &points) const;

    const StrokeGraph &m_graph;
    double m_scale;
    RecognitionWeights m_weights;
};

} // namespace ms

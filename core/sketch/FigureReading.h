#pragma once

#include "sketch/FigureFit.h"

#include <memory>
#include <optional>
#include <vector>

namespace ms {

// The lines of a drawing read as a figure, and the stroke graph it was read off. A hand that
// stops on a thigh or by the hip is joined to it as a gap at a joint would be, and the limbs
// then run into each other; so the drawing is read again with each join of a line end left out
// in turn, in rounds, while the reading gets better. A join the figure needed, left out, leaves
// its stroke unexplained and costs; one it did not need is better left loose
// (RecognitionWeights::looseJoinBonus), as a line that stops near another more often just
// stops there than meets it across a gap.
struct FigureReading
{
    std::unique_ptr<StrokeGraph> graph;
    std::optional<FigureFit::Candidate> figure; // read off graph

    // lines and pens as StrokeGraph takes them (the head and a nose already left out); reason:
    // why the first graph is no figure, when it is not.
    static FigureReading best(const std::vector<std::vector<Eigen::Vector2d>> &lines,
                              const std::vector<Pen> &pens, double scale,
                              const std::optional<DrawnHead> &head, QString &reason,
                              const RecognitionWeights &weights = {});
};

} // namespace ms

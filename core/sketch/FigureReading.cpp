#include "sketch/FigureReading.h"

#include <algorithm>
#include <limits>
#include <tuple>

namespace ms {

namespace {

// The drawing read with the joins loose left out; score is its cost less the bonus of each
// join left loose.
FigureReading readWithout(const std::vector<std::vector<Eigen::Vector2d>> &lines,
                          const std::vector<Pen> &pens, double scale,
                          const std::optional<DrawnHead> &head, const RecognitionWeights &weights,
                          const std::vector<int> &loose, double &score)
{
    FigureReading r;
    r.graph = std::make_unique<StrokeGraph>(lines, pens, scale, loose);
    QString why;
    r.figure = FigureFit(*r.graph, scale, head, weights).best(why);
    score = r.figure ? r.figure->cost - weights.looseJoinBonus * double(loose.size())
                     : std::numeric_limits<double>::infinity();
    return r;
}

} // namespace

FigureReading FigureReading::best(const std::vector<std::vector<Eigen::Vector2d>> &lines,
                                  const std::vector<Pen> &pens, double scale,
                                  const std::optional<DrawnHead> &head, QString &reason,
                                  const RecognitionWeights &weights)
{
    FigureReading best;
    best.graph = std::make_unique<StrokeGraph>(lines, pens, scale);
    best.figure = FigureFit(*best.graph, scale, head, weights).best(reason);
    const int joins = best.graph->endJoinCount();
    // Ink traced over and over makes a graph with many more edges than a stick figure's 16 or
    // so; reading it again for each join would take seconds and explain nothing more.
    if (best.graph->edges().size() > weights.maxRereadEdges)
        return best;
    double bestScore = best.figure ? best.figure->cost : std::numeric_limits<double>::infinity();
    // Each round reads the drawing with each remaining join left out, then leaves out the
    // ones that helped, best first, keeping each only while the reading still gets better:
    // a few rounds reach what one join at a time would take many for.
    std::vector<int> loose;
    for (int round = 0; round < weights.maxLooseJoins; ++round) {
        struct Helped
        {
            double score;
            int join;
            FigureReading reading;
        };
        std::vector<Helped> helped;
        for (int join = 0; join < joins; ++join) {
            if (std::find(loose.begin(), loose.end(), join) != loose.end())
                continue;
            std::vector<int> tried = loose;
            tried.push_back(join);
            double score = 0;
            FigureReading r = readWithout(lines, pens, scale, head, weights, tried, score);
            if (score < bestScore)
                helped.push_back({score, join, std::move(r)});
        }
        if (helped.empty())
            break;
        std::sort(helped.begin(), helped.end(), [](const Helped &x, const Helped &y) {
            return std::tie(x.score, x.join) < std::tie(y.score, y.join);
        });
        bestScore = helped.front().score;
        best = std::move(helped.front().reading);
        loose.push_back(helped.front().join);
        for (size_t k = 1; k < helped.size(); ++k) {
            std::vector<int> tried = loose;
            tried.push_back(helped[k].join);
            double score = 0;
            FigureReading r = readWithout(lines, pens, scale, head, weights, tried, score);
            if (score < bestScore) {
                bestScore = score;
                best = std::move(r);
                loose = std::move(tried);
            }
        }
    }
    return best;
}

} // namespace ms

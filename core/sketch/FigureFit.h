#pragma once

#include "sketch/HeadFinder.h"
#include "sketch/RecognitionWeights.h"
#include "sketch/StrokeGraph.h"

#include <QString>

#include <optional>
#include <vector>

namespace ms {

// The stick figure in a stroke graph: which node is the neck and which the pelvis, which line
// between them is the trunk, which branches are the arms, the legs and the neck line. Every
// node and every way out of it is tried as the neck and the trunk's start, and each reading is
// priced by RecognitionWeights (ink left unexplained, limbs out of proportion, a limb not drawn, a
// head away from the neck); the cheapest wins. Tried on one graph; FigureReading tries the
// drawing's other graphs.
class FigureFit
{
public:
    // A limb or the trunk read off the graph: the nodes it passes, from the body outwards.
    struct Branch
    {
        std::vector<int> nodes;
        std::vector<int> edges;
        double length = 0;
        double leftInk = 0; // drawn with the left-limb pen
        int end() const { return nodes.back(); }
    };

    // One reading of the graph as a figure. No arms, or one, or no legs, when they are not
    // drawn (a partial figure); no neck edges when no neck line was drawn.
    struct Candidate
    {
        double cost = 0;
        // The share of the ink (the head left out) that no part of it draws and that is not
        // drawn over a part of it again (a line gone over twice, a sketchy stroke); set on
        // the reading best() gives.
        double unexplained = 0;
        double retraced = 0; // the share of the ink drawn over a part of it again
        Branch trunk, neck;
        std::vector<Branch> arms, legs; // two legs, or none when they are not drawn
        int neckNode = -1, pelvisNode = -1;
    };

    // scale: the figure's size, which sets every tolerance; head: the drawn head, which the
    // neck should reach. The graph must outlive the fit.
    FigureFit(const StrokeGraph &graph, double scale, const std::optional<DrawnHead> &head,
              const RecognitionWeights &weights = {});

    // The best reading of the graph as a stick figure, or the most telling reason why not
    // ("no second leg found"). A reading comes back however poor it is: whether it is a
    // figure at all is for its cost to say (RecognitionWeights::worstReading).
    std::optional<Candidate> best(QString &reason) const;

    // Ink this close to a line of the figure (of the figure's size) is that line drawn again.
    static constexpr double kRetraced = 0.03;

private:
    void measureInk(Candidate &c) const;
    Branch follow(int start, int edge, const std::vector<char> &used, bool stopAtJunction) const;
    void markUsed(const Branch &b, std::vector<char> &used) const;
    std::vector<Branch> branchesFrom(int node, const std::vector<char> &used) const;
    double lengthCost(double length, double trunk, double low, double high) const;
    void read(int neckNode, int trunkEdge, std::optional<Candidate> &best, QString &why,
              int &limbs) const;
    void readWithTrunk(int neckNode, const Branch &trunkBranch, std::optional<Candidate> &best,
                       QString &why, int &limbs) const;
    // trunk: its length, neck to pelvis; used: the trunk's edges.
    void readWithoutLegs(int neckNode, const Branch &trunkBranch, double trunk,
                         const std::vector<char> &used, std::optional<Candidate> &best) const;
    void consider(Candidate c, double trunk, double total, std::optional<Candidate> &best) const;
    std::vector<char> inkOf(const Candidate &c) const;
    void extendLimbs(Candidate &c) const;
    double cost(const Candidate &c, double trunk, double total) const;

    const StrokeGraph &m_graph;
    double m_scale;
    std::optional<DrawnHead> m_head;
    RecognitionWeights m_weights;
};

} // namespace ms

#include "sketch/FigureFit.h"

#include "sketch/Ink.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ms {

using Eigen::Vector2d;

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchRecognizer)
};

} // namespace

FigureFit::FigureFit(const StrokeGraph &graph, double scale, const std::optional<DrawnHead> &head,
                     const RecognitionWeights &weights)
    : m_graph(graph), m_scale(scale), m_head(head), m_weights(weights)
{
}

std::optional<FigureFit::Candidate> FigureFit::best(QString &reason) const
{
    std::optional<Candidate> best;
    int bestLimbs = -1; // for the reason: the most complete failed reading
    for (int n = 0; n < int(m_graph.nodes().size()); ++n)
        for (int e : m_graph.nodes()[n].edges) {
            QString why;
            int limbs = 0;
            read(n, e, best, why, limbs);
            // Reasons from upright readings first: an upside-down reading that takes the
            // arms for legs explains nothing to the user.
            const Vector2d towards = m_graph.direction(e, n);
            if (towards.y() > 0)
                limbs += 10;
            if (limbs > bestLimbs && !why.isEmpty()) {
                bestLimbs = limbs;
                reason = why;
            }
        }
    if (best)
        measureInk(*best);
    return best;
}

void FigureFit::measureInk(Candidate &c) const
{
    const std::vector<char> used = inkOf(c);
    const double near = kRetraced * m_scale;
    auto onTheFigure = [&](const Vector2d &p) {
        for (size_t e = 0; e < used.size(); ++e) {
            if (!used[e])
                continue;
            const std::vector<Vector2d> &line = m_graph.edges()[e].points;
            for (size_t i = 1; i < line.size(); ++i)
                if (ink::squaredDistanceToSegment(p, line[i - 1], line[i]) <= near * near)
                    return true;
        }
        return false;
    };
    double total = 0, left = 0, again = 0;
    for (size_t e = 0; e < used.size(); ++e) {
        const StrokeGraph::Edge &edge = m_graph.edges()[e];
        total += edge.length;
        if (used[e])
            continue;
        // By length, piece by piece (the ink's two ends sit on junctions of the figure).
        double off = 0, drawn = 0;
        for (size_t i = 1; i < edge.ink.size(); ++i) {
            const double piece = (edge.ink[i] - edge.ink[i - 1]).norm();
            drawn += piece;
            if (!onTheFigure(0.5 * (edge.ink[i] + edge.ink[i - 1])))
                off += piece;
        }
        const double share = drawn > 0 ? off / drawn : 1.0;
        left += edge.length * share;
        again += edge.length * (1 - share);
    }
    c.unexplained = total > 0 ? left / total : 0.0;
    c.retraced = total > 0 ? again / total : 0.0;
}

FigureFit::Branch FigureFit::follow(int start, int edge, const std::vector<char> &used,
                                    bool stopAtJunction) const
{
    Branch b;
    b.nodes.push_back(start);
    int node = start;
    std::vector<char> mine(m_graph.edges().size(), 0);
    while (edge >= 0 && !used[edge] && !mine[edge]) {
        const StrokeGraph::Edge &e = m_graph.edges()[edge];
        mine[edge] = 1;
        const int next = e.other(node);
        const bool revisit = std::find(b.nodes.begin(), b.nodes.end(), next) != b.nodes.end();
        // Two limbs drawn over each other meet at the knee and again at the ankles: the
        // way back up the other shin is the other leg, not more of this one. Only a loop
        // back to the root (hands together) is one ink line to cut in two.
        if (revisit && next != start && b.edges.size() > 1) {
            mine[edge] = 0;
            break;
        }
        b.edges.push_back(edge);
        b.length += e.length;
        if (e.pen == Pen::Left)
            b.leftInk += e.length;
        b.nodes.push_back(next);
        if (revisit)
            break;
        const Vector2d incoming = -m_graph.direction(edge, next);
        int continuation = -1;
        // Up to ~50 degrees off straight at a crossing: where a hand touches a leg, the
        // leg's two pieces meet at an angle of their own, and a limb bent at the junction
        // still goes on there (the straightest way on wins, so arms crossing the trunk
        // still cross it).
        double straightest = std::cos(0.9);
        const int degree = m_graph.degree(next);
        if (degree == 2) {
            for (int c : m_graph.nodes()[next].edges)
                if (c != edge)
                    continuation = c;
        } else if (degree > 2 && !stopAtJunction) {
            for (int c : m_graph.nodes()[next].edges) {
                if (c == edge || used[c] || mine[c])
                    continue;
                const double d = m_graph.direction(c, next).dot(incoming);
                if (d > straightest) {
                    straightest = d;
                    continuation = c;
                }
            }
        }
        node = next;
        edge = continuation;
    }
    return b;
}

void FigureFit::markUsed(const Branch &b, std::vector<char> &used) const
{
    for (int e : b.edges)
        used[e] = 1;
}

// The branches leaving node over edges not yet used, longest first. Nothing is marked
// used: which of them are limbs is for the caller to try.
std::vector<FigureFit::Branch> FigureFit::branchesFrom(int node,
                                                       const std::vector<char> &used) const
{
    std::vector<Branch> out;
    std::vector<char> taken = used;
    for (int e : m_graph.nodes()[node].edges) {
        if (taken[e])
            continue;
        Branch b = follow(node, e, taken, false);
        markUsed(b, taken);
        // Two limbs that meet at their ends (hands together) come back as one loop: cut
        // it in two where the ink is halfway round.
        if (b.end() == node && b.edges.size() >= 2) {
            double walked = 0;
            size_t cut = 1;
            for (size_t k = 0; k + 1 < b.edges.size(); ++k) {
                walked += m_graph.edges()[b.edges[k]].length;
                cut = k + 1;
                if (walked >= 0.5 * b.length)
                    break;
            }
            Branch first, second;
            first.nodes.assign(b.nodes.begin(), b.nodes.begin() + cut + 1);
            first.edges.assign(b.edges.begin(), b.edges.begin() + cut);
            second.nodes.assign(b.nodes.rbegin(), b.nodes.rend() - cut);
            second.edges.assign(b.edges.rbegin(), b.edges.rend() - cut);
            for (Branch *part : {&first, &second})
                for (int pe : part->edges) {
                    part->length += m_graph.edges()[pe].length;
                    if (m_graph.edges()[pe].pen == Pen::Left)
                        part->leftInk += m_graph.edges()[pe].length;
                }
            out.push_back(std::move(first));
            out.push_back(std::move(second));
            continue;
        }
        out.push_back(std::move(b));
    }
    std::sort(out.begin(), out.end(),
              [](const Branch &a, const Branch &b) { return a.length > b.length; });
    if (out.size() > 5)
        out.resize(5);
    return out;
}

// Outside [low, high] times the trunk, a limb's length costs quadratically in log ratio.
double FigureFit::lengthCost(double length, double trunk, double low, double high) const
{
    const double r = length / std::max(trunk, 1e-9);
    const double below = std::max(0.0, std::log(low / std::max(r, 1e-9)));
    const double above = std::max(0.0, std::log(r / high));
    return m_weights.limbLength * (below * below + above * above);
}

// Every reading with the neck at neckNode and the trunk leaving over trunkEdge: the trunk
// may end at any junction on its straight course (a hand that touches the trunk is not
// the pelvis), and any two branches at each end may be the limbs (a hand near the hip
// joins the ink there). The cheapest goes into best.
void FigureFit::read(int neckNode, int trunkEdge, std::optional<Candidate> &best, QString &why,
                     int &limbs) const
{
    const std::vector<char> none(m_graph.edges().size(), 0);
    const Branch straight = follow(neckNode, trunkEdge, none, false);
    for (size_t stop = 1; stop < straight.nodes.size(); ++stop) {
        const int pelvisNode = straight.nodes[stop];
        if (pelvisNode == neckNode)
            break;
        Branch trunk;
        trunk.nodes.assign(straight.nodes.begin(), straight.nodes.begin() + stop + 1);
        trunk.edges.assign(straight.edges.begin(), straight.edges.begin() + stop);
        for (int e : trunk.edges)
            trunk.length += m_graph.edges()[e].length;
        readWithTrunk(neckNode, trunk, best, why, limbs);
    }
}

void FigureFit::readWithTrunk(int neckNode, const Branch &trunkBranch,
                              std::optional<Candidate> &best, QString &why, int &limbs) const
{
    const int pelvisNode = trunkBranch.end();
    const Vector2d neck = m_graph.nodes()[neckNode].position;
    const Vector2d pelvis = m_graph.nodes()[pelvisNode].position;
    const double trunk = (pelvis - neck).norm();
    if (trunk < 0.05 * m_scale) {
        why = Tr::tr("no body line found");
        return;
    }
    std::vector<char> used(m_graph.edges().size(), 0);
    markUsed(trunkBranch, used);
    const std::vector<Branch> legs = branchesFrom(pelvisNode, used);
    if (legs.empty() && m_head)
        readWithoutLegs(neckNode, trunkBranch, trunk, used, best);
    if (legs.size() < 2) {
        if (int(legs.size()) >= limbs) {
            limbs = int(legs.size());
            why = legs.empty() ? Tr::tr("no legs found below the body line")
                               : Tr::tr("no second leg found");
        }
        return;
    }
    limbs = std::max(limbs, 2);
    const double total = m_graph.totalLength();
    for (size_t a = 0; a < legs.size(); ++a)
        for (size_t b = a + 1; b < legs.size(); ++b) {
            std::vector<char> withLegs = used;
            markUsed(legs[a], withLegs);
            markUsed(legs[b], withLegs);
            const std::vector<Branch> up = branchesFrom(neckNode, withLegs);
            Candidate body;
            body.neckNode = neckNode;
            body.pelvisNode = pelvisNode;
            body.trunk = trunkBranch;
            body.legs = {legs[a], legs[b]};
            if (up.size() < 2) {
                // Fewer than two branches: an arm or both not drawn, a partial figure (an arm
                // over the trunk or behind the other still has a branch of its own).
                limbs = std::max(limbs, 2 + int(up.size()));
                for (int n = -1; n < int(up.size()); ++n) {
                    Candidate c = body;
                    for (int k = 0; k < int(up.size()); ++k)
                        (k == n ? c.neck : c.arms.emplace_back()) = up[size_t(k)];
                    consider(std::move(c), trunk, total, best);
                }
                continue;
            }
            limbs = 4;
            // Two branches under a head may be the neck line and the one arm drawn: read both
            // as arms, the arm's hand would end on the head.
            if (m_head && up.size() == 2)
                for (int n = 0; n < 2; ++n) {
                    Candidate c = body;
                    c.neck = up[size_t(n)];
                    c.arms = {up[size_t(1 - n)]};
                    consider(std::move(c), trunk, total, best);
                }
            // Which branch at the neck is the neck line (none, or one), which two the arms.
            for (int n = -1; n < int(up.size()); ++n)
                for (int x = 0; x < int(up.size()); ++x)
                    for (int y = x + 1; y < int(up.size()); ++y) {
                        if (x == n || y == n)
                            continue;
                        Candidate c = body;
                        c.arms = {up[size_t(x)], up[size_t(y)]};
                        if (n >= 0)
                            c.neck = up[size_t(n)];
                        consider(std::move(c), trunk, total, best);
                    }
        }
}

// An upper body: a head, the trunk ending in nothing and two arms, which is what is drawn
// when the legs do not matter (a punch, a wave). Without the head to tell the neck, or with
// fewer arms, such lines are too little to be a figure (a head on a line, a letter T).
void FigureFit::readWithoutLegs(int neckNode, const Branch &trunkBranch, double trunk,
                                const std::vector<char> &used, std::optional<Candidate> &best) const
{
    // A trunk is a few heads long: one far longer runs on into a leg (a figure with one leg).
    if (trunk > m_weights.upperBodyLongestTrunk * m_head->radius)
        return;
    // An upper body hangs from its head: the trunk goes on from the head through the neck. A
    // line that leaves the neck far off that way is a limb (a figure with one leg, whose trunk
    // runs on into the leg, read with an arm for its trunk).
    const Vector2d neck = m_graph.nodes()[neckNode].position;
    const Vector2d fromHead = neck - m_head->center;
    const Vector2d down = m_graph.nodes()[trunkBranch.end()].position - neck;
    if (fromHead.norm() < 1e-9 || down.norm() < 1e-9 ||
        fromHead.normalized().dot(down.normalized()) < std::cos(m_weights.upperBodyMostAskew))
        return;
    // Nor is it a limb when another line leaves the neck more in line with the head.
    const double inLine =
        fromHead.normalized().dot(m_graph.direction(trunkBranch.edges[0], neckNode));
    for (int e : m_graph.nodes()[neckNode].edges)
        if (fromHead.normalized().dot(m_graph.direction(e, neckNode)) > inLine + 0.02)
            return;
    const std::vector<Branch> up = branchesFrom(neckNode, used);
    const double total = m_graph.totalLength();
    for (int n = -1; n < int(up.size()); ++n)
        for (int x = 0; x < int(up.size()); ++x)
            for (int y = x + 1; y < int(up.size()); ++y) {
                // ... and its arms are not much shorter than it (one arm may be seen end-on).
                if (x == n || y == n ||
                    std::max(up[size_t(x)].length, up[size_t(y)].length) <
                        m_weights.upperBodyShortestArm * trunk)
                    continue;
                Candidate c;
                c.neckNode = neckNode;
                c.pelvisNode = trunkBranch.end();
                c.trunk = trunkBranch;
                c.arms = {up[size_t(x)], up[size_t(y)]};
                if (n >= 0)
                    c.neck = up[size_t(n)];
                consider(std::move(c), trunk, total, best);
            }
}

// A reading completed and priced, kept when it is the cheapest yet.
void FigureFit::consider(Candidate c, double trunk, double total,
                         std::optional<Candidate> &best) const
{
    extendLimbs(c);
    c.cost = cost(c, trunk, total);
    if (!best || c.cost < best->cost)
        best = std::move(c);
}

// The edges a reading explains.
std::vector<char> FigureFit::inkOf(const Candidate &c) const
{
    std::vector<char> used(m_graph.edges().size(), 0);
    markUsed(c.trunk, used);
    markUsed(c.neck, used);
    for (const std::vector<Branch> *limbs : {&c.arms, &c.legs})
        for (const Branch &b : *limbs)
            markUsed(b, used);
    return used;
}

// A limb drawn partly over another line (an upper arm along the trunk, a thigh over
// the other) comes off it with a bend, too sharp to be followed through the junction:
// ink that leaves a limb's end and belongs to nothing else is the rest of that limb.
void FigureFit::extendLimbs(Candidate &c) const
{
    std::vector<char> used = inkOf(c);
    for (std::vector<Branch> *limbs : {&c.arms, &c.legs})
        for (Branch &b : *limbs) {
            const int end = b.end();
            if (m_graph.degree(end) < 3 || end == c.neckNode || end == c.pelvisNode)
                continue;
            int longest = -1;
            for (int e : m_graph.nodes()[end].edges)
                if (!used[e] &&
                    (longest < 0 || m_graph.edges()[e].length > m_graph.edges()[longest].length))
                    longest = e;
            if (longest < 0)
                continue;
            const Branch more = follow(end, longest, used, false);
            markUsed(more, used);
            b.nodes.insert(b.nodes.end(), more.nodes.begin() + 1, more.nodes.end());
            b.edges.insert(b.edges.end(), more.edges.begin(), more.edges.end());
            b.length += more.length;
            b.leftInk += more.leftInk;
        }
}

double FigureFit::cost(const Candidate &c, double trunk, double total) const
{
    const RecognitionWeights &w = m_weights;
    const Vector2d neck = m_graph.nodes()[c.neckNode].position;
    const Vector2d pelvis = m_graph.nodes()[c.pelvisNode].position;
    const std::vector<char> inked = inkOf(c);
    double usedInk = 0;
    for (size_t e = 0; e < inked.size(); ++e)
        if (inked[e])
            usedInk += m_graph.edges()[e].length;
    double cost = w.unexplainedInk * std::max(0.0, total - usedInk) / std::max(total, 1e-9);
    cost += w.bentTrunk * std::max(0.0, c.trunk.length / std::max(trunk, 1e-9) - 1.0);
    for (const Branch &leg : c.legs)
        cost += lengthCost(leg.length, trunk, w.shortestLeg, w.longestLeg);
    if (c.legs.empty()) {
        cost += w.legsNotDrawn;
        // An upper body hangs from its head: the trunk goes on from the head through the neck
        // (a limb taken for the trunk leaves at an angle).
        if (m_head && (neck - m_head->center).norm() > 1e-9)
            cost += w.upperBodyAskew *
                    (1 - (neck - m_head->center).normalized().dot((pelvis - neck).normalized()));
    }
    for (const Branch &arm : c.arms)
        cost += lengthCost(arm.length, trunk, w.shortestArm, w.longestArm);
    // Without a head, a figure short of arms is as likely a few lines that are no figure (an
    // arrow, a letter): too dear to be taken.
    cost += (m_head ? w.armNotDrawn : w.armNotDrawnWithoutAHead) * double(2 - c.arms.size());
    // Without a head, a hand that ends where a foot does closes a shape: more often the corner
    // of a house or a box than a figure touching its toes.
    if (!m_head)
        for (const Branch &arm : c.arms)
            for (const Branch &leg : c.legs)
                if ((m_graph.nodes()[arm.end()].position - m_graph.nodes()[leg.end()].position)
                        .norm() < StrokeGraph::kJoinDistance * m_scale)
                    cost += w.handOnAFootWithoutAHead;
    cost += w.legsAboveBody * std::max(0.0, (neck.y() - pelvis.y()) / trunk);
    double arms = 0;
    for (const Branch &arm : c.arms)
        arms += arm.length * 2 / double(c.arms.size());
    if (c.legs.size() == 2) {
        const double legs = c.legs[0].length + c.legs[1].length;
        const double legsToTrunk = std::log(legs / std::max(w.legsToTrunk * 2 * trunk, 1e-9));
        cost += w.proportion * legsToTrunk * legsToTrunk;
        if (!c.arms.empty())
            cost += w.armsOutgrowLegs * std::max(0.0, std::log(arms / std::max(legs, 1e-9)));
    }
    if (!c.neck.edges.empty()) {
        cost += lengthCost(c.neck.length, trunk, w.shortestNeck, w.longestNeck);
        const Vector2d d = (m_graph.nodes()[c.neck.end()].position - neck).normalized();
        cost += w.neckDownwards * (1 + d.dot((pelvis - neck).normalized()));
    }
    if (m_head) {
        const Vector2d top = c.neck.edges.empty() ? neck : m_graph.nodes()[c.neck.end()].position;
        const double gap = std::max(0.0, (top - m_head->center).norm() - m_head->radius) / m_scale;
        cost += w.headApart * std::max(0.0, gap - 0.5 * StrokeGraph::kJoinDistance);
        // A head sits beyond the neck, within 60 degrees of the trunk's line, not beside it
        // or over the trunk: a loop the trunk runs into is arms (hands on the hips drawn as
        // one stroke), a curve beside the neck an arm.
        const Vector2d toHead = m_head->center - neck, down = pelvis - neck;
        if (toHead.norm() > 1e-9)
            cost += w.headOverTheTrunk *
                    std::max(0.0, toHead.normalized().dot(down.normalized()) + 0.5);
        // Nor is the neck in the middle of its head: a curve round the neck is part of a limb
        // (a loop of arms drawn in two strokes).
        const double depth = 0.5 - (top - m_head->center).norm() / std::max(m_head->radius, 1e-9);
        cost += w.neckInsideTheHead * std::max(0.0, depth);
    }
    return cost;
}

} // namespace ms

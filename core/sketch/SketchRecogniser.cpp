#include "sketch/SketchRecogniser.h"

#include "sketch/Ink.h"
#include "sketch/StrokeGraph.h"

#include <Eigen/Geometry>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <tuple>

namespace ms {

using Eigen::Vector2d;

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(SketchRecogniser)
};

// Proportions of the drawn stick figure, measured on the Bandai Namco keyframe poses with
// the shoulders at the neck and the hips at the pelvis: neck-elbow 0.25, elbow-wrist 0.175,
// pelvis-knee 0.33, knee-ankle 0.32, pelvis-neck 0.32 body heights.
constexpr double kElbowAlongArm = 0.59;
constexpr double kKneeAlongLeg = 0.51;
// Legs are about twice the trunk (0.65 against 0.32); what a reading whose legs are not costs,
// per squared log ratio.
constexpr double kLegsToTrunk = 2.0;
constexpr double kProportionCost = 0.1;
// What reading an arm as hidden (over the trunk, behind the other arm) costs against a drawn one.
constexpr double kHiddenArmCost = 1.5;
// The cost above which the best reading is refused (confidence below about 0.1), and above
// which it is poor enough to look for another (an arm hidden costs kHiddenArmCost).
constexpr double kWorstReading = 2.3;
constexpr double kPoorReading = 1.0;
// A hanging arm along the trunk, in trunk lengths from the neck (elbow 0.25, wrist 0.42 body
// heights below the shoulder, trunk 0.32).
constexpr double kHangingElbow = 0.78;
constexpr double kHangingWrist = 1.3;
// Where a head that was not drawn is assumed: its centre this many trunk lengths above the neck.
constexpr double kHeadAboveNeck = 0.3;
// A limb drawn nearly straight: how far a hand's wobble takes the ink off its line (of the
// figure size), and how far along the limb the joint strays from its proportion.
constexpr double kFitWobble = 0.006;
constexpr double kFitSpread = 0.1;
// A hook at a limb's end: at least this long (of the figure size), at most this part of the
// limb, turning more than this (radians), and its ink this straight (off its line, of its length).
constexpr double kHookShortest = 0.015;
constexpr double kHookLongest = 0.25;
constexpr double kHookTurn = 1.0;
constexpr double kHookStraightness = 0.3;
// How many of the most head-like strokes are each tried as the head.
constexpr size_t kHeadCandidates = 2;
// What taking a less head-like stroke for the head costs, per unit of likeness it lacks.
constexpr double kHeadLikenessCost = 0.5;
// Reading the drawing again with joins of line ends left out: how much better a reading with
// each join left out is taken to be, how many rounds at most, and the largest graph so read.
constexpr double kLooseJoinBonus = 0.015;
constexpr int kMaxLooseJoins = 8;
constexpr size_t kMaxRereadEdges = 24;

struct Head
{
    Vector2d centre{0, 0};
    double radius = 0;
};

// A least-squares circle through the points (Kasa's fit): the centre of a loop drawn
// open or closed, where the bounding box of a partial loop would be off.
std::optional<Head> fitCircle(const std::vector<Vector2d> &points)
{
    Eigen::MatrixXd a(points.size(), 3);
    Eigen::VectorXd b(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        a(Eigen::Index(i), 0) = points[i].x();
        a(Eigen::Index(i), 1) = points[i].y();
        a(Eigen::Index(i), 2) = 1;
        b(Eigen::Index(i)) = points[i].squaredNorm();
    }
    const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
    const Vector2d centre(0.5 * x(0), 0.5 * x(1));
    const double r2 = x(2) + centre.squaredNorm();
    if (!std::isfinite(r2) || r2 <= 0)
        return std::nullopt;
    return Head{centre, std::sqrt(r2)};
}

// How much a stroke looks like a head: closed or nearly closed loops (winding close to a
// full turn) and scribbles (much more ink than the area it covers) that are small against
// the whole figure. 0 means "not a head".
double headLikeness(const std::vector<Vector2d> &points, double scale, Head &head)
{
    const double length = ink::length(points);
    Eigen::AlignedBox2d box;
    for (const Vector2d &p : points)
        box.extend(p);
    const double extent = box.diagonal().norm();
    if (points.size() < 5 || extent > 0.45 * scale || extent < 0.03 * scale)
        return 0;
    const std::vector<Vector2d> coarse = ink::resampled(points, 0.02 * scale);
    double winding = 0;
    for (size_t i = 2; i < coarse.size(); ++i) {
        const Vector2d a = coarse[i - 1] - coarse[i - 2], b = coarse[i] - coarse[i - 1];
        winding += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    const double loop = std::abs(winding) / (2 * std::numbers::pi); // 1 for a closed circle
    const double density = length / extent; // 2.2 for a circle, 1 for a line
    // An open loop of 280 degrees measures under 0.7 on the coarse points (its ends fall
    // between them), and it is still a head; a limb curled back on itself turns half as much.
    if (loop > 0.6) {
        if (std::optional<Head> circle = fitCircle(coarse);
            circle && circle->radius < 0.4 * scale &&
            (circle->centre - box.center()).norm() < 0.5 * extent) {
            head = *circle;
            return std::min(loop, 1.2);
        }
    }
    if (density > 2.6) {
        head = {box.center(), 0.5 * std::max(box.sizes().x(), box.sizes().y())};
        return std::min(density / 3.0, 1.2);
    }
    return 0;
}

// A limb or the trunk read off the graph: the nodes it passes, from the body outwards.
struct Branch
{
    std::vector<int> nodes;
    std::vector<int> edges;
    double length = 0;
    double leftInk = 0; // drawn with the left-limb pen
    int end() const { return nodes.back(); }
};

class FigureFit
{
public:
    FigureFit(const StrokeGraph &graph, double scale, const std::optional<Head> &head)
        : m_graph(graph), m_scale(scale), m_head(head)
    {
    }

    struct Candidate
    {
        double cost = 0;
        Branch trunk, neck;
        std::vector<Branch> arms, legs;
        int neckNode = -1, pelvisNode = -1;
    };

    // The best reading of the graph as a stick figure, or the most telling reason why not.
    std::optional<Candidate> best(QString &reason) const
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
        return best;
    }

private:
    Branch follow(int start, int edge, const std::vector<char> &used, bool stopAtJunction) const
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

    void markUsed(const Branch &b, std::vector<char> &used) const
    {
        for (int e : b.edges)
            used[e] = 1;
    }

    // The branches leaving node over edges not yet used, longest first. Nothing is marked
    // used: which of them are limbs is for the caller to try.
    std::vector<Branch> branchesFrom(int node, const std::vector<char> &used) const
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
    static double lengthCost(double length, double trunk, double low, double high)
    {
        const double r = length / std::max(trunk, 1e-9);
        const double below = std::max(0.0, std::log(low / std::max(r, 1e-9)));
        const double above = std::max(0.0, std::log(r / high));
        return 2.0 * (below * below + above * above);
    }

    // Every reading with the neck at neckNode and the trunk leaving over trunkEdge: the trunk
    // may end at any junction on its straight course (a hand that touches the trunk is not
    // the pelvis), and any two branches at each end may be the limbs (a hand near the hip
    // joins the ink there). The cheapest goes into best.
    void read(int neckNode, int trunkEdge, std::optional<Candidate> &best, QString &why,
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

    void readWithTrunk(int neckNode, const Branch &trunkBranch, std::optional<Candidate> &best,
                       QString &why, int &limbs) const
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
                if (up.size() < 2) {
                    // Arms drawn over the trunk (a side view) or one arm hiding the other
                    // leave fewer than two branches: a reading, but a costlier one.
                    limbs = std::max(limbs, 2 + int(up.size()));
                    for (int n = -1; n < int(up.size()); ++n) {
                        Candidate c;
                        c.neckNode = neckNode;
                        c.pelvisNode = pelvisNode;
                        c.trunk = trunkBranch;
                        c.legs = {legs[a], legs[b]};
                        for (int k = 0; k < int(up.size()); ++k)
                            (k == n ? c.neck : c.arms.emplace_back()) = up[size_t(k)];
                        extendLimbs(c);
                        c.cost = cost(c, trunk, total);
                        if (!best || c.cost < best->cost)
                            best = std::move(c);
                    }
                    continue;
                }
                limbs = 4;
                // Which branch at the neck is the neck line (none, or one), which two the arms.
                for (int n = -1; n < int(up.size()); ++n)
                    for (int x = 0; x < int(up.size()); ++x)
                        for (int y = x + 1; y < int(up.size()); ++y) {
                            if (x == n || y == n)
                                continue;
                            Candidate c;
                            c.neckNode = neckNode;
                            c.pelvisNode = pelvisNode;
                            c.trunk = trunkBranch;
                            c.legs = {legs[a], legs[b]};
                            c.arms = {up[size_t(x)], up[size_t(y)]};
                            if (n >= 0)
                                c.neck = up[size_t(n)];
                            extendLimbs(c);
                            c.cost = cost(c, trunk, total);
                            if (!best || c.cost < best->cost)
                                best = std::move(c);
                        }
            }
    }

    // The edges a reading explains.
    std::vector<char> inkOf(const Candidate &c) const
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
    void extendLimbs(Candidate &c) const
    {
        std::vector<char> used = inkOf(c);
        for (std::vector<Branch> *limbs : {&c.arms, &c.legs})
            for (Branch &b : *limbs) {
                const int end = b.end();
                if (m_graph.degree(end) < 3 || end == c.neckNode || end == c.pelvisNode)
                    continue;
                int longest = -1;
                for (int e : m_graph.nodes()[end].edges)
                    if (!used[e] && (longest < 0 ||
                                     m_graph.edges()[e].length > m_graph.edges()[longest].length))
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

    double cost(const Candidate &c, double trunk, double total) const
    {
        const Vector2d neck = m_graph.nodes()[c.neckNode].position;
        const Vector2d pelvis = m_graph.nodes()[c.pelvisNode].position;
        const std::vector<char> inked = inkOf(c);
        double usedInk = 0;
        for (size_t e = 0; e < inked.size(); ++e)
            if (inked[e])
                usedInk += m_graph.edges()[e].length;
        double cost = 3.0 * std::max(0.0, total - usedInk) / std::max(total, 1e-9);
        // A trunk is drawn straight: a bent "trunk" is an arm that ends at the hip, and the
        // trunk is then the straight line beside it.
        cost += 2.0 * std::max(0.0, c.trunk.length / std::max(trunk, 1e-9) - 1.0);
        for (const Branch &leg : c.legs)
            cost += lengthCost(leg.length, trunk, 0.45, 2.8);
        for (const Branch &arm : c.arms)
            cost += lengthCost(arm.length, trunk, 0.3, 2.4);
        cost += kHiddenArmCost * double(2 - c.arms.size());
        // Legs hang below the body and arms do not outgrow them, in most poses.
        cost += 0.6 * std::max(0.0, (neck.y() - pelvis.y()) / trunk);
        double arms = 0;
        for (const Branch &arm : c.arms)
            arms += arm.length * 2 / double(c.arms.size());
        const double legs = c.legs[0].length + c.legs[1].length;
        // A light pull towards the body's proportions, to settle readings otherwise alike: a
        // neck taken where an arm drawn down the trunk crosses it makes the trunk short.
        const double legsToTrunk = std::log(legs / std::max(kLegsToTrunk * 2 * trunk, 1e-9));
        cost += kProportionCost * legsToTrunk * legsToTrunk;
        if (!c.arms.empty())
            cost += 0.5 * std::max(0.0, std::log(arms / std::max(legs, 1e-9)));
        if (!c.neck.edges.empty()) {
            // A neck line is short and leaves the trunk upwards.
            cost += lengthCost(c.neck.length, trunk, 0.0001, 0.6);
            const Vector2d d = (m_graph.nodes()[c.neck.end()].position - neck).normalized();
            cost += 0.3 * (1 + d.dot((pelvis - neck).normalized()));
        }
        if (m_head) {
            const Vector2d top =
                c.neck.edges.empty() ? neck : m_graph.nodes()[c.neck.end()].position;
            const double gap =
                std::max(0.0, (top - m_head->centre).norm() - m_head->radius) / m_scale;
            cost += 4.0 * std::max(0.0, gap - 0.5 * StrokeGraph::kJoinDistance);
        }
        return cost;
    }

    const StrokeGraph &m_graph;
    double m_scale;
    std::optional<Head> m_head;
};

struct Reading
{
    std::unique_ptr<StrokeGraph> graph;
    std::optional<FigureFit::Candidate> figure; // read off graph
};

// The strokes read as a figure. A hand that stops on a thigh or by the hip is joined to it as a
// gap at a joint would be, and the limbs then run into each other; so the drawing is read
// again with each join of a line end left out in turn, in rounds, while the reading gets better.
// A join the figure needed, left out, leaves its stroke unexplained and costs; one it did not
// need is better left loose (kLooseJoinBonus), as a line that stops near another more often
// just stops there than meets it across a gap.
Reading bestReading(const std::vector<std::vector<Vector2d>> &lines, const std::vector<Pen> &pens,
                    double scale, const std::optional<Head> &head, QString &reason)
{
    Reading best;
    best.graph = std::make_unique<StrokeGraph>(lines, pens, scale);
    best.figure = FigureFit(*best.graph, scale, head).best(reason);
    const int joins = best.graph->endJoinCount();
    // Ink traced over and over makes a graph with many more edges than a stick figure's 16 or
    // so; reading it again for each join would take seconds and explain nothing more.
    if (best.graph->edges().size() > kMaxRereadEdges)
        return best;
    double bestScore = best.figure ? best.figure->cost : std::numeric_limits<double>::infinity();
    auto readWithout = [&](const std::vector<int> &loose, double &score) {
        Reading r;
        r.graph = std::make_unique<StrokeGraph>(lines, pens, scale, loose);
        QString why;
        r.figure = FigureFit(*r.graph, scale, head).best(why);
        score = r.figure ? r.figure->cost - kLooseJoinBonus * double(loose.size())
                         : std::numeric_limits<double>::infinity();
        return r;
    };
    // Each round reads the drawing with each remaining join left out, then leaves out the
    // ones that helped, best first, keeping each only while the reading still gets better:
    // a few rounds reach what one join at a time would take many for.
    std::vector<int> loose;
    for (int round = 0; round < kMaxLooseJoins; ++round) {
        struct Helped
        {
            double score;
            int join;
            Reading reading;
        };
        std::vector<Helped> helped;
        for (int join = 0; join < joins; ++join) {
            if (std::find(loose.begin(), loose.end(), join) != loose.end())
                continue;
            std::vector<int> tried = loose;
            tried.push_back(join);
            double score = 0;
            Reading r = readWithout(tried, score);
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
            Reading r = readWithout(tried, score);
            if (score < bestScore) {
                bestScore = score;
                best = std::move(r);
                loose = std::move(tried);
            }
        }
    }
    return best;
}

// The ink of a branch from its root to its end. Where the branch passes a junction, the ink's
// own points are used rather than the junction's: a hand that touches a leg moves the node a
// little, and that must not read as a bend of the leg.
std::vector<Vector2d> branchInk(const StrokeGraph &graph, const Branch &b, bool drawn = false)
{
    std::vector<Vector2d> points;
    for (size_t k = 0; k < b.edges.size(); ++k) {
        const StrokeGraph::Edge &e = graph.edges()[b.edges[k]];
        const bool forward = e.from == b.nodes[k];
        std::vector<Vector2d> p = drawn ? e.ink : e.points;
        p.front() = e.inkFrom;
        p.back() = e.inkTo;
        if (!forward)
            std::reverse(p.begin(), p.end());
        if (k == 0) // the root joint (neck or pelvis) is where the limbs meet
            p.front() = graph.nodes()[b.nodes[0]].position;
        const bool joins = !points.empty() && (points.back() - p.front()).norm() < 1;
        points.insert(points.end(), p.begin() + (joins ? 1 : 0), p.end());
    }
    return points;
}

Vector2d alongInk(const std::vector<Vector2d> &points, double fraction)
{
    const double target = fraction * ink::length(points);
    double walked = 0;
    for (size_t i = 1; i < points.size(); ++i) {
        const double step = (points[i] - points[i - 1]).norm();
        if (walked + step >= target && step > 0)
            return points[i - 1] + (target - walked) / step * (points[i] - points[i - 1]);
        walked += step;
    }
    return points.back();
}

// A forearm or shin seen end-on is drawn a few pixels long: the limb ends in a hook too
// small for the corner test, whose simplified line and window both pass over it. The hook's
// bend is the joint. (At the root the same test finds hooks that are only the junction's
// untidiness, and it is not made there.)
std::optional<Vector2d> hookJoint(const std::vector<Vector2d> &points, double scale)
{
    if (points.size() < 4)
        return std::nullopt;
    const std::vector<double> arc = ink::arcLengths(points);
    const double length = arc.back();
    const Vector2d tip = points.back();
    double sharpest = kHookTurn;
    std::optional<Vector2d> joint;
    for (size_t i = points.size() - 2; i >= 1; --i) {
        const double piece = length - arc[i];
        if (piece < kHookShortest * scale)
            continue;
        if (piece > kHookLongest * length)
            break;
        const Vector2d corner = points[i];
        // The hook itself is straight: its ink stays near the line from the corner to the tip.
        const Vector2d d = tip - corner;
        if (d.squaredNorm() < 1e-12) // curled back onto its corner: no straight hook
            continue;
        double off2 = 0;
        for (size_t k = i + 1; k + 1 < points.size(); ++k)
            off2 = std::max(off2, ink::squaredDistanceToSegment(points[k], corner, tip));
        if (std::sqrt(off2) > kHookStraightness * piece)
            continue;
        // The bone before it, over a stretch a few times the hook's length.
        size_t j = i;
        while (j > 0 && arc[i] - arc[j] < std::max(3 * piece, 0.05 * scale))
            --j;
        if (arc[i] - arc[j] < 2 * piece)
            continue;
        const Vector2d before = (corner - points[j]).normalized();
        const double turn = std::acos(std::clamp(before.dot(d.normalized()), -1.0, 1.0));
        if (turn > sharpest) {
            sharpest = turn;
            joint = corner;
        }
    }
    return joint;
}

// The middle joint of a limb: its sharpest bend away from the ends, or, for a limb drawn
// straight, the place the body's proportions put it.
Vector2d middleJoint(const StrokeGraph &graph, const Branch &b, double proportion, double scale,
                     bool &guessed)
{
    const std::vector<Vector2d> points = branchInk(graph, b);
    const double length = ink::length(points);
    guessed = false;
    // Bends are read from the ink itself, so a corner inside one stroke and two strokes
    // meeting at an angle count alike.
    const std::vector<int> corners =
        ink::simplified(points, StrokeGraph::kSimplifyDistance * scale);
    double sharpest = StrokeGraph::kCornerAngle;
    Vector2d joint(0, 0);
    const std::vector<double> arc = ink::arcLengths(points);
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
        const int i = corners[k];
        const double walkedTo = arc[size_t(i)];
        if (walkedTo < 0.2 * length || walkedTo > 0.85 * length)
            continue;
        const Vector2d in = (points[size_t(i)] - points[size_t(corners[k - 1])]).normalized();
        const Vector2d out = (points[size_t(corners[k + 1])] - points[size_t(i)]).normalized();
        const double turn = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
        if (turn > sharpest) {
            sharpest = turn;
            joint = points[size_t(i)];
        }
    }
    if (sharpest > StrokeGraph::kCornerAngle)
        return joint;
    const std::vector<Vector2d> drawn = branchInk(graph, b, true);
    if (const std::optional<Vector2d> hook = hookJoint(drawn, scale))
        return *hook;
    guessed = true;
    // A limb bent too little for a corner: the two straight bones that fit the ink best,
    // weighed against where the body's proportions put the joint, so that a hand's wobble
    // on a really straight limb does not move it far.
    const double sigma = kFitWobble * scale;
    const std::vector<double> drawnArc = ink::arcLengths(drawn);
    const double drawnLength = drawnArc.empty() ? 0 : drawnArc.back();
    double cheapest = std::numeric_limits<double>::infinity();
    Vector2d fitted = alongInk(points, proportion);
    for (size_t i = 1; i + 1 < drawn.size(); ++i) {
        const double fraction = drawnArc[i] / std::max(drawnLength, 1e-9);
        if (fraction < 0.2 || fraction > 0.85)
            continue;
        double misfit = 0;
        for (size_t k = 1; k + 1 < drawn.size(); ++k)
            misfit += k <= i ? ink::squaredDistanceToSegment(drawn[k], drawn.front(), drawn[i])
                             : ink::squaredDistanceToSegment(drawn[k], drawn[i], drawn.back());
        const double prior = (fraction - proportion) / kFitSpread;
        const double c = misfit / (sigma * sigma * double(drawn.size())) + prior * prior;
        if (c < cheapest) {
            cheapest = c;
            fitted = drawn[i];
        }
    }
    return fitted;
}

} // namespace

Result<RecognisedFigure> SketchRecogniser::recognise(const std::vector<Stroke> &strokes)
{
    using R = Result<RecognisedFigure>;
    // The figure's size sets every tolerance. It is measured on the strokes that carry the
    // drawing: a dot or a slip far away (a fraction of the ink) must not stretch it.
    std::vector<double> inkLengths;
    double totalInk = 0;
    for (const Stroke &s : strokes) {
        double length = 0;
        for (size_t i = 1; i < s.points.size(); ++i) {
            const Vector2d step = s.points[i].position - s.points[i - 1].position;
            if (step.allFinite())
                length += std::min(step.norm(), 1e7);
        }
        inkLengths.push_back(length);
        totalInk += length;
    }
    Eigen::AlignedBox2d box;
    for (size_t k = 0; k < strokes.size(); ++k)
        if (inkLengths[k] >= 0.02 * totalInk || totalInk <= 0)
            for (const StrokePoint &p : strokes[k].points)
                if (p.position.allFinite())
                    box.extend(p.position);
    if (box.isEmpty())
        return R::failure(Tr::tr("nothing is drawn"));
    const double scale = std::max(box.sizes().x(), box.sizes().y());
    if (scale < 10)
        return R::failure(Tr::tr("the drawing is too small to read"));

    struct Ink
    {
        std::vector<Vector2d> points;
        Pen pen;
        double length;
    };
    std::vector<Ink> inks;
    for (const Stroke &s : strokes) {
        std::vector<Vector2d> raw;
        for (const StrokePoint &p : s.points)
            if (p.position.allFinite() && (raw.empty() || (p.position - raw.back()).norm() > 1e-6))
                raw.push_back(p.position);
        if (raw.size() < 2)
            continue;
        std::vector<Vector2d> points = ink::resampled(raw, scale / 120);
        const double length = ink::length(points);
        if (length < 0.025 * scale) // a dot: an eye, a slip of the pen
            continue;
        inks.push_back({std::move(points), s.pen, length});
    }

    // The head: a stroke that looks like one. The likeliest is not always it (an arm with the
    // hand on the hip is a loop too), so each of the likeliest few is tried as the head and
    // the figure read best decides.
    struct HeadChoice
    {
        int ink = -1;
        std::optional<Head> head;
        double likeness = 0;
    };
    std::vector<HeadChoice> heads;
    for (int k = 0; k < int(inks.size()); ++k) {
        Head h;
        if (const double likeness = headLikeness(inks[k].points, scale, h); likeness > 0)
            heads.push_back({k, h, likeness});
    }
    std::sort(heads.begin(), heads.end(),
              [](const HeadChoice &x, const HeadChoice &y) { return x.likeness > y.likeness; });
    if (heads.size() > kHeadCandidates)
        heads.resize(kHeadCandidates);
    // A head drawn first is the whole drawing, too big against itself to pass for a head: it
    // would be one on a figure several times its size.
    Head lone;
    if (heads.empty() && inks.size() == 1 && headLikeness(inks[0].points, 4 * scale, lone) > 0)
        return R::failure(Tr::tr("only a head is drawn"));
    if (heads.empty())
        heads.push_back({});

    // A nose: a short straight tick leaving the head's outline, which tells where the face is.
    auto noseOf = [&](int headInk, const Head *head, int &facing) {
        facing = 0;
        int tickInk = -1;
        for (int k = 0; k < int(inks.size()); ++k) {
            const Ink &t = inks[k];
            if (k == headInk || t.length > 0.15 * scale || t.length > 1.5 * head->radius)
                continue;
            const Vector2d a = t.points.front(), b = t.points.back();
            if ((b - a).norm() < 0.8 * t.length)
                continue;
            const double ra = (a - head->centre).norm(), rb = (b - head->centre).norm();
            const Vector2d inner = ra < rb ? a : b, outer = ra < rb ? b : a;
            const double rIn = std::min(ra, rb), rOut = std::max(ra, rb);
            if (rIn > 1.35 * head->radius || rIn < 0.5 * head->radius || rOut < 1.15 * head->radius)
                continue;
            const Vector2d out = (outer - inner).normalized();
            if (std::abs(out.x()) < 0.5)
                continue;
            // A nose touches only the head: a short piece of a line that goes on (a neck or
            // an arm drawn in two strokes) has other ink at one of its ends.
            const double reach = StrokeGraph::kJoinDistance * scale;
            bool touches = false;
            for (int other = 0; other < int(inks.size()) && !touches; ++other) {
                if (other == k || other == headInk)
                    continue;
                for (const Vector2d &p : inks[other].points)
                    if ((p - a).norm() < reach || (p - b).norm() < reach) {
                        touches = true;
                        break;
                    }
            }
            if (touches)
                continue;
            facing = out.x() > 0 ? 1 : -1;
            tickInk = k;
            break;
        }

        return tickInk;
    };

    std::optional<Head> head;
    int facing = 0;
    std::optional<Reading> chosen;
    double chosenScore = 0;
    QString reason = Tr::tr("the strokes do not make a stick figure");
    auto readWith = [&](const HeadChoice &choice) {
        int choiceFacing = 0;
        const int tickInk = choice.head ? noseOf(choice.ink, &*choice.head, choiceFacing) : -1;
        std::vector<std::vector<Vector2d>> lines;
        std::vector<Pen> pens;
        for (int k = 0; k < int(inks.size()); ++k)
            if (k != choice.ink && k != tickInk) {
                lines.push_back(inks[k].points);
                pens.push_back(inks[k].pen);
            }
        if (lines.empty()) {
            if (!chosen)
                reason = choice.head ? Tr::tr("only a head is drawn")
                                     : Tr::tr("no lines for a body found");
            return;
        }
        QString why = Tr::tr("the strokes do not make a stick figure");
        Reading r = bestReading(lines, pens, scale, choice.head, why);
        const double score =
            r.figure
                ? r.figure->cost + kHeadLikenessCost * (heads.front().likeness - choice.likeness)
                : 0;
        // The first reading stands (its reason too, when it is no figure) until a figure
        // that scores better comes; a figure too poor to keep gives way to any better one.
        const bool refused = chosen && chosen->figure && chosen->figure->cost > kWorstReading;
        if (chosen && !(r.figure && (!chosen->figure || score < chosenScore ||
                                     (refused && r.figure->cost < chosen->figure->cost))))
            return;
        chosenScore = score;
        reason = why;
        head = choice.head;
        facing = choiceFacing;
        chosen = std::move(r);
    };
    for (const HeadChoice &choice : heads)
        readWith(choice);
    // No head at all, when the best reading with a head-like stroke taken for the head is no
    // figure or a poor one (an arm missing, ink unexplained): a loop can be arms (hands on the
    // hips, raised arms joined) on a figure drawn without a head. Not when that stroke is all
    // there is: "only a head is drawn" tells the user more than any reading of it as a body.
    if (heads.front().head && chosen && (!chosen->figure || chosen->figure->cost > kPoorReading))
        readWith({});
    if (!chosen)
        return R::failure(reason);
    const Reading &reading = *chosen;
    const std::optional<FigureFit::Candidate> &best = reading.figure;
    const StrokeGraph &graph = *reading.graph;
    // A reading this poor (an arm taken for a leg, most of the ink unexplained) is no
    // figure: better the reason than a wrong skeleton.
    if (!best || best->cost > kWorstReading)
        return R::failure(reason);

    RecognisedFigure figure;
    figure.facing = facing;
    figure.headDrawn = head.has_value();
    auto set = [&](StickJoint j, const Vector2d &p) { figure.joints[toIndex(j)] = p; };
    const Vector2d neck = graph.nodes()[best->neckNode].position;
    const Vector2d pelvis = graph.nodes()[best->pelvisNode].position;
    set(StickJoint::Neck, neck);
    set(StickJoint::LeftShoulder, neck);
    set(StickJoint::RightShoulder, neck);
    set(StickJoint::Pelvis, pelvis);
    set(StickJoint::LeftHip, pelvis);
    set(StickJoint::RightHip, pelvis);
    if (head) {
        set(StickJoint::Head, head->centre);
    } else if (!best->neck.edges.empty()) {
        // Along the neck line, and at least as far as a head's centre is above the neck: a
        // short line up from the shoulders is more often the trunk drawn on past them than a
        // neck that ends at the head's centre.
        const Vector2d top = graph.nodes()[best->neck.end()].position;
        const double reach = std::max((top - neck).norm(), kHeadAboveNeck * (neck - pelvis).norm());
        set(StickJoint::Head, neck + reach * (top - neck).normalized());
        figure.guesses << Tr::tr("head (not drawn): at the end of the neck line");
    } else {
        set(StickJoint::Head, neck + kHeadAboveNeck * (neck - pelvis));
        figure.guesses << Tr::tr("head (not drawn): above the neck");
    }

    // Which drawn limb of a pair is the figure's left: the left-limb pen says so; without
    // it the choice is arbitrary (the lifter tries both), made as a front view would show it.
    auto assign = [&](const std::vector<Branch> &pair, StickJoint leftMiddle,
                      StickJoint rightMiddle, StickJoint leftEnd, StickJoint rightEnd,
                      double proportion, const QString &leftName, const QString &rightName,
                      bool &known) {
        int left =
            graph.nodes()[pair[0].end()].position.x() >= graph.nodes()[pair[1].end()].position.x()
                ? 0
                : 1;
        known = false;
        const double l0 = pair[0].leftInk / std::max(pair[0].length, 1e-9);
        const double l1 = pair[1].leftInk / std::max(pair[1].length, 1e-9);
        if (std::max(l0, l1) > 0.5 && std::min(l0, l1) < 0.5) {
            left = l0 > l1 ? 0 : 1;
            known = true;
        }
        for (int side = 0; side < 2; ++side) {
            const Branch &b = pair[size_t(side == 0 ? left : 1 - left)];
            bool guessed = false;
            set(side == 0 ? leftMiddle : rightMiddle,
                middleJoint(graph, b, proportion, scale, guessed));
            set(side == 0 ? leftEnd : rightEnd, graph.edges()[b.edges.back()].inkAt(b.end()));
            if (guessed)
                figure.guesses << (side == 0 ? leftName : rightName);
        }
    };
    if (best->arms.size() == 2) {
        assign(best->arms, StickJoint::LeftElbow, StickJoint::RightElbow, StickJoint::LeftWrist,
               StickJoint::RightWrist, kElbowAlongArm,
               Tr::tr("left elbow (straight arm): placed by proportion"),
               Tr::tr("right elbow (straight arm): placed by proportion"), figure.armSidesKnown);
    } else if (best->arms.size() == 1) {
        // One arm drawn: in a side view the other is behind it.
        bool guessed = false;
        const Branch &arm = best->arms[0];
        const Vector2d elbow = middleJoint(graph, arm, kElbowAlongArm, scale, guessed);
        const Vector2d wrist = graph.edges()[arm.edges.back()].inkAt(arm.end());
        set(StickJoint::LeftElbow, elbow);
        set(StickJoint::RightElbow, elbow);
        set(StickJoint::LeftWrist, wrist);
        set(StickJoint::RightWrist, wrist);
        figure.guesses << Tr::tr("one arm drawn: the other is taken to be behind it");
    } else {
        // No arm apart from the trunk: they hang along it, as a side view draws them.
        const Vector2d down = pelvis - neck;
        for (StickJoint j : {StickJoint::LeftElbow, StickJoint::RightElbow})
            set(j, neck + kHangingElbow * down);
        for (StickJoint j : {StickJoint::LeftWrist, StickJoint::RightWrist})
            set(j, neck + kHangingWrist * down);
        figure.guesses << Tr::tr("no arms drawn: they are taken to hang along the body");
    }
    assign(best->legs, StickJoint::LeftKnee, StickJoint::RightKnee, StickJoint::LeftAnkle,
           StickJoint::RightAnkle, kKneeAlongLeg,
           Tr::tr("left knee (straight leg): placed by proportion"),
           Tr::tr("right knee (straight leg): placed by proportion"), figure.legSidesKnown);

    figure.figureHeight = sketchFigureHeight(figure.joints);
    figure.confidence = std::exp(-best->cost);
    return figure;
}

} // namespace ms

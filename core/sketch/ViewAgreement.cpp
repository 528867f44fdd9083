#include "sketch/ViewAgreement.h"

#include "database/MotionDatabase.h"
#include "sketch/DrawingView.h"
#include "sketch/PoseLifter.h"

#include <algorithm>
#include <cmath>

namespace ms {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

const std::vector<DrawingView> &views()
{
    // Finer than the lifter's: only a few poses are compared here, and the view is the point.
    // Pitches span the synthesiser's -20..30 degrees.
    static const std::vector<DrawingView> all =
        DrawingView::ring(48, {-0.35, -0.17, 0.0, 0.17, 0.35, 0.52});
    return all;
}

// Those of views() from above or level.
const std::vector<DrawingView> &viewsFromAbove()
{
    static const std::vector<DrawingView> above = [] {
        std::vector<DrawingView> out;
        for (const DrawingView &view : views())
            if (view.pitch >= 0)
                out.push_back(view);
        return out;
    }();
    return above;
}

int rowOfFrame(const DatabaseMotion &motion, int frame)
{
    const auto it = std::lower_bound(motion.keyframes.begin(), motion.keyframes.end(), frame);
    if (it == motion.keyframes.end() || *it != frame)
        return -1;
    return motion.firstKeyframe + int(it - motion.keyframes.begin());
}

} // namespace

ViewAgreement::ViewAgreement(const std::vector<RecognizedFigure> &drawings,
                             const std::vector<double> &floors, bool fromAbove)
    : m_fromAbove(fromAbove)
{
    for (size_t i = 0; i < drawings.size(); ++i)
        m_floors.push_back(std::max(kMinFloor, i < floors.size() ? floors[i] : 0.0));
    for (const RecognizedFigure &figure : drawings) {
        std::vector<Drawing> readings;
        const std::vector<PoseLifter::SideDrawing> sides = PoseLifter::sideDrawings(figure);
        const std::vector<std::vector<int>> hidden = PoseLifter::sideHiddenJoints(figure);
        const std::vector<std::pair<bool, bool>> swaps = PoseLifter::sideSwaps(figure);
        for (size_t r = 0; r < sides.size(); ++r) {
            Drawing d{sides[r], hidden[r], swaps[r].first, swaps[r].second};
            double norm = 0;
            for (const Vector2d &p : d.joints)
                norm += p.squaredNorm();
            if (norm <= 0)
                continue;
            for (Vector2d &p : d.joints)
                p /= std::sqrt(norm);
            readings.push_back(d);
        }
        m_drawings.push_back(std::move(readings));
    }
}

double ViewAgreement::cost(const MotionDatabase &database, const SearchResult &result) const
{
    return fits(database, result).oneView;
}

double ViewAgreement::costFromEachView(const MotionDatabase &database,
                                       const SearchResult &result) const
{
    return fits(database, result).eachView;
}

ViewAgreement::Fits ViewAgreement::fits(const MotionDatabase &database,
                                        const SearchResult &result) const
{
    if (m_drawings.empty() || !database.hasPoses())
        return {}; // nothing to judge by: the search's own ranking stands
    const DatabaseMotion &motion = database.motion(result.motion);
    struct Matched
    {
        const std::vector<Drawing> *readings;
        std::array<Vector3d, kSketchJointCount> pose; // pelvis at the origin
        double floor;
        Seen seen;
    };
    std::vector<Matched> matched;
    std::vector<bool> inResult(m_drawings.size(), false);
    // Poses are kept in each keyframe's body frame; turned back by the body's heading (against
    // the first matched keyframe's) they stand as in the scene, where one camera saw them all.
    int firstRow = -1;
    for (const auto &[keyframe, frame] : result.matches) {
        if (keyframe >= 0 && keyframe < int(m_drawings.size()))
            inResult[size_t(keyframe)] = true;
        const int row = rowOfFrame(motion, frame);
        if (keyframe < 0 || keyframe >= int(m_drawings.size()) || row < 0 ||
            m_drawings[size_t(keyframe)].empty())
            continue;
        if (firstRow < 0)
            firstRow = row;
        const StickPose pose = asDrawn(database.keyframePose(row, firstRow));
        Matched m{&m_drawings[size_t(keyframe)], {}, m_floors[size_t(keyframe)], {}};
        m.seen.keyframe = keyframe;
        m.seen.frame = frame;
        m.seen.referenceRow = firstRow;
        for (int k = 0; k < kSketchJointCount; ++k)
            m.pose[k] = pose[toIndex(kSketchJoints[k])] - pose[toIndex(StickJoint::Pelvis)];
        matched.push_back(m);
    }
    double unmatched = 0;
    for (size_t i = 0; i < m_drawings.size(); ++i)
        if (!inResult[i])
            unmatched += kUnmatched / m_floors[i];
    const std::vector<DrawingView> &ring = m_fromAbove ? viewsFromAbove() : views();
    std::vector<double> together(ring.size(), 0.0);
    // The reading each keyframe is best seen under from each view.
    std::vector<std::vector<int>> readingFrom(matched.size(), std::vector<int>(ring.size(), 0));
    const auto seenFrom = [&](size_t i, size_t v) {
        Seen seen = matched[i].seen;
        const Drawing &d = (*matched[i].readings)[size_t(readingFrom[i][v])];
        seen.view = ring[v];
        seen.swapArms = d.swapArms;
        seen.swapLegs = d.swapLegs;
        return seen;
    };
    Fits out;
    double apart = 0;
    for (size_t i = 0; i < matched.size(); ++i) {
        const Matched &m = matched[i];
        double alone = 1e30;
        size_t best = 0;
        for (size_t v = 0; v < ring.size(); ++v) {
            const DrawingView &view = ring[v];
            std::array<Vector2d, kSketchJointCount> projected;
            double total = 0;
            for (int k = 0; k < kSketchJointCount; ++k) {
                projected[k] = {view.right.dot(m.pose[k]), view.up.dot(m.pose[k])};
                total += projected[k].squaredNorm();
            }
            // 1 - cos^2 of the angle between drawing and projection, as the lifter measures.
            double residual = 1;
            for (size_t r = 0; r < m.readings->size(); ++r) {
                const Drawing &d = (*m.readings)[r];
                double norm = total;
                for (const int k : d.hidden)
                    norm -= projected[size_t(k)].squaredNorm();
                if (norm <= 1e-12)
                    continue;
                double dot = 0;
                for (int k = 0; k < kSketchJointCount; ++k)
                    dot += d.joints[k].dot(projected[k]);
                if (dot > 0 && 1 - dot * dot / norm < residual) {
                    residual = 1 - dot * dot / norm;
                    readingFrom[i][v] = int(r);
                }
            }
            // In units of the drawing's own floor: a rough drawing, which no pose fits well,
            // says less about which pose it is than a neat one.
            together[v] += residual / m.floor;
            if (residual / m.floor < alone) {
                alone = residual / m.floor;
                best = v;
            }
        }
        apart += alone;
        out.seenInEach.push_back(seenFrom(i, best));
    }
    const double keyframes = double(m_drawings.size());
    const auto oneView = std::min_element(together.begin(), together.end());
    const double one = matched.empty() ? 0 : *oneView;
    for (size_t i = 0; i < matched.size(); ++i)
        out.seenInOne.push_back(seenFrom(i, size_t(oneView - together.begin())));
    out.oneView = (one + unmatched) / keyframes;
    out.eachView = (apart + unmatched) / keyframes;
    return out;
}

bool ViewAgreement::drawnFromOneView(const std::vector<Fits> &best)
{
    if (best.empty())
        return true;
    double closest = 1e30;
    for (const Fits &f : best)
        closest = std::min(closest, (f.oneView + kRatioFloor) / (f.eachView + kRatioFloor));
    return closest <= kCutRatio;
}

std::vector<ViewAgreement::Judgement>
ViewAgreement::judge(const MotionDatabase &database, const std::vector<SearchResult> &results) const
{
    std::vector<Fits> all;
    for (const SearchResult &r : results)
        all.push_back(fits(database, r));
    // Whether the storyboard was drawn from one camera is told by the results the search
    // likes best, and then holds for every result alike: judged each on its own, a result
    // whose poses fit a view per keyframe would always look better than one camera's.
    const std::vector<Fits> best(all.begin(),
                                 all.begin() + std::min<ptrdiff_t>(ptrdiff_t(all.size()), kJudges));
    const bool oneView = drawnFromOneView(best);
    std::vector<Judgement> judged;
    for (Fits &f : all)
        judged.push_back(oneView ? Judgement{f.oneView, std::move(f.seenInOne)}
                                 : Judgement{f.eachView, std::move(f.seenInEach)});
    return judged;
}

void ViewAgreement::rescore(const MotionDatabase &database,
                            std::vector<SearchResult> &results) const
{
    const std::vector<Judgement> judged = judge(database, results);
    for (size_t i = 0; i < results.size(); ++i)
        results[i].cost += kWeight * judged[i].cost;
}

} // namespace ms

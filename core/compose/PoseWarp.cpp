#include "compose/PoseWarp.h"

#include "compose/FootContact.h"
#include "compose/FootHold.h"
#include "compose/LegIk.h"
#include "compose/TransitionQuality.h"
#include "motion/ForwardKinematics.h"
#include "sketch/Sketch.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(ms::PoseWarp)
};

// One frame of the clip, turned joint by joint in world space.
class Poser
{
public:
    Poser(const Motion &clip, int frame) : m_pose(clip.skeleton(), clip.fps(), 1)
    {
        for (int j = 0; j < clip.jointCount(); ++j) {
            m_pose.rotation(0, j) = clip.rotation(frame, j);
            m_pose.translation(0, j) = clip.translation(frame, j);
        }
        refresh();
    }

    const Motion &pose() const { return m_pose; }
    Vector3d at(int joint) const { return m_world.positions[size_t(joint)]; }

    // Turns joint (and all below it) by q, a rotation in world space about the joint.
    void turn(int joint, const Quaterniond &q)
    {
        const int parent = m_pose.skeleton().joint(joint).parent;
        const Quaterniond above =
            parent < 0 ? Quaterniond::Identity() : m_world.rotations[size_t(parent)];
        m_pose.rotation(0, joint) =
            (above.conjugate() * q * above * m_pose.rotation(0, joint)).normalized();
        refresh();
    }

private:
    void refresh() { computeWorldPose(m_pose, 0, m_world); }

    Motion m_pose;
    WorldPose m_world;
};

// Where a bone from pivot should point so that its tip shows at `target` (the picture's
// coordinates) with its length kept: the depth the picture leaves open on the side of the
// camera the clip has the tip, or none when the target is out of the bone's reach.
Vector3d aimed(const DrawingFit &view, const Vector3d &pivot, const Vector3d &tip,
               const Vector2d &target)
{
    const Vector3d bone = tip - pivot;
    const double length = bone.norm();
    Vector2d across = target - view.project(pivot);
    const double reach = across.norm();
    double depth = 0;
    if (reach >= length)
        across *= length / std::max(reach, 1e-12);
    else
        depth = std::copysign(std::sqrt(length * length - reach * reach), bone.dot(view.toward));
    return across.x() * view.right + across.y() * view.up + depth * view.toward;
}

void aim(Poser &poser, const DrawingFit &view, int joint, const Vector3d &tip,
         const Vector2d &target)
{
    const Vector3d pivot = poser.at(joint);
    if ((tip - pivot).norm() < 1e-9)
        return;
    poser.turn(joint, Quaterniond::FromTwoVectors(tip - pivot, aimed(view, pivot, tip, target)));
}

// Turns a limb about the line from its root to its end, which keeps where the end is and how
// far the limb bends, until its middle joint shows `across` to the side of that line (signed,
// to the left of the line from root to end, in world units): how a limb drawn too straight for
// a corner still tells where its bend shows. Of the two turns that do so the smaller, and no
// more than kMostSwivel; the end joint keeps its way in the world.
void swivel(Poser &poser, const DrawingFit &view, int root, int middle, int end, double across)
{
    const Vector3d base = poser.at(root);
    const Vector3d axis = (poser.at(end) - base).normalized();
    const Vector2d line = view.project(poser.at(end)) - view.project(base);
    if (!axis.allFinite() || line.norm() < 1e-9)
        return;
    const Vector2d left = Vector2d(-line.y(), line.x()).normalized();
    Vector3d side = left.x() * view.right + left.y() * view.up;
    side = (side - side.dot(axis) * axis).normalized();
    const Vector3d other = axis.cross(side);
    Vector3d bend = poser.at(middle) - base;
    bend -= bend.dot(axis) * axis;
    const double radius = bend.norm();
    if (radius < 1e-9 || !side.allFinite())
        return;
    const double now = std::atan2(bend.dot(other), bend.dot(side));
    const double wanted = std::acos(std::clamp(across / radius, -1.0, 1.0));
    auto turnTo = [&](double angle) { return std::remainder(angle - now, 2 * std::numbers::pi); };
    const double a = turnTo(wanted), b = turnTo(-wanted);
    const double turn = std::clamp(std::abs(a) <= std::abs(b) ? a : b, -PoseWarp::kMostSwivel,
                                   PoseWarp::kMostSwivel);
    const Quaterniond q(Eigen::AngleAxisd(turn, axis));
    poser.turn(root, q);
    // The hand or foot keeps the way it faces: the turn is the limb's, not the toes' or fingers'.
    poser.turn(end, q.conjugate());
}

// The joints between the pelvis and the neck, lowest first: the spine a drawn trunk bends.
std::vector<int> spineOf(const Skeleton &skeleton, const HumanoidMap &map)
{
    std::vector<int> chain;
    const int pelvis = map.joint(StickJoint::Pelvis);
    for (int j = skeleton.joint(map.joint(StickJoint::Neck)).parent; j >= 0;
         j = skeleton.joint(j).parent) {
        if (j == pelvis) {
            std::reverse(chain.begin(), chain.end());
            return chain;
        }
        chain.push_back(j);
    }
    return {}; // the neck does not hang below the pelvis: leave the trunk as it is
}

// Bends one key's pose until its joints show where the drawing has them. Each joint is aimed
// at where the drawing has it from the joint it is drawn from (the neck for an elbow, the
// pelvis for a knee), as that joint now shows: a trunk drawn longer than the skeleton's, which
// no bend can reach, then shifts the limbs drawn from it with it rather than tearing them.
void bend(Poser &poser, const HumanoidMap &map, const std::vector<int> &spine,
          const DrawingFit &view, const DrawingFit::Key &key, double height)
{
    using S = StickJoint;
    const DrawnPose &drawing = key.drawing;
    auto shown = [&](S j) { return view.project(poser.at(map.joint(j))); };
    // Where joint j is drawn, from where `from` now shows.
    auto target = [&](S j, S from) {
        return Vector2d(shown(from) + (drawing.at(j) - drawing.at(from)) / key.scale);
    };
    auto drawn = [&](S j) { return drawing.weight(j) > 0; };

    const int neck = map.joint(S::Neck);
    if (drawn(S::Neck) && !spine.empty()) {
        const Vector3d pelvis = poser.at(map.joint(S::Pelvis));
        const Vector3d want =
            pelvis + aimed(view, pelvis, poser.at(neck), target(S::Neck, S::Pelvis));
        // Shared out along the spine, and again, so that a chain of several joints bends as a
        // back does and the neck ends where it is drawn.
        for (int pass = 0; pass < 3; ++pass)
            for (size_t i = 0; i < spine.size(); ++i) {
                const Vector3d pivot = poser.at(spine[i]);
                if ((want - pivot).norm() < 1e-9 || (poser.at(neck) - pivot).norm() < 1e-9)
                    continue;
                const Quaterniond q =
                    Quaterniond::FromTwoVectors(poser.at(neck) - pivot, want - pivot);
                poser.turn(spine[i],
                           Quaterniond::Identity().slerp(1.0 / double(spine.size() - i), q));
            }
    }
    if (drawn(S::Head)) {
        const Vector3d up = poser.at(map.joint(S::Head)) - poser.at(neck);
        if (up.norm() > 1e-9)
            aim(poser, view, neck, poser.at(neck) + up.normalized() * kDrawnHeadDistance * height,
                target(S::Head, S::Neck));
    }
    // Limbs as drawn: from the neck (shoulders) or the pelvis (hips), then the middle joint.
    const S limbs[4][4] = {{S::LeftShoulder, S::LeftElbow, S::LeftWrist, S::Neck},
                           {S::RightShoulder, S::RightElbow, S::RightWrist, S::Neck},
                           {S::LeftHip, S::LeftKnee, S::LeftAnkle, S::Pelvis},
                           {S::RightHip, S::RightKnee, S::RightAnkle, S::Pelvis}};
    for (const auto &limb : limbs) {
        const int root = map.joint(limb[0]), middle = map.joint(limb[1]), end = map.joint(limb[2]);
        if (drawn(limb[1])) {
            aim(poser, view, root, poser.at(middle), target(limb[1], limb[3]));
            if (drawn(limb[2]))
                aim(poser, view, middle, poser.at(end), target(limb[2], limb[1]));
        } else if (drawn(limb[2])) {
            // A limb drawn too straight for its elbow or knee to be read says nothing of how
            // far it bends: it turns whole, as the clip bends it, to point its end where it is
            // drawn. Where the recogniser put the middle joint still says on which side of
            // the line, and how far, the bend shows (the limb's shown length for the drawn
            // one's): most often, that it hardly shows, the bend being in the depth.
            aim(poser, view, root, poser.at(end), target(limb[2], limb[3]));
            const Vector2d from = drawing.at(limb[3]), line = drawing.at(limb[2]) - from;
            const double shownLength =
                (view.project(poser.at(end)) - view.project(poser.at(root))).norm();
            if (line.norm() > 1e-9) {
                const Vector2d left = Vector2d(-line.y(), line.x()) / line.norm();
                swivel(poser, view, root, middle, end,
                       (drawing.at(limb[1]) - from).dot(left) / line.norm() * shownLength);
            }
        }
    }
}

Quaterniond fromRotationVector(const Vector3d &v)
{
    const double angle = v.norm();
    return angle < 1e-12 ? Quaterniond::Identity()
                         : Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

Vector3d rotationVector(const Quaterniond &q)
{
    const Eigen::AngleAxisd a(q.normalized());
    return a.angle() * a.axis();
}

} // namespace

std::vector<double> PoseWarp::keyWeights(const std::vector<int> &keys,
                                         const std::vector<double> &reaches, double f)
{
    std::vector<double> out(keys.size(), 0.0);
    if (keys.empty())
        return out;
    struct Point
    {
        double t;
        int key; // -1: a point where every weight is 0
    };
    std::vector<Point> points;
    for (size_t i = 0; i < keys.size(); ++i) {
        if (i == 0 || keys[i] - keys[i - 1] > reaches[i - 1] + reaches[i]) {
            if (i > 0)
                points.push_back({keys[i - 1] + reaches[i - 1], -1});
            points.push_back({keys[i] - reaches[i], -1});
        }
        points.push_back({double(keys[i]), int(i)});
    }
    points.push_back({keys.back() + reaches.back(), -1});
    if (f <= points.front().t || f >= points.back().t)
        return out;
    size_t a = 0;
    while (points[a + 1].t < f)
        ++a;
    const Point &p0 = points[a], &p1 = points[a + 1];
    const double h = p1.t - p0.t;
    const double s = (f - p0.t) / h;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h01 = 1 - h00;
    const double h10 = s * s * s - 2 * s * s + s, h11 = s * s * s - s * s;
    // Catmull-Rom slopes at the keys, flat where the weights are 0.
    auto slope = [&](size_t i, int key) {
        if (points[i].key < 0)
            return 0.0;
        const double before = points[i - 1].key == key, after = points[i + 1].key == key;
        return (after - before) / (points[i + 1].t - points[i - 1].t);
    };
    for (size_t k = 0; k < keys.size(); ++k) {
        const double v0 = p0.key == int(k), v1 = p1.key == int(k);
        out[k] = h00 * v0 + h01 * v1 + h * (h10 * slope(a, int(k)) + h11 * slope(a + 1, int(k)));
    }
    return out;
}

Result<PoseWarp::Warped> PoseWarp::warped(const Motion &clip, const HumanoidMap &map,
                                          const std::vector<int> &keys,
                                          const std::vector<DrawnPose> &drawings, double follow)
{
    return warped(clip, map, keys, drawings, std::vector<double>(keys.size(), follow));
}

Result<PoseWarp::Warped> PoseWarp::warped(const Motion &clip, const HumanoidMap &map,
                                          const std::vector<int> &keys,
                                          const std::vector<DrawnPose> &drawings,
                                          const std::vector<double> &follows)
{
    using R = Result<Warped>;
    if (keys.size() != drawings.size() || keys.size() != follows.size())
        return R::failure(
            Tr::tr("%1 keys need as many drawings, not %2").arg(keys.size()).arg(drawings.size()));
    for (size_t i = 0; i < keys.size(); ++i)
        if (keys[i] < 0 || keys[i] >= clip.frameCount() || (i > 0 && keys[i] <= keys[i - 1]))
            return R::failure(Tr::tr("key %1 (frame %2) is not a later frame of the clip")
                                  .arg(i + 1)
                                  .arg(keys[i]));
    Warped out;
    out.motion = clip;
    std::vector<StickPose> poses;
    for (const int key : keys)
        poses.push_back(map.stickPose(worldPositions(clip, key)));
    out.fit = DrawingFit::best(poses, drawings);
    std::vector<double> follow;
    for (const double f : follows)
        follow.push_back(std::clamp(f, 0.0, 1.0));
    if (keys.empty() || *std::max_element(follow.begin(), follow.end()) <= 0)
        return out;

    // Each key's offsets: per joint, the turn in its parent's frame, as a rotation vector.
    const int joints = clip.jointCount();
    const std::vector<int> spine = spineOf(clip.skeleton(), map);
    const std::array<int, 2> ankles = FootContact::ankles(map);
    double ground = 1e300;
    for (int f = 0; f < clip.frameCount(); ++f) {
        const std::vector<Vector3d> p = worldPositions(clip, f);
        ground = std::min({ground, p[size_t(ankles[0])].y(), p[size_t(ankles[1])].y()});
    }
    // A storyboard may cut to another camera between keyframes: a drawing that its own view
    // explains far better than the segment's one view is followed from its own.
    const std::vector<DrawingFit> own = DrawingFit::each(poses, drawings);
    // (Zero for keys with nothing drawn: Eigen leaves a vector uninitialised.)
    std::vector<std::vector<Vector3d>> offsets(
        keys.size(), std::vector<Vector3d>(size_t(joints), Vector3d::Zero()));
    std::vector<double> lift(keys.size(), 0.0);
    // How far each key's change moves a joint, for how slowly it must fade.
    std::vector<double> moved(keys.size(), 0.0);
    for (size_t i = 0; i < keys.size(); ++i) {
        const bool ownView = own[i].keys[0].error < kOwnViewGain * out.fit.keys[i].error;
        const DrawingFit &view = ownView ? own[i] : out.fit;
        const DrawingFit::Key &key = ownView ? own[i].keys[0] : out.fit.keys[i];
        if (!key.drawing.drawn() || key.scale <= 0)
            continue;
        const double height = bodyHeight(poses[i]);
        Poser poser(clip, keys[i]);
        bend(poser, map, spine, view, key, height);
        Motion followed = poser.pose();
        for (int j = 0; j < joints; ++j) {
            const Quaterniond turn =
                poser.pose().rotation(0, j) * clip.rotation(keys[i], j).conjugate();
            offsets[i][size_t(j)] = follow[i] * rotationVector(turn);
            out.largestChange =
                std::max(out.largestChange, offsets[i][size_t(j)].norm() * 180 / std::numbers::pi);
            followed.rotation(0, j) =
                (fromRotationVector(offsets[i][size_t(j)]) * clip.rotation(keys[i], j))
                    .normalized();
        }
        // The root follows the supporting leg: the lower foot, when it is on the ground, stays
        // at its height however the drawing bends the legs.
        const std::vector<Vector3d> before = worldPositions(clip, keys[i]);
        const std::vector<Vector3d> after = worldPositions(followed, 0);
        const size_t support =
            before[size_t(ankles[0])].y() <= before[size_t(ankles[1])].y() ? 0 : 1;
        const int ankle = ankles[support];
        if (before[size_t(ankle)].y() - ground <= FootContact::kHeight * height)
            lift[i] = before[size_t(ankle)].y() - after[size_t(ankle)].y();
        for (size_t j = 0; j < before.size(); ++j)
            moved[i] = std::max(moved[i], (after[j] - before[j]).norm() + std::abs(lift[i]));
    }
    // A smoothstep fade over r frames moves a joint at most 1.5 moved / r per frame.
    const double fastest = largestStep(clip);
    std::vector<double> reaches;
    for (const double m : moved)
        reaches.push_back(std::clamp(fastest > 0 ? 1.5 * m / (kFadeSpeedShare * fastest) : 0.0,
                                     std::max(1.0, kReachSeconds * clip.fps()),
                                     std::max(1.0, kLongestReachSeconds * clip.fps())));

    int first = clip.frameCount(), last = -1;
    for (int f = 0; f < clip.frameCount(); ++f) {
        const std::vector<double> w = keyWeights(keys, reaches, f);
        bool touched = false;
        for (int j = 0; j < joints; ++j) {
            Vector3d v = Vector3d::Zero();
            for (size_t i = 0; i < keys.size(); ++i)
                v += w[i] * offsets[i][size_t(j)];
            if (v.squaredNorm() == 0)
                continue;
            out.motion.rotation(f, j) = (fromRotationVector(v) * clip.rotation(f, j)).normalized();
            touched = true;
        }
        for (size_t i = 0; i < keys.size(); ++i)
            out.motion.rootTranslation(f).y() += w[i] * lift[i];
        if (touched) {
            first = std::min(first, f);
            last = f;
        }
    }

    if (last < 0)
        return out;
    // The offsets are right at the keys; added to the clip's own bend between them they can
    // bend a knee backwards. (Elbows are left as they are: how an arm bends is less sure from
    // a clip, and holding them so made hands leap.) Once before the feet are held, so that the
    // hold bends knees that point the right way, and once after, for what its reach undid.
    const std::array<LegJoints, 2> legs = legsOf(map);
    const std::array<Vector3d, 2> knees = kneeBendsOf(clip, legs);
    // (A knee folded up past itself, as in the clip, stays folded.)
    std::vector<std::array<double, 2>> clipBends(size_t(last - first + 1));
    for (int f = first; f <= last; ++f)
        for (size_t side = 0; side < 2; ++side)
            clipBends[size_t(f - first)][side] = hingeAngle(clip, f, legs[side], knees[side]);
    auto kneesForward = [&](double least) {
        for (int f = first; f <= last; ++f)
            for (size_t side = 0; side < 2; ++side)
                if (const double clipBend = clipBends[size_t(f - first)][side];
                    !std::isnan(clipBend))
                    keepHingeBendingForward(out.motion, f, legs[side], knees[side], least, least,
                                            clipBend);
    };
    kneesForward(kLeastBend);
    // Feet the clip plants stay planted: the offsets turn the legs a little differently from
    // frame to frame, which would make a standing foot slide.
    FootHold::hold(
        out.motion, clip, map, keys,
        [&](int f) {
            double sum = 0;
            for (const double w : keyWeights(keys, reaches, f))
                sum += std::abs(w);
            return sum;
        },
        first, last, knees, fastest);
    // (Only just bent: the hold straightens a leg to reach, and easing that back to a few
    // degrees would lift the foot it holds.)
    kneesForward(kLeastBend / 8);
    return out;
}

} // namespace ms

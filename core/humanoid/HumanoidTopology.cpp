// Finds the stick joints from the shape of the hierarchy when the names say nothing
// ("joint17", a rig in another language). A humanoid has two hubs: the pelvis, where two
// similar legs and the spine meet, and the chest, where two similar arms and the neck meet.

#include "humanoid/HumanoidDetection.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace ms::detail {

namespace {

// Tr::tr, not a free tr(): lupdate files a call under the class it sits in unless the
// context comes from Q_DECLARE_TR_FUNCTIONS, and then its translation would never be found.
struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(HumanoidMap)
};

struct Shape
{
    const Skeleton &skeleton;
    const std::vector<Eigen::Vector3d> &pose;
    std::vector<std::vector<int>> children;
    std::vector<double> reach; // longest bone path from a joint down to a leaf

    Shape(const Skeleton &s, const std::vector<Eigen::Vector3d> &p) : skeleton(s), pose(p)
    {
        const int n = s.jointCount();
        children.resize(n);
        reach.assign(n, 0.0);
        for (int j = 0; j < n; ++j)
            if (s.joint(j).parent >= 0)
                children[s.joint(j).parent].push_back(j);
        for (int j = n - 1; j >= 0; --j)
            for (int c : children[j])
                reach[j] = std::max(reach[j], reach[c] + bone(c));
    }

    double bone(int child) const
    {
        return (pose[child] - pose[skeleton.joint(child).parent]).norm();
    }
    double branchReach(int child) const { return bone(child) + reach[child]; }

    // The joints of a branch, from its first joint down the longest path to a leaf.
    std::vector<int> chain(int first) const
    {
        std::vector<int> joints{first};
        for (int j = first; !children[j].empty();) {
            j = *std::max_element(children[j].begin(), children[j].end(),
                                  [&](int a, int b) { return branchReach(a) < branchReach(b); });
            joints.push_back(j);
        }
        return joints;
    }

    // Joints of a chain where bones of nonzero length start, so that coincident helper joints
    // (an ASF hip joint of length zero, a twist bone) do not count as segments.
    std::vector<int> corners(const std::vector<int> &c, double minBone) const
    {
        std::vector<int> out{c.front()};
        for (size_t i = 1; i < c.size(); ++i)
            if ((pose[c[i]] - pose[out.back()]).norm() > minBone)
                out.push_back(c[i]);
        return out;
    }
};

// The limb's upper and lower bone: the longest pair of consecutive segments in a human's
// proportions (upper arm and thigh about as long as forearm and shin, neither short against
// the limb's longest bone) with a remainder (hand or foot) shorter than the lower bone. This
// skips a clavicle or hip joint before the limb and a hand or foot after it.
bool limbJoints(const Shape &shape, const std::vector<int> &chainJoints, double minBone, int &upper,
                int &middle, int &lower)
{
    const std::vector<int> c = shape.corners(chainJoints, minBone);
    auto length = [&](size_t a, size_t b) { return (shape.pose[c[b]] - shape.pose[c[a]]).norm(); };
    double longest = 0;
    for (size_t i = 0; i + 1 < c.size(); ++i)
        longest = std::max(longest, length(i, i + 1));
    double best = 0;
    for (size_t i = 0; i + 2 < c.size(); ++i) {
        const double upperBone = length(i, i + 1), lowerBone = length(i + 1, i + 2);
        double rest = 0;
        for (size_t k = i + 2; k + 1 < c.size(); ++k)
            rest += length(k, k + 1);
        const double ratio = upperBone / lowerBone;
        if (rest >= lowerBone || ratio < 0.75 || ratio > 1.7 || upperBone < 0.4 * longest ||
            lowerBone < 0.4 * longest)
            continue;
        if (upperBone + lowerBone > best) {
            best = upperBone + lowerBone;
            upper = c[i];
            middle = c[i + 1];
            lower = c[i + 2];
        }
    }
    return best > 0;
}

// The branches leaving a joint (its children with something below them), longest first.
std::vector<int> branchesOf(const Shape &shape, int joint, double minReach)
{
    std::vector<int> branches;
    for (int c : shape.children[joint])
        if (shape.branchReach(c) > minReach)
            branches.push_back(c);
    std::sort(branches.begin(), branches.end(),
              [&](int a, int b) { return shape.branchReach(a) > shape.branchReach(b); });
    return branches;
}

bool similar(double a, double b)
{
    return std::min(a, b) >= 0.7 * std::max(a, b);
}

// A hub: a joint where a pair of similar limbs (legs or arms) leaves beside one odd branch
// (the spine or the neck).
struct Hub
{
    int joint = -1;
    int odd = -1;
    int pair[2] = {-1, -1};
};

bool isBelow(const Skeleton &s, int ancestor, int joint)
{
    for (int p = joint; p >= 0; p = s.joint(p).parent)
        if (p == ancestor)
            return true;
    return false;
}

} // namespace

std::optional<StickJointIndices>
matchTopology(const Skeleton &skeleton, const std::vector<Eigen::Vector3d> &pose, QString *why)
{
    if (skeleton.jointCount() < kStickJointCount) {
        *why = Tr::tr("%1 joints are too few for a body").arg(skeleton.jointCount());
        return std::nullopt;
    }
    const Shape shape(skeleton, pose);
    Eigen::Vector3d low = pose.front(), high = pose.front();
    for (const Eigen::Vector3d &p : pose) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    const double size = (high - low).norm();
    if (size <= 0) {
        *why = Tr::tr("every joint sits at the same place");
        return std::nullopt;
    }
    const double longBranch = 0.15 * size;
    for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
        int longOnes = 0;
        for (int c : shape.children[joint])
            longOnes += shape.branchReach(c) > longBranch;
        if (longOnes > 3) {
            *why = Tr::tr("%1 long limbs meet at \"%2\"")
                       .arg(longOnes)
                       .arg(skeleton.joint(joint).name);
            return std::nullopt;
        }
    }
    // The pelvis: the joint nearest the root where two similar legs leave beside a spine that
    // leads to the chest; the chest: the first joint up that spine where two similar arms, not
    // much shorter than the legs, leave beside a neck. Lengths are compared with the legs
    // rather than with the whole skeleton, whose extent a far-away ground joint can inflate.
    Hub pelvisHub, chestHub;
    for (int p = 0; p < skeleton.jointCount() && pelvisHub.joint < 0; ++p) {
        const std::vector<int> branches = branchesOf(shape, p, 0.0);
        if (branches.size() < 3)
            continue;
        for (int spine : branches) {
            std::vector<int> legs;
            for (int b : branches)
                if (b != spine && legs.size() < 2)
                    legs.push_back(b);
            const double legReach = shape.branchReach(legs[0]);
            if (!similar(legReach, shape.branchReach(legs[1])))
                continue;
            for (int c = spine; c < skeleton.jointCount() && pelvisHub.joint < 0; ++c) {
                if (!isBelow(skeleton, spine, c))
                    continue;
                const std::vector<int> up = branchesOf(shape, c, 0.05 * legReach);
                if (up.size() < 3 || shape.branchReach(up[1]) < 0.4 * legReach ||
                    !similar(shape.branchReach(up[0]), shape.branchReach(up[1])))
                    continue;
                pelvisHub = {p, spine, {legs[0], legs[1]}};
                chestHub = {c, up[2], {up[0], up[1]}};
            }
            if (pelvisHub.joint >= 0)
                break;
        }
    }
    if (pelvisHub.joint < 0) {
        *why = Tr::tr("no pelvis with two legs below a chest with two arms and a head");
        return std::nullopt;
    }
    const Hub *pelvis = &pelvisHub, *chest = &chestHub;

    StickJointIndices j;
    j.fill(-1);
    using S = StickJoint;
    const double legReach = shape.branchReach(pelvis->pair[0]);
    const double minBone = 0.02 * legReach;
    j[toIndex(S::Pelvis)] = pelvis->joint;
    const std::vector<int> neckChain = shape.corners(shape.chain(chest->odd), minBone);
    // The head: the last joint of the neck branch that still has a child (the leaf beyond it
    // is the top of the skull).
    j[toIndex(S::Head)] = neckChain.back();
    for (int k : neckChain)
        if (!shape.children[k].empty())
            j[toIndex(S::Head)] = k;
    int limbs[2][2][3]; // [legs|arms][branch][upper, middle, lower]
    const Hub *hub[2] = {pelvis, chest};
    for (int h = 0; h < 2; ++h)
        for (int b = 0; b < 2; ++b)
            if (!limbJoints(shape, shape.chain(hub[h]->pair[b]), minBone, limbs[h][b][0],
                            limbs[h][b][1], limbs[h][b][2])) {
                *why = Tr::tr("a limb has fewer than two bones");
                return std::nullopt;
            }

    // The neck is the base of the neck branch; where the arms leave from the neck itself (the
    // branch holds only the head), it is the hub.
    j[toIndex(S::Neck)] =
        neckChain.front() != j[toIndex(S::Head)] ? neckChain.front() : chest->joint;

    // Left is up x forward. Up is taken as the direction from the pelvis to the neck; forward
    // as the way the feet point (ankle to toe tip), or where there are no feet, the side the
    // knees bend towards (the knee sits in front of the hip-ankle line).
    const Eigen::Vector3d up = (pose[j[toIndex(S::Neck)]] - pose[pelvis->joint]).normalized();
    Eigen::Vector3d forward = Eigen::Vector3d::Zero();
    for (int b = 0; b < 2; ++b) {
        const Eigen::Vector3d hip = pose[limbs[0][b][0]], knee = pose[limbs[0][b][1]],
                              ankle = pose[limbs[0][b][2]];
        const std::vector<int> leg = shape.chain(pelvis->pair[b]);
        const Eigen::Vector3d toe = pose[leg.back()] - ankle;
        const Eigen::Vector3d axis = (ankle - hip).normalized();
        const Eigen::Vector3d bend = (knee - hip) - axis.dot(knee - hip) * axis;
        const Eigen::Vector3d flatToe = toe - up.dot(toe) * up;
        forward += flatToe.norm() > 0.05 * legReach ? Eigen::Vector3d(flatToe) : bend;
    }
    forward -= up.dot(forward) * up;
    const Eigen::Vector3d left = up.cross(forward);
    // Legs by the bend of the knees; arms by the side of the hips they are on, which holds
    // whatever the arms do.
    const Eigen::Vector3d hipSide = pose[limbs[0][0][0]] - pose[limbs[0][1][0]];
    const double legSide = hipSide.dot(left);
    const double armSide =
        (pose[limbs[1][0][0]] - pose[limbs[1][1][0]]).dot(legSide >= 0 ? hipSide : -hipSide);
    const StickJoint leftJoints[2][3] = {{S::LeftHip, S::LeftKnee, S::LeftAnkle},
                                         {S::LeftShoulder, S::LeftElbow, S::LeftWrist}};
    for (int h = 0; h < 2; ++h) {
        // Straight legs give no forward; then sides stay as found, which downstream code
        // tolerates because it considers both left/right assignments anyway.
        const int l = (h == 0 ? legSide : armSide) >= 0 ? 0 : 1;
        for (int k = 0; k < 3; ++k) {
            j[toIndex(leftJoints[h][k])] = limbs[h][l][k];
            j[toIndex(mirrored(leftJoints[h][k]))] = limbs[h][1 - l][k];
        }
    }
    return j;
}

} // namespace ms::detail

#include "compose/FootContact.h"

#include "motion/ForwardKinematics.h"

#include <algorithm>
#include <limits>

namespace ms {

FootContact::FootContact(double ground, double height, double fps)
    : m_maxHeight(ground + kHeight * height), m_maxStep(kSpeed * height / fps)
{
}

bool FootContact::planted(const Eigen::Vector3d &from, const Eigen::Vector3d &to) const
{
    return std::max(from.y(), to.y()) <= m_maxHeight && (to - from).norm() <= m_maxStep;
}

std::array<int, 2> FootContact::ankles(const HumanoidMap &map)
{
    return {map.joint(StickJoint::LeftAnkle), map.joint(StickJoint::RightAnkle)};
}

std::array<std::vector<bool>, 2> FootContact::plantedFeet(const Motion &motion)
{
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    const int frames = motion.frameCount();
    if (!map || frames < 2)
        return {};
    const std::array<int, 2> feet = ankles(*map);
    std::array<std::vector<Eigen::Vector3d>, 2> track;
    double ground = std::numeric_limits<double>::max();
    double height = 0;
    for (int f = 0; f < frames; ++f) {
        const std::vector<Eigen::Vector3d> positions = worldPositions(motion, f);
        if (f == 0)
            height = bodyHeight(map->stickPose(positions));
        for (size_t side = 0; side < 2; ++side) {
            track[side].push_back(positions[size_t(feet[side])]);
            ground = std::min(ground, track[side].back().y());
        }
    }
    const FootContact contact(ground, height, motion.fps());
    std::array<std::vector<bool>, 2> planted;
    for (size_t side = 0; side < 2; ++side) {
        const std::vector<Eigen::Vector3d> &t = track[side];
        planted[side].push_back(contact.planted(t[0], t[1]));
        for (size_t f = 1; f < t.size(); ++f)
            planted[side].push_back(contact.planted(t[f - 1], t[f]));
    }
    return planted;
}

} // namespace ms

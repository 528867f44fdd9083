#include "compose/FootLock.h"

#include "motion/ForwardKinematics.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ms {

FootLock::FootLock(const HumanoidMap &map, double fps)
    : m_fade(std::max(2, int(std::lround(0.12 * fps)))), m_legs(legsOf(map))
{
}

bool FootLock::apply(Motion &out, int f, const std::array<bool, 2> &planted)
{
    std::vector<Eigen::Vector3d> before;
    bool active = false;
    for (size_t side = 0; side < 2; ++side) {
        Leg &leg = m_state[side];
        if (planted[side] && !leg.locked) {
            if (before.empty())
                before = worldPositions(out, std::max(0, f - (m_started ? 0 : 1)));
            // A new run starts from where the foot is shown: the fading target if any.
            leg.pin = leg.fading > 0 ? leg.last : before[size_t(m_legs[side].ankle)];
            leg.locked = true;
            leg.fading = 0;
        } else if (!planted[side] && leg.locked) {
            leg.locked = false;
            leg.fadeLength = m_fade;
            leg.fading = m_fade;
        }
        if (!leg.locked && leg.fading == 0)
            continue;
        Eigen::Vector3d target = leg.pin;
        if (!leg.locked) {
            const Eigen::Vector3d free = worldPositions(out, f)[size_t(m_legs[side].ankle)];
            const double t = double(leg.fadeLength - leg.fading + 1) / (leg.fadeLength + 1);
            const double keep = 1 - t * t * (3 - 2 * t);
            target = keep * leg.pin + (1 - keep) * free;
            --leg.fading;
        }
        leg.last = reachWithLeg(out, f, m_legs[side], target);
        active = active || leg.locked || leg.fading > 0;
    }
    m_started = true;
    return active;
}

} // namespace ms

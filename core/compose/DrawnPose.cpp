#include "compose/DrawnPose.h"

#include <cmath>
#include <utility>

namespace ms {

bool DrawnPose::drawn() const
{
    for (const double w : weights)
        if (w > 0)
            return true;
    return false;
}

DrawnPose DrawnPose::withSidesSwapped(bool arms, bool legs) const
{
    DrawnPose out = *this;
    auto swap = [&](StickJoint j) {
        const size_t a = size_t(toIndex(j)), b = size_t(toIndex(mirrored(j)));
        out.joints[a] = joints[b];
        out.weights[a] = weights[b];
    };
    for (int k = 0; k < kStickJointCount; ++k) {
        const StickJoint j = StickJoint(k);
        const bool arm = j == StickJoint::LeftShoulder || j == StickJoint::RightShoulder ||
                         j == StickJoint::LeftElbow || j == StickJoint::RightElbow ||
                         j == StickJoint::LeftWrist || j == StickJoint::RightWrist;
        const bool leg = j == StickJoint::LeftHip || j == StickJoint::RightHip ||
                         j == StickJoint::LeftKnee || j == StickJoint::RightKnee ||
                         j == StickJoint::LeftAnkle || j == StickJoint::RightAnkle;
        if ((arm && arms) || (leg && legs))
            swap(j);
    }
    return out;
}

void DrawnPose::appendTo(QList<double> &numbers) const
{
    for (int k = 0; k < kStickJointCount; ++k)
        numbers << joints[size_t(k)].x() << joints[size_t(k)].y() << weights[size_t(k)];
    numbers << double(int(armSidesKnown) | int(legSidesKnown) << 1);
}

std::optional<DrawnPose> DrawnPose::read(const QList<double> &numbers, qsizetype at)
{
    if (at < 0 || at + kNumbers > numbers.size())
        return std::nullopt;
    // A figure is a unit tall: a joint a hundred heights from its pelvis is no drawing.
    constexpr double kFarthest = 100;
    DrawnPose pose;
    for (int k = 0; k < kStickJointCount; ++k) {
        const double x = numbers[at + 3 * k], y = numbers[at + 3 * k + 1];
        const double w = numbers[at + 3 * k + 2];
        if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > kFarthest ||
            std::abs(y) > kFarthest || !(w >= kGuessed && w <= kPlacedByHand))
            return std::nullopt;
        pose.joints[size_t(k)] = {x, y};
        pose.weights[size_t(k)] = w;
    }
    const double sides = numbers[at + kNumbers - 1];
    if (sides != 0 && sides != 1 && sides != 2 && sides != 3)
        return std::nullopt;
    pose.armSidesKnown = int(sides) & 1;
    pose.legSidesKnown = int(sides) & 2;
    return pose;
}

} // namespace ms

#include "compose/DrawnPose.h"

#include "sketch/Sketch.h"

#include <cmath>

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
    for (int k = 0; k < kStickJointCount; ++k) {
        const size_t from = size_t(toIndex(readingOf(StickJoint(k), arms, legs)));
        out.joints[size_t(k)] = joints[from];
        out.weights[size_t(k)] = weights[from];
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

#include "motion/Units.h"

#include "humanoid/HumanoidMap.h"
#include "motion/ForwardKinematics.h"

#include <array>
#include <cmath>
#include <limits>

namespace ms {

namespace {

struct NamedUnit
{
    double meters;
    const char *name;
};

// The last is the CMU database's (an ASF's default "length 0.45": inches / 0.45), which its BVH
// conversions keep without saying so.
constexpr std::array<NamedUnit, 5> kUnits = {
    {{1.0, "m"}, {0.01, "cm"}, {0.001, "mm"}, {0.0254, "in"}, {0.0254 / 0.45, "CMU units"}}};

// Legs, trunk and neck of an adult (bodyHeight()), in metres.
constexpr double kTypicalBody = 1.45;

} // namespace

QString LengthUnit::name() const
{
    for (const NamedUnit &unit : kUnits)
        if (std::abs(meters - unit.meters) < 1e-9 * unit.meters)
            return QString::fromLatin1(unit.name);
    return QString::number(meters, 'g', 6) + u" m"_qs;
}

LengthUnit lengthUnitOf(const Motion &motion)
{
    if (motion.skeleton().metersPerUnit() > 0)
        return {motion.skeleton().metersPerUnit(), true};
    const Result<HumanoidMap> map = HumanoidMap::detect(motion);
    if (!map || motion.frameCount() == 0)
        return {0.01, false};
    const double body = bodyHeight(map->stickPose(worldPositions(motion, 0)));
    if (!(body > 0) || !std::isfinite(body))
        return {0.01, false};
    // Metres first, then centimetres: any character from a toddler to a giant stays as its
    // file has it. Else the unit that brings the body nearest an adult's size.
    if (body >= 0.5 && body <= 4.0)
        return {1.0, false};
    if (body >= 50 && body <= 400)
        return {0.01, false};
    double best = 0.01, bestMiss = std::numeric_limits<double>::infinity();
    for (const NamedUnit &unit : kUnits) {
        const double miss = std::abs(std::log(body * unit.meters / kTypicalBody));
        if (miss < bestMiss) {
            bestMiss = miss;
            best = unit.meters;
        }
    }
    return {best, false};
}

Motion scaled(const Motion &motion, double factor)
{
    Motion out = motion;
    Skeleton &skeleton = out.skeleton();
    for (int j = 0; j < skeleton.jointCount(); ++j)
        skeleton.joint(j).offset *= factor;
    if (skeleton.metersPerUnit() > 0)
        skeleton.setMetersPerUnit(skeleton.metersPerUnit() / factor);
    for (int f = 0; f < out.frameCount(); ++f)
        for (int j = 0; j < out.jointCount(); ++j)
            out.translation(f, j) *= factor;
    return out;
}

double standingHeight(const Motion &motion)
{
    const std::vector<Eigen::Vector3d> p =
        motion.frameCount() > 0 ? worldPositions(motion, 0) : motion.skeleton().restPositions();
    if (p.empty())
        return 0;
    double low = p.front().y(), high = low;
    for (const Eigen::Vector3d &q : p) {
        low = std::min(low, q.y());
        high = std::max(high, q.y());
    }
    return high - low;
}

} // namespace ms

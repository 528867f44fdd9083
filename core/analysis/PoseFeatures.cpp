#include "analysis/PoseFeatures.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace ms {

QString featureName(Feature feature)
{
    static const char *const names[kFeatureCount] = {
        "hand-hand",         "foot-foot",          "left hand-head",    "right hand-head",
        "left hand-pelvis",  "right hand-pelvis",  "hand order",        "foot order",
        "left hand height",  "right hand height",  "left hand forward", "right hand forward",
        "left foot forward", "right foot forward", "left elbow angle",  "right elbow angle",
        "left knee angle",   "right knee angle",   "left foot height",  "right foot height",
        "trunk inclination"};
    return QString::fromLatin1(names[static_cast<int>(feature)]);
}

namespace {

// The angle a limb bends at its middle joint: 0 when straight.
float bend(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
{
    const Eigen::Vector3d upper = b - a, lower = c - b;
    const double n = upper.norm() * lower.norm();
    if (n < 1e-12)
        return 0.0f;
    return float(std::acos(std::clamp(upper.dot(lower) / n, -1.0, 1.0)));
}

} // namespace

FeatureVector poseFeatures(const StickPose &p)
{
    using S = StickJoint;
    auto at = [&](S j) -> const Eigen::Vector3d & { return p[toIndex(j)]; };
    const Eigen::Vector3d &neck = at(S::Neck), &pelvis = at(S::Pelvis), &head = at(S::Head);
    const Eigen::Vector3d &lw = at(S::LeftWrist), &rw = at(S::RightWrist);
    const Eigen::Vector3d &la = at(S::LeftAnkle), &ra = at(S::RightAnkle);
    FeatureVector f;
    auto set = [&](Feature feature, double value) { f[static_cast<int>(feature)] = float(value); };
    set(Feature::HandDistance, (lw - rw).norm());
    set(Feature::FootDistance, (la - ra).norm());
    set(Feature::LeftHandToHead, (lw - head).norm());
    set(Feature::RightHandToHead, (rw - head).norm());
    set(Feature::LeftHandToPelvis, (lw - pelvis).norm());
    set(Feature::RightHandToPelvis, (rw - pelvis).norm());
    set(Feature::HandOrder, lw.x() - rw.x());
    set(Feature::FootOrder, la.x() - ra.x());
    set(Feature::LeftHandHeight, lw.y() - neck.y());
    set(Feature::RightHandHeight, rw.y() - neck.y());
    set(Feature::LeftHandForward, lw.z());
    set(Feature::RightHandForward, rw.z());
    set(Feature::LeftFootForward, la.z());
    set(Feature::RightFootForward, ra.z());
    // Shoulders at the neck and hips at the pelvis, as in a sketch.
    set(Feature::LeftElbowAngle, bend(neck, at(S::LeftElbow), lw));
    set(Feature::RightElbowAngle, bend(neck, at(S::RightElbow), rw));
    set(Feature::LeftKneeAngle, bend(pelvis, at(S::LeftKnee), la));
    set(Feature::RightKneeAngle, bend(pelvis, at(S::RightKnee), ra));
    set(Feature::LeftFootHeight, la.y() - pelvis.y());
    set(Feature::RightFootHeight, ra.y() - pelvis.y());
    const Eigen::Vector3d trunk = neck - pelvis;
    set(Feature::TrunkInclination,
        trunk.norm() < 1e-12 ? 0.0 : std::acos(std::clamp(trunk.normalized().y(), -1.0, 1.0)));
    return f;
}

FeatureNormalizer::FeatureNormalizer()
{
    m_low.fill(0.0f);
    m_high.fill(1.0f);
}

FeatureNormalizer FeatureNormalizer::fromSamples(const std::vector<FeatureVector> &samples)
{
    FeatureNormalizer n;
    if (samples.empty())
        return n;
    std::vector<float> column(samples.size());
    for (int k = 0; k < kFeatureCount; ++k) {
        for (size_t i = 0; i < samples.size(); ++i)
            column[i] = samples[i][k];
        auto percentile = [&](double q) {
            const size_t at = std::min(column.size() - 1, size_t(q * (column.size() - 1) + 0.5));
            std::nth_element(column.begin(), column.begin() + at, column.end());
            return column[at];
        };
        n.m_low[k] = percentile(0.05);
        n.m_high[k] = percentile(0.95);
        // A feature that never varies would divide by zero; give it a unit range.
        if (!(n.m_high[k] - n.m_low[k] > 1e-6f))
            n.m_high[k] = n.m_low[k] + 1.0f;
    }
    return n;
}

FeatureVector FeatureNormalizer::apply(const FeatureVector &raw) const
{
    FeatureVector out;
    for (int k = 0; k < kFeatureCount; ++k)
        out[k] = (raw[k] - m_low[k]) / (m_high[k] - m_low[k]);
    return out;
}

QJsonObject FeatureNormalizer::toJson() const
{
    QJsonArray low, high;
    for (int k = 0; k < kFeatureCount; ++k) {
        low.append(m_low[k]);
        high.append(m_high[k]);
    }
    return {{u"low"_qs, low}, {u"high"_qs, high}};
}

bool FeatureNormalizer::fromJson(const QJsonObject &json, FeatureNormalizer &n)
{
    const QJsonArray low = json[u"low"_qs].toArray(), high = json[u"high"_qs].toArray();
    if (low.size() != kFeatureCount || high.size() != kFeatureCount)
        return false;
    for (int k = 0; k < kFeatureCount; ++k) {
        n.m_low[k] = float(low[k].toDouble());
        n.m_high[k] = float(high[k].toDouble());
        if (!std::isfinite(n.m_low[k]) || !(n.m_high[k] > n.m_low[k]))
            return false;
    }
    return true;
}

void leaveOutLimbs(FeatureVector &features, bool leftArm, bool rightArm, bool leftLeg,
                   bool rightLeg)
{
    using F = Feature;
    const float none = std::numeric_limits<float>::quiet_NaN();
    const auto clear = [&](std::initializer_list<F> list) {
        for (const F f : list)
            features[size_t(f)] = none;
    };
    if (leftArm)
        clear({F::LeftHandToHead, F::LeftHandToPelvis, F::LeftHandHeight, F::LeftHandForward,
               F::LeftElbowAngle});
    if (rightArm)
        clear({F::RightHandToHead, F::RightHandToPelvis, F::RightHandHeight, F::RightHandForward,
               F::RightElbowAngle});
    if (leftArm || rightArm)
        clear({F::HandDistance, F::HandOrder});
    if (leftLeg)
        clear({F::LeftFootForward, F::LeftKneeAngle, F::LeftFootHeight});
    if (rightLeg)
        clear({F::RightFootForward, F::RightKneeAngle, F::RightFootHeight});
    if (leftLeg || rightLeg)
        clear({F::FootDistance, F::FootOrder});
}

} // namespace ms

#pragma once

#include "humanoid/StickFigure.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <vector>

namespace ms {

// The 21 distance and angle functions of a body-frame pose (DESIGN.md, "Pose features"), in
// the families of the paper's Fig. 2. Shoulders are taken at the Neck and hips at the Pelvis,
// as a sketch draws them, so database poses and sketches are measured the same way.
inline constexpr int kFeatureCount = 21;
using FeatureVector = std::array<float, kFeatureCount>;

enum class Feature : int {
    HandDistance, // wrist to wrist
    FootDistance, // ankle to ankle
    LeftHandToHead,
    RightHandToHead,
    LeftHandToPelvis,
    RightHandToPelvis,
    HandOrder,      // left wrist's lateral place minus the right's: < 0 when crossed
    FootOrder,      // the same for the ankles
    LeftHandHeight, // wrist above (> 0) or below the neck
    RightHandHeight,
    LeftHandForward, // wrist in front of (> 0) or behind the pelvis
    RightHandForward,
    LeftFootForward,
    RightFootForward,
    LeftElbowAngle, // radians; 0 straight, growing as it bends
    RightElbowAngle,
    LeftKneeAngle,
    RightKneeAngle,
    LeftFootHeight, // ankle height against the pelvis
    RightFootHeight,
    TrunkInclination, // angle of pelvis-to-neck from vertical, radians
};

QString featureName(Feature feature);

// pose must be in the body frame (toBodyFrame).
FeatureVector poseFeatures(const StickPose &bodyPose);

// A partial figure's features say nothing of the limbs not drawn: theirs are set to NaN, which
// the search leaves out of its distance (FeatureDistance).
void leaveOutLimbs(FeatureVector &features, bool leftArm, bool rightArm, bool leftLeg,
                   bool rightLeg);

// Brings every feature to about the same range over a database: (value - low) / (high - low)
// with low and high the 5th and 95th percentiles, robust to a few wild poses.
class FeatureNormalizer
{
public:
    FeatureNormalizer();
    static FeatureNormalizer fromSamples(const std::vector<FeatureVector> &samples);

    FeatureVector apply(const FeatureVector &raw) const;
    float low(int feature) const { return m_low[feature]; }
    float high(int feature) const { return m_high[feature]; }

    QJsonObject toJson() const;
    static bool fromJson(const QJsonObject &json, FeatureNormalizer &normalizer);

private:
    FeatureVector m_low{};
    FeatureVector m_high{};
};

} // namespace ms

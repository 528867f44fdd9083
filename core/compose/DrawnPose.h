#pragma once

#include "humanoid/StickFigure.h"

#include <Eigen/Core>
#include <QList>

#include <array>
#include <optional>

namespace ms {

// A keyframe as drawn: the pose a Warp bends its clip towards. Each stick joint's place in the
// picture about the pelvis, y up, in the drawing's figure heights, and how far it is to be
// believed: 0 not drawn or placed by proportion (the recogniser's guess), 1 read off the
// strokes, 2 placed by hand (Adjust joints). A drawing puts the shoulders at the neck and the
// hips at the pelvis, so those carry no weight of their own.
struct DrawnPose
{
    static constexpr double kGuessed = 0, kRead = 1, kPlacedByHand = 2;

    // (Eigen leaves its vectors uninitialised: joints with no weight must still be numbers.)
    std::array<Eigen::Vector2d, kStickJointCount> joints = [] {
        std::array<Eigen::Vector2d, kStickJointCount> zero;
        zero.fill(Eigen::Vector2d::Zero());
        return zero;
    }();
    std::array<double, kStickJointCount> weights{};
    // Whether the drawing's "left" limbs are the figure's left (a left-limb pen); otherwise
    // either limb of a pair may be the left one, and the warp takes the reading its clip fits.
    bool armSidesKnown = false;
    bool legSidesKnown = false;

    // Whether any joint is to be followed.
    bool drawn() const;
    double weight(StickJoint j) const { return weights[size_t(toIndex(j))]; }
    const Eigen::Vector2d &at(StickJoint j) const { return joints[size_t(toIndex(j))]; }

    // The same drawing with its arms (and/or legs) read the other way round (readingOf).
    DrawnPose withSidesSwapped(bool arms, bool legs) const;

    // How a Warp node keeps drawings: kNumbers numbers each, one after another (x, y and weight
    // per joint, then the known sides as bits).
    static constexpr int kNumbers = 3 * kStickJointCount + 1;
    void appendTo(QList<double> &numbers) const;
    // The drawing starting at numbers[at]; none when there are not kNumbers numbers there or
    // they are not a drawing (a weight out of 0..2, a coordinate not finite or absurdly far).
    static std::optional<DrawnPose> read(const QList<double> &numbers, qsizetype at);
};

} // namespace ms

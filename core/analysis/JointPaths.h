#pragma once

#include "humanoid/StickFigure.h"

#include <Eigen/Core>

#include <vector>

namespace ms {

// The joints a motion trail can be drawn from (issue 25): the hands, the feet and the pelvis.
inline constexpr StickJoint kTrailJoints[] = {StickJoint::Pelvis, StickJoint::LeftWrist,
                                              StickJoint::RightWrist, StickJoint::LeftAnkle,
                                              StickJoint::RightAnkle};
inline constexpr int kTrailJointCount = 5;

// The place of joint in kTrailJoints; -1 when no trail is drawn from it.
int trailJointIndex(StickJoint joint);

// Where the trail joints go over a whole motion, sampled at kRate: world positions in body
// heights, the first frame's pelvis at the origin. A drawn trail is compared with these (the
// database keeps only key poses otherwise, and a trail is about what happens between them).
// At 15 Hz Bandai's 3.9 hours take 12 MB; a hand's sweep of half a second still has 8 samples.
class JointPaths
{
public:
    static constexpr double kRate = 15; // samples per second

    JointPaths() = default;
    // world: every frame's world stick pose; height: the body height the key poses use.
    static JointPaths of(const std::vector<StickPose> &world, double fps, double height);
    // Samples as stored (kTrailJointCount x 3 floats each); a trailing partial sample is dropped.
    static JointPaths fromValues(std::vector<float> values);

    bool empty() const { return m_values.empty(); }
    int sampleCount() const { return int(m_values.size() / (kTrailJointCount * 3)); }
    const std::vector<float> &values() const { return m_values; }
    // trailJoint: an index into kTrailJoints; the position at time t (seconds), linearly
    // between samples, held at the ends.
    Eigen::Vector3d at(double t, int trailJoint) const;
    // The joint's path from t0 to t1 in `steps` equal steps (steps + 1 points), as a body
    // with `heading` (MotionSummary::headings) sees it: from the pelvis where it is at t0, in
    // that body's frame (x left, y up, z forward), in body heights. What a trail drawn on a
    // keyframe with that heading is compared with.
    std::vector<Eigen::Vector3d> seenFrom(double t0, double t1, int trailJoint, int steps,
                                          double heading) const;

private:
    Eigen::Vector3d sample(int i, int trailJoint) const;
    std::vector<float> m_values;
};

} // namespace ms

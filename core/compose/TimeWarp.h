#pragma once

#include "Result.h"
#include "motion/Motion.h"

#include <QStringList>

#include <vector>

namespace ms {

// A smooth, monotone map from output frames to input frames that plays given input frames
// (keys) at given output frames (times): a monotone cubic (Fritsch–Carlson) through the keys,
// the clip's own speed after the last one. The speed of every stretch between keys (and of the
// head before the first) is bounded: a stretch that would have to play faster or slower is
// given the nearest speed allowed, its key and those after it move, and a note says so.
//
// A stretch may also be bounded frame by frame (stepLimits: the fastest each step of the input,
// frame f to f + 1, may play), so that a joint is never sped up beyond the fastest its clip
// moves: such a stretch gains its time where the clip moves slowly and plays its fast moves at
// no more than their limit; where even that cannot reach a key in time, the key moves.
class TimeMap
{
public:
    // The speeds a Warp plays a stretch at, at most half and twice its clip's own.
    static constexpr double kSlowest = 0.5;
    static constexpr double kFastest = 2.0;
    // A step this share over the peak (belowPeak) counts as at it: the cubic's rounding.
    static constexpr double kOverPeak = 1e-3;

    // keys: strictly increasing input frames within [0, inputFrames - 1]; times: the output
    // frame each should play at, increasing. slowest/fastest: input frames per output frame.
    // stepLimits: empty, or one per input step (each held within slowest..fastest).
    // keyNumbers: what the notes call each key (the sketch's keyframe numbers), else 1, 2, ...
    static Result<TimeMap> through(const std::vector<double> &keys,
                                   const std::vector<double> &times, int inputFrames,
                                   double slowest = kSlowest, double fastest = kFastest,
                                   const std::vector<double> &stepLimits = {},
                                   const std::vector<int> &keyNumbers = {});

    // The same with times counted from the first key's, which plays `head` output frames in
    // (the frames before it stretched to fill them), or where the input has it when head < 0:
    // how a Warp node places its keys.
    static Result<TimeMap> fromFirstKey(const std::vector<double> &keys, std::vector<double> times,
                                        double head, int inputFrames,
                                        const std::vector<double> &stepLimits = {},
                                        const std::vector<int> &keyNumbers = {});

    // fromFirstKey for `played`, no joint of whose body moves further in an output frame than
    // `peak` wherever the bound allows: limited by stepLimits, then, where the curve's easing
    // from one speed to the next still carries a joint past the peak, those steps slowed (a
    // few rounds). warped: when given, `played` played through the map returned (what the
    // last round measured, so the caller need not warp it again); left as it is when the map
    // would be longer than a Motion may be.
    static Result<TimeMap> belowPeak(const std::vector<double> &keys,
                                     const std::vector<double> &times, double head,
                                     const Motion &played, double peak, Motion *warped = nullptr,
                                     const std::vector<int> &keyNumbers = {});

    // The input frame output frame u shows (clamped to the input's frames).
    double input(double u) const;
    // The output frame that shows input frame x: the inverse.
    double output(double x) const;
    // How many output frames the map plays: up to the input's last frame.
    int outputFrames() const;
    // Where each key plays after bounding, in output frames.
    const std::vector<double> &keyTimes() const { return m_keyTimes; }
    // What bounding moved, in the user's words; empty when every key is where it was asked.
    const QStringList &notes() const { return m_notes; }

private:
    std::vector<double> m_u, m_x, m_slope; // knots and the curve's slope at each
    std::vector<double> m_keyTimes;
    QStringList m_notes;
};

// The fastest each step of `played` may play so that no joint of its body moves further in an
// output frame than `peak` (in the motion's length units, e.g. its source clip's largestStep).
std::vector<double> stepLimits(const Motion &played, double peak);

// The motion played through the map, frame by frame (slerped between input frames).
Motion timeWarped(const Motion &motion, const TimeMap &map);

} // namespace ms

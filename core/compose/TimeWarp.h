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
class TimeMap
{
public:
    // keys: strictly increasing input frames within [0, inputFrames - 1]; times: the output
    // frame each should play at, increasing. slowest/fastest: input frames per output frame.
    static Result<TimeMap> through(const std::vector<double> &keys,
                                   const std::vector<double> &times, int inputFrames,
                                   double slowest = 0.5, double fastest = 2.0);

    // The same with times counted from the first key's, which plays `head` output frames in
    // (the frames before it stretched to fill them), or where the input has it when head < 0:
    // how a Warp node places its keys.
    static Result<TimeMap> fromFirstKey(const std::vector<double> &keys, std::vector<double> times,
                                        double head, int inputFrames);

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

// The motion played through the map, frame by frame (slerped between input frames).
Motion timeWarped(const Motion &motion, const TimeMap &map);

} // namespace ms

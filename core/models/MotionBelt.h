#pragma once

#include "humanoid/StickFigure.h"

#include <QMetaType>

#include <vector>

namespace ms {

class MotionDatabase;
struct MotionSummary;

// What a Motion Belt shows of a clip: its key poses (body frame) at their frames, and the part
// of the clip that matched the sketch. Item models hand it to views in their BeltRole.
struct MotionBelt
{
    std::vector<StickPose> poses;
    std::vector<int> frames;
    // The yaw each pose is drawn from (PoseKeyframe::bestView), chosen once with the poses
    // instead of on every paint; empty: chosen as drawn.
    std::vector<double> views;
    int frameCount = 0;
    double fps = 30;
    int spanStart = -1, spanEnd = -1; // the matched frames; -1: none

    // The belt of an analysed motion (its keyframes and their poses), with no matched span.
    static MotionBelt fromSummary(const MotionSummary &summary);
    // The belt of an indexed clip from the poses the database keeps (empty when it has none).
    static MotionBelt ofDatabaseMotion(const MotionDatabase &database, int motion);

    // Fills views for the poses (both factories do).
    void chooseViews();
};

} // namespace ms

Q_DECLARE_METATYPE(ms::MotionBelt)

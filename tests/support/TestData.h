#pragma once

#include "Result.h"
#include "humanoid/StickFigure.h"
#include "motion/Motion.h"

#include <QString>
#include <QTest>

#include <vector>

namespace ms::test {

// The unpacked ../shared/data folder (MOTIONSKETCH_DATA, default ~/.cache/motionsketch-data),
// or empty when it is not there.
QString dataRoot();
// A path inside it, or empty when missing.
QString dataFile(const QString &relative);
QString bandaiFolder();
// Every Bandai Namco BVH file, sorted.
QStringList bandaiFiles();

// A small humanoid motion built in code (CMU-like names), for tests that need no data.
Motion syntheticWalk(int frames = 40, double fps = 30.0);

// "synthetic" (syntheticWalk(90)) or a file under the data folder. *missing is set when the
// data is not there, so that the caller can skip.
Result<Motion> sampleMotion(const QString &source, bool *missing);

// Stick poses of every frame (through the motion's humanoid map).
std::vector<StickPose> stickTrajectory(const Motion &motion);

// The largest distance between joints of the same name, over every frame, divided by the
// body height of a. Joints missing from b are skipped; returns -1 when frame counts differ.
double maxJointError(const Motion &a, const Motion &b, int *worstFrame = nullptr,
                     QString *worstJoint = nullptr);

double motionBodyHeight(const Motion &motion);

} // namespace ms::test

// Loads a sample motion (sampleMotion) into `var`, skipping the test when the data is missing.
#define LOAD(var, source)                                                                          \
    bool var##Missing = false;                                                                     \
    Result<Motion> var##Loaded = ms::test::sampleMotion(source, &var##Missing);                    \
    if (var##Missing)                                                                              \
        QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA");     \
    QVERIFY2(var##Loaded.ok(), qPrintable(var##Loaded.error()));                                   \
    const Motion &var = *var##Loaded

#define MS_REQUIRE_DATA(path)                                                                      \
    do {                                                                                           \
        if ((path).isEmpty())                                                                      \
            QSKIP("motion data not found: run ../shared/data/unpack.sh or set MOTIONSKETCH_DATA"); \
    } while (false)

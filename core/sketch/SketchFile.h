#pragma once

#include "Result.h"
#include "sketch/Sketch.h"

#include <QByteArray>
#include <QString>

namespace ms {

// The sketch file of DESIGN.md ("Sketch file"): UTF-8 JSON, canvas pixels with y down.
// Reading validates everything and names the first problem it finds ("keyframe 2, stroke 5,
// point 17: not a number"); it never crashes and never allocates in proportion to what a file
// merely claims. Writing goes through QSaveFile, so a crash mid-save leaves the old file.
class SketchFile
{
public:
    static constexpr qint64 kMaxBytes = 64 * 1024 * 1024;
    static constexpr int kMaxPoints = 1'000'000; // in the whole sketch
    // A storyboard has a few dozen; searching 1,000 took 35 s, 256 take 4 s (Bandai set 1).
    static constexpr int kMaxKeyframes = 256;
    // A floor route's points, and how far from the origin they may be (metres): a stage, not
    // a map.
    static constexpr int kMaxPathPoints = 100'000;
    static constexpr double kFarthestPathPoint = 10'000;

    static Result<Sketch> read(const QString &path);
    // name is used in messages (the file name, or "clipboard").
    static Result<Sketch> parse(const QByteArray &json, const QString &name = {});

    static QByteArray toJson(const Sketch &sketch);
    static Status write(const Sketch &sketch, const QString &path);
};

} // namespace ms
